// The branch jet evaluator: its jet is the jet evaluator's bit for bit, it records the
// min, max and abs tied at a point, and its search finds the jets of the sides that
// meet there, and only sides some neighbourhood of the point takes. The batch jet
// evaluator marks the same points.

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "tape/common_direction.hpp"
#include "tape/evaluators.hpp"

namespace imp {
namespace {

bool same_bits(const Jet& a, const Jet& b) { return std::memcmp(&a, &b, sizeof(Jet)) == 0; }

// The gradients of the jets, sorted, to compare as sets.
std::vector<glm::dvec3> gradients(const std::vector<Jet>& jets) {
    std::vector<glm::dvec3> g;
    for (const Jet& j : jets) g.push_back(j.grad);
    std::sort(g.begin(), g.end(), [](glm::dvec3 a, glm::dvec3 b) {
        return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
    });
    return g;
}

// max(|x| - 1, |y| - 1, |z| - 1) minus a bore x^2 + y^2 < 0.25: every kind of op with a
// branch.
NodeId bored_cube(Graph& g) {
    const NodeId one = g.constant(1.0);
    const NodeId cube = g.max(g.max(g.sub(g.abs(g.x()), one), g.sub(g.abs(g.y()), one)), g.sub(g.abs(g.z()), one));
    const NodeId bore = g.sub(g.sqrt(g.add(g.square(g.x()), g.square(g.y()))), g.constant(0.5));
    return g.max(cube, g.neg(bore));
}

TEST(BranchJetEvaluator, ItsJetIsTheJetEvaluatorsBitForBit) {
    Graph g;
    const Tape t = Tape::compile(g, bored_cube(g));
    JetEvaluator jets(t);
    BranchJetEvaluator branches(t);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (int i = 0; i < 500; ++i) {
        const glm::dvec3 p(u(rng), u(rng), u(rng));
        EXPECT_TRUE(same_bits(branches.eval(p, 1e-6), jets.eval(p)));
    }
    // And on the creases, where it takes the same side as the jet evaluator.
    for (glm::dvec3 p : {glm::dvec3(1, 1, 1), glm::dvec3(0.5, 0, 1), glm::dvec3(0, 0, 0)})
        EXPECT_TRUE(same_bits(branches.eval(p, 1e-6), jets.eval(p)));
}

TEST(BranchJetEvaluator, RecordsTheTiesWithinItsTolerance) {
    Graph g;
    const Tape t = Tape::compile(g, g.max(g.x(), g.y()));
    BranchJetEvaluator e(t);
    e.eval({0.3, 0.3, 0}, 0.0);
    EXPECT_EQ(e.ties().size(), 1u);
    // |x - y| = 1e-7 against |grad x - grad y| = sqrt 2.
    e.eval({0.3, 0.3 + 1e-7, 0}, 1e-7);
    EXPECT_EQ(e.ties().size(), 1u);
    e.eval({0.3, 0.3 + 1e-7, 0}, 0.5e-7);
    EXPECT_TRUE(e.ties().empty());
    const Tape a = Tape::compile(g, g.abs(g.z()));
    BranchJetEvaluator f(a);
    f.eval({1, 2, 1e-9}, 1e-8);
    EXPECT_EQ(f.ties().size(), 1u);
    f.eval({1, 2, 1e-7}, 1e-8);
    EXPECT_TRUE(f.ties().empty());
}

TEST(BranchJetEvaluator, FindsTheFacesMeetingAtACorner) {
    Graph g;
    const Tape t = Tape::compile(g, g.max(g.max(g.x(), g.y()), g.z()));
    BranchJetEvaluator e(t);
    e.eval({0, 0, 0}, 1e-6);
    EXPECT_EQ(e.ties().size(), 2u);
    EXPECT_EQ(gradients(e.branch_jets()),
              (std::vector<glm::dvec3>{{0, 0, 1}, {0, 1, 0}, {1, 0, 0}}));
    // On the edge x = y only two.
    e.eval({0, 0, -1}, 1e-6);
    EXPECT_EQ(gradients(e.branch_jets()), (std::vector<glm::dvec3>{{0, 1, 0}, {1, 0, 0}}));
    // Away from both, the field's own jet alone.
    e.eval({0.5, 0, -1}, 1e-6);
    EXPECT_EQ(e.branch_jets().size(), 1u);
}

TEST(BranchJetEvaluator, SideGradientsAreTheSidesGradientsBitForBit) {
    // A box's corner, edge and face, and a capsule-like seam, through abs, min and max
    // with the guards of a distance: the gradient walks find the jets' gradients.
    Graph g;
    const NodeId box = g.max(g.max(g.sub(g.abs(g.x()), g.constant(1.0)), g.sub(g.abs(g.y()), g.constant(1.0))),
                             g.sub(g.abs(g.z()), g.constant(1.0)));
    const NodeId round = g.sqrt(g.max(g.add(g.square(g.x()), g.square(g.y())), g.constant(1e-200)));
    const Tape t = Tape::compile(g, g.min(box, g.sub(round, g.constant(0.5))));
    BranchJetEvaluator e(t);
    for (glm::dvec3 p : {glm::dvec3(1, 1, 1), glm::dvec3(1, 1, 0.3), glm::dvec3(1, 0.2, 0.3), glm::dvec3(1e-9, 1, -1),
                         glm::dvec3(0.5, 0, 2), glm::dvec3(0.3, 0.2, 0.1)}) {
        SCOPED_TRACE(testing::Message() << p.x << " " << p.y << " " << p.z);
        const auto found = e.side_gradients(p, 1e-6);
        ASSERT_TRUE(found.has_value());
        e.eval(p, 1e-6);
        std::vector<glm::dvec3> from_jets;
        for (const Jet& j : e.branch_jets()) from_jets.push_back(j.grad);
        // The jets' sides are the distinct realised ones; the gradients keep repeats.
        std::vector<glm::dvec3> distinct;
        for (glm::dvec3 v : *found)
            if (std::find(distinct.begin(), distinct.end(), v) == distinct.end()) distinct.push_back(v);
        for (glm::dvec3 v : from_jets) EXPECT_NE(std::find(distinct.begin(), distinct.end(), v), distinct.end());
        for (glm::dvec3 v : distinct) EXPECT_NE(std::find(from_jets.begin(), from_jets.end(), v), from_jets.end());
    }
    // pow may tell constants apart by their Hessians: no gradient walks then.
    Graph h;
    const Tape powered = Tape::compile(h, h.binary(Op::Pow, h.x(), h.y()));
    BranchJetEvaluator q(powered);
    EXPECT_FALSE(q.side_gradients({1, 2, 3}, 1e-6).has_value());
}

TEST(BranchJetEvaluator, AskingTwiceAfterOneEvalFindsTheSameSides) {
    // The search starts from the record of eval's walk; a second search after it must
    // not start from the first search's last walk instead.
    Graph g;
    const Tape t = Tape::compile(g, g.max(g.max(g.x(), g.y()), g.z()));
    BranchJetEvaluator e(t);
    // x leads by less than the tolerance: x's side is the field's own, and the last
    // walk of the first search takes another.
    e.eval({1e-9, 0, 0}, 1e-6);
    const std::vector<glm::dvec3> first = gradients(e.branch_jets());
    EXPECT_EQ(first, (std::vector<glm::dvec3>{{0, 0, 1}, {0, 1, 0}, {1, 0, 0}}));
    EXPECT_EQ(gradients(e.branch_jets()), first);
}

TEST(BranchJetEvaluator, ReachesSidesTwoFlipsAway) {
    // min(max(x, y), max(z, w)), w = -(x + y + z), all four tied at 0: w's side takes the
    // other operand at both the min and the second max.
    Graph g;
    const NodeId w = g.neg(g.add(g.add(g.x(), g.y()), g.z()));
    const Tape t = Tape::compile(g, g.min(g.max(g.x(), g.y()), g.max(g.z(), w)));
    BranchJetEvaluator e(t);
    e.eval({0, 0, 0}, 1e-6);
    EXPECT_EQ(gradients(e.branch_jets()),
              (std::vector<glm::dvec3>{{-1, -1, -1}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}}));
}

TEST(BranchJetEvaluator, AbsHasBothSigns) {
    Graph g;
    const Tape t = Tape::compile(g, g.sub(g.abs(g.x()), g.constant(0.0)));
    BranchJetEvaluator e(t);
    e.eval({0, 0.2, 0.3}, 1e-6);
    EXPECT_EQ(gradients(e.branch_jets()), (std::vector<glm::dvec3>{{-1, 0, 0}, {1, 0, 0}}));
}

TEST(BranchJetEvaluator, KeepsOnlyChoicesANeighbourhoodTakesTogether) {
    // min(x, 0) + max(x, 0) is x: taking x at both (2x) or 0 at both (0) needs x < 0
    // and x > 0 at once.
    Graph g;
    const NodeId zero = g.constant(0.0);
    const Tape t = Tape::compile(g, g.add(g.min(g.x(), zero), g.max(g.x(), zero)));
    BranchJetEvaluator e(t);
    e.eval({0, 1, 1}, 1e-6);
    EXPECT_EQ(e.ties().size(), 2u);
    EXPECT_EQ(gradients(e.branch_jets()), (std::vector<glm::dvec3>{{1, 0, 0}}));
}

TEST(BranchJetEvaluator, TiesUnderABranchNotTakenSplitNothing) {
    // max(min(x, y), 5): the min is tied at x = y = 0, but the max takes 5.
    Graph g;
    const Tape t = Tape::compile(g, g.max(g.min(g.x(), g.y()), g.constant(5.0)));
    BranchJetEvaluator e(t);
    e.eval({0, 0, 0}, 1e-6);
    EXPECT_EQ(e.ties().size(), 1u);
    const std::vector<Jet> sides = e.branch_jets();
    ASSERT_EQ(sides.size(), 1u);
    EXPECT_EQ(sides[0].value, 5.0);
}

TEST(BatchJetEvaluator, MarksThePointsWhereABranchTies) {
    Graph g;
    const Tape t = Tape::compile(g, bored_cube(g));
    const std::vector<glm::vec3> points = {{1, 1, 1}, {0.3f, 0.2f, 1}, {1, 0.5f, 0.25f}, {0.5f, 0, 1},
                                           {0.7f, 0.7f, 1}, {0.2f, 0.1f, 0.3f}};
    std::vector<float> xs, ys, zs;
    for (glm::vec3 p : points) {
        xs.push_back(p.x);
        ys.push_back(p.y);
        zs.push_back(p.z);
    }
    const std::vector<double> tolerance(points.size(), 1e-6);
    std::vector<std::uint8_t> tied(points.size(), 7);
    std::vector<Jet> marked(points.size()), plain(points.size());
    BatchJetEvaluator batch(t);
    batch.eval(xs.data(), ys.data(), zs.data(), points.size(), marked.data(), tolerance.data(), tied.data());
    batch.eval(xs.data(), ys.data(), zs.data(), points.size(), plain.data());
    BranchJetEvaluator one(t);
    for (std::size_t i = 0; i < points.size(); ++i) {
        EXPECT_TRUE(same_bits(marked[i], plain[i])) << i;
        one.eval(glm::dvec3(points[i]), 1e-6);
        EXPECT_EQ(tied[i] != 0, !one.ties().empty()) << i;
    }
    // The corner, the rim, and x = y on the top face, where the max of |x| - 1 and
    // |y| - 1 ties under the max that takes |z| - 1.
    EXPECT_EQ(tied, (std::vector<std::uint8_t>{1, 0, 0, 1, 1, 0}));
}

TEST(CommonDirection, IsThereADirectionIntoEveryHalfSpace) {
    using V = std::vector<glm::dvec3>;
    EXPECT_TRUE(common_direction(V{}));
    EXPECT_TRUE(common_direction(V{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}));
    EXPECT_FALSE(common_direction(V{{1, 0, 0}, {-1, 0, 0}}));
    EXPECT_FALSE(common_direction(V{{1, 0, 0}, {-1, 1, 0}, {-1, -1, 0}}));
    // A thin wedge: in the plane, around +y.
    EXPECT_TRUE(common_direction(V{{1, 0.01, 0}, {-1, 0.01, 0}}));
    // Coplanar, the cone is a wedge times the normal's line.
    EXPECT_TRUE(common_direction(V{{1, 1, 0}, {-1, 1, 0}, {0, 1, 0}}));
    // Around the corner of a box seen from inside it, and the spurious side of a box's
    // distance: largest = qx needs x < 0, qx > qy and y > 0 (in sum's square) at once.
    EXPECT_TRUE(common_direction(V{{-1, 0, 0}, {1, -1, 0}, {1, 0, -1}}));
    EXPECT_FALSE(common_direction(V{{-1, 0, 0}, {1, -1, 0}, {0, 1, 0}}));
    // Zero vectors constrain nothing.
    EXPECT_TRUE(common_direction(V{{0, 0, 0}, {0, 0, -2}}));
}

}  // namespace
}  // namespace imp
