#include "export/interrupt_cleanup.hpp"

#include <atomic>
#include <csignal>
#include <cstring>

#include <limits.h>
#include <unistd.h>

namespace imp {

namespace {

constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP};

// Read by the handler, which may only use async-signal-safe calls: a fixed buffer,
// a lock-free flag, unlink, sigaction and raise.
char registered_path[PATH_MAX];
std::atomic<bool> armed{false};
struct sigaction previous[sizeof kCleanupSignals / sizeof kCleanupSignals[0]];
struct sigaction previous_file_size_limit;

std::size_t slot_of(int signal_number) {
    for (std::size_t i = 0; i < std::size(kCleanupSignals); ++i)
        if (kCleanupSignals[i] == signal_number) return i;
    return 0;
}

extern "C" void remove_registered_and_reraise(int signal_number) {
    if (armed.exchange(false)) ::unlink(registered_path);
    // Back to what the signal did before (the default: end the process), then again,
    // now that the handler's return lets it through.
    ::sigaction(signal_number, &previous[slot_of(signal_number)], nullptr);
    ::raise(signal_number);
}

}  // namespace

InterruptCleanup::InterruptCleanup(const std::filesystem::path& path) {
    const std::string& text = path.native();
    // A path this long cannot be created anyway (ENAMETOOLONG): nothing to remove.
    const bool fits = text.size() < sizeof registered_path;
    if (fits) std::memcpy(registered_path, text.c_str(), text.size() + 1);
    armed.store(fits);
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    ::sigaction(SIGXFSZ, &ignore, &previous_file_size_limit);
    struct sigaction cleanup {};
    cleanup.sa_handler = remove_registered_and_reraise;
    sigemptyset(&cleanup.sa_mask);
    for (std::size_t i = 0; i < std::size(kCleanupSignals); ++i) {
        ::sigaction(kCleanupSignals[i], nullptr, &previous[i]);
        // A signal the process ignores stays ignored.
        if (previous[i].sa_handler == SIG_IGN) continue;
        ::sigaction(kCleanupSignals[i], &cleanup, nullptr);
    }
}

void InterruptCleanup::release() { armed.store(false); }

InterruptCleanup::~InterruptCleanup() {
    release();
    for (std::size_t i = 0; i < std::size(kCleanupSignals); ++i) ::sigaction(kCleanupSignals[i], &previous[i], nullptr);
    ::sigaction(SIGXFSZ, &previous_file_size_limit, nullptr);
}

}  // namespace imp
