#include "repl/history_file.hpp"

#include <cstdlib>
#include <string_view>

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

}  // namespace imp
