#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <set>
#include <thread>

#include <tbb/info.h>
#include <tbb/parallel_for.h>

#include "app/thread_limit.hpp"

namespace imp::cli {
namespace {

// The threads a parallel loop of slow items runs on (slow enough that every worker
// the pool may use takes some).
std::size_t threads_used() {
    std::mutex m;
    std::set<std::thread::id> seen;
    tbb::parallel_for(0, 64, [&](int) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        const std::lock_guard lock(m);
        seen.insert(std::this_thread::get_id());
    });
    return seen.size();
}

TEST(ThreadLimit, OneThreadKeepsEveryParallelLoopOnOneThread) {
    {
        const ThreadLimit limit(1);
        EXPECT_EQ(threads_used(), 1u);
    }
    // Lifted again when it goes.
    if (tbb::info::default_concurrency() > 1) {
        EXPECT_GT(threads_used(), 1u);
    }
}

TEST(ThreadLimit, ZeroSetsNoLimit) {
    const ThreadLimit limit(0);
    if (tbb::info::default_concurrency() > 1) {
        EXPECT_GT(threads_used(), 1u);
    }
}

}  // namespace
}  // namespace imp::cli
