#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tape/evaluators.hpp"

namespace imp {
namespace {

NodeId sphere(Graph& g, glm::dvec3 c, double r) {
    NodeId dx = g.sub(g.x(), g.constant(c.x));
    NodeId dy = g.sub(g.y(), g.constant(c.y));
    NodeId dz = g.sub(g.z(), g.constant(c.z));
    return g.sub(g.sqrt(g.add(g.add(g.square(dx), g.square(dy)), g.square(dz))), g.constant(r));
}

// Values of both tapes at random points of the box must be identical: the simplified
// tape computes the same expressions minus the decided min/max.
void expect_same_inside(const Tape& full, const Tape& simple, glm::dvec3 lo, glm::dvec3 hi) {
    PointEvaluator a(full), b(simple);
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> t(0.0, 1.0);
    for (int i = 0; i < 500; ++i) {
        const glm::dvec3 p = lo + glm::dvec3(t(rng), t(rng), t(rng)) * (hi - lo);
        EXPECT_EQ(a.eval(p), b.eval(p)) << p.x << ", " << p.y << ", " << p.z;
    }
}

// A row of eight spheres along x, unioned, minus a slab: far from most spheres, a box
// proves most of the union's min instructions irrelevant.
struct Row {
    Graph g;
    NodeId root;
    Row() {
        NodeId u = sphere(g, {0, 0, 0}, 0.8);
        for (int i = 1; i < 8; ++i) u = g.min(u, sphere(g, {2.0 * i, 0, 0}, 0.8));
        NodeId slab = g.sub(g.abs(g.z()), g.constant(0.2));
        root = g.max(u, g.neg(slab));
    }
};

TEST(TapeSimplified, DropsDecidedBranchesAndKeepsValuesInsideTheBox) {
    Row row;
    Tape t = Tape::compile(row.g, row.root);
    EXPECT_EQ(t.choice_count(), 8u);
    IntervalEvaluator ie(t);
    const glm::dvec3 lo(5.5, -0.5, 0.3), hi(6.5, 0.5, 0.9);   // around sphere 3, off the slab
    ie.eval(lo, hi);
    Tape s = t.simplified(ie.choices());
    // Left: sphere 3 and the slab (the max with the slab overlaps in this box).
    EXPECT_LT(s.size(), t.size() / 3);
    EXPECT_EQ(s.choice_count(), 1u);
    EXPECT_LE(s.slot_count(), t.slot_count());
    expect_same_inside(t, s, lo, hi);
    // The short tape still drives every evaluator.
    JetEvaluator jf(t), js(s);
    const glm::dvec3 p(6.2, 0.1, 0.5);
    EXPECT_EQ(jf.eval(p).grad, js.eval(p).grad);
}

TEST(TapeSimplified, UndecidedChoicesChangeNothing) {
    Row row;
    Tape t = Tape::compile(row.g, row.root);
    Tape s = t.simplified(std::vector<Choice>(t.choice_count(), Choice::Both));
    EXPECT_EQ(s.size(), t.size());
    EXPECT_EQ(s.choice_count(), t.choice_count());
    expect_same_inside(t, s, {-1, -1, -1}, {15, 1, 1});
}

TEST(TapeSimplified, CanBeSimplifiedAgainOnASmallerBox) {
    Row row;
    Tape t = Tape::compile(row.g, row.root);
    IntervalEvaluator ie(t);
    const glm::dvec3 lo(3.0, -1, -1), hi(7.0, 1, 1);
    ie.eval(lo, hi);
    Tape s1 = t.simplified(ie.choices());
    EXPECT_LT(s1.size(), t.size());
    IntervalEvaluator ie1(s1);
    // Deep inside sphere 3 and the slab's hole: the slab's side of the max wins.
    const glm::dvec3 lo2(5.9, -0.1, 0.0), hi2(6.1, 0.1, 0.1);
    ie1.eval(lo2, hi2);
    Tape s2 = s1.simplified(ie1.choices());
    EXPECT_LT(s2.size(), s1.size());
    EXPECT_EQ(s2.choice_count(), 0u);
    expect_same_inside(t, s1, lo, hi);
    expect_same_inside(t, s2, lo2, hi2);
}

TEST(TapeSimplified, ResultCanCollapseToALeaf) {
    Graph g;
    Tape t = Tape::compile(g, g.min(g.x(), g.constant(100.0)));
    IntervalEvaluator ie(t);
    ie.eval({0, 0, 0}, {1, 1, 1});
    Tape s = t.simplified(ie.choices());
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s.instructions()[0].op, Op::X);
    EXPECT_EQ(PointEvaluator(s).eval({0.25, 0, 0}), 0.25);
}

TEST(TapeSimplified, ForwardsThroughChainsOfDecidedChoices) {
    Graph g;
    // max(min(min(x, 10), 20), -5) over x in [0, 1] is x.
    NodeId f = g.max(g.min(g.min(g.x(), g.constant(10.0)), g.constant(20.0)), g.constant(-5.0));
    Tape t = Tape::compile(g, f);
    IntervalEvaluator ie(t);
    ie.eval({0, 0, 0}, {1, 1, 1});
    Tape s = t.simplified(ie.choices());
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s.instructions()[0].op, Op::X);
}

TEST(TapeSimplified, RejectsAChoiceArrayOfTheWrongSize) {
    Row row;
    Tape t = Tape::compile(row.g, row.root);
    EXPECT_THROW(t.simplified({}), std::invalid_argument);
    EXPECT_THROW(t.simplified(std::vector<Choice>(t.choice_count() + 1, Choice::Left)),
                 std::invalid_argument);
}

// At any point, simplifying by the branches the point itself takes gives a tape with
// no min/max left that agrees with the full tape there.
TEST(TapeSimplified, AgreesWithTheBranchesEachPointTakes) {
    Graph g;
    NodeId a = g.min(g.x(), g.y());
    NodeId b = g.max(g.z(), g.mul(g.x(), g.constant(0.5)));
    NodeId f = g.min(a, b);
    Tape t = Tape::compile(g, f);
    ASSERT_EQ(t.choice_count(), 3u);
    PointEvaluator full(t);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> d(-2, 2);
    for (int i = 0; i < 300; ++i) {
        const glm::dvec3 p(d(rng), d(rng), d(rng));
        // The branch each min/max takes at p, found by comparing operand values.
        std::vector<Choice> at_p;
        std::vector<double> slot(t.slot_count());
        for (const Instruction& in : t.instructions()) {
            double va = slot[in.a], vb = slot[in.b], r = 0;
            switch (in.op) {
            case Op::X: r = p.x; break;
            case Op::Y: r = p.y; break;
            case Op::Z: r = p.z; break;
            case Op::Const: r = in.constant; break;
            case Op::Min:
                r = std::fmin(va, vb);
                at_p.push_back(va <= vb ? Choice::Left : Choice::Right);
                break;
            case Op::Max:
                r = std::fmax(va, vb);
                at_p.push_back(va >= vb ? Choice::Left : Choice::Right);
                break;
            default: r = apply_op(in.op, va, vb);
            }
            slot[in.out] = r;
        }
        Tape s = t.simplified(at_p);
        EXPECT_EQ(s.choice_count(), 0u);
        EXPECT_EQ(PointEvaluator(s).eval(p), full.eval(p));
    }
}

}  // namespace
}  // namespace imp
