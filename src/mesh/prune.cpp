#include "mesh/prune.hpp"

#include <algorithm>
#include <mutex>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "base/stopwatch.hpp"
#include "mesh/mesh_field.hpp"
#include "mesh/mesher.hpp"
#include "tape/evaluators.hpp"
#include "tape/simplification_cache.hpp"

namespace imp {

namespace {

// A box of bricks [lo, hi) along each axis: a node of the octree.
struct Node {
    std::array<std::int64_t, 3> lo, hi;
    bool single() const { return hi[0] - lo[0] == 1 && hi[1] - lo[1] == 1 && hi[2] - lo[2] == 1; }
};

class Pruner {
public:
    Pruner(const BrickGrid& bricks, const PruneOptions& options) : bricks_(bricks), options_(options) {
        // Room for the surviving bricks up front (a few percent of all, for most
        // shapes): growing the array would fault in every copy of it.
        found_.reserve(std::min<std::size_t>(bricks.count(), std::size_t{1} << 16));
    }

    PrunedBricks run(const std::shared_ptr<const Tape>& tape) {
        visit(Node{{0, 0, 0}, bricks_.bricks}, tape);
        std::sort(found_.begin(), found_.end(),
                  [](const SurfaceBrick& a, const SurfaceBrick& b) { return a.order < b.order; });
        PrunedBricks result;
        result.bricks = std::move(found_);
        result.interval_evaluations = interval_evaluations_;
        result.tapes_simplified = simplified_tapes_.made();
        result.tapes_reused = simplified_tapes_.reused();
        for (double s : seconds_) result.seconds += s;
        return result;
    }

private:
    void visit(const Node& node, const std::shared_ptr<const Tape>& tape_of_parent) {
        if (options_.cancel && options_.cancel->load(std::memory_order_relaxed)) throw MeshCancelled();
        const Tape& tape = *tape_of_parent;
        std::shared_ptr<const Tape> simpler;   // this node's tape, when simplification helps
        if (options_.prune) {
            const Stopwatch prune_time;
            const auto [lo, hi] = padded_cell_box(bricks_.grid, first_cell(node), end_cell(node));
            IntervalEvaluator intervals(tape);
            Interval range = intervals.eval(lo, hi);
            if (options_.cap) {
                const Interval box = box_field_range(*options_.cap, lo, hi);
                range = {std::max(range.lo, box.lo), std::max(range.hi, box.hi)};
            }
            ++interval_evaluations_;
            // Strictly away from 0 only: a float sample where the double field is exactly 0
            // may round either way.
            const bool decided = range.lo > 0.0 || range.hi < 0.0;
            if (!decided && options_.simplify) {
                const auto& choices = intervals.choices();
                if (std::any_of(choices.begin(), choices.end(), [](Choice c) { return c != Choice::Both; }))
                    simpler = simplified_tapes_.simplified(tape_of_parent, choices);
            }
            seconds_.local() += prune_time.seconds();
            if (decided) {
                if (options_.decided) options_.decided(cells_of(node));
                return;
            }
        }
        const std::shared_ptr<const Tape>& here = simpler ? simpler : tape_of_parent;
        if (node.single()) {
            SurfaceBrick brick{bricks_.order_of(node.lo), bricks_.range_of(node.lo), here};
            std::lock_guard lock(found_mutex_);
            found_.push_back(std::move(brick));
            return;
        }
        std::array<Node, 8> children;
        int count = 0;
        const int splits[3] = {node.hi[0] - node.lo[0] > 1, node.hi[1] - node.lo[1] > 1,
                               node.hi[2] - node.lo[2] > 1};
        for (int c = 0; c < 8; ++c) {
            Node child = node;
            bool valid = true;
            for (int a = 0; a < 3; ++a) {
                const int side = c >> a & 1;
                if (!splits[a]) {
                    valid = valid && side == 0;
                    continue;
                }
                const std::int64_t mid = node.lo[a] + (node.hi[a] - node.lo[a]) / 2;
                child.lo[a] = side ? mid : node.lo[a];
                child.hi[a] = side ? node.hi[a] : mid;
            }
            if (valid) children[count++] = child;
        }
        tbb::parallel_for(0, count, [&](int c) { visit(children[c], here); });
    }

    std::array<std::int64_t, 3> first_cell(const Node& n) const {
        std::array<std::int64_t, 3> c;
        for (int a = 0; a < 3; ++a) c[a] = n.lo[a] * bricks_.side;
        return c;
    }

    std::array<std::int64_t, 3> end_cell(const Node& n) const {
        std::array<std::int64_t, 3> c;
        for (int a = 0; a < 3; ++a) c[a] = std::min(n.hi[a] * bricks_.side, bricks_.grid.cells[a]);
        return c;
    }

    double cells_of(const Node& n) const {
        const auto lo = first_cell(n), hi = end_cell(n);
        double cells = 1.0;
        for (int a = 0; a < 3; ++a) cells *= double(hi[a] - lo[a]);
        return cells;
    }

    const BrickGrid& bricks_;
    const PruneOptions& options_;
    tbb::enumerable_thread_specific<double> seconds_{0.0};
    std::atomic<std::size_t> interval_evaluations_{0};
    SimplificationCache simplified_tapes_;
    std::mutex found_mutex_;
    std::vector<SurfaceBrick> found_;
};

}  // namespace

PrunedBricks find_surface_bricks(const std::shared_ptr<const Tape>& tape, const BrickGrid& bricks,
                                 const PruneOptions& options) {
    return Pruner(bricks, options).run(tape);
}

std::pair<glm::dvec3, glm::dvec3> padded_cell_box(const Grid& grid, const std::array<std::int64_t, 3>& lo,
                                                  const std::array<std::int64_t, 3>& hi) {
    const glm::dvec3 pad(1e-3 * grid.cell);
    return {grid.point(lo[0], lo[1], lo[2]) - pad, grid.point(hi[0], hi[1], hi[2]) + pad};
}

}  // namespace imp
