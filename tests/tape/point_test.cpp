#include <bit>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tape/evaluators.hpp"
#include "tape_test_util.hpp"

namespace imp {
namespace {

// Same double, or both NaN.
bool same(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) ||
           (std::isnan(a) && std::isnan(b));
}

std::vector<double> interesting_values() {
    std::vector<double> v{0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 2.5, -2.5, 3.0, 1e-300, -7.25,
                          1e10, -1e10, M_PI, M_PI / 2, 0.999999, -1.000001,
                          std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity(),
                          std::numeric_limits<double>::quiet_NaN()};
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> d(-10.0, 10.0);
    for (int i = 0; i < 30; ++i) v.push_back(d(rng));
    return v;
}

TEST(PointEvaluator, UnaryOpsAgreeWithApplyOp) {
    for (Op op : test::kUnaryOps) {
        Graph g;
        Tape t = Tape::compile(g, test::apply_to_xy(g, op));
        PointEvaluator pe(t);
        for (double a : interesting_values())
            EXPECT_TRUE(same(pe.eval({a, 0, 0}), apply_op(op, a, 0.0)))
                << op_name(op) << "(" << a << ") = " << pe.eval({a, 0, 0});
    }
}

TEST(PointEvaluator, BinaryOpsAgreeWithApplyOp) {
    const auto values = interesting_values();
    for (Op op : test::kBinaryOps) {
        Graph g;
        Tape t = Tape::compile(g, test::apply_to_xy(g, op));
        PointEvaluator pe(t);
        for (double a : values)
            for (double b : values)
                EXPECT_TRUE(same(pe.eval({a, b, 0}), apply_op(op, a, b)))
                    << op_name(op) << "(" << a << ", " << b << ")";
    }
}

TEST(PointEvaluator, SameOperandTwice) {
    Graph g;
    NodeId r = g.binary(Op::Pow, g.x(), g.x());   // x^x
    Tape t = Tape::compile(g, r);
    EXPECT_DOUBLE_EQ(PointEvaluator(t).eval({3, 0, 0}), 27.0);
}

TEST(PointEvaluator, CompositeField) {
    Graph g;
    // A unit sphere at (1, 0, 0) unioned with a plane z = -2.
    NodeId dx = g.sub(g.x(), g.constant(1.0));
    NodeId sphere = g.sub(g.sqrt(g.add(g.add(g.square(dx), g.square(g.y())), g.square(g.z()))),
                          g.constant(1.0));
    NodeId plane = g.add(g.z(), g.constant(2.0));
    Tape t = Tape::compile(g, g.min(sphere, plane));
    PointEvaluator pe(t);
    EXPECT_DOUBLE_EQ(pe.eval({1, 0, 0}), -1.0);
    EXPECT_DOUBLE_EQ(pe.eval({4, 0, 0}), 2.0);
    EXPECT_DOUBLE_EQ(pe.eval({1, 0, -5}), -3.0);
}

}  // namespace
}  // namespace imp
