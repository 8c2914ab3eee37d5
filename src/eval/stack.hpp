#pragma once
// Stack safety. The evaluator recurses over the AST and through user calls; two
// things keep that from ever overflowing the C++ stack:
//  - StackLimit tells how far down the current thread's stack may grow, so the
//    interpreter can stop with an error well before the guard page;
//  - run_with_large_stack runs work on a thread with a big stack, so that the
//    language's own limits (nesting depth, call depth) are what users meet.

#include <cstddef>
#include <functional>

namespace imp {

class StackLimit {
public:
    // Leaves `reserve` bytes of the current thread's stack unused.
    static StackLimit for_current_thread(std::size_t reserve = 256 * 1024);
    bool exceeded() const {
        char here;
        return limit_ != nullptr && &here < limit_;
    }

private:
    const char* limit_ = nullptr;   // the stack grows down towards this address
};

inline constexpr std::size_t kLargeStackBytes = std::size_t{512} << 20;

// Runs body on a new thread with `bytes` of stack and returns its result; runs it
// on the calling thread if such a thread cannot be created. An exception thrown by
// body is rethrown here.
int run_with_large_stack(const std::function<int()>& body, std::size_t bytes = kLargeStackBytes);

}  // namespace imp
