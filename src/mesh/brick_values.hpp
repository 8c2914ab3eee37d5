#pragma once
// The grid values of the bricks being meshed. Grid points shared by bricks are
// evaluated once, by their owner, into the owner's block of values; a brick about to
// be meshed gathers all its points from their owners. Blocks come from a pool and go
// back to it as layers are done with (schedule.hpp), so that only a few layers hold
// values at a time.
//
// A brick's points fall in eight regions by which of its far faces (+x, +y, +z) they
// lie on (mask bits x | y << 1 | z << 2); the points of region r also belong to the
// neighbours at offsets d within r, and the one with the largest d owns them (the
// brick itself, d = 0, where no neighbour is meshed). So a brick owns all its low
// points, and reads only from itself and its neighbours above: a layer of z can be
// gathered once it and the layer above are sampled. (Where two meshed bricks share an
// edge and the brick between them is not meshed, both sample the points along it.)

#include <array>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <span>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "mesh/brick.hpp"
#include "base/huge_pages.hpp"
#include "mesh/mesh_field.hpp"
#include "mesh/prune.hpp"

namespace imp {

// Grid points of a brick as local indices, [lo, hi) along each axis.
struct PointBox {
    std::array<std::int64_t, 3> lo{0, 0, 0};
    std::array<std::int64_t, 3> hi{0, 0, 0};
};

struct SampleCounts {
    std::size_t evaluated = 0;   // in float batches
    std::size_t rechecked = 0;   // again in double, being within rounding of 0
};

// Per-thread memory for sample_points, so bricks do not allocate.
struct SampleScratch {
    std::vector<float> xs, ys, zs, samples;
};

// Evaluates the brick's grid points inside `boxes` into `values`, which holds all the
// brick's (cells + 1)^3 points, x fastest. A float sample within `recheck` of 0 takes
// the double field's sign: float rounding would otherwise scatter the signs of a face
// lying on a grid plane.
void sample_points(const Grid& grid, const BrickRange& range, std::span<const PointBox> boxes,
                   MeshField& field, double recheck, SampleScratch& scratch, float* values,
                   SampleCounts& counts);

class BrickValues {
public:
    // `bricks` in order, as find_surface_bricks yields them; they must outlive this.
    // Runs on TBB, in the caller's task arena.
    BrickValues(const BrickGrid& grid, std::span<const SurfaceBrick> bricks, double recheck);
    BrickValues(const BrickValues&) = delete;
    BrickValues& operator=(const BrickValues&) = delete;

    // Samples the points brick `at` owns, with `field`, into a block from the pool.
    SampleCounts sample(std::size_t at, MeshField& field);
    // All the brick's (cells + 1)^3 points, x fastest, copied from their owners, which
    // must have been sampled and not released: in this thread's buffer, until its
    // next call.
    std::span<const float> gather(std::size_t at);
    // Bricks [begin, end) will not be gathered from again: their blocks go back to the pool.
    void release(std::size_t begin, std::size_t end);
    // Every block's memory goes back to the kernel; nothing may be sampled or gathered after.
    void free_memory();

private:
    struct Slot {
        BrickRange range;
        // The brick and its neighbours at +x, +y, +z and the diagonals between, by offset
        // bits; null where not meshed or outside the grid.
        std::array<const Slot*, 8> neighbours{};
        float* values = nullptr;   // its (cells + 1)^3 grid points; only owned ones set
    };
    struct Scratch {
        SampleScratch sampling;
        std::vector<float> gathered;
    };

    static int owner_of(const Slot& slot, int r);
    static PointBox region_box(const Slot& slot, int r);
    float* take_block();

    const Grid& grid_;
    std::int64_t side_;
    double recheck_;
    std::vector<Slot> slots_;
    tbb::enumerable_thread_specific<Scratch> scratch_;
    std::mutex blocks_mutex_;
    // Blocks of values, in huge pages: fresh memory would cost more to map than to sample.
    HugePageArena block_memory_;
    std::vector<float*> free_blocks_;
};

}  // namespace imp
