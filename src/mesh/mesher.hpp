#pragma once
// Meshing a box, in bricks, on all cores: dual contouring (the default) or marching
// cubes.
//
//   MeshResult r = mesh_tape(tape, MeshOptions{.box = b, .resolution = 128});
//
// The box is split into bricks of brick_cells^3 cells. An octree over the bricks asks
// interval arithmetic whether the surface can pass through each node and skips the
// nodes that cannot; nodes that survive get a tape simplified for their box. Each
// surviving brick samples its grid points once, in float batches, finds its cells'
// polygons with the case table of case_table.hpp, and refines the crossings on the
// cell edges onto the surface together, in float batches (double Newton for the few
// that float cannot settle).
//
// Marching cubes triangulates the polygons. Its vertices are named by their grid edge,
// so bricks weld into one indexed mesh; vertices crowded within a thousandth of a cell
// of one grid point are then merged into one (snap.hpp), so that no sliver triangles
// join them, or spread apart where merging would break the manifold.
//
// Dual contouring (dual_contouring.hpp) gives each polygon a vertex inside its cell,
// where the planes of its crossings' exact normals meet, so that sharp edges and
// corners are kept; its quads sit around the crossed grid edges, those between bricks
// made after the weld (dual_seams.hpp).
//
// The bricks are merged in index order, so the mesh is the same for every thread
// count, and with or without pruning. The parts, each in its file: prune.hpp finds
// the bricks that may hold surface, brick_values.hpp samples and shares their grid
// points, schedule.hpp orders the work layer by layer, extract.hpp (marching_cubes.hpp,
// dual_contouring.hpp) makes each brick's piece, and weld.hpp, snap.hpp and
// dual_seams.hpp join the pieces; mesher.cpp composes them.
//
// For a shape that closes inside the box (or with cap) the mesh is a closed,
// consistently oriented 2-manifold: every edge in two triangles, used in opposite
// directions, counter-clockwise seen from outside. No two vertices lie closer than
// 1e-4 of a cell, and no triangle has an area below 1e-8 of a cell's face.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

#include "field/shape.hpp"
#include "mesh/mesh.hpp"
#include "tape/tape.hpp"

