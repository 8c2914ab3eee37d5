#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "tape/evaluators.hpp"
#include "tape_test_util.hpp"

namespace imp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Box { glm::dvec3 lo, hi; };

// Random boxes of many sizes and places, plus boxes whose faces sit on the places
// where ops change behaviour (0, +-1, multiples of pi/2).
std::vector<Box> boxes(unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> centre(-8.0, 8.0);
    std::uniform_int_distribution<int> scale(-3, 2);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Box> out;
    for (int i = 0; i < 400; ++i) {
        glm::dvec3 lo, hi;
        for (int k = 0; k < 3; ++k) {
            const double w = std::pow(10.0, scale(rng)) * unit(rng);
            lo[k] = centre(rng);
            hi[k] = lo[k] + w;
        }
        out.push_back({lo, hi});
    }
    const double pi = std::numbers::pi;
    const double marks[] = {0.0, 1.0, -1.0, pi / 2, -pi / 2, pi, 2.0, 3.0, -2.0};
    for (double a : marks)
        for (double b : marks)
            if (a < b) out.push_back({{a, a, a}, {b, b, b}});
    for (double a : marks) out.push_back({{a, a, a}, {a, a, a}});   // degenerate boxes
    return out;
}

// Points of the box: its corners, its centre, random interior points, and any of the
// marks that fall inside.
std::vector<glm::dvec3> points_in(const Box& b, std::mt19937_64& rng) {
    std::vector<glm::dvec3> pts;
    for (int c = 0; c < 8; ++c)
        pts.push_back({c & 1 ? b.hi.x : b.lo.x, c & 2 ? b.hi.y : b.lo.y, c & 4 ? b.hi.z : b.lo.z});
    std::uniform_real_distribution<double> t(0.0, 1.0);
    for (int i = 0; i < 40; ++i)
        pts.push_back(b.lo + glm::dvec3(t(rng), t(rng), t(rng)) * (b.hi - b.lo));
    for (double m : {0.0, 1.0, -1.0, std::numbers::pi / 2})
        if (b.lo.x <= m && m <= b.hi.x) pts.push_back({m, b.lo.y, b.hi.z});
    return pts;
}

void expect_encloses(const Tape& t, const std::vector<Box>& bs, const std::string& name) {
    IntervalEvaluator ie(t);
    PointEvaluator pe(t);
    std::mt19937_64 rng(4);
    int checked = 0;
    for (const Box& b : bs) {
        const Interval r = ie.eval(b.lo, b.hi);
        ASSERT_FALSE(std::isnan(r.lo) || std::isnan(r.hi)) << name;
        ASSERT_LE(r.lo, r.hi) << name;
        for (glm::dvec3 p : points_in(b, rng)) {
            const double v = pe.eval(p);
            if (std::isnan(v)) continue;
            ++checked;
            EXPECT_TRUE(r.lo <= v && v <= r.hi)
                << name << " at (" << p.x << ", " << p.y << ", " << p.z << ") = " << v
                << " not in [" << r.lo << ", " << r.hi << "] for box x in [" << b.lo.x << ", "
                << b.hi.x << "], y in [" << b.lo.y << ", " << b.hi.y << "]";
        }
    }
    EXPECT_GT(checked, 400) << name;
}

TEST(IntervalEvaluator, EveryUnaryOpEnclosesSampledValues) {
    for (Op op : test::kUnaryOps) {
        Graph g;
        Tape t = Tape::compile(g, g.unary(op, g.x()));
        expect_encloses(t, boxes(1), std::string(op_name(op)));
        // Also over a wider range of arguments, so trig ops cover many periods.
        Tape wide = Tape::compile(g, g.unary(op, g.mul(g.x(), g.constant(7.0))));
        expect_encloses(wide, boxes(2), std::string(op_name(op)) + " wide");
    }
}

