#pragma once
// The grid cut into bricks, and what extracting a brick yields: a piece of the surface
// whose vertices are named by global keys, so that the pieces of all bricks weld into
// one mesh (weld.hpp).

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory_resource>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/grid.hpp"

namespace imp {

// Cells [first, first + cells) of the grid, per axis.
struct BrickRange {
    std::array<std::int64_t, 3> first{0, 0, 0};
    std::array<std::int64_t, 3> cells{0, 0, 0};
};

// Bricks have at most this many grid points along an axis (MeshOptions::brick_cells
// is at most 128).
inline constexpr std::size_t kMaxBrickPoints = 129;

// The grid in bricks of `side` cells along each axis (the last along an axis may be
// thinner), numbered x fastest: the order in which their pieces merge.
struct BrickGrid {
    Grid grid;
    std::int64_t side = 16;
    std::array<std::int64_t, 3> bricks{1, 1, 1};   // along x, y, z

    BrickGrid() = default;
    BrickGrid(const Grid& g, std::int64_t brick_side) : grid(g), side(brick_side) {
        for (int a = 0; a < 3; ++a) bricks[a] = (grid.cells[a] + side - 1) / side;
    }
    std::size_t count() const { return static_cast<std::size_t>(bricks[0] * bricks[1] * bricks[2]); }
    std::uint64_t order_of(const std::array<std::int64_t, 3>& b) const {
        return static_cast<std::uint64_t>(b[0] + bricks[0] * (b[1] + bricks[1] * b[2]));
    }
    BrickRange range_of(const std::array<std::int64_t, 3>& b) const {
        BrickRange range;
        for (int a = 0; a < 3; ++a) {
            range.first[a] = b[a] * side;
            range.cells[a] = std::min(side, grid.cells[a] - range.first[a]);
        }
        return range;
    }
};

struct BrickVertex {
    glm::vec3 position;
    glm::vec3 normal;            // unit, or zero where the gradient vanished
};

// A vertex on a face of the brick, which neighbours may have too: they weld by key.
// Its owner is the first brick in merge order that has it: the one whose piece
// numbers it.
struct SharedVertex {
    std::uint32_t index;         // into the piece's vertices
    bool owned;                  // no brick earlier in merge order has this vertex
    std::uint64_t key;           // the same in every brick that has the vertex (edge_key() for marching cubes)
};

// A cell of the dual mesher's on a brick's outer layers, where the triangles that
// join it to other bricks' cells are made after the weld (dual_seams.hpp).
struct SeamCell {
    std::uint64_t key;     // cell_key
    std::uint32_t first;   // the piece's vertex of its first polygon; the others follow
    std::uint16_t case_id;   // its case (case_table.hpp)
};

// A dual vertex whose triangles may pass through others: one its fit put well away
// from its crossings' mean (on a sharp edge or corner, or held at a side of its cell),
// or one within half a cell of a second sheet in its cell. With the mean, where it
// goes should they (dual_untangle.hpp).
struct FittedVertex {
    std::uint32_t vertex = 0;   // the piece's; once welded, the mesh's
    glm::dvec3 mean{0.0};       // inside its vertex's box in its cell
};

// A dual vertex held at its cell's side on a brick's outer layer, whose fit lies in a
// cell of the next brick: it goes there once the pieces are welded, where the
// vertices around that cell are known (dual_seams.hpp).
struct SeamBorrow {
    std::uint32_t vertex = 0;   // the piece's; once welded, the mesh's
    std::uint64_t cell = 0;     // cell_key of the cell across the seam
    glm::dvec3 position{0.0};   // the fit there, on the surface
    glm::vec3 normal{0.0f};     // its feature normal
    // The edge's point nearest the vertex's held place, across the seam too, tried
    // where the fit comes near the vertices around it.
    bool has_second = false;
    std::uint64_t second_cell = 0;
    glm::dvec3 second_position{0.0};
};

// Its arrays live in `memory`, which the extractor keeps until the pieces are welded.
struct BrickPiece {
    explicit BrickPiece(std::pmr::memory_resource* memory = std::pmr::get_default_resource())
        : vertices(memory), shared(memory), small_triangles(memory), triangles(memory), seam_cells(memory),
          fitted(memory), seam_borrows(memory) {}

    std::uint64_t order = 0;                     // bricks merge in this order
    std::pmr::vector<BrickVertex> vertices;
    std::pmr::vector<SharedVertex> shared;       // in increasing index order
    // Indices into vertices, 3 per triangle: in 16 bits while the piece has at most
    // 65536 vertices (always, for bricks of up to 26 cells), which halves what the
    // pieces of a mesh hold; else in `triangles`. One of the two is empty.
    std::pmr::vector<std::uint16_t> small_triangles;
    std::pmr::vector<std::uint32_t> triangles;
    std::size_t index_count() const { return small_triangles.size() + triangles.size(); }
    std::pmr::vector<SeamCell> seam_cells;       // dual mesher only
    std::pmr::vector<FittedVertex> fitted;       // dual mesher only
    std::pmr::vector<SeamBorrow> seam_borrows;   // dual mesher only
    std::size_t refine_evaluations = 0;
    std::size_t refined_in_double = 0;
    std::size_t fallback_triangulations = 0;   // polygons fanned without the face rule
    std::size_t cells_merged = 0;      // dual: cells whose vertex became a block's
    std::size_t merged_vertices = 0;   // dual: the vertices that stand for blocks
    double seconds_extract = 0.0;
    double seconds_refine = 0.0;
};

}  // namespace imp
