#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tape/evaluators.hpp"
#include "tape_test_util.hpp"

namespace imp {
namespace {

// Relative-or-absolute float tolerance; NaN must meet NaN, infinities must match.
::testing::AssertionResult close_float(double expected, float got, double tol) {
    if (std::isnan(expected) && std::isnan(got)) return ::testing::AssertionSuccess();
    if (std::isinf(expected) && expected == got) return ::testing::AssertionSuccess();
    if (std::fabs(expected - got) <= tol * std::fmax(1.0, std::fabs(expected)))
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "expected " << expected << ", got " << got;
}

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

// The batch gradient evaluator against the double gradient evaluator at each point.
void expect_matches_gradient(const Tape& t, const Points& p, double tol, const char* what) {
    const std::size_t n = p.xs.size();
    std::vector<float> v(n, -1.0f), gx(n, -1.0f), gy(n, -1.0f), gz(n, -1.0f);
    BatchGradientEvaluator batch(t);
    batch.eval(p.xs.data(), p.ys.data(), p.zs.data(), n, v.data(), gx.data(), gy.data(), gz.data());
    GradientEvaluator exact(t);
    for (std::size_t i = 0; i < n; ++i) {
        const Gradient want = exact.eval({p.xs[i], p.ys[i], p.zs[i]});
        const auto where = ::testing::Message() << what << " at (" << p.xs[i] << ", " << p.ys[i]
                                                << ", " << p.zs[i] << ")";
        EXPECT_TRUE(close_float(want.value, v[i], tol)) << where << " value";
        EXPECT_TRUE(close_float(want.grad.x, gx[i], tol)) << where << " d/dx";
        EXPECT_TRUE(close_float(want.grad.y, gy[i], tol)) << where << " d/dy";
        EXPECT_TRUE(close_float(want.grad.z, gz[i], tol)) << where << " d/dz";
    }
}

TEST(BatchGradientEvaluator, EveryOpMatchesTheGradientEvaluator) {
    for (Op op : test::kUnaryOps) {
        Graph g;
        // x + 2y - z, so every partial is non-trivial.
        NodeId arg = g.sub(g.add(g.x(), g.mul(g.constant(2.0), g.y())), g.z());
        if (op == Op::Asin || op == Op::Acos || op == Op::Tan) arg = g.mul(arg, g.constant(0.2));
        if (op == Op::Sqrt || op == Op::Log) arg = g.add(g.abs(arg), g.constant(0.1));
        Tape t = Tape::compile(g, g.unary(op, arg));
        expect_matches_gradient(t, samples(500, -1.0f, 1.0f, 7), 1e-5, op_name(op).data());
    }
    for (Op op : test::kBinaryOps) {
        Graph g;
        NodeId a = g.add(g.x(), g.z());
        NodeId b = g.sub(g.y(), g.mul(g.constant(0.5), g.z()));
        if (op == Op::Pow) a = g.add(g.abs(a), g.constant(0.1));
        Tape t = Tape::compile(g, g.binary(op, a, b));
        Points p = samples(500, 0.1f, 2.0f, 11);
        if (op == Op::Mod || op == Op::Min || op == Op::Max) {
            // Keep away from the jumps and kinks, where float and double may take either side.
            Points kept;
            for (std::size_t i = 0; i < p.xs.size(); ++i) {
                const double u = double(p.xs[i]) + p.zs[i], w = double(p.ys[i]) - 0.5 * p.zs[i];
                const double q = u / w;
                if (op == Op::Mod ? std::fabs(q - std::round(q)) < 1e-3 : std::fabs(u - w) < 1e-3) continue;
                kept.xs.push_back(p.xs[i]);
                kept.ys.push_back(p.ys[i]);
                kept.zs.push_back(p.zs[i]);
            }
            p = kept;
        }
        expect_matches_gradient(t, p, op == Op::Mod ? 1e-4 : 1e-5, op_name(op).data());
    }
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

TEST(BatchGradientEvaluator, AnyCountOfPointsAcrossBatches) {
    Graph g;
    NodeId f = g.add(g.mul(g.unary(Op::Sin, g.x()), g.unary(Op::Cos, g.y())), g.mul(g.z(), g.z()));
    Tape t = Tape::compile(g, f);
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, BatchGradientEvaluator::kBatch - 1,
                          BatchGradientEvaluator::kBatch, BatchGradientEvaluator::kBatch + 1,
                          std::size_t{1000}})
        expect_matches_gradient(t, samples(n, -3.0f, 3.0f, 5), 1e-5, "sin x cos y + z^2");
}

TEST(BatchGradientEvaluator, HugeTrigArgumentsFallBackToLibm) {
    Graph g;
    Tape t = Tape::compile(g, g.unary(Op::Sin, g.mul(g.x(), g.constant(1e5))));
    Points p = samples(200, -1.0f, 1.0f, 9);
    std::vector<float> v(200), gx(200), gy(200), gz(200);
    BatchGradientEvaluator(t).eval(p.xs.data(), p.ys.data(), p.zs.data(), 200, v.data(), gx.data(),
                                   gy.data(), gz.data());
    for (std::size_t i = 0; i < 200; ++i) {
        const float u = p.xs[i] * 1e5f;
        EXPECT_FLOAT_EQ(v[i], std::sin(u));
        EXPECT_NEAR(gx[i], 1e5 * std::cos(double(u)), 1e5 * 1e-5);
        EXPECT_EQ(gy[i], 0.0f);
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
    BatchEvaluator(t).eval(xs, ys, zs, out, 1);
    EXPECT_LT(out[0], 0.0f);
    EXPECT_GT(out[0], -1e-37f);
}

TEST(BatchGradientEvaluator, EmptyTapeIsAnError) {
    Tape empty;
    EXPECT_THROW(BatchGradientEvaluator{empty}, std::invalid_argument);
}

}  // namespace
}  // namespace imp