TEST(IntervalEvaluator, EveryBinaryOpEnclosesSampledValues) {
    for (Op op : test::kBinaryOps) {
        Graph g;
        Tape t = Tape::compile(g, g.binary(op, g.x(), g.y()));
        expect_encloses(t, boxes(3), std::string(op_name(op)));
        // Constant right operands take special paths (integer powers, mod by a constant).
        for (double c : {3.0, 2.0, -1.0, 0.5, 2.5, -2.0}) {
            Tape tc = Tape::compile(g, g.binary(op, g.x(), g.constant(c)));
            const std::string name = std::string(op_name(op)) + " constant " + std::to_string(c);
            expect_encloses(tc, boxes(5), name);
        }
        Tape tl = Tape::compile(g, g.binary(op, g.constant(2.0), g.x()));
        expect_encloses(tl, boxes(6), std::string(op_name(op)) + " constant left");
    }
}

TEST(IntervalEvaluator, CompositeFieldsEncloseSampledValues) {
    Graph g;
    NodeId x = g.x(), y = g.y(), z = g.z();
    auto sin = [&](NodeId a) { return g.unary(Op::Sin, a); };
    auto cos = [&](NodeId a) { return g.unary(Op::Cos, a); };
    auto exp = [&](NodeId a) { return g.unary(Op::Exp, a); };
    auto length = [&](NodeId a, NodeId b) { return g.sqrt(g.add(g.square(a), g.square(b))); };
    auto k = [&](double v) { return g.constant(v); };
    NodeId sphere = g.sub(g.sqrt(g.add(g.add(g.square(x), g.square(y)), g.square(z))), k(2.0));
    NodeId gyroid =
        g.add(g.add(g.mul(sin(x), cos(y)), g.mul(sin(y), cos(z))), g.mul(sin(z), cos(x)));
    NodeId sum = g.add(exp(g.mul(k(-4.0), sphere)), exp(g.mul(k(-4.0), gyroid)));
    NodeId blend = g.div(g.unary(Op::Log, sum), k(-4.0));
    NodeId torus = g.sub(length(g.sub(length(x, y), k(3.0)), z), k(1.0));
    NodeId base = g.add(g.abs(g.unary(Op::Atan, g.mul(x, y))), k(0.5));
    NodeId twisted = g.binary(Op::Pow, base, g.add(k(1.0), g.mul(k(0.1), z)));
    NodeId polar = g.binary(Op::Atan2, g.sub(y, g.constant(0.5)), x);
    NodeId repeated = g.binary(Op::Mod, g.add(x, g.mul(y, y)), g.constant(1.5));
    const std::pair<const char*, NodeId> fields[] = {
        {"sphere", sphere},
        {"gyroid", gyroid},
        {"csg", g.max(g.min(sphere, torus), g.neg(gyroid))},
        {"blend", blend},
        {"twisted", twisted},
        {"polar", polar},
        {"repeated", repeated},
    };
    for (const auto& [name, f] : fields) {
        Tape t = Tape::compile(g, f);
        expect_encloses(t, boxes(8), name);
    }
}

TEST(IntervalEvaluator, KnownEnclosures) {
    Graph g;
    auto eval1 = [&](NodeId f, double lo, double hi) {
        Tape t = Tape::compile(g, f);
        return IntervalEvaluator(t).eval({lo, lo, lo}, {hi, hi, hi});
    };
    const double pi = std::numbers::pi;
    Interval s = eval1(g.unary(Op::Sin, g.x()), 0.0, pi);   // max inside
    EXPECT_EQ(s.hi, 1.0);
    EXPECT_NEAR(s.lo, 0.0, 1e-15);
    Interval c = eval1(g.unary(Op::Cos, g.x()), 0.5, 1.0);  // monotonic: tight
    EXPECT_NEAR(c.lo, std::cos(1.0), 1e-15);
    EXPECT_NEAR(c.hi, std::cos(0.5), 1e-15);
    Interval r = eval1(g.sqrt(g.x()), -4.0, 9.0);   // clamped at 0
    EXPECT_EQ(r.lo, 0.0);
    EXPECT_EQ(r.hi, 3.0);
    Interval d = eval1(g.div(g.constant(1.0), g.x()), -1.0, 1.0);
    EXPECT_EQ(d.lo, -kInf);
    EXPECT_EQ(d.hi, kInf);
    Interval l = eval1(g.unary(Op::Log, g.x()), -5.0, -1.0);   // undefined throughout
    EXPECT_EQ(l.lo, -kInf);
    EXPECT_EQ(l.hi, kInf);
    Interval sq = eval1(g.square(g.x()), -2.0, 1.0);
    EXPECT_EQ(sq.lo, 0.0);
    EXPECT_EQ(sq.hi, 4.0);
    Interval m = eval1(g.binary(Op::Mod, g.x(), g.constant(2.0)), -100.0, 100.0);
    EXPECT_NEAR(m.lo, 0.0, 1e-10);
    EXPECT_NEAR(m.hi, 2.0, 1e-10);
    Interval p = eval1(g.binary(Op::Pow, g.x(), g.constant(2.0)), -3.0, 1.0);
    EXPECT_EQ(p.lo, 0.0);
    EXPECT_NEAR(p.hi, 9.0, 1e-14);
}

