// One suite, written once, run over every evaluator of a tape (a typed test per
// evaluator): each op's value against the real arithmetic, derivatives against
// central differences, leaves, batches of any size, the libm fallback of huge
// trigonometric arguments and fmin's rule for NaN. Each evaluator is seen through an
// adapter that says how precise it is and which derivatives it has.

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "../field/field_eval.hpp"
#include "tape/evaluators.hpp"
#include "tape_test_util.hpp"

namespace imp {
namespace {

// What an evaluator says at one point. Intervals give [lo, hi] over the box [p, p];
// the others give lo = hi = value.
struct Sampled {
    double lo = 0.0, hi = 0.0;
    glm::dvec3 grad{0.0};
    glm::dmat3 hess{0.0};
};

using Points = std::vector<glm::dvec3>;

struct FloatRows {
    std::vector<float> xs, ys, zs;
    explicit FloatRows(const Points& points) {
        for (const glm::dvec3& p : points) {
            xs.push_back(static_cast<float>(p.x));
            ys.push_back(static_cast<float>(p.y));
            zs.push_back(static_cast<float>(p.z));
        }
    }
};

// A scalar evaluator E asked at each point in turn; sample(e, p) gives its Sampled.
template <class E, class Sample>
std::vector<Sampled> one_at_a_time(const Tape& t, const Points& points, Sample sample) {
    E e(t);
    std::vector<Sampled> out;
    for (const glm::dvec3& p : points) out.push_back(sample(e, p));
    return out;
}

struct PointAdapter {
    static constexpr int kOrder = 0;
    static constexpr double kTolerance = 0.0;   // the same functions as the reference
    static std::vector<Sampled> eval(const Tape& t, const Points& points) {
        return one_at_a_time<PointEvaluator>(t, points, [](PointEvaluator& e, glm::dvec3 p) {
            const double v = e.eval(p);
            return Sampled{v, v};
        });
    }
};

struct GradientAdapter {
    static constexpr int kOrder = 1;
    static constexpr double kTolerance = 0.0;
    static std::vector<Sampled> eval(const Tape& t, const Points& points) {
        return one_at_a_time<GradientEvaluator>(t, points, [](GradientEvaluator& e, glm::dvec3 p) {
            const Gradient g = e.eval(p);
            return Sampled{g.value, g.value, g.grad};
        });
    }
};

struct JetAdapter {
    static constexpr int kOrder = 2;
    static constexpr double kTolerance = 0.0;
    static std::vector<Sampled> eval(const Tape& t, const Points& points) {
        return one_at_a_time<JetEvaluator>(t, points, [](JetEvaluator& e, glm::dvec3 p) {
            const Jet j = e.eval(p);
            return Sampled{j.value, j.value, j.grad, j.hess};
        });
    }
};

struct IntervalAdapter {
    static constexpr int kOrder = 0;
    static constexpr double kTolerance = 1e-12;   // libm endpoints widen by a few ulps
    static std::vector<Sampled> eval(const Tape& t, const Points& points) {
        return one_at_a_time<IntervalEvaluator>(t, points, [](IntervalEvaluator& e, glm::dvec3 p) {
            const Interval r = e.eval(p, p);
            return Sampled{r.lo, r.hi};
        });
    }
};

struct BatchAdapter {
    static constexpr int kOrder = 0;
    static constexpr double kTolerance = 1e-5;
    static std::vector<Sampled> eval(const Tape& t, const Points& points) {
        const FloatRows in(points);
        std::vector<float> v(points.size(), -1.0f);
        BatchEvaluator e(t);
        e.eval(in.xs.data(), in.ys.data(), in.zs.data(), points.size(), v.data());
        std::vector<Sampled> out;
        for (float f : v) out.push_back({f, f});
        return out;
    }
};

struct BatchGradientAdapter {
    static constexpr int kOrder = 1;
    static constexpr double kTolerance = 1e-5;
    static std::vector<Sampled> eval(const Tape& t, const Points& points) {
        const FloatRows in(points);
        const std::size_t n = points.size();
        std::vector<float> v(n, -1.0f), gx(n, -1.0f), gy(n, -1.0f), gz(n, -1.0f);
        BatchGradientEvaluator e(t);
        e.eval(in.xs.data(), in.ys.data(), in.zs.data(), n, v.data(), gx.data(), gy.data(), gz.data());
        std::vector<Sampled> out;
        for (std::size_t i = 0; i < n; ++i) out.push_back({v[i], v[i], {gx[i], gy[i], gz[i]}});
        return out;
    }
};

struct BatchJetAdapter {
    static constexpr int kOrder = 2;
    static constexpr double kTolerance = 1e-12;
    static std::vector<Sampled> eval(const Tape& t, const Points& points) {
        const FloatRows in(points);
        std::vector<Jet> jets(points.size());
        BatchJetEvaluator e(t);
        e.eval(in.xs.data(), in.ys.data(), in.zs.data(), points.size(), jets.data());
        std::vector<Sampled> out;
        for (const Jet& j : jets) out.push_back({j.value, j.value, j.grad, j.hess});
        return out;
    }
};

// |want - got| within tol, relative to the larger of 1 and |want|.
::testing::AssertionResult close(double want, double got, double tol) {
    if (std::isnan(want) && std::isnan(got)) return ::testing::AssertionSuccess();
    if (std::isinf(want) && want == got) return ::testing::AssertionSuccess();
    if (std::fabs(want - got) <= tol * std::fmax(1.0, std::fabs(want))) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "want " << want << ", got " << got << " (tolerance " << tol << ")";
}

// The sample's value range holds the reference, and is no wider than the tolerance.
::testing::AssertionResult holds(double want, const Sampled& s, double tol) {
    if (std::isnan(want) && std::isnan(s.lo) && std::isnan(s.hi)) return ::testing::AssertionSuccess();
    const double slack = tol * std::fmax(1.0, std::fabs(want));
    if (s.lo - slack <= want && want <= s.hi + slack && s.hi - s.lo <= 2 * slack)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "want " << want << ", got [" << s.lo << ", " << s.hi
                                         << "] (tolerance " << tol << ")";
}

// Points in [-1, 1]^3 that float represents exactly, so that float evaluators see the
// same inputs as the reference.
Points sample_points(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> d(-1.0f, 1.0f);
    Points out;
    for (int i = 0; i < n; ++i) out.push_back({d(rng), d(rng), d(rng)});
    return out;
}

// One field per op over u in about [0.2, 0.8] and v in about [1.3, 1.7], where every op
// is defined and smooth except at the jumps of round and floor-like ops (see smooth_at),
// and the ops defined on every number again over w = 3x + 0.1y, in about [-3.1, 3.1].
struct OpFields {
    Graph g;
    NodeId u, v, w;
    std::vector<std::pair<std::string, NodeId>> fields;

