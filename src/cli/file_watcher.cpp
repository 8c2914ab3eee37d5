#include "cli/file_watcher.hpp"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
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

// Waits until `fd` or `stop_fd` is readable or `timeout_ms` passes (-1: forever).
// Returns the revents of both.
std::pair<short, short> poll_two(int fd, int stop_fd, int timeout_ms) {
    pollfd fds[2] = {{fd, POLLIN, 0}, {stop_fd, POLLIN, 0}};
    const nfds_t count = stop_fd >= 0 ? 2 : 1;
    while (::poll(fds, count, timeout_ms) < 0) {
        if (errno != EINTR) throw std::system_error(errno, std::generic_category(), "poll");
    }
    return {fds[0].revents, count == 2 ? fds[1].revents : short{0}};
}

}  // namespace

FileWatcher::FileWatcher() : fd_(::inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {
    if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "cannot watch files (inotify)");
}

FileWatcher::~FileWatcher() { ::close(fd_); }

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
        auto [events, stop] = poll_two(fd_, stop_fd, -1);
        if (stop) return Wake::stopped;
        if (events) changed_since();
    }
    // The burst ends when the folders have been quiet for `quiet`.
    while (true) {
        auto [events, stop] = poll_two(fd_, stop_fd, static_cast<int>(quiet.count()));
        if (stop) return Wake::stopped;
        if (!events) break;
        bool ignored = false;
        while (read_events(ignored)) {}
    }
    pending_ = false;
    return Wake::changed;
}

}  // namespace imp::cli
