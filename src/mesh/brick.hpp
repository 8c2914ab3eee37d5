#pragma once
// One brick of the grid: sample the grid points it owns, run marching cubes over its
// cells (from values its neighbours may have sampled), and refine the vertices it needs. Its output names vertices by global grid ids, so
// the pieces of all bricks weld into one mesh (weld.hpp).

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory_resource>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/grid.hpp"
#include "mesh/huge_pages.hpp"
#include "mesh/mesh_field.hpp"
#include "mesh/refine.hpp"

namespace imp {

// Cells [first, first + cells) of the grid, per axis.
struct BrickRange {
    std::array<std::int64_t, 3> first{0, 0, 0};
    std::array<std::int64_t, 3> cells{0, 0, 0};
};

struct BrickVertex {
    glm::vec3 position;
    glm::vec3 normal;            // unit, or zero where the gradient vanished
};

// A vertex on a face of the brick, which neighbours may have too: they weld by key.
// Its owner is the first brick in merge order around its edge: the one whose piece
// numbers it.
struct SharedVertex {
    std::uint32_t index;         // into the piece's vertices
    bool owned;                  // no brick earlier in merge order has this edge
    std::uint64_t key;           // edge_key() of the grid edge it lies on
};

// Its arrays live in `memory`, which the mesher keeps until the pieces are welded.
struct BrickPiece {
    explicit BrickPiece(std::pmr::memory_resource* memory = std::pmr::get_default_resource())
        : vertices(memory), shared(memory), small_triangles(memory), triangles(memory) {}

    std::uint64_t order = 0;                     // bricks merge in this order
    std::pmr::vector<BrickVertex> vertices;
    std::pmr::vector<SharedVertex> shared;       // in increasing index order
    // Indices into vertices, 3 per triangle: in 16 bits while the piece has at most
    // 65536 vertices (always, for bricks of up to 26 cells), which halves what the
    // pieces of a mesh hold; else in `triangles`. One of the two is empty.
    std::pmr::vector<std::uint16_t> small_triangles;
    std::pmr::vector<std::uint32_t> triangles;
    std::size_t index_count() const { return small_triangles.size() + triangles.size(); }
    std::size_t refine_evaluations = 0;
    std::size_t refined_in_double = 0;
    std::size_t fallback_triangulations = 0;   // polygons fanned without the face rule
    double seconds_extract = 0.0;
    double seconds_refine = 0.0;
};

// How grid points are classified and vertices placed.
struct VertexPlacement {
    RootTolerance tolerance;   // how close to the surface vertices must come (world units)
    // Vertices keep at least this distance from the ends of their edge, so that no two
    // vertices coincide and no triangle collapses, even once written as floats.
    double margin = 0.0;
    // Samples this close to 0 are re-evaluated in double, which decides their sign:
    // float rounding would otherwise scatter the signs of a face lying on a grid plane.
    double recheck = 0.0;
};

// Bricks have at most this many grid points along an axis (MeshOptions::brick_cells
// is at most 128).
inline constexpr std::size_t kMaxBrickPoints = 129;

// Reusable per-thread memory, so bricks do not allocate.
struct BrickScratch {
    std::array<std::vector<double>, 3> coordinates;   // the brick's grid planes per axis
    std::vector<float> xs, ys, zs, samples;   // sample_points' batch
    std::vector<float> values;               // the brick's grid points, for mesh_brick
    std::vector<std::uint8_t> inside;        // per grid point: 1 where the sample is < 0
    std::vector<std::int32_t> edge_vertex;   // per local grid edge: vertex index or -1 (all -1 between bricks)
    std::vector<std::uint32_t> edges;        // local edge slot of each vertex, in order
    std::vector<std::uint8_t> polygon_sizes;        // the cells' polygons, in order...
    std::vector<std::uint32_t> polygon_vertices;    // ...their vertices, concatenated...
    std::vector<std::uint8_t> polygon_edges;        // ...and the cube edges they lie on
    std::vector<std::uint32_t> triangles;    // the piece's triangles, being built
    std::vector<SharedVertex> shared;        // the piece's shared vertices, being found
    std::vector<EdgeCrossing> crossings;     // per vertex: its edge, inside end first
    std::vector<EdgeRoot> roots;             // per vertex: where the crossing was found
    RootScratch refine;
    // Where this thread's pieces keep their arrays until the weld: huge pages, so that
    // the pieces of a whole mesh fault in a few at a time.
    HugePageArena pieces;
};

// Grid points of a brick as local indices, [lo, hi) along each axis.
struct PointBox {
    std::array<std::int64_t, 3> lo{0, 0, 0};
    std::array<std::int64_t, 3> hi{0, 0, 0};
};

struct SampleCounts {
    std::size_t evaluated = 0;   // in float batches
    std::size_t rechecked = 0;   // again in double, being within rounding of 0
};

// Evaluates the brick's grid points inside `boxes` into `values`, which holds all the
// brick's (cells + 1)^3 points, x fastest. A float sample within rounding of 0 takes
// the double field's sign.
void sample_points(const Grid& grid, const BrickRange& range, std::span<const PointBox> boxes,
                   MeshField& field, const VertexPlacement& placement, BrickScratch& scratch,
                   float* values, SampleCounts& counts);

// Marching cubes over the brick's cells from scratch.values, which the caller has
// filled with the samples of all the brick's (cells + 1)^3 grid points, x fastest.
BrickPiece mesh_brick(const Grid& grid, const BrickRange& range, MeshField& field,
                      const VertexPlacement& placement, BrickScratch& scratch);

}  // namespace imp
