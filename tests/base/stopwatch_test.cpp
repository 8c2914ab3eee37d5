// The stopwatch's seconds and laps.

#include "base/stopwatch.hpp"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

namespace imp {
namespace {

TEST(Stopwatch, CountsSecondsAndStartsAgainAtALap) {
    Stopwatch watch;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const double first = watch.lap();
    EXPECT_GE(first, 0.05);
    EXPECT_LT(first, 5.0);
    // After the lap it counts from zero again: well under the 50 ms slept before it.
    EXPECT_LT(watch.seconds(), first);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    EXPECT_GE(watch.seconds(), 0.01);
}

}  // namespace
}  // namespace imp
