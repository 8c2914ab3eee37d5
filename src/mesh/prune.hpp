#pragma once
// Which bricks the surface may pass through. An octree over the bricks asks interval
// arithmetic whether the surface can pass through each node and skips the nodes that
// cannot; a node that survives gets a tape simplified for its box, which its bricks
// sample and mesh with. Without pruning every brick survives, with the whole tape.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "field/shape.hpp"
#include "mesh/brick.hpp"
#include "tape/tape.hpp"

namespace imp {

// A brick the octree could not decide: its cells may hold surface.
struct SurfaceBrick {
    std::uint64_t order = 0;            // BrickGrid::order_of its position
    BrickRange range;
    // Equals the whole tape wherever a point lies in the brick's padded_cell_box.
    std::shared_ptr<const Tape> tape;
};

struct PruneOptions {
    bool prune = true;                  // skip boxes whose interval excludes 0
    bool simplify = true;               // with prune: simplify the tape per surviving node
    std::optional<Bounds> cap;          // the field is max(f, box field) (MeshField)
    // Read before each node: once it is true, MeshCancelled is thrown. Null: never.
    const std::atomic<bool>* cancel = nullptr;
    // Called with the cells of each node found to hold no surface, from worker
    // threads, maybe at once.
    std::function<void(double)> decided;
};

struct PrunedBricks {
    std::vector<SurfaceBrick> bricks;   // in order
    std::size_t interval_evaluations = 0;
    std::size_t tapes_simplified = 0;   // distinct tapes made for nodes
    std::size_t tapes_reused = 0;       // nodes that took a tape made for another
    double seconds = 0.0;               // summed over threads
};

// Runs on TBB, in the caller's task arena. The bricks may hold `tape` itself.
PrunedBricks find_surface_bricks(const std::shared_ptr<const Tape>& tape, const BrickGrid& bricks,
                                 const PruneOptions& options);

// The box of grid cells [lo, hi) in space, grown by a sliver so that it surely holds
// the float coordinates its grid points are sampled at: the box a node's tape is
// simplified for.
std::pair<glm::dvec3, glm::dvec3> padded_cell_box(const Grid& grid, const std::array<std::int64_t, 3>& lo,
                                                  const std::array<std::int64_t, 3>& hi);

}  // namespace imp
