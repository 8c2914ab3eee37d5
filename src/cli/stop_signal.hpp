#pragma once
// Turns SIGINT and SIGTERM into a readable file descriptor, so that a long-running
// command (imp view, imp mesh --watch) can wait for a change or a stop in one poll
// and finish cleanly, with exit status 0, instead of being killed.

namespace imp::cli {

// Installs the handlers (once) and returns the descriptor that becomes readable when
// either signal arrives. It stays readable from then on.
int stop_signal_fd();

}  // namespace imp::cli
