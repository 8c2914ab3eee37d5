#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tape/evaluators.hpp"
#include "tape_test_util.hpp"

namespace imp {
namespace {

struct Points {
    std::vector<float> xs, ys, zs;
};

Points samples(std::size_t n, float lo, float hi, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> d(lo, hi);
    Points p;
    for (std::size_t i = 0; i < n; ++i) {
        p.xs.push_back(d(rng));
        p.ys.push_back(d(rng));
        p.zs.push_back(d(rng));
    }
    return p;
}

TEST(BatchGradientEvaluator, SphereGradientIsTheUnitRadialDirection) {
    Graph g;
    NodeId f = g.sub(g.sqrt(g.add(g.add(g.square(g.x()), g.square(g.y())), g.square(g.z()))),
                     g.constant(1.5));
    Tape t = Tape::compile(g, f);
    const Points p = samples(300, -2.0f, 2.0f, 3);
    std::vector<float> v(300), gx(300), gy(300), gz(300);
    BatchGradientEvaluator(t).eval(p.xs.data(), p.ys.data(), p.zs.data(), 300, v.data(), gx.data(),
                                   gy.data(), gz.data());
    for (std::size_t i = 0; i < 300; ++i) {
        const glm::dvec3 q(p.xs[i], p.ys[i], p.zs[i]);
        const glm::dvec3 radial = q / glm::length(q);
        EXPECT_NEAR(v[i], glm::length(q) - 1.5, 1e-6);
        EXPECT_NEAR(gx[i], radial.x, 1e-6);
        EXPECT_NEAR(gy[i], radial.y, 1e-6);
        EXPECT_NEAR(gz[i], radial.z, 1e-6);
    }
}

TEST(BatchGradientEvaluator, NonSmoothOpsPickTheGradientEvaluatorsSide) {
    Graph g;
    // abs at 0 takes +; min on a tie takes the left operand; floor is flat.
    const NodeId abs_x = g.abs(g.x());
    const NodeId tie = g.min(g.mul(g.constant(2.0), g.y()), g.add(g.y(), g.y()));
    const NodeId f = g.add(g.add(abs_x, tie), g.unary(Op::Floor, g.z()));
    Tape t = Tape::compile(g, f);
    float xs[] = {0.0f}, ys[] = {0.25f}, zs[] = {1.5f}, v[1], gx[1], gy[1], gz[1];
    BatchGradientEvaluator(t).eval(xs, ys, zs, 1, v, gx, gy, gz);
    const Gradient want = GradientEvaluator(t).eval({0.0, 0.25, 1.5});
    EXPECT_EQ(v[0], 1.5f);
    EXPECT_EQ(gx[0], 1.0f);
    EXPECT_EQ(gx[0], want.grad.x);
    EXPECT_EQ(gy[0], 2.0f);
    EXPECT_EQ(gz[0], 0.0f);
}

TEST(BatchGradientEvaluator, FlatOperandOfAnInfiniteSlopeStaysFlat) {
    // sqrt(max(x, 0)^2) + y: for x < 0 the square root's operand is the constant 0, where
    // sqrt's slope is infinite; the gradient is (0, 1, 0), not NaN.
    Graph g;
    const NodeId outside = g.sqrt(g.square(g.max(g.x(), g.constant(0.0))));
    Tape t = Tape::compile(g, g.add(outside, g.y()));
    float xs[] = {-0.5f, 0.5f}, ys[] = {0.25f, 0.25f}, zs[] = {0.0f, 0.0f}, v[2], gx[2], gy[2], gz[2];
    BatchGradientEvaluator(t).eval(xs, ys, zs, 2, v, gx, gy, gz);
    EXPECT_EQ(v[0], 0.25f);
    EXPECT_EQ(gx[0], 0.0f);
    EXPECT_EQ(gy[0], 1.0f);
    EXPECT_EQ(gz[0], 0.0f);
    EXPECT_EQ(v[1], 0.75f);
    EXPECT_EQ(gx[1], 1.0f);
}

TEST(BatchGradientEvaluator, TinyConstantsKeepTheirSideOfZero) {
    // min(x, 1e-100) at x = 0 is x in double; in float 1e-100 must not become 0 (a tie,
    // which could take either side), or fields that step off a kink this way lose it.
    Graph g;
    Tape t = Tape::compile(g, g.add(g.min(g.constant(1e-100), g.x()), g.min(g.y(), g.constant(-1e-100))));
    float xs[] = {0.0f}, ys[] = {0.0f}, zs[] = {0.0f}, v[1], gx[1], gy[1], gz[1];
    BatchGradientEvaluator(t).eval(xs, ys, zs, 1, v, gx, gy, gz);
    EXPECT_EQ(gx[0], 1.0f);
    EXPECT_EQ(gy[0], 0.0f);
    float out[1];
    BatchEvaluator(t).eval(xs, ys, zs, 1, out);
    EXPECT_LT(out[0], 0.0f);
    EXPECT_GT(out[0], -1e-37f);
}

TEST(BatchGradientEvaluator, EmptyTapeIsAnError) {
    Tape empty;
    EXPECT_THROW(BatchGradientEvaluator{empty}, std::invalid_argument);
}

}  // namespace
}  // namespace imp