namespace imp {

// What a mesh takes per triangle, all told, at its peak: its share of the vertices
// (about half a vertex each), of the pieces the bricks make and of the weld, colours
// and export that follow.
inline constexpr double kMeshBytesPerTriangle = 105.0;

// How a brick's surface becomes triangles.
enum class MeshMethod {
    dual,    // a vertex per cell polygon, on sharp edges and corners (dual_contouring.hpp)
    cubes,   // marching cubes: vertices on the cell edges (marching_cubes.hpp)
};

struct MeshOptions {
    Bounds box;                   // must be finite and non-empty
    MeshMethod method = MeshMethod::dual;
    double cell_size = 0.0;       // edge of a grid cell; if 0, resolution decides
    int resolution = 0;           // cells along the box's longest side
    int threads = 0;              // 0: all cores
    // Stop with std::length_error once the triangles found would take more memory
    // than this (kMeshBytesPerTriangle each); 0: no limit.
    std::size_t max_memory = 0;
    bool cap = false;             // close shapes cut by the box on its faces
    bool prune = true;            // skip boxes whose interval excludes 0
    bool simplify = true;         // with prune: simplify the tape per surviving node
    // The dual mesher's cells merge into blocks of up to 16 where every crossing's plane
    // in the block passes within this distance (world units) of one vertex
    // (dual_merge.hpp); 0: uniform cells.
    double merge_tolerance = 0.0;
    int brick_cells = 16;         // cells along a brick's side
    // Number the welded vertices serially in merge order instead of on all cores by
    // owner: the same mesh, more slowly; tests compare the two.
    bool weld_serially = false;
    // Fill MeshResult::vertex_tapes, for evaluating the field at the vertices (their
    // curvature); a caller that will not can skip the pass that makes them.
    bool vertex_tapes = true;
    // Called with the fraction of the grid decided so far (0..1, increasing), from the
    // worker threads, one call at a time.
    std::function<void(double)> progress;
    // Read before each box of the octree and each brick: once it is true, mesh_tape
    // stops and throws MeshCancelled (Ctrl-C in the REPL sets it). Null: never.
    const std::atomic<bool>* cancel = nullptr;
};

// What mesh_tape throws when MeshOptions::cancel turned true.
struct MeshCancelled : std::runtime_error {
    MeshCancelled() : std::runtime_error("meshing was cancelled") {}
};

struct MeshStats {
    std::array<std::int64_t, 3> cells{0, 0, 0};   // grid cells along x, y, z
    double cell_size = 0.0;
    std::size_t bricks = 0;              // bricks in the grid
    std::size_t bricks_sampled = 0;      // bricks whose grid points were evaluated
    std::size_t interval_evaluations = 0;
    std::size_t tapes_simplified = 0;    // distinct tapes made for boxes
    std::size_t tapes_reused = 0;        // boxes that took a tape made for another box
    std::size_t grid_points_evaluated = 0;   // in float batches
    std::size_t grid_points_rechecked = 0;   // again in double, being within rounding of 0
    std::size_t refine_evaluations = 0;      // field evaluations placing vertices
    std::size_t refined_in_double = 0;       // vertices the float steps left to double Newton
    std::size_t vertices = 0;
    std::size_t triangles = 0;
    std::size_t normal_fallbacks = 0;    // vertices whose gradient vanished
    std::size_t fallback_triangulations = 0;   // polygons with no face-safe triangulation (expected 0)
    std::size_t crowds_merged = 0;       // grid points whose crowded vertices were merged into one
    std::size_t crowds_spread = 0;       // crowds spread apart instead, as merging would break the manifold
    std::size_t seam_triangles = 0;      // dual: triangles joining cells of different bricks
    std::size_t vertices_fitted = 0;     // dual: vertices checked for crossing triangles (FittedVertex)
    std::size_t cells_merged = 0;        // dual: cells whose vertex became a merged block's (dual_merge.hpp)
    std::size_t merged_vertices = 0;     // dual: vertices that stand for merged blocks
    std::size_t vertices_untangled = 0;  // dual: fitted vertices moved back to their mean, their triangles crossing others
    std::size_t crossings_left = 0;      // dual: triangle pairs still crossing with no fitted vertex (expected 0)
    // Seconds, summed over threads (the phases overlap across bricks).
    double seconds_prune = 0.0;      // interval evaluation and tape simplification
    double seconds_evaluate = 0.0;   // sampling grid points
    double seconds_extract = 0.0;    // case lookup and triangle assembly
    double seconds_refine = 0.0;     // root finding and normals
    double seconds_weld = 0.0;       // merging bricks into one mesh
    double seconds_snap = 0.0;       // merging vertices crowded at grid points
    double seconds_untangle = 0.0;   // dual: finding triangles that cross and moving their vertices (wall clock)
    bool welded_serially = false;    // some piece lacked a shared vertex it owns (or asked for)
    double seconds_total = 0.0;      // wall clock
};

// A run of the mesh's vertices, from `first` up to the next run's first (the last run
// up to the end), with a tape that equals the mesher's wherever a point lies in [lo, hi]:
// the one simplified for the box where those vertices were found. Evaluating the field
// at the vertices (their curvature, say) then costs what the shape costs locally. The
// tape may be the mesher's own, which the caller owns and must keep.
struct VertexTapeRun {
    std::uint32_t first = 0;
    std::shared_ptr<const Tape> tape;
    glm::dvec3 lo{0.0}, hi{0.0};
};

struct MeshResult {
    Mesh mesh;
    MeshStats stats;
    std::vector<VertexTapeRun> vertex_tapes;   // in vertex order, from 0; empty when not asked for
};

// Throws std::invalid_argument for an unusable box, cell size, resolution, brick size,
// or a grid too large to index.
MeshResult mesh_tape(const Tape& tape, const MeshOptions& options);

}  // namespace imp
