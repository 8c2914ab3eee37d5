#include "cli/stop_signal.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace imp::cli {

namespace {

int pipe_ends[2] = {-1, -1};

void on_stop_signal(int) {
    const int saved = errno;
    const char byte = 1;
    [[maybe_unused]] ssize_t written = ::write(pipe_ends[1], &byte, 1);   // a full pipe is readable already
    errno = saved;
}

}  // namespace

int stop_signal_fd() {
    if (pipe_ends[0] >= 0) return pipe_ends[0];
    if (::pipe2(pipe_ends, O_CLOEXEC | O_NONBLOCK) != 0)
        throw std::system_error(errno, std::generic_category(), "pipe");
    struct sigaction action = {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    ::sigaction(SIGINT, &action, nullptr);
    ::sigaction(SIGTERM, &action, nullptr);
    return pipe_ends[0];
}

}  // namespace imp::cli
