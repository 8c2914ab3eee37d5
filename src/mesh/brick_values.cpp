#include "mesh/brick_values.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <utility>

#include <tbb/parallel_for.h>

namespace imp {

namespace {

// Where a float sample is within rounding of 0, the double field decides the sign. The
// double value depends only on the point, so it does not matter which brick asks.
float recheck_near_zero(MeshField& field, glm::dvec3 p) {
    const Gradient at = field.gradient(p);
    // Within what the rounding of the point's own coordinates moves the field, the
    // value is 0: a face on a grid plane whose coordinate is not exact in binary
    // (a cell of 1/24) is then outside, as it is where the coordinate is exact.
    const glm::dvec3 a = glm::abs(p);
    if (std::fabs(at.value) <= 8.0 * DBL_EPSILON * std::max({a.x, a.y, a.z}) * glm::length(at.grad)) return 0.0f;
    const double d = at.value;
    const float f = static_cast<float>(d);
    // Keep the double's sign even where the float rounds to (-)0.
    return d < 0.0 ? std::min(f, -std::numeric_limits<float>::denorm_min())
         : d >= 0.0 ? std::max(f, 0.0f)
                    : f;
}

std::size_t point_count(const BrickRange& range) {
    return static_cast<std::size_t>((range.cells[0] + 1) * (range.cells[1] + 1) * (range.cells[2] + 1));
}

}  // namespace

void sample_points(const Grid& grid, const BrickRange& range, std::span<const PointBox> boxes,
                   MeshField& field, double recheck, SampleScratch& scratch, float* values,
                   SampleCounts& counts) {
    // All boxes in one batch: the evaluator works in full batches of lanes, so small
    // boxes alone would each cost a whole one.
    std::size_t n = 0;
    for (const PointBox& box : boxes)
        n += static_cast<std::size_t>(std::max<std::int64_t>(0, box.hi[0] - box.lo[0]) *
                                      std::max<std::int64_t>(0, box.hi[1] - box.lo[1]) *
                                      std::max<std::int64_t>(0, box.hi[2] - box.lo[2]));
    if (n == 0) return;
    scratch.xs.resize(n);
    scratch.ys.resize(n);
    scratch.zs.resize(n);
    scratch.samples.resize(n);
    auto coordinate = [&](int a, std::int64_t local) { return grid.coordinate(a, range.first[a] + local); };
    std::size_t at = 0;
    for (const PointBox& box : boxes) {
        const std::int64_t width = box.hi[0] - box.lo[0];
        if (width <= 0) continue;
        float cx[kMaxBrickPoints];
        for (std::int64_t i = 0; i < width; ++i) cx[i] = static_cast<float>(coordinate(0, box.lo[0] + i));
        for (std::int64_t k = box.lo[2]; k < box.hi[2]; ++k) {
            const float z = static_cast<float>(coordinate(2, k));
            for (std::int64_t j = box.lo[1]; j < box.hi[1]; ++j, at += width) {
                const float y = static_cast<float>(coordinate(1, j));
                std::copy(cx, cx + width, &scratch.xs[at]);
                std::fill_n(&scratch.ys[at], width, y);
                std::fill_n(&scratch.zs[at], width, z);
            }
        }
    }
    field.values(scratch.xs.data(), scratch.ys.data(), scratch.zs.data(), scratch.samples.data(), n);
    counts.evaluated += n;

    const float limit = static_cast<float>(recheck);
    const std::int64_t nx = range.cells[0] + 1, ny = range.cells[1] + 1;
    at = 0;
    for (const PointBox& box : boxes) {
        const std::int64_t width = box.hi[0] - box.lo[0];
        if (width <= 0) continue;
        for (std::int64_t k = box.lo[2]; k < box.hi[2]; ++k)
            for (std::int64_t j = box.lo[1]; j < box.hi[1]; ++j, at += width) {
                float* row = values + (box.lo[0] + nx * (j + ny * k));
                const float* sampled = &scratch.samples[at];
                std::copy(sampled, sampled + width, row);
                // Most rows have no sample near 0: a loop that vectorises looks first.
                int candidates = 0;
                for (std::int64_t i = 0; i < width; ++i) candidates += std::fabs(row[i]) <= limit ? 1 : 0;
                if (candidates == 0) continue;
                for (std::int64_t i = 0; i < width; ++i) {
                    if (!(std::fabs(row[i]) <= limit)) continue;
                    row[i] = recheck_near_zero(field, {coordinate(0, box.lo[0] + i), coordinate(1, j),
                                                       coordinate(2, k)});
                    ++counts.rechecked;
                }
            }
    }
}

BrickValues::BrickValues(const BrickGrid& grid, std::span<const SurfaceBrick> bricks, double recheck)
    : grid_(grid.grid), side_(grid.side), recheck_(recheck), slots_(bricks.size()) {
    tbb::parallel_for(std::size_t{0}, bricks.size(), [&](std::size_t at) {
        Slot& slot = slots_[at];
        slot.range = bricks[at].range;
        std::array<std::int64_t, 3> b;
        for (int a = 0; a < 3; ++a) b[a] = slot.range.first[a] / side_;
        slot.neighbours[0] = &slot;
        for (int d = 1; d < 8; ++d) {
            std::array<std::int64_t, 3> n;
            bool inside = true;
            for (int a = 0; a < 3; ++a) {
                n[a] = b[a] + (d >> a & 1);
                inside = inside && n[a] < grid.bricks[a];
            }
            if (!inside) continue;
            const std::uint64_t order = grid.order_of(n);
            auto it = std::lower_bound(bricks.begin(), bricks.end(), order,
                                       [](const SurfaceBrick& s, std::uint64_t o) { return s.order < o; });
            if (it != bricks.end() && it->order == order) slot.neighbours[d] = &slots_[it - bricks.begin()];
        }
    });
}

int BrickValues::owner_of(const Slot& slot, int r) {
    for (int d = r; d > 0; --d)
        if ((d & ~r) == 0 && slot.neighbours[d]) return d;
    return 0;
}

PointBox BrickValues::region_box(const Slot& slot, int r) {
    PointBox box;
    for (int a = 0; a < 3; ++a) {
        const bool far = (r >> a & 1) != 0;
        box.lo[a] = far ? slot.range.cells[a] : 0;
        box.hi[a] = far ? slot.range.cells[a] + 1 : slot.range.cells[a];
    }
    return box;
}

SampleCounts BrickValues::sample(std::size_t at, MeshField& field) {
    Slot& slot = slots_[at];
    slot.values = take_block();
    std::array<PointBox, 8> owned;
    std::size_t count = 0;
    for (int r = 0; r < 8; ++r)
        if (owner_of(slot, r) == 0) owned[count++] = region_box(slot, r);
    SampleCounts counts;
    sample_points(grid_, slot.range, std::span<const PointBox>(owned.data(), count), field, recheck_,
                  scratch_.local().sampling, slot.values, counts);
    return counts;
}

std::span<const float> BrickValues::gather(std::size_t at) {
    const Slot& slot = slots_[at];
    std::vector<float>& values = scratch_.local().gathered;
    values.resize(point_count(slot.range));
    const std::int64_t nx = slot.range.cells[0] + 1, ny = slot.range.cells[1] + 1;
    for (int r = 0; r < 8; ++r) {
        const int d = owner_of(slot, r);
        const Slot& owner = *slot.neighbours[d];
        const std::int64_t ox = owner.range.cells[0] + 1, oy = owner.range.cells[1] + 1;
        const std::int64_t shift[3] = {(d & 1) * side_, (d >> 1 & 1) * side_, (d >> 2 & 1) * side_};
        const PointBox box = region_box(slot, r);
        const std::int64_t width = box.hi[0] - box.lo[0];
        if (width <= 0) continue;
        for (std::int64_t k = box.lo[2]; k < box.hi[2]; ++k)
            for (std::int64_t j = box.lo[1]; j < box.hi[1]; ++j) {
                const float* from = owner.values +
                    ((box.lo[0] - shift[0]) + ox * ((j - shift[1]) + oy * (k - shift[2])));
                std::copy(from, from + width, values.data() + (box.lo[0] + nx * (j + ny * k)));
            }
    }
    return values;
}

void BrickValues::release(std::size_t begin, std::size_t end) {
    std::lock_guard lock(blocks_mutex_);
    for (std::size_t at = begin; at < end; ++at) free_blocks_.push_back(std::exchange(slots_[at].values, nullptr));
}

void BrickValues::free_memory() {
    free_blocks_.clear();
    block_memory_.release();
}

// Blocks are reused from layer to layer: fresh memory would cost more to map than to sample.
float* BrickValues::take_block() {
    std::lock_guard lock(blocks_mutex_);
    if (!free_blocks_.empty()) {
        float* block = free_blocks_.back();
        free_blocks_.pop_back();
        return block;
    }
    const std::size_t side = static_cast<std::size_t>(side_ + 1);
    return static_cast<float*>(block_memory_.allocate(side * side * side * sizeof(float), alignof(float)));
}

}  // namespace imp
