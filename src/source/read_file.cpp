#include "source/read_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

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

struct Descriptor {
    int fd;
    ~Descriptor() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

FileContents read_regular_file(const std::string& path, std::size_t max_bytes) {
    // Non-blocking, so that opening a FIFO does not wait for a writer.
    Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
    if (file.fd < 0) return {std::nullopt, lowercase_first(std::strerror(errno))};
    struct stat st {};
    if (::fstat(file.fd, &st) != 0) return {std::nullopt, lowercase_first(std::strerror(errno))};
    if (S_ISDIR(st.st_mode)) return {std::nullopt, "is a directory"};
    if (!S_ISREG(st.st_mode)) return {std::nullopt, "is not a regular file (a device, FIFO or socket)"};
    const FileContents too_large{std::nullopt, "file is too large (over " + std::to_string(max_bytes >> 20) + " MiB)"};
    if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) return too_large;
    std::string text;
    char buffer[1 << 16];
    while (true) {
        const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return {std::nullopt, lowercase_first(std::strerror(errno))};
        if (n == 0) break;
        text.append(buffer, static_cast<std::size_t>(n));
        // The file may grow while it is read.
        if (text.size() > max_bytes) return too_large;
    }
    return {std::move(text), ""};
}

FileContents read_source_file(const std::string& path) {
    if (path == "-") return read_stream(stdin);
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return {std::nullopt, "is a directory"};
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!in) return {std::nullopt, lowercase_first(std::strerror(errno))};
    return read_stream(in.get());
}

}  // namespace imp
