#include "repl/history_file.hpp"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <string_view>

#include <sys/stat.h>

namespace imp {

std::optional<std::filesystem::path> history_path(GetEnv getenv_fn) {
    if (!getenv_fn) getenv_fn = [](const char* name) -> const char* { return std::getenv(name); };
    if (const char* explicit_path = getenv_fn("IMP_HISTORY")) {
        if (std::string_view(explicit_path).empty()) return std::nullopt;
        return std::filesystem::path(explicit_path);
    }
    const char* home = getenv_fn("HOME");
    if (!home || std::string_view(home).empty()) return std::nullopt;
    return std::filesystem::path(home) / ".imp_history";
}

std::optional<std::string> history_file_problem(const std::filesystem::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        if (errno == ENOENT) return std::nullopt;
        return std::string("cannot be read");
    }
    if (!S_ISREG(st.st_mode)) return std::string("is not a regular file");
    if (static_cast<std::uintmax_t>(st.st_size) > kMaxHistoryFileBytes)
        return std::string("is larger than a history file (over 4 MiB)");
    if (st.st_size == 0) return std::nullopt;
    // libedit's format begins with this line.
    constexpr std::string_view kHeader = "_HiStOrY_V2_";
    std::ifstream in(path, std::ios::binary);
    std::string first_line;
    std::getline(in, first_line);
    if (first_line != kHeader) return std::string("is not a history file (it does not start with ") +
                                      std::string(kHeader) + ")";
    return std::nullopt;
}

}  // namespace imp
