#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tape/evaluators.hpp"
#include "tape_test_util.hpp"

namespace imp {
namespace {

::testing::AssertionResult close(double expected, double got, double tol) {
    if (std::isnan(expected) && std::isnan(got)) return ::testing::AssertionSuccess();
    if (std::fabs(expected - got) <= tol * std::fmax(1.0, std::fabs(expected)))
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "expected " << expected << ", got " << got;
}

struct Points {
    std::vector<float> xs, ys, zs;
    void add(float x, float y, float z) {
        xs.push_back(x);
        ys.push_back(y);
        zs.push_back(z);
    }
};

Points samples(std::size_t n, float lo, float hi, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> d(lo, hi);
    Points p;
    for (std::size_t i = 0; i < n; ++i) p.add(d(rng), d(rng), d(rng));
    return p;
}

void expect_matches_jet(const Tape& t, const Points& p, double tol, const std::string& what) {
    const std::size_t n = p.xs.size();
    std::vector<Jet> got(n);
    BatchJetEvaluator batch(t);
    batch.eval(p.xs.data(), p.ys.data(), p.zs.data(), n, got.data());
    JetEvaluator exact(t);
    for (std::size_t i = 0; i < n; ++i) {
        const Jet want = exact.eval({p.xs[i], p.ys[i], p.zs[i]});
        SCOPED_TRACE(what + " at (" + std::to_string(p.xs[i]) + ", " + std::to_string(p.ys[i]) + ", " +
                     std::to_string(p.zs[i]) + ")");
        EXPECT_TRUE(close(want.value, got[i].value, tol)) << "value";
        for (int a = 0; a < 3; ++a) EXPECT_TRUE(close(want.grad[a], got[i].grad[a], tol)) << "d/d" << a;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                EXPECT_TRUE(close(want.hess[a][b], got[i].hess[a][b], tol)) << "hess " << a << b;
    }
}

TEST(BatchJetEvaluator, EveryOpMatchesTheJetEvaluator) {
    for (Op op : test::kUnaryOps) {
        Graph g;
        // A curved argument, so every Hessian entry of the result is non-trivial.
        NodeId arg = g.add(g.mul(g.x(), g.y()), g.sub(g.z(), g.mul(g.constant(0.5), g.x())));
        if (op == Op::Asin || op == Op::Acos || op == Op::Tan) arg = g.mul(arg, g.constant(0.2));
        if (op == Op::Sqrt || op == Op::Log) arg = g.add(g.abs(arg), g.constant(0.1));
        Tape t = Tape::compile(g, g.unary(op, arg));
        expect_matches_jet(t, samples(300, -1.0f, 1.0f, 7), 1e-12, std::string(op_name(op)));
    }
    for (Op op : test::kBinaryOps) {
        Graph g;
        NodeId a = g.add(g.mul(g.x(), g.z()), g.y());
        NodeId b = g.sub(g.mul(g.y(), g.y()), g.mul(g.constant(0.5), g.z()));
        if (op == Op::Pow) a = g.add(g.abs(a), g.constant(0.5));
        if (op == Op::Div || op == Op::Mod || op == Op::Atan2) b = g.add(b, g.constant(1.5));
        Tape t = Tape::compile(g, g.binary(op, a, b));
        Points p = samples(300, 0.1f, 1.0f, 11);
        if (op == Op::Mod || op == Op::Min || op == Op::Max) {
            Points kept;
            for (std::size_t i = 0; i < p.xs.size(); ++i) {
                const double x = p.xs[i], y = p.ys[i], z = p.zs[i];
                const double u = x * z + y, w = y * y - 0.5 * z + (op == Op::Mod ? 1.5 : 0.0);
                const double q = u / w;
                if (op == Op::Mod ? std::fabs(q - std::round(q)) < 1e-3 : std::fabs(u - w) < 1e-3) continue;
                kept.add(p.xs[i], p.ys[i], p.zs[i]);
            }
            p = kept;
        }
        expect_matches_jet(t, p, 1e-12, std::string(op_name(op)));
    }
}

TEST(BatchJetEvaluator, SphereHessianIsTheProjectionOverTheRadius) {
    // For |p| - r: grad = p / |p|, hess = (I - n n^T) / |p|.
    Graph g;
    NodeId f = g.sub(g.sqrt(g.add(g.add(g.square(g.x()), g.square(g.y())), g.square(g.z()))),
                     g.constant(1.0));
    Tape t = Tape::compile(g, f);
    const Points p = samples(200, -2.0f, 2.0f, 3);
    std::vector<Jet> jets(200);
    BatchJetEvaluator(t).eval(p.xs.data(), p.ys.data(), p.zs.data(), 200, jets.data());
    for (std::size_t i = 0; i < 200; ++i) {
        const glm::dvec3 q(p.xs[i], p.ys[i], p.zs[i]);
        const double len = glm::length(q);
        const glm::dvec3 n = q / len;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                EXPECT_NEAR(jets[i].hess[a][b], ((a == b ? 1.0 : 0.0) - n[a] * n[b]) / len, 1e-12);
    }
}

TEST(BatchJetEvaluator, FlatOperandOfAnInfiniteSlopeStaysFlat) {
    Graph g;
    const NodeId outside = g.sqrt(g.square(g.max(g.x(), g.constant(0.0))));
    Tape t = Tape::compile(g, g.add(outside, g.square(g.y())));
    float xs[] = {-0.5f}, ys[] = {0.25f}, zs[] = {0.0f};
    Jet j;
    BatchJetEvaluator(t).eval(xs, ys, zs, 1, &j);
    EXPECT_EQ(j.value, 0.0625);
    EXPECT_EQ(j.grad, glm::dvec3(0.0, 0.5, 0.0));
    EXPECT_EQ(j.hess[0][0], 0.0);
    EXPECT_EQ(j.hess[1][1], 2.0);
}

TEST(BatchJetEvaluator, AnyCountOfPointsAcrossBatches) {
    Graph g;
    NodeId f = g.add(g.mul(g.unary(Op::Sin, g.x()), g.unary(Op::Cos, g.y())), g.mul(g.z(), g.z()));
    Tape t = Tape::compile(g, f);
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, BatchJetEvaluator::kBatch + 1, std::size_t{300}})
        expect_matches_jet(t, samples(n, -3.0f, 3.0f, 5), 1e-12, "sin x cos y + z^2");
}

TEST(BatchJetEvaluator, HugeTrigArgumentsFallBackToLibm) {
    // Beyond the lane polynomials' range (8192): sin(x) at exactly representable x.
    Graph g;
    Tape t = Tape::compile(g, g.add(g.unary(Op::Sin, g.x()), g.unary(Op::Cos, g.y())));
    expect_matches_jet(t, samples(200, 9000.0f, 20000.0f, 9), 1e-12, "sin x + cos y");
}

}  // namespace
}  // namespace imp
