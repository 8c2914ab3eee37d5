#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tape/evaluators.hpp"
#include "tape_test_util.hpp"

namespace imp {
namespace {

constexpr double kTol = 1e-9;

void expect_near_rel(double want, double got, double tol, const std::string& what) {
    EXPECT_NEAR(got, want, tol * std::fmax(1.0, std::fabs(want))) << what;
}

void expect_jet(const Jet& j, double f, glm::dvec3 g, const glm::dmat3& h, double tol = kTol) {
    expect_near_rel(f, j.value, tol, "value");
    for (int i = 0; i < 3; ++i) expect_near_rel(g[i], j.grad[i], tol, "grad " + std::to_string(i));
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            expect_near_rel(h[c][r], j.hess[c][r], tol,
                            "hess " + std::to_string(r) + "," + std::to_string(c));
}

glm::dmat3 sym(double xx, double xy, double xz, double yy, double yz, double zz) {
    return glm::dmat3(xx, xy, xz, xy, yy, yz, xz, yz, zz);
}

NodeId length(Graph& g) {
    return g.sqrt(g.add(g.add(g.square(g.x()), g.square(g.y())), g.square(g.z())));
}

TEST(JetEvaluator, EuclideanLength) {
    Graph g;
    Tape t = Tape::compile(g, length(g));
    JetEvaluator je(t);
    for (glm::dvec3 p : {glm::dvec3(1, 2, 3), glm::dvec3(-0.3, 0.01, 5), glm::dvec3(0, 0, -2)}) {
        const double r = glm::length(p);
        const glm::dmat3 h = (glm::dmat3(1.0) - glm::outerProduct(p, p) / (r * r)) / r;
        expect_jet(je.eval(p), r, p / r, h);
    }
}

TEST(JetEvaluator, SinTimesExpOverZ) {
    Graph g;
    NodeId f = g.div(g.mul(g.unary(Op::Sin, g.x()), g.unary(Op::Exp, g.y())), g.z());
    Tape t = Tape::compile(g, f);
    JetEvaluator je(t);
    for (glm::dvec3 p : {glm::dvec3(0.7, -0.4, 1.3), glm::dvec3(-2.0, 1.1, -0.6)}) {
        const double s = std::sin(p.x), c = std::cos(p.x), e = std::exp(p.y), z = p.z;
        expect_jet(je.eval(p), s * e / z, {c * e / z, s * e / z, -s * e / (z * z)},
                   sym(-s * e / z, c * e / z, -c * e / (z * z), s * e / z, -s * e / (z * z),
                       2 * s * e / (z * z * z)));
    }
}

TEST(JetEvaluator, Atan2) {
    Graph g;
    Tape t = Tape::compile(g, g.binary(Op::Atan2, g.y(), g.x()));
    JetEvaluator je(t);
    for (glm::dvec3 p :
         {glm::dvec3(1.5, 0.5, 0), glm::dvec3(-2, -0.25, 7), glm::dvec3(-1, 1e-3, 0)}) {
        const double x = p.x, y = p.y, r2 = x * x + y * y, r4 = r2 * r2;
        expect_jet(je.eval(p), std::atan2(y, x), {-y / r2, x / r2, 0},
                   sym(2 * x * y / r4, (y * y - x * x) / r4, 0, -2 * x * y / r4, 0, 0));
    }
}

TEST(JetEvaluator, PowWithBothOperandsVarying) {
    Graph g;
    Tape t = Tape::compile(g, g.binary(Op::Pow, g.x(), g.y()));
    JetEvaluator je(t);
    for (glm::dvec3 p : {glm::dvec3(1.7, 2.3, 0), glm::dvec3(0.4, -1.5, 0)}) {
        const double x = p.x, y = p.y, f = std::pow(x, y), l = std::log(x);
        expect_jet(je.eval(p), f, {y * f / x, f * l, 0},
                   sym(y * (y - 1) * f / (x * x), f / x * (1 + y * l), 0, f * l * l, 0, 0));
    }
}

TEST(JetEvaluator, PowWithConstantExponentOfNegativeBase) {
    Graph g;
    Tape cube = Tape::compile(g, g.binary(Op::Pow, g.x(), g.constant(3.0)));
    expect_jet(JetEvaluator(cube).eval({-2, 0, 0}), -8, {12, 0, 0}, sym(-12, 0, 0, 0, 0, 0));
    // (x^2)^1.5 = |x|^3
    Tape abs_cube = Tape::compile(g, g.binary(Op::Pow, g.square(g.x()), g.constant(1.5)));
    expect_jet(JetEvaluator(abs_cube).eval({-2, 0, 0}), 8, {-12, 0, 0}, sym(12, 0, 0, 0, 0, 0));
    // x^0 and x^1 at 0 have finite derivatives.
    Tape one = Tape::compile(g, g.binary(Op::Pow, g.x(), g.constant(1.0)));
    expect_jet(JetEvaluator(one).eval({0, 0, 0}), 0, {1, 0, 0}, glm::dmat3(0.0));
    Tape zero = Tape::compile(g, g.binary(Op::Pow, g.x(), g.constant(0.0)));
    expect_jet(JetEvaluator(zero).eval({0, 0, 0}), 1, {0, 0, 0}, glm::dmat3(0.0));
}

TEST(JetEvaluator, PowWithConstantBase) {
    Graph g;
    Tape t = Tape::compile(g, g.binary(Op::Pow, g.constant(2.0), g.mul(g.x(), g.y())));
    const double x = 0.5, y = 3, f = std::pow(2.0, x * y), l = std::log(2.0);
    expect_jet(JetEvaluator(t).eval({x, y, 0}), f, {f * l * y, f * l * x, 0},
               sym(f * l * l * y * y, f * l + f * l * l * x * y, 0, f * l * l * x * x, 0, 0));
}

TEST(JetEvaluator, NonSmoothOpsPickADeterministicSide) {
    Graph g;
    Tape abs = Tape::compile(g, g.abs(g.x()));
    EXPECT_EQ(JetEvaluator(abs).eval({0, 0, 0}).grad.x, 1.0);
    EXPECT_EQ(JetEvaluator(abs).eval({-3, 0, 0}).grad.x, -1.0);
    // min/max on a tie take the left operand (the lower node id: x before y).
    Tape mn = Tape::compile(g, g.min(g.x(), g.y()));
    EXPECT_EQ(JetEvaluator(mn).eval({1, 1, 0}).grad, glm::dvec3(1, 0, 0));
    EXPECT_EQ(JetEvaluator(mn).eval({2, 1, 0}).grad, glm::dvec3(0, 1, 0));
    Tape mx = Tape::compile(g, g.max(g.x(), g.y()));
    EXPECT_EQ(JetEvaluator(mx).eval({1, 1, 0}).grad, glm::dvec3(1, 0, 0));
    EXPECT_EQ(JetEvaluator(mx).eval({1, 2, 0}).grad, glm::dvec3(0, 1, 0));
    for (Op op : {Op::Floor, Op::Ceil, Op::Round}) {
        Tape step = Tape::compile(g, g.unary(op, g.mul(g.x(), g.y())));
        const Jet j = JetEvaluator(step).eval({1.3, 2.1, 0});
        EXPECT_EQ(j.value, apply_op(op, 1.3 * 2.1, 0));
        EXPECT_EQ(j.grad, glm::dvec3(0.0));
        EXPECT_EQ(j.hess, glm::dmat3(0.0));
    }
    // mod(x, y) = x - y floor(x / y): at (7.5, 2), floor = 3.
    Tape mod = Tape::compile(g, g.binary(Op::Mod, g.x(), g.y()));
    expect_jet(JetEvaluator(mod).eval({7.5, 2, 0}), 1.5, {1, -3, 0}, glm::dmat3(0.0));
}

// Mean curvature (|g|^2 tr H - g^T H g) / (2 |g|^3) of a torus, against the reference
// value (1/r + cos t / (R + r cos t)) / 2.
TEST(JetEvaluator, TorusMeanCurvature) {
    Graph g;
    const double R = 2.0, r = 0.5;
    NodeId ring = g.sub(g.sqrt(g.add(g.square(g.x()), g.square(g.y()))), g.constant(R));
    NodeId f = g.sub(g.sqrt(g.add(g.square(ring), g.square(g.z()))), g.constant(r));
    Tape t = Tape::compile(g, f);
    JetEvaluator je(t);
    for (double angle : {0.3, 1.2, 2.5, -2.0}) {
        const glm::dvec3 p(R + r * std::cos(angle), 0.0, r * std::sin(angle));
        const Jet j = je.eval(p);
        const double gn = glm::length(j.grad);
        const double trace = j.hess[0][0] + j.hess[1][1] + j.hess[2][2];
        const double mean =
            (gn * gn * trace - glm::dot(j.grad, j.hess * j.grad)) / (2 * gn * gn * gn);
        EXPECT_NEAR(j.value, 0.0, 1e-12);
        EXPECT_NEAR(mean, (1 / r + std::cos(angle) / (R + r * std::cos(angle))) / 2, kTol);
    }
}

}  // namespace
}  // namespace imp
