#pragma once
// Ctrl-C while a command runs (a long :mesh): the command stops and the session stays.
// While a CatchInterrupts lives, SIGINT sets interrupt_requested() instead of ending
// the process; work that can stop (the mesher, through MeshOptions::cancel) reads it.

#include <atomic>
#include <csignal>

namespace imp {

const std::atomic<bool>& interrupt_requested();

class CatchInterrupts {
public:
    CatchInterrupts();    // clears the flag and takes over SIGINT
    ~CatchInterrupts();   // gives SIGINT back to what handled it before
    CatchInterrupts(const CatchInterrupts&) = delete;
    CatchInterrupts& operator=(const CatchInterrupts&) = delete;

private:
    struct sigaction previous_ {};
};

}  // namespace imp
