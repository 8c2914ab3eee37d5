#pragma once
// Seconds of wall time since a start, for the stages' timing reports.

#include <chrono>

namespace imp {

class Stopwatch {
public:
    Stopwatch() : start_(Clock::now()) {}

    double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

    // The seconds so far, starting again from now.
    double lap() {
        const auto now = Clock::now();
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        start_ = now;
        return elapsed;
    }

private:
    using Clock = std::chrono::steady_clock;
    Clock::time_point start_;
};

}  // namespace imp
