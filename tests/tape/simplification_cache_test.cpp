// The mesher's cache of simplified tapes: one tape per parent and choices, the same
// instructions as simplifying afresh, safe to share between threads.

#include <memory>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tape/evaluators.hpp"
#include "tape/simplification_cache.hpp"

namespace imp {
namespace {

// min(min(x, y), z - 1): two choices an interval decides by where the box lies.
std::shared_ptr<const Tape> three_planes() {
    Graph g;
    const NodeId f = g.min(g.min(g.x(), g.y()), g.sub(g.z(), g.constant(1.0)));
    return std::make_shared<const Tape>(Tape::compile(g, f));
}

std::vector<Choice> choices_over(const Tape& tape, glm::dvec3 lo, glm::dvec3 hi) {
    IntervalEvaluator intervals(tape);
    intervals.eval(lo, hi);
    return intervals.choices();
}

void expect_same_instructions(const Tape& a, const Tape& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a.instructions()[i].op, b.instructions()[i].op) << i;
        EXPECT_EQ(a.instructions()[i].out, b.instructions()[i].out) << i;
        EXPECT_EQ(a.instructions()[i].a, b.instructions()[i].a) << i;
        EXPECT_EQ(a.instructions()[i].b, b.instructions()[i].b) << i;
    }
}

TEST(SimplificationCache, TheSameChoicesOnTheSameTapeGiveOneTape) {
    const auto tape = three_planes();
    // Two boxes where y is far below x and z - 1: both keep y alone.
    const auto near_y = choices_over(*tape, {5, -3, 5}, {6, -2, 6});
    ASSERT_EQ(near_y, choices_over(*tape, {7, -4, 8}, {9, -3, 9}));
    SimplificationCache cache;
    const auto first = cache.simplified(tape, near_y);
    const auto second = cache.simplified(tape, near_y);
    EXPECT_EQ(first.get(), second.get());
    EXPECT_EQ(cache.made(), 1u);
    EXPECT_EQ(cache.reused(), 1u);
    expect_same_instructions(*first, tape->simplified(near_y));
    EXPECT_EQ(first->size(), 1u);   // y
}

TEST(SimplificationCache, OtherChoicesOrOtherParentsGiveOtherTapes) {
    const auto tape = three_planes();
    const auto other = three_planes();   // the same instructions, another tape
    const auto near_y = choices_over(*tape, {5, -3, 5}, {6, -2, 6});
    const auto near_x = choices_over(*tape, {-3, 5, 5}, {-2, 6, 6});
    ASSERT_NE(near_y, near_x);
    SimplificationCache cache;
    const auto y = cache.simplified(tape, near_y);
    const auto x = cache.simplified(tape, near_x);
    const auto y_of_other = cache.simplified(other, near_y);
    EXPECT_NE(y.get(), x.get());
    EXPECT_NE(y.get(), y_of_other.get());
    EXPECT_EQ(cache.made(), 3u);
    EXPECT_EQ(cache.reused(), 0u);
    EXPECT_EQ(PointEvaluator(*x).eval({-2.5, 5.5, 5.5}), -2.5);
    EXPECT_EQ(PointEvaluator(*y).eval({5.5, -2.5, 5.5}), -2.5);
}

// A key holds a parent's address: were the parent freed, a new tape could take that
// address and be handed the old one's simplification.
TEST(SimplificationCache, KeepsItsParentsAlive) {
    auto tape = three_planes();
    const std::weak_ptr<const Tape> watch = tape;
    SimplificationCache cache;
    const auto simple = cache.simplified(tape, choices_over(*tape, {5, -3, 5}, {6, -2, 6}));
    tape.reset();
    EXPECT_FALSE(watch.expired());
}

TEST(SimplificationCache, ThreadsAskingAtOnceShareOneTapePerKey) {
    const auto tape = three_planes();
    const std::vector<std::vector<Choice>> keys = {choices_over(*tape, {5, -3, 5}, {6, -2, 6}),
                                                   choices_over(*tape, {-3, 5, 5}, {-2, 6, 6}),
                                                   choices_over(*tape, {5, 5, -3}, {6, 6, -2})};
    SimplificationCache cache;
    constexpr int kThreads = 4, kRounds = 200;
    std::vector<std::vector<const Tape*>> seen(kThreads, std::vector<const Tape*>(keys.size(), nullptr));
    std::vector<std::vector<std::shared_ptr<const Tape>>> held(kThreads);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t) {
        threads.emplace_back([&, t] {
            for (int round = 0; round < kRounds; ++round) {
                const std::size_t k = static_cast<std::size_t>(round + t) % keys.size();
                auto got = cache.simplified(tape, keys[k]);
                if (!seen[t][k]) seen[t][k] = got.get();
                EXPECT_EQ(seen[t][k], got.get());
                held[t].push_back(std::move(got));
            }
        });
    }
    for (std::thread& t : threads) t.join();
    for (int t = 1; t < kThreads; ++t) EXPECT_EQ(seen[t], seen[0]);
    EXPECT_EQ(cache.made(), keys.size());
    EXPECT_EQ(cache.reused(), kThreads * kRounds - keys.size());
}

}  // namespace
}  // namespace imp