TEST(IntervalEvaluator, NeverNaNEvenWithInfiniteBoxes) {
    std::vector<Box> wild;
    for (double lo : {-kInf, -1.0, 0.0, 2.0})
        for (double hi : {-0.5, 0.0, 3.0, kInf})
            if (lo <= hi) wild.push_back({{lo, lo, lo}, {hi, hi, hi}});
    for (Op op : test::kUnaryOps) {
        Graph g;
        Tape t = Tape::compile(g, g.sub(g.unary(op, g.x()), g.unary(op, g.y())));
        IntervalEvaluator ie(t);
        for (const Box& b : wild) {
            Interval r = ie.eval(b.lo, b.hi);
            EXPECT_FALSE(std::isnan(r.lo) || std::isnan(r.hi)) << op_name(op);
            EXPECT_LE(r.lo, r.hi) << op_name(op);
        }
    }
    for (Op op : test::kBinaryOps) {
        Graph g;
        Tape t = Tape::compile(g, g.mul(g.binary(op, g.x(), g.y()), g.binary(op, g.y(), g.x())));
        IntervalEvaluator ie(t);
        for (const Box& b : wild) {
            Interval r = ie.eval(b.lo, b.hi);
            EXPECT_FALSE(std::isnan(r.lo) || std::isnan(r.hi)) << op_name(op);
            EXPECT_LE(r.lo, r.hi) << op_name(op);
        }
    }
}

TEST(IntervalEvaluator, InvertedOrNaNBoxesGiveEverything) {
    Graph g;
    Tape t = Tape::compile(g, g.add(g.x(), g.y()));
    IntervalEvaluator ie(t);
    const Interval inverted = ie.eval({1, 0, 0}, {0, 1, 1});
    EXPECT_EQ(inverted.lo, -kInf);
    EXPECT_EQ(inverted.hi, kInf);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Interval undefined = ie.eval({0, nan, 0}, {1, 1, 1});
    EXPECT_EQ(undefined.lo, -kInf);
    EXPECT_EQ(undefined.hi, kInf);
}

TEST(IntervalEvaluator, RecordsWhichBranchOfMinAndMaxWins) {
    Graph g;
    // max(min(x, y + 10), -x - 5): over x, y in [0, 1], min is x (left), and x beats
    // -x - 5 (left again).
    NodeId inner = g.min(g.x(), g.add(g.y(), g.constant(10.0)));
    NodeId f = g.max(inner, g.sub(g.neg(g.x()), g.constant(5.0)));
    Tape t = Tape::compile(g, f);
    ASSERT_EQ(t.choice_count(), 2u);
    IntervalEvaluator ie(t);
    ie.eval({0, 0, 0}, {1, 1, 1});
    // The graph may order commutative operands either way; find out which side x is.
    std::vector<Choice> want;
    for (const Instruction& in : t.instructions()) {
        if (in.op != Op::Min && in.op != Op::Max) continue;
        const bool x_left = in.op == Op::Min ? g.node(inner).a == g.x() : g.node(f).a == inner;
        want.push_back(x_left ? Choice::Left : Choice::Right);
    }
    EXPECT_EQ(ie.choices(), want);
    // Over a box where the operands overlap, neither branch is decided.
    ie.eval({5, 0, 0}, {20, 1, 1});
    EXPECT_EQ(ie.choices()[0], Choice::Both);
}

}  // namespace
}  // namespace imp
