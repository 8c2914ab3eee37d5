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

// Points where every op is comfortably defined and well conditioned in float, so that
// float and double agree to a few ulps (floor/round/mod away from their jumps).
struct Sample { float x, y, z; };

std::vector<Sample> samples(std::size_t n, float lo, float hi, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> d(lo, hi);
    std::vector<Sample> s(n);
    for (auto& p : s) p = {d(rng), d(rng), d(rng)};
    return s;
}

void expect_batch_matches_point(const Graph&, const Tape& t, const std::vector<Sample>& pts,
                                double tol, const char* what) {
    std::vector<float> xs, ys, zs;
    for (auto p : pts) { xs.push_back(p.x); ys.push_back(p.y); zs.push_back(p.z); }
    std::vector<float> out(pts.size(), -12345.0f);
    BatchEvaluator be(t);
    be.eval(xs.data(), ys.data(), zs.data(), pts.size(), out.data());
    PointEvaluator pe(t);
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const double want = pe.eval({xs[i], ys[i], zs[i]});
        EXPECT_TRUE(close_float(want, out[i], tol))
            << what << " at (" << xs[i] << ", " << ys[i] << ", " << zs[i] << ")";
    }
}

TEST(BatchEvaluator, LargeTapeWithSlotReuse) {
    Graph g;
    NodeId f = g.constant(0.0);
    for (int i = 0; i < 200; ++i) {
        NodeId c = g.constant(0.01 * i);
        NodeId slope = g.constant(1.0 - 0.003 * i);
        NodeId term = g.unary(Op::Sin, g.add(g.mul(g.x(), c), g.mul(g.y(), slope)));
        f = g.binary(i % 3 == 0 ? Op::Max : Op::Add, f, g.mul(term, g.z()));
    }
    Tape t = Tape::compile(g, f);
    EXPECT_LT(t.slot_count(), t.size() / 10);
    expect_batch_matches_point(g, t, samples(600, -2.0f, 2.0f, 5), 1e-4, "sum of sines");
}

}  // namespace
}  // namespace imp
