#include "source/read_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "source/source.hpp"

namespace imp {

namespace {

std::string lowercase_first(std::string s) {
    if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z') s[0] = static_cast<char>(s[0] - 'A' + 'a');
    return s;
}

FileContents read_stream(std::FILE* in) {
    std::string text;
    char buffer[1 << 16];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, in)) > 0) {
        text.append(buffer, n);
        if (text.size() > kMaxSourceBytes) return {std::nullopt, "file is too large (over 256 MiB)"};
    }
    if (std::ferror(in)) return {std::nullopt, lowercase_first(std::strerror(errno))};
    return {std::move(text), ""};
}

}  // namespace

FileContents read_source_file(const std::string& path) {
    if (path == "-") return read_stream(stdin);
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return {std::nullopt, "is a directory"};
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!in) return {std::nullopt, lowercase_first(std::strerror(errno))};
    return read_stream(in.get());
}

}  // namespace imp
