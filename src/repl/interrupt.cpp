#include "repl/interrupt.hpp"

namespace imp {

namespace {

// A lock-free atomic is all a signal handler may touch.
std::atomic<bool> requested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void note_interrupt(int) { requested.store(true, std::memory_order_relaxed); }

}  // namespace

const std::atomic<bool>& interrupt_requested() { return requested; }

CatchInterrupts::CatchInterrupts() {
    requested.store(false);
    struct sigaction catcher {};
    catcher.sa_handler = note_interrupt;
    sigemptyset(&catcher.sa_mask);
    ::sigaction(SIGINT, &catcher, &previous_);
}

CatchInterrupts::~CatchInterrupts() { ::sigaction(SIGINT, &previous_, nullptr); }

}  // namespace imp
