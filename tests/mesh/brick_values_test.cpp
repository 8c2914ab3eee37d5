// Brick values (mesh/brick_values.hpp): each grid point is sampled once, by the brick
// that owns it, and every brick gathers all its points from their owners, whichever
// neighbours are meshed.

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <utility>
#include <tuple>
#include <vector>

#include "mesh/brick_values.hpp"
#include "test_shapes.hpp"

namespace imp {
namespace {

// 19 x 13 x 11 cells in bricks of 5: thinner bricks at the far ends of each axis.
BrickGrid uneven_bricks() {
    Grid grid;
    grid.origin = glm::dvec3(-1.0, -0.7, -0.6);
    grid.cell = 0.1;
    grid.cells = {19, 13, 11};
    grid.end = grid.origin + glm::dvec3(1.9, 1.3, 1.1);
    return BrickGrid(grid, 5);
}

// Every brick of the grid but those `skip` says: as pruning might leave them.
std::vector<SurfaceBrick> bricks_of(const BrickGrid& grid, const std::shared_ptr<const Tape>& tape,
                                    bool (*skip)(std::int64_t, std::int64_t, std::int64_t)) {
    std::vector<SurfaceBrick> bricks;
    for (std::int64_t k = 0; k < grid.bricks[2]; ++k)
        for (std::int64_t j = 0; j < grid.bricks[1]; ++j)
            for (std::int64_t i = 0; i < grid.bricks[0]; ++i)
                if (!skip(i, j, k)) bricks.push_back({grid.order_of({i, j, k}), grid.range_of({i, j, k}), tape});
    return bricks;
}

// Checks that every brick gathers the values it would sample itself; returns how many
// points were sampled and how many distinct points the bricks have.
std::pair<std::size_t, std::size_t> gather_all(bool (*skip)(std::int64_t, std::int64_t, std::int64_t)) {
    const test::Field f = test::sphere(0.55, {0.1, 0.0, -0.05});
    const std::shared_ptr<const Tape> tape(std::shared_ptr<const Tape>(), &f.tape);
    const BrickGrid grid = uneven_bricks();
    const std::vector<SurfaceBrick> bricks = bricks_of(grid, tape, skip);
    BrickValues values(grid, bricks, 1e-5);
    SampleCounts total;
    for (std::size_t at = 0; at < bricks.size(); ++at) {
        MeshField field(f.tape, std::nullopt);
        const SampleCounts counts = values.sample(at, field);
        total.evaluated += counts.evaluated;
    }
    std::set<std::tuple<std::int64_t, std::int64_t, std::int64_t>> points;
    SampleScratch scratch;
    for (std::size_t at = 0; at < bricks.size(); ++at) {
        const BrickRange& r = bricks[at].range;
        const std::span<const float> gathered = values.gather(at);
        // The brick's points sampled by itself, all of them.
        std::vector<float> own(gathered.size());
        MeshField field(f.tape, std::nullopt);
        const PointBox all{{0, 0, 0}, {r.cells[0] + 1, r.cells[1] + 1, r.cells[2] + 1}};
        SampleCounts counts;
        sample_points(grid.grid, r, {&all, 1}, field, 1e-5, scratch, own.data(), counts);
        EXPECT_EQ(counts.evaluated, gathered.size());
        for (std::size_t p = 0; p < own.size(); ++p) {
            EXPECT_EQ(gathered[p], own[p]) << "brick " << at << " point " << p;
        }
        for (std::int64_t k = 0; k <= r.cells[2]; ++k)
            for (std::int64_t j = 0; j <= r.cells[1]; ++j)
                for (std::int64_t i = 0; i <= r.cells[0]; ++i)
                    points.insert({r.first[0] + i, r.first[1] + j, r.first[2] + k});
    }
    return {total.evaluated, points.size()};
}

TEST(BrickValues, EveryBrickGathersWhatItsOwnersSampledOnce) {
    const auto [sampled, points] = gather_all([](std::int64_t, std::int64_t, std::int64_t) { return false; });
    EXPECT_EQ(sampled, points) << "some point was sampled twice, or never";
    EXPECT_EQ(points, 20u * 14u * 12u);
}

// Where a brick's neighbour is not meshed, the brick samples what the neighbour would
// have owned; where two of its neighbours are and the one between them is not, both
// sample the points along their shared edge.
TEST(BrickValues, MissingNeighboursLeaveTheirPointsToTheBrick) {
    const auto [sampled, points] =
        gather_all([](std::int64_t i, std::int64_t j, std::int64_t k) { return (i + 2 * j + 3 * k) % 3 == 1; });
    EXPECT_GE(sampled, points);
    EXPECT_LT(sampled, points + points / 50);
}

}  // namespace
}  // namespace imp
