#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tape/evaluators.hpp"
#include "tape_test_util.hpp"

namespace imp {
namespace {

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

}  // namespace
}  // namespace imp
