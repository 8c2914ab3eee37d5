// Marching cubes behind the Extractor seam (mesh/extract.hpp): one brick's values in,
// its piece of surface out, with the vertices other bricks share keyed by grid edge.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "mesh/brick_values.hpp"
#include "mesh/marching_cubes.hpp"
#include "test_shapes.hpp"

namespace imp {
namespace {

Grid unit_cells(std::int64_t n) {
    Grid grid;
    grid.origin = glm::dvec3(0.0);
    grid.cell = 1.0;
    grid.cells = {n, n, n};
    grid.end = glm::dvec3(double(n));
    return grid;
}

// The piece marching cubes makes of a sphere in `range` of a grid of unit cells 8 across,
// through the Extractor interface.
BrickPiece piece_of_sphere(double radius, glm::dvec3 centre, const BrickRange& range) {
    const Grid grid = unit_cells(8);
    const test::Field f = test::sphere(radius, centre);
    MeshField field(f.tape, std::nullopt);
    std::vector<float> values(static_cast<std::size_t>((range.cells[0] + 1) * (range.cells[1] + 1) *
                                                       (range.cells[2] + 1)));
    const PointBox all{{0, 0, 0}, {range.cells[0] + 1, range.cells[1] + 1, range.cells[2] + 1}};
    SampleScratch scratch;
    SampleCounts counts;
    sample_points(grid, range, {&all, 1}, field, 1e-6, scratch, values.data(), counts);
    const std::unique_ptr<Extractor> extractor =
        std::make_unique<MarchingCubes>(grid, VertexPlacement{{1e-6, 1e-7}, 1e-6});
    // The piece's arrays live in the extractor's memory: copied out before it goes.
    const BrickPiece piece = extractor->extract(range, values, field);
    BrickPiece copy;
    copy.vertices.assign(piece.vertices.begin(), piece.vertices.end());
    copy.shared.assign(piece.shared.begin(), piece.shared.end());
    copy.small_triangles.assign(piece.small_triangles.begin(), piece.small_triangles.end());
    copy.triangles.assign(piece.triangles.begin(), piece.triangles.end());
    return copy;
}

// A sphere of radius 0.4 around grid point (2, 3, 4): of the one cell above it, only
// that corner is inside, so the cell holds one triangle, across its three edges there.
TEST(MarchingCubes, OneCornerInsideIsOneTriangleOnItsThreeEdges) {
    const BrickPiece piece = piece_of_sphere(0.4, {2.0, 3.0, 4.0}, BrickRange{{2, 3, 4}, {1, 1, 1}});

    ASSERT_EQ(piece.vertices.size(), 3u);
    EXPECT_EQ(piece.small_triangles.size(), 3u);
    EXPECT_TRUE(piece.triangles.empty());
    ASSERT_EQ(piece.shared.size(), 3u);   // a one-cell brick has every edge on its faces
    std::vector<std::uint64_t> keys;
    for (const SharedVertex& s : piece.shared) {
        keys.push_back(s.key);
        EXPECT_FALSE(s.owned) << "the bricks below along the other axes come first";
        const glm::vec3 p = piece.vertices[s.index].position;
        EXPECT_NEAR(glm::length(glm::dvec3(p) - glm::dvec3(2, 3, 4)), 0.4, 1e-5);
        const glm::vec3 n = piece.vertices[s.index].normal;
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
        EXPECT_GT(glm::dot(glm::dvec3(n), glm::dvec3(p) - glm::dvec3(2, 3, 4)), 0.0) << "normals point outwards";
    }
    std::sort(keys.begin(), keys.end());
    EXPECT_EQ(keys, (std::vector<std::uint64_t>{edge_key(2, 3, 4, 0), edge_key(2, 3, 4, 1), edge_key(2, 3, 4, 2)}));
}

TEST(MarchingCubes, TheFirstBrickOwnsItsVerticesAndInteriorOnesAreNotShared) {
    const BrickPiece piece = piece_of_sphere(2.5, {0.0, 0.0, 0.0}, BrickRange{{0, 0, 0}, {4, 4, 4}});
    EXPECT_GT(piece.vertices.size(), piece.shared.size());
    for (const SharedVertex& s : piece.shared) {
        // Vertices on the brick's faces are shared; here they lie on the grid's own
        // faces, where no brick comes before this one.
        const glm::vec3 p = piece.vertices[s.index].position;
        EXPECT_TRUE(s.owned);
        EXPECT_TRUE(p.x == 4.0f || p.y == 4.0f || p.z == 4.0f || p.x == 0.0f || p.y == 0.0f || p.z == 0.0f);
    }
}

TEST(MarchingCubes, NoSignChangeIsAnEmptyPiece) {
    const BrickPiece piece = piece_of_sphere(1.0, {6.0, 6.0, 6.0}, BrickRange{{0, 0, 0}, {4, 4, 4}});
    EXPECT_TRUE(piece.vertices.empty());
    EXPECT_EQ(piece.index_count(), 0u);
}

}  // namespace
}  // namespace imp
