#include <stdexcept>

#include <gtest/gtest.h>

#include "tape/evaluators.hpp"
#include "tape/tape.hpp"

namespace imp {
namespace {

TEST(TapeCompile, EmitsOperandsBeforeUsersAndResultLast) {
    Graph g;
    // (x + y) * (x - 2)
    NodeId sum = g.add(g.x(), g.y());
    NodeId diff = g.sub(g.x(), g.constant(2.0));
    NodeId root = g.mul(sum, diff);
    Tape t = Tape::compile(g, root);
    ASSERT_EQ(t.size(), 6u);   // x, y, add, 2, sub, mul
    EXPECT_EQ(t.instructions().back().op, Op::Mul);
    EXPECT_EQ(t.result_slot(), t.instructions().back().out);
    PointEvaluator pe(t);
    EXPECT_DOUBLE_EQ(pe.eval({3.0, 4.0, 0.0}), (3.0 + 4.0) * (3.0 - 2.0));
}

TEST(TapeCompile, SharedSubexpressionsAreEmittedOnce) {
    Graph g;
    NodeId r = g.sqrt(g.add(g.square(g.x()), g.square(g.y())));
    NodeId root = g.add(g.mul(r, r), r);   // r * r becomes square(r)
    Tape t = Tape::compile(g, root);
    EXPECT_EQ(t.size(), g.count_reachable(root));
}

TEST(TapeCompile, OnlyReachableNodesAreEmitted) {
    Graph g;
    g.unary(Op::Sin, g.z());   // unrelated
    NodeId root = g.add(g.x(), g.constant(1.0));
    Tape t = Tape::compile(g, root);
    EXPECT_EQ(t.size(), 3u);
    for (const Instruction& in : t.instructions()) EXPECT_NE(in.op, Op::Z);
}

TEST(TapeCompile, LeafRoots) {
    Graph g;
    Tape c = Tape::compile(g, g.constant(-2.5));
    EXPECT_EQ(c.size(), 1u);
    EXPECT_EQ(PointEvaluator(c).eval({1, 2, 3}), -2.5);
    Tape z = Tape::compile(g, g.z());
    EXPECT_EQ(PointEvaluator(z).eval({1, 2, 3}), 3.0);
}

TEST(TapeCompile, RejectsNodesOutsideTheGraph) {
    Graph g;
    EXPECT_THROW(Tape::compile(g, kNoNode), std::invalid_argument);
    EXPECT_THROW(Tape::compile(g, static_cast<NodeId>(g.size())), std::invalid_argument);
}

TEST(TapeCompile, EvaluatorsRejectAnEmptyTape) {
    Tape empty;
    EXPECT_THROW(PointEvaluator{empty}, std::invalid_argument);
    EXPECT_THROW(BatchEvaluator{empty}, std::invalid_argument);
}

TEST(TapeCompile, OutputSlotNeverAliasesAnOperand) {
    Graph g;
    NodeId f = g.x();
    for (int i = 0; i < 50; ++i)
        f = g.add(g.mul(f, g.y()), g.unary(Op::Sin, i % 2 ? g.z() : f));
    Tape t = Tape::compile(g, f);
    for (const Instruction& in : t.instructions()) {
        const int arity = op_arity(in.op);
        if (arity >= 1) {
            EXPECT_NE(in.out, in.a);
        }
        if (arity == 2) {
            EXPECT_NE(in.out, in.b);
        }
    }
}

// A balanced sum of 1024 distinct terms: without reuse it needs a slot per node; with
// liveness it needs about log2(1024) live partial sums.
TEST(TapeCompile, DeadSlotsAreReused) {
    Graph g;
    std::vector<NodeId> terms;
    for (int i = 0; i < 1024; ++i) terms.push_back(g.mul(g.x(), g.constant(i + 1)));
    while (terms.size() > 1) {
        std::vector<NodeId> next;
        for (std::size_t i = 0; i + 1 < terms.size(); i += 2)
            next.push_back(g.add(terms[i], terms[i + 1]));
        terms = next;
    }
    Tape t = Tape::compile(g, terms[0]);
    EXPECT_GT(t.size(), 2000u);
    EXPECT_LE(t.slot_count(), 16u);
    // sum_{i=1}^{1024} i * x at x = 0.5
    EXPECT_DOUBLE_EQ(PointEvaluator(t).eval({0.5, 0, 0}), 0.5 * 1024.0 * 1025.0 / 2.0);
}

TEST(TapeCompile, DeepChainCompilesWithoutRecursion) {
    Graph g;
    NodeId f = g.x();
    const int depth = 100000;
    for (int i = 0; i < depth; ++i) f = g.add(f, g.y());
    Tape t = Tape::compile(g, f);
    EXPECT_EQ(t.size(), static_cast<std::size_t>(depth) + 2);
    EXPECT_LE(t.slot_count(), 4u);
    EXPECT_DOUBLE_EQ(PointEvaluator(t).eval({1.0, 0.5, 0.0}), 1.0 + 0.5 * depth);
}

}  // namespace
}  // namespace imp

namespace imp {
namespace {

TEST(TapeCompile, StopsPastTheInstructionLimit) {
    Graph g;
    NodeId sum = g.add(g.x(), g.y());   // x, y, add: three instructions
    EXPECT_EQ(Tape::compile(g, sum, 3).size(), 3u);
    try {
        Tape::compile(g, sum, 2);
        FAIL() << "compiled past the limit";
    } catch (const std::length_error& e) {
        EXPECT_STREQ(e.what(), "the shape's field needs more than 2 instructions to evaluate; imp evaluates "
                               "fields of at most that many");
    }
}

}  // namespace
}  // namespace imp