    OpFields() {
        const NodeId wave = g.unary(Op::Sin, g.add(g.x(), g.mul(g.y(), g.z())));
        u = g.add(g.constant(0.5), g.mul(g.constant(0.1), g.add(wave, g.mul(g.x(), g.z()))));
        v = g.add(g.constant(1.5), g.mul(g.constant(0.2), g.add(g.mul(g.x(), g.y()), g.z())));
        for (Op op : test::kUnaryOps) fields.push_back({std::string(op_name(op)), g.unary(op, u)});
        for (Op op : test::kBinaryOps) fields.push_back({std::string(op_name(op)), g.binary(op, u, v)});
        // v / u lies in about [1.6, 8.5], so mod's floor takes several values.
        fields.push_back({"mod(v, u)", g.binary(Op::Mod, v, u)});
        w = g.add(g.mul(g.constant(3.0), g.x()), g.mul(g.constant(0.1), g.y()));
        for (Op op : {Op::Neg, Op::Abs, Op::Square, Op::Sin, Op::Cos, Op::Atan, Op::Exp, Op::Floor,
                      Op::Ceil, Op::Round})
            fields.push_back({std::string(op_name(op)) + "(w)", g.unary(op, w)});
        fields.push_back({"mod(w, v)", g.binary(Op::Mod, w, v)});
    }

