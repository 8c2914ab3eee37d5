#include "cli/file_watcher.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <system_error>

namespace imp::cli {

namespace {

constexpr std::uint32_t kEvents =
    IN_CLOSE_WRITE | IN_MODIFY | IN_MOVED_TO | IN_MOVED_FROM | IN_CREATE | IN_DELETE | IN_ATTRIB;

std::filesystem::path absolute_folder(const std::filesystem::path& file) {
    std::error_code ec;
    std::filesystem::path full = std::filesystem::absolute(file, ec).lexically_normal();
    return full.parent_path();
}

// Waits until one of `fds` (a negative one is left out) is readable or `timeout_ms`
// passes (-1: forever). Returns whether each was readable.
template <std::size_t N>
std::array<bool, N> poll_all(const std::array<int, N>& fds, int timeout_ms) {
    std::array<pollfd, N> polled{};
    for (std::size_t i = 0; i < N; ++i) polled[i] = {fds[i], POLLIN, 0};   // poll skips negative fds
    while (::poll(polled.data(), N, timeout_ms) < 0) {
        if (errno != EINTR) throw std::system_error(errno, std::generic_category(), "poll");
    }
    std::array<bool, N> readable{};
    for (std::size_t i = 0; i < N; ++i) readable[i] = polled[i].revents != 0;
    return readable;
}

}  // namespace

FileWatcher::FileWatcher()
    : fd_(::inotify_init1(IN_NONBLOCK | IN_CLOEXEC)), poke_fd_(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {
    if (fd_ < 0 || poke_fd_ < 0)
        throw std::system_error(errno, std::generic_category(), "cannot watch files (inotify)");
}

FileWatcher::~FileWatcher() {
    ::close(fd_);
    ::close(poke_fd_);
}

void FileWatcher::poke() {
    const std::uint64_t one = 1;
    [[maybe_unused]] ssize_t written = ::write(poke_fd_, &one, sizeof one);   // only fails when it is already poked
}

void FileWatcher::watch(const std::vector<std::filesystem::path>& files) {
    names_.clear();
    std::set<std::filesystem::path> wanted;
    for (const std::filesystem::path& file : files) {
        std::filesystem::path folder = absolute_folder(file);
        names_.insert({folder, file.filename().string()});
        wanted.insert(folder);
    }
    // Folders watched already keep their watch, so no event queued for them is lost.
    for (auto it = folders_.begin(); it != folders_.end();) {
        if (wanted.erase(it->second)) {
            ++it;
            continue;
        }
        ::inotify_rm_watch(fd_, it->first);
        it = folders_.erase(it);
    }
    for (const std::filesystem::path& folder : wanted) {
        const int wd = ::inotify_add_watch(fd_, folder.c_str(), kEvents);
        if (wd >= 0) folders_[wd] = folder;
    }
}

bool FileWatcher::read_events(bool& relevant) {
    std::uint64_t pokes = 0;
    if (::read(poke_fd_, &pokes, sizeof pokes) == sizeof pokes) relevant = true;
    alignas(inotify_event) char buffer[16384];
    const ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n <= 0) return false;
    for (ssize_t at = 0; at < n;) {
        const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
        at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
        auto folder = folders_.find(event->wd);
        if (folder == folders_.end() || event->len == 0) continue;
        if (names_.count({folder->second, std::string(event->name)})) relevant = true;
    }
    return true;
}

bool FileWatcher::changed_since() {
    bool relevant = false;
    while (read_events(relevant)) {}
    pending_ = pending_ || relevant;
    return pending_;
}

FileWatcher::Wake FileWatcher::wait(int stop_fd, std::chrono::milliseconds quiet) {
    while (!pending_) {
        auto [events, poked, stop] = poll_all<3>({fd_, poke_fd_, stop_fd}, -1);
        if (stop) return Wake::stopped;
        if (events || poked) changed_since();
    }
    // The burst ends when the folders have been quiet for `quiet`.
    while (true) {
        auto [events, poked, stop] = poll_all<3>({fd_, poke_fd_, stop_fd}, static_cast<int>(quiet.count()));
        if (stop) return Wake::stopped;
        if (!events && !poked) break;
        bool ignored = false;
        while (read_events(ignored)) {}
    }
    pending_ = false;
    return Wake::changed;
}

}  // namespace imp::cli
