// The octree's pruning (mesh/prune.hpp): the bricks it keeps are those the surface may
// cross, in order, each with a tape that equals the whole one inside its box.

#include <gtest/gtest.h>

#include <memory>
#include <set>

#include <tbb/task_arena.h>

#include "mesh/prune.hpp"
#include "tape/evaluators.hpp"
#include "test_shapes.hpp"

namespace imp {
namespace {

// 40 cells along each axis of [-1, 1]^3, in bricks of 8: 5 x 5 x 5.
BrickGrid test_bricks() {
    Grid grid;
    grid.origin = glm::dvec3(-1.0);
    grid.end = glm::dvec3(1.0);
    grid.cell = 2.0 / 40.0;
    grid.cells = {40, 40, 40};
    return BrickGrid(grid, 8);
}

// Two spheres apart: their union is a min, which boxes near one sphere simplify away.
test::Field two_spheres() {
    test::Field f;
    Graph& g = *f.graph;
    f.root = g.min(test::sphere_node(g, {-0.5, 0.1, 0.05}, 0.3), test::sphere_node(g, {0.45, -0.1, 0.0}, 0.35));
    f.compile();
    return f;
}

// Whether the field changes sign over the brick's grid points, in double.
bool surface_crosses(const Tape& tape, const Grid& grid, const BrickRange& r) {
    PointEvaluator eval(tape);
    bool inside = false, outside = false;
    for (std::int64_t k = 0; k <= r.cells[2]; ++k)
        for (std::int64_t j = 0; j <= r.cells[1]; ++j)
            for (std::int64_t i = 0; i <= r.cells[0]; ++i) {
                const double v = eval.eval(grid.point(r.first[0] + i, r.first[1] + j, r.first[2] + k));
                (v < 0.0 ? inside : outside) = true;
            }
    return inside && outside;
}

TEST(Prune, WithoutPruningEveryBrickSurvivesWithTheWholeTape) {
    const test::Field f = two_spheres();
    const std::shared_ptr<const Tape> whole(std::shared_ptr<const Tape>(), &f.tape);
    const BrickGrid bricks = test_bricks();
    PruneOptions options;
    options.prune = false;
    const PrunedBricks all = find_surface_bricks(whole, bricks, options);
    ASSERT_EQ(all.bricks.size(), 125u);
    for (std::size_t at = 0; at < all.bricks.size(); ++at) {
        EXPECT_EQ(all.bricks[at].order, at);
        EXPECT_EQ(all.bricks[at].tape, whole);
    }
    EXPECT_EQ(all.bricks[7].range.first, (std::array<std::int64_t, 3>{16, 8, 0}));
    EXPECT_EQ(all.bricks[7].range.cells, (std::array<std::int64_t, 3>{8, 8, 8}));
    EXPECT_EQ(all.interval_evaluations, 0u);
}

TEST(Prune, KeepsEveryBrickTheSurfaceCrossesAndDecidesTheRest) {
    const test::Field f = two_spheres();
    const std::shared_ptr<const Tape> whole(std::shared_ptr<const Tape>(), &f.tape);
    const BrickGrid bricks = test_bricks();
    double decided = 0.0;
    PruneOptions options;
    options.decided = [&](double cells) { decided += cells; };
    tbb::task_arena one_thread(1);   // `decided` adds up without a lock
    const PrunedBricks kept = one_thread.execute([&] { return find_surface_bricks(whole, bricks, options); });

    std::set<std::uint64_t> orders;
    double kept_cells = 0.0;
    for (std::size_t at = 0; at < kept.bricks.size(); ++at) {
        const SurfaceBrick& b = kept.bricks[at];
        if (at > 0) {
            EXPECT_LT(kept.bricks[at - 1].order, b.order);
        }
        orders.insert(b.order);
        kept_cells += double(b.range.cells[0] * b.range.cells[1] * b.range.cells[2]);
    }
    EXPECT_LT(kept.bricks.size(), 125u / 2) << "too little was pruned";
    EXPECT_EQ(decided + kept_cells, 40.0 * 40.0 * 40.0);
    EXPECT_GT(kept.interval_evaluations, 0u);

    PruneOptions all_options;
    all_options.prune = false;
    std::size_t crossed = 0;
    for (const SurfaceBrick& b : find_surface_bricks(whole, bricks, all_options).bricks) {
        if (!surface_crosses(f.tape, bricks.grid, b.range)) continue;
        ++crossed;
        EXPECT_TRUE(orders.count(b.order)) << "brick " << b.order << " holds surface but was pruned";
    }
    EXPECT_GT(crossed, 10u);
}

TEST(Prune, SimplifiedTapesEqualTheWholeTapeInTheirBricks) {
    const test::Field f = two_spheres();
    const std::shared_ptr<const Tape> whole(std::shared_ptr<const Tape>(), &f.tape);
    const BrickGrid bricks = test_bricks();
    const PrunedBricks kept = find_surface_bricks(whole, bricks, PruneOptions{});
    EXPECT_GT(kept.tapes_simplified, 0u);
    std::size_t simplified = 0;
    PointEvaluator exact(f.tape);
    for (const SurfaceBrick& b : kept.bricks) {
        if (b.tape == whole) continue;
        ++simplified;
        EXPECT_LT(b.tape->size(), f.tape.size());
        PointEvaluator local(*b.tape);
        const BrickRange& r = b.range;
        for (std::int64_t k = 0; k <= r.cells[2]; k += 2)
            for (std::int64_t j = 0; j <= r.cells[1]; j += 2)
                for (std::int64_t i = 0; i <= r.cells[0]; i += 2) {
                    const glm::dvec3 p = bricks.grid.point(r.first[0] + i, r.first[1] + j, r.first[2] + k);
                    ASSERT_EQ(local.eval(p), exact.eval(p));
                }
    }
    EXPECT_GT(simplified, kept.bricks.size() / 2) << "most kept bricks lie near one sphere only";
}

}  // namespace
}  // namespace imp