    // Away from the jumps of round, floor and mod, and from abs's kink at w = 0.
    bool smooth_at(glm::dvec3 p, double margin) const {
        const double uv = test::field_at(g, u, p), vv = test::field_at(g, v, p);
        const double wv = test::field_at(g, w, p);
        auto off_integers = [margin](double r) { return std::fabs(r - std::round(r)) >= margin; };
        return off_integers(uv * 2) && off_integers(uv / vv) && off_integers(vv / uv) &&
               off_integers(wv * 2) && off_integers(wv / vv);
    }
};

// Every evaluator; those with derivatives; those that give one value at a point.
template <class Adapter>
class EveryEvaluator : public ::testing::Test {};
template <class Adapter>
class EveryDerivativeEvaluator : public ::testing::Test {};
template <class Adapter>
class EveryPointwiseEvaluator : public ::testing::Test {};

using Evaluators = ::testing::Types<PointAdapter, GradientAdapter, JetAdapter, IntervalAdapter,
                                    BatchAdapter, BatchGradientAdapter, BatchJetAdapter>;
using DerivativeEvaluators =
    ::testing::Types<GradientAdapter, JetAdapter, BatchGradientAdapter, BatchJetAdapter>;
using PointwiseEvaluators = ::testing::Types<PointAdapter, GradientAdapter, JetAdapter, BatchAdapter,
                                             BatchGradientAdapter, BatchJetAdapter>;
TYPED_TEST_SUITE(EveryEvaluator, Evaluators);
TYPED_TEST_SUITE(EveryDerivativeEvaluator, DerivativeEvaluators);
TYPED_TEST_SUITE(EveryPointwiseEvaluator, PointwiseEvaluators);

TYPED_TEST(EveryEvaluator, EveryOpHasTheValueOfTheRealArithmetic) {
    const OpFields ops;
    Points points;
    for (const glm::dvec3& p : sample_points(300, 7))
        if (ops.smooth_at(p, 1e-3)) points.push_back(p);
    ASSERT_GT(points.size(), 150u);
    for (const auto& [name, field] : ops.fields) {
        const Tape t = Tape::compile(ops.g, field);
        const std::vector<Sampled> got = TypeParam::eval(t, points);
        for (std::size_t i = 0; i < points.size(); ++i)
            EXPECT_TRUE(holds(test::field_at(ops.g, field, points[i]), got[i], TypeParam::kTolerance))
                << name << " at (" << points[i].x << ", " << points[i].y << ", " << points[i].z << ")";
    }
}

TYPED_TEST(EveryDerivativeEvaluator, EveryOpHasTheDerivativesOfCentralDifferences) {
    const OpFields ops;
    Points points;
    for (const glm::dvec3& p : sample_points(60, 11))
        if (ops.smooth_at(p, 1e-2)) points.push_back(p);
    ASSERT_GT(points.size(), 20u);
    // Float partials agree with double ones to float precision; double ones to what
    // central differences resolve.
    const double gradient_tolerance = std::fmax(TypeParam::kTolerance, 1e-7);
    for (const auto& [name, field] : ops.fields) {
        const Tape t = Tape::compile(ops.g, field);
        const std::vector<Sampled> got = TypeParam::eval(t, points);
        auto f = [&ops, root = field](glm::dvec3 p) { return test::field_at(ops.g, root, p); };
        for (std::size_t k = 0; k < points.size(); ++k) {
            const glm::dvec3 p = points[k];
            for (int i = 0; i < 3; ++i) {
                glm::dvec3 e(0.0);
                e[i] = 1e-5;
                EXPECT_TRUE(close((f(p + e) - f(p - e)) / 2e-5, got[k].grad[i], gradient_tolerance))
                    << name << " d/dx" << i;
                if constexpr (TypeParam::kOrder == 2) {
                    for (int j = 0; j < 3; ++j) {
                        glm::dvec3 e2(0.0);
                        e2[j] = 1e-4;
                        e[i] = 1e-4;
                        const double second = (f(p + e + e2) - f(p + e - e2) - f(p - e + e2) + f(p - e - e2)) / 4e-8;
                        EXPECT_TRUE(close(second, got[k].hess[i][j], 1e-5)) << name << " d2/dx" << i << "dx" << j;
                        EXPECT_EQ(got[k].hess[i][j], got[k].hess[j][i]) << name;
                        e[i] = 1e-5;
                    }
                }
            }
        }
    }
}

TYPED_TEST(EveryEvaluator, LeavesAreTheCoordinatesAndConstants) {
    Graph g;
    const Points points{{0.25, -0.5, 0.75}, {-1.0, 0.125, 0.0}};
    const NodeId leaves[] = {g.x(), g.y(), g.z(), g.constant(0.375)};
    for (int leaf = 0; leaf < 4; ++leaf) {
        const Tape t = Tape::compile(g, leaves[leaf]);
        const std::vector<Sampled> got = TypeParam::eval(t, points);
        for (std::size_t k = 0; k < points.size(); ++k) {
            const double want = leaf < 3 ? points[k][leaf] : 0.375;
            EXPECT_EQ(got[k].lo, want);
            EXPECT_EQ(got[k].hi, want);
            if constexpr (TypeParam::kOrder >= 1) {
                for (int i = 0; i < 3; ++i) EXPECT_EQ(got[k].grad[i], i == leaf ? 1.0 : 0.0);
            }
            if constexpr (TypeParam::kOrder == 2) {
                EXPECT_EQ(got[k].hess, glm::dmat3(0.0));
            }
        }
    }
}

TYPED_TEST(EveryEvaluator, AnyCountOfPointsGivesTheResultsOfOneAtATime) {
    Graph g;
    const NodeId f = g.sub(g.sqrt(g.add(g.square(g.x()), g.add(g.square(g.y()), g.square(g.z())))),
                           g.constant(0.5));
    const Tape t = Tape::compile(g, f);
    for (std::size_t n : {std::size_t{1}, std::size_t{31}, std::size_t{64}, std::size_t{257}, std::size_t{700}}) {
        const Points points = sample_points(static_cast<int>(n), 5);
        const std::vector<Sampled> together = TypeParam::eval(t, points);
        ASSERT_EQ(together.size(), n);
        for (std::size_t k = 0; k < n; k += 13) {
            const Sampled alone = TypeParam::eval(t, {points[k]}).front();
            EXPECT_EQ(together[k].lo, alone.lo) << n << " points, point " << k;
            EXPECT_EQ(together[k].hi, alone.hi);
            EXPECT_EQ(together[k].grad, alone.grad);
            EXPECT_EQ(together[k].hess, alone.hess);
        }
    }
}

TYPED_TEST(EveryEvaluator, HugeTrigArgumentsMatchLibm) {
    Graph g;
    // Past the lane math's range reduction (8192), where lane evaluators use libm.
    const Points points{{1e5, 0.0, 0.0}, {3e7, 0.0, 0.0}, {-8192.5, 0.0, 0.0}, {8193.0, 0.0, 0.0}};
    const Op ops[] = {Op::Sin, Op::Cos};
    for (Op op : ops) {
        const Tape t = Tape::compile(g, g.unary(op, g.x()));
        const std::vector<Sampled> got = TypeParam::eval(t, points);
        for (std::size_t k = 0; k < points.size(); ++k) {
            const double x = points[k].x;
            const double value = op == Op::Sin ? std::sin(x) : std::cos(x);
            const double slope = op == Op::Sin ? std::cos(x) : -std::sin(x);
            EXPECT_TRUE(holds(value, got[k], std::fmax(TypeParam::kTolerance, 1e-15))) << op_name(op) << " at " << x;
            if constexpr (TypeParam::kOrder >= 1) {
                EXPECT_TRUE(close(slope, got[k].grad.x, std::fmax(TypeParam::kTolerance, 1e-15))) << op_name(op);
            }
        }
    }
}

// (An interval encloses the defined part only, so it has its own rule.)
TYPED_TEST(EveryPointwiseEvaluator, MinAndMaxTakeTheDefinedOperandLikeFmin) {
    Graph g;
    const NodeId undefined_below_zero = g.sqrt(g.x());
    const Points points{{-1.0, 0.5, 0.0}, {-0.25, -2.0, 0.0}};
    for (Op op : {Op::Min, Op::Max}) {
        for (bool left : {true, false}) {
            const NodeId f = left ? g.binary(op, undefined_below_zero, g.y()) : g.binary(op, g.y(), undefined_below_zero);
            const std::vector<Sampled> got = TypeParam::eval(Tape::compile(g, f), points);
            for (std::size_t k = 0; k < points.size(); ++k) {
                EXPECT_EQ(got[k].lo, points[k].y) << op_name(op) << (left ? " left" : " right");
                if constexpr (TypeParam::kOrder >= 1) {
                    EXPECT_EQ(got[k].grad, glm::dvec3(0.0, 1.0, 0.0));
                }
            }
        }
    }
}

}  // namespace
}  // namespace imp
