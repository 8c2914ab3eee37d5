#include "mesh/mesher.hpp"

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cstdio>
#include <cmath>
#include <deque>
#include <memory>
#include <memory_resource>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "base/stopwatch.hpp"
#include "mesh/brick.hpp"
#include "mesh/huge_pages.hpp"
#include "mesh/snap.hpp"
#include "mesh/weld.hpp"
#include "tape/evaluators.hpp"
#include "tape/simplification_cache.hpp"

namespace imp {

namespace {

std::string gigabytes(double bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g GB", bytes / 1e9);
    return text;
}

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("mesh: " + what); }

// The grid over the box: cubic cells from the box's low corner, the last along each
// axis stretched or shrunk to end on the box's high corner. Capping grows the box by
// half a cell all round, so that the outermost grid points lie strictly outside the
// box and the cap's faces fall inside cells.
Grid make_grid(const MeshOptions& o) {
    const Bounds& box = o.box;
    if (!box.is_bounded()) fail("the box must be finite (open along " + box.open_axes() + ")");
    const glm::dvec3 extent = box.hi - box.lo;
    if (!(extent.x > 0.0 && extent.y > 0.0 && extent.z > 0.0))
        fail("the box must have positive size along every axis");
    double cell = 0.0;
    if (o.cell_size > 0.0 && std::isfinite(o.cell_size)) {
        cell = o.cell_size;
    } else if (o.cell_size != 0.0) {
        fail("the cell size must be a positive number");
    } else if (o.resolution > 0) {
        cell = std::max({extent.x, extent.y, extent.z}) / o.resolution;
    } else {
        fail("give a positive cell size or resolution");
    }
    Grid grid;
    grid.cell = cell;
    const double grow = o.cap ? 0.5 * cell : 0.0;
    grid.origin = box.lo - glm::dvec3(grow);
    grid.end = box.hi + glm::dvec3(grow);
    for (int a = 0; a < 3; ++a) {
        const double span = grid.end[a] - grid.origin[a];
        // A hair of tolerance, so that a span of exactly n cells gets n, not n + 1; and
        // a last cell thinner than half a cell joins the one before it.
        double n = std::ceil(span / cell - 1e-9);
        if (n > 1.0 && span - (n - 1.0) * cell < 0.5 * cell) n -= 1.0;
        if (!(n <= double(kMaxGridCells) - 1.0))
            fail("the grid would have " + std::to_string(n) + " cells along an axis (at most " +
                 std::to_string(kMaxGridCells - 1) + ")");
        grid.cells[a] = std::max<std::int64_t>(1, static_cast<std::int64_t>(n));
    }
    return grid;
}

// Vertices closer than kSnapReach cells to one grid point are merged, or, where that
// would break the manifold, spread to kSpreadTo cells from it. No two vertices are then
// closer than 1e-4 of a cell, and no triangle is smaller than 1e-8 of a cell's face (a
// triangle across the three edges at a grid point, its corners a, b and c cells from
// it, has area sqrt(a^2 b^2 + b^2 c^2 + c^2 a^2) / 2).
constexpr double kSnapReach = 1e-3;
constexpr double kSpreadTo = 2e-4;

// How far vertices keep from grid points: far enough that distinct vertices stay
// distinct once written as floats, and never more than 1e-5 of a cell.
double vertex_margin(const Grid& grid) {
    const glm::dvec3 far = glm::max(glm::abs(grid.origin), glm::abs(grid.point(
        grid.cells[0], grid.cells[1], grid.cells[2])));
    const double largest = std::max({far.x, far.y, far.z});
    const double relative = 8.0 * FLT_EPSILON * largest / grid.cell;
    return grid.cell * std::clamp(relative, 1e-7, 1e-5);
}

// A box of bricks [lo, hi) along each axis: a node of the octree.
struct Node {
    std::array<std::int64_t, 3> lo, hi;
    bool single() const { return hi[0] - lo[0] == 1 && hi[1] - lo[1] == 1 && hi[2] - lo[2] == 1; }
};

class Mesher {
public:
    Mesher(const Tape& tape, const MeshOptions& options)
        : tape_(tape), options_(options), grid_(make_grid(options)) {
        if (options.brick_cells < 1 || options.brick_cells > 128)
            fail("the brick size must be between 1 and 128 cells");
        if (options.threads < 0) fail("the thread count must not be negative");
        if (tape.empty()) fail("the shape has no field to mesh");
        brick_ = options.brick_cells;
        for (int a = 0; a < 3; ++a) bricks_[a] = (grid_.cells[a] + brick_ - 1) / brick_;
        // The mesh needs vertices within 1e-4 cells of the surface; float steps aim ten
        // times closer, the double fallback a hundred.
        placement_.tolerance.batch = 1e-5 * grid_.cell;
        placement_.tolerance.exact = 1e-6 * grid_.cell;
        placement_.margin = vertex_margin(grid_);
        placement_.recheck = 1e-4 * grid_.cell;
        if (options.cap) cap_ = options.box;
        total_cells_ = double(grid_.cells[0]) * double(grid_.cells[1]) * double(grid_.cells[2]);
    }

    MeshResult run() {
        const Stopwatch total;
        // More threads than cores would only queue; TBB caps them anyway.
        const int cores = tbb::info::default_concurrency();
        const int threads = options_.threads > 0 ? std::min(options_.threads, cores) : cores;
        tbb::task_arena arena(threads);
        // The root tape is the caller's; nodes' simplified tapes live as long as a brick uses them.
        const std::shared_ptr<const Tape> root(std::shared_ptr<const Tape>(), &tape_);
        // Room for the sampled bricks up front (a few percent of all, for most
        // shapes): growing the array would fault in every copy of it.
        const std::size_t all_bricks = static_cast<std::size_t>(bricks_[0] * bricks_[1] * bricks_[2]);
        sampled_.reserve(std::min<std::size_t>(all_bricks, std::size_t{1} << 16));
        arena.execute([&] {
            visit(Node{{0, 0, 0}, bricks_}, root);
            link_neighbours();
            mesh_layers();
        });
        // The blocks of values are done with: their memory goes back now, so that the
        // weld's arrays fault in pages just freed rather than fresh ones.
        free_blocks_.clear();
        block_memory_.release();

        // Sorted by reference: the pieces' arrays stay where their threads put them.
        std::vector<const BrickPiece*> in_order;
        in_order.reserve(pieces_.size());
        for (const BrickPiece& p : pieces_) in_order.push_back(&p);
        std::sort(in_order.begin(), in_order.end(),
                  [](const BrickPiece* a, const BrickPiece* b) { return a->order < b->order; });
        MeshResult result;
        MeshStats& s = result.stats;
        const Stopwatch weld_time;
        const WeldNumbering numbering = options_.weld_serially ? WeldNumbering::serial : WeldNumbering::by_owners;
        WeldResult welded = arena.execute([&] { return weld_pieces(in_order, numbering); });
        s.seconds_weld = weld_time.seconds();
        s.welded_serially = welded.numbered_serially;
        result.mesh = std::move(welded.mesh);
        const Stopwatch snap_time;
        const SnapReport snapped =
            arena.execute([&] { return snap_to_grid_points(result.mesh, grid_, kSnapReach * grid_.cell,
                                                                  kSpreadTo * grid_.cell); });
        s.seconds_snap = snap_time.seconds();
        s.crowds_merged = snapped.crowds_merged;
        s.crowds_spread = snapped.crowds_spread;
        if (options_.vertex_tapes)
            result.vertex_tapes = vertex_tape_runs(in_order, welded.first_new, result.mesh.positions.size());

        s.cells = grid_.cells;
        s.cell_size = grid_.cell;
        s.bricks = static_cast<std::size_t>(bricks_[0] * bricks_[1] * bricks_[2]);
        s.bricks_sampled = sampled_.size();
        s.interval_evaluations = interval_evaluations_;
        s.tapes_simplified = simplified_tapes_.made();
        s.tapes_reused = simplified_tapes_.reused();
        s.normal_fallbacks = welded.normal_fallbacks;
        s.vertices = result.mesh.positions.size();
        s.triangles = result.mesh.triangle_count();
        for (const auto& t : times_) {
            s.seconds_prune += t.prune;
            s.grid_points_evaluated += t.points;
            s.grid_points_rechecked += t.rechecked;
            s.seconds_evaluate += t.evaluate;
        }
        for (const auto& p : pieces_) {
            s.seconds_extract += p.seconds_extract;
            s.seconds_refine += p.seconds_refine;
            s.refine_evaluations += p.refine_evaluations;
            s.refined_in_double += p.refined_in_double;
            s.fallback_triangulations += p.fallback_triangulations;
        }
        s.seconds_total = total.seconds();
        if (options_.progress) options_.progress(1.0);
        return result;
    }

private:
    struct ThreadTimes {
        double prune = 0.0;
        double evaluate = 0.0;
        std::size_t points = 0;
        std::size_t rechecked = 0;
    };

    // The node's cells as a box in space, grown by a sliver so that it surely holds
    // the float coordinates the grid points are sampled at.
    std::pair<glm::dvec3, glm::dvec3> node_box(const Node& n) const {
        std::array<std::int64_t, 3> c0, c1;
        for (int a = 0; a < 3; ++a) {
            c0[a] = n.lo[a] * brick_;
            c1[a] = std::min(n.hi[a] * brick_, grid_.cells[a]);
        }
        const glm::dvec3 pad(1e-3 * grid_.cell);
        return {grid_.point(c0[0], c0[1], c0[2]) - pad, grid_.point(c1[0], c1[1], c1[2]) + pad};
    }

    // The pieces' runs of vertex ids (merge order) with their bricks' tapes, runs in a
    // row with the same tape merged (their boxes lie in the node the tape was made for,
    // and so does the box around them).
    std::vector<VertexTapeRun> vertex_tape_runs(std::span<const BrickPiece* const> pieces,
                                                std::span<const std::uint32_t> first_new,
                                                std::size_t vertex_count) const {
        // link_neighbours left the sampled bricks in order, as the pieces are.
        const std::vector<SampledBrick>& bricks = sampled_;
        std::vector<VertexTapeRun> runs;
        std::size_t brick = 0;
        for (std::size_t p = 0; p < pieces.size(); ++p) {
            // Snapping took some vertices off the end.
            const std::size_t end = std::min<std::size_t>(p + 1 < pieces.size() ? first_new[p + 1] : vertex_count,
                                                          vertex_count);
            if (end <= first_new[p]) continue;   // every vertex of the piece is an earlier one's
            while (brick + 1 < bricks.size() && bricks[brick].order < pieces[p]->order) ++brick;
            if (bricks.empty() || bricks[brick].order != pieces[p]->order) {
                // Every piece comes from a sampled brick; were one not to, its vertices
                // would take the whole tape, which holds everywhere.
                const std::shared_ptr<const Tape> whole(std::shared_ptr<const Tape>(), &tape_);
                runs.push_back({first_new[p], whole, glm::dvec3(-INFINITY), glm::dvec3(INFINITY)});
                continue;
            }
            const SampledBrick& b = bricks[brick];
            // Padded as node_box pads: the box the brick's tape was proved for holds it.
            const glm::dvec3 pad(1e-3 * grid_.cell);
            const glm::dvec3 lo = grid_.point(b.range.first[0], b.range.first[1], b.range.first[2]) - pad;
            const glm::dvec3 hi = grid_.point(b.range.first[0] + b.range.cells[0], b.range.first[1] + b.range.cells[1],
                                              b.range.first[2] + b.range.cells[2]) + pad;
            if (!runs.empty() && runs.back().tape == b.tape) {
                runs.back().lo = glm::min(runs.back().lo, lo);
                runs.back().hi = glm::max(runs.back().hi, hi);
            } else {
                runs.push_back({first_new[p], b.tape, lo, hi});
            }
        }
        return runs;
    }

    // A brick the octree could not decide: its cells are meshed.
    struct SampledBrick {
        std::uint64_t order = 0;       // index in the grid of bricks, x fastest
        BrickRange range;
        std::shared_ptr<const Tape> tape;
        // The brick and its neighbours at +x, +y, +z and the diagonals between, by offset
        // bits (x | y << 1 | z << 2); null where not sampled or outside the grid.
        std::array<const SampledBrick*, 8> neighbours{};
        float* values = nullptr;   // its (cells + 1)^3 grid points; only owned ones set
    };

    void stop_if_cancelled() const {
        if (options_.cancel && options_.cancel->load(std::memory_order_relaxed)) throw MeshCancelled();
    }

    void visit(const Node& node, const std::shared_ptr<const Tape>& tape_of_parent) {
        stop_if_cancelled();
        const Tape& tape = *tape_of_parent;
        std::shared_ptr<const Tape> simpler;   // this node's tape, when simplification helps
        if (options_.prune) {
            const Stopwatch prune_time;
            const auto [lo, hi] = node_box(node);
            IntervalEvaluator intervals(tape);
            Interval range = intervals.eval(lo, hi);
            if (cap_) {
                const Interval box = box_field_range(*cap_, lo, hi);
                range = {std::max(range.lo, box.lo), std::max(range.hi, box.hi)};
            }
            ++interval_evaluations_;
            // Strictly away from 0 only: a float sample where the double field is exactly 0
            // may round either way.
            const bool decided = range.lo > 0.0 || range.hi < 0.0;
            if (!decided && options_.simplify) {
                const auto& choices = intervals.choices();
                if (std::any_of(choices.begin(), choices.end(),
                                [](Choice c) { return c != Choice::Both; }))
                    simpler = simplified_tapes_.simplified(tape_of_parent, choices);
            }
            times_.local().prune += prune_time.seconds();
            if (decided) {
                report_progress(node_cells(node));
                return;
            }
        }
        const std::shared_ptr<const Tape>& here = simpler ? simpler : tape_of_parent;
        if (node.single()) {
            SampledBrick brick;
            brick.order = order_of(node.lo);
            for (int a = 0; a < 3; ++a) {
                brick.range.first[a] = node.lo[a] * brick_;
                brick.range.cells[a] = std::min(brick_, grid_.cells[a] - brick.range.first[a]);
            }
            brick.tape = here;
            std::lock_guard lock(pieces_mutex_);
            sampled_.push_back(std::move(brick));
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

    std::uint64_t order_of(const std::array<std::int64_t, 3>& b) const {
        return static_cast<std::uint64_t>(b[0] + bricks_[0] * (b[1] + bricks_[1] * b[2]));
    }

    void link_neighbours() {
        std::sort(sampled_.begin(), sampled_.end(),
                  [](const SampledBrick& a, const SampledBrick& b) { return a.order < b.order; });
        tbb::parallel_for(std::size_t{0}, sampled_.size(), [&](std::size_t at) {
            SampledBrick& brick = sampled_[at];
            std::array<std::int64_t, 3> b;
            for (int a = 0; a < 3; ++a) b[a] = brick.range.first[a] / brick_;
            brick.neighbours[0] = &brick;
            for (int d = 1; d < 8; ++d) {
                std::array<std::int64_t, 3> n;
                bool inside = true;
                for (int a = 0; a < 3; ++a) {
                    n[a] = b[a] + (d >> a & 1);
                    inside = inside && n[a] < bricks_[a];
                }
                if (!inside) continue;
                const std::uint64_t order = order_of(n);
                auto it = std::lower_bound(sampled_.begin(), sampled_.end(), order,
                                           [](const SampledBrick& s, std::uint64_t o) { return s.order < o; });
                if (it != sampled_.end() && it->order == order) brick.neighbours[d] = &*it;
            }
        });
    }

    // Grid points shared by bricks are evaluated once, by their owner. A brick's points
    // fall in eight regions by which of its far faces (+x, +y, +z) they lie on (mask
    // bits x | y << 1 | z << 2); the points of region r also belong to the neighbours
    // at offsets d within r, and the sampled one with the largest d owns them (the
    // brick itself, d = 0, where none is). So a brick owns all its low points, and
    // reads only from itself and its neighbours above: a layer of z can be meshed once
    // it and the layer above are evaluated (mesh_layers).
    static int owner_of_region(const SampledBrick& brick, int r) {
        for (int d = r; d > 0; --d)
            if ((d & ~r) == 0 && brick.neighbours[d]) return d;
        return 0;
    }

    static PointBox region_box(const SampledBrick& brick, int r) {
        PointBox box;
        for (int a = 0; a < 3; ++a) {
            const bool far = (r >> a & 1) != 0;
            box.lo[a] = far ? brick.range.cells[a] : 0;
            box.hi[a] = far ? brick.range.cells[a] + 1 : brick.range.cells[a];
        }
        return box;
    }

    static std::size_t point_count(const BrickRange& range) {
        return static_cast<std::size_t>((range.cells[0] + 1) * (range.cells[1] + 1) * (range.cells[2] + 1));
    }

    // Layer l (the bricks of one z) is meshed once layers l and l + 1 are evaluated.
    // Its values are done with once layers l - 1 and l are meshed (l - 1 reads them
    // too); then layer l + kLayersAhead is evaluated in their blocks, so that only a
    // few layers hold values at a time. The layers run as tasks that start one
    // another as they finish, with no barrier between layers: a thread held up by one
    // brick (a slow fault on fresh memory, a brick with many triangles) leaves the
    // others work from the next layers.
    static constexpr std::size_t kLayersAhead = 4;

    // A layer has at least one brick, so a count at 0 means all its bricks are done;
    // the last decrement publishes their work to whoever reads the 0.
    struct LayerState {
        std::size_t begin = 0, end = 0;        // its bricks in sampled_
        std::atomic<std::size_t> evaluations_left{0};
        std::atomic<std::size_t> meshes_left{0};
        std::atomic<bool> meshing{false};     // its meshing has been started
        std::atomic<bool> released{false};    // its blocks have been given back
        bool evaluated() const { return evaluations_left == 0; }
        bool meshed() const { return meshes_left == 0; }
    };

    void mesh_layers() {
        // The bricks of each layer of z, as [begin, end) of sampled_ (sorted by order).
        std::vector<std::size_t> begins;
        for (std::size_t at = 0; at < sampled_.size(); ++at)
            if (at == 0 || sampled_[at].range.first[2] != sampled_[at - 1].range.first[2]) begins.push_back(at);
        layer_count_ = begins.size();
        layers_ = std::make_unique<LayerState[]>(layer_count_);
        for (std::size_t l = 0; l < layer_count_; ++l) {
            LayerState& layer = layers_[l];
            layer.begin = begins[l];
            layer.end = l + 1 < layer_count_ ? begins[l + 1] : sampled_.size();
            layer.evaluations_left = layer.meshes_left = layer.end - layer.begin;
        }
        for (std::size_t l = 0; l < std::min(layer_count_, kLayersAhead); ++l) start_evaluating(l);
        layer_tasks_.wait();
    }

    void start_evaluating(std::size_t l) {
        const LayerState& layer = layers_[l];
        for (std::size_t at = layer.begin; at < layer.end; ++at) {
            layer_tasks_.run([this, l, at] {
                stop_if_cancelled();
                evaluate_brick_at(at);
                if (--layers_[l].evaluations_left == 0) {
                    if (l > 0) start_meshing_if_ready(l - 1);
                    start_meshing_if_ready(l);
                }
            });
        }
    }

    // Called as each of layers l and l + 1 is evaluated: whichever call finds both
    // done starts the meshing, once.
    void start_meshing_if_ready(std::size_t l) {
        LayerState& layer = layers_[l];
        const bool above_done = l + 1 == layer_count_ || layers_[l + 1].evaluated();
        if (!layer.evaluated() || !above_done || layer.meshing.exchange(true)) return;
        for (std::size_t at = layer.begin; at < layer.end; ++at) {
            layer_tasks_.run([this, l, at] {
                stop_if_cancelled();
                mesh_brick_at(at);
                if (--layers_[l].meshes_left == 0) layer_meshed(l);
            });
        }
    }

    void layer_meshed(std::size_t l) {
        release_if_done(l);
        if (l + 1 < layer_count_) release_if_done(l + 1);
    }

    // Called as each of layers l - 1 and l is meshed: whichever call finds both done
    // gives layer l's blocks back, once, and starts the evaluation that reuses them.
    void release_if_done(std::size_t l) {
        LayerState& layer = layers_[l];
        const bool below_done = l == 0 || layers_[l - 1].meshed();
        if (!layer.meshed() || !below_done || layer.released.exchange(true)) return;
        {
            std::lock_guard lock(blocks_mutex_);
            for (std::size_t at = layer.begin; at < layer.end; ++at)
                free_blocks_.push_back(std::exchange(sampled_[at].values, nullptr));
        }
        if (l + kLayersAhead < layer_count_) start_evaluating(l + kLayersAhead);
    }

    // Blocks of values for a brick's points, reused from layer to layer: fresh memory
    // would cost more to map than to sample.
    float* take_block() {
        std::lock_guard lock(blocks_mutex_);
        if (!free_blocks_.empty()) {
            float* block = free_blocks_.back();
            free_blocks_.pop_back();
            return block;
        }
        const std::size_t side = static_cast<std::size_t>(brick_ + 1);
        return static_cast<float*>(block_memory_.allocate(side * side * side * sizeof(float), alignof(float)));
    }

    void evaluate_brick_at(std::size_t at) {
        const Stopwatch watch;
        SampledBrick& brick = sampled_[at];
        brick.values = take_block();
        MeshField field(*brick.tape, cap_);
        std::array<PointBox, 8> owned;
        std::size_t count = 0;
        for (int r = 0; r < 8; ++r)
            if (owner_of_region(brick, r) == 0) owned[count++] = region_box(brick, r);
        SampleCounts counts;
        sample_points(grid_, brick.range, std::span<const PointBox>(owned.data(), count), field,
                      placement_, scratch_.local(), brick.values, counts);
        ThreadTimes& t = times_.local();
        t.points += counts.evaluated;
        t.rechecked += counts.rechecked;
        t.evaluate += watch.seconds();
    }

    void mesh_brick_at(std::size_t at) {
        const SampledBrick& brick = sampled_[at];
        BrickScratch& scratch = scratch_.local();
        gather_values(brick, scratch.values);
        MeshField field(*brick.tape, cap_);
        BrickPiece piece = mesh_brick(grid_, brick.range, field, placement_, scratch);
        piece.order = brick.order;
        check_memory(piece.index_count() / 3);
        if (piece.index_count() > 0) {
            std::lock_guard lock(pieces_mutex_);
            pieces_.push_back(std::move(piece));
        }
        const auto& c = brick.range.cells;
        report_progress(double(c[0]) * double(c[1]) * double(c[2]));
    }

    // Throwing here cancels the other bricks' tasks; the job stops with the message.
    void check_memory(std::size_t new_triangles) {
        if (options_.max_memory == 0) return;
        const std::size_t triangles = triangles_found_ += new_triangles;
        const double bytes = double(triangles) * kMeshBytesPerTriangle;
        if (bytes > double(options_.max_memory))
            throw std::length_error("mesh: the mesh passed " + std::to_string(triangles) + " triangles, about " +
                                    gigabytes(bytes) + ", more than the memory limit of " +
                                    gigabytes(double(options_.max_memory)) +
                                    "; use a coarser --resolution or --cell, or raise --max-memory");
    }

    // The brick's grid points, each region copied from its owner.
    void gather_values(const SampledBrick& brick, std::vector<float>& values) const {
        values.resize(point_count(brick.range));
        const std::int64_t nx = brick.range.cells[0] + 1, ny = brick.range.cells[1] + 1;
        for (int r = 0; r < 8; ++r) {
            const int d = owner_of_region(brick, r);
            const SampledBrick& owner = *brick.neighbours[d];
            const std::int64_t ox = owner.range.cells[0] + 1, oy = owner.range.cells[1] + 1;
            const std::int64_t shift[3] = {(d & 1) * brick_, (d >> 1 & 1) * brick_, (d >> 2 & 1) * brick_};
            const PointBox box = region_box(brick, r);
            const std::int64_t width = box.hi[0] - box.lo[0];
            if (width <= 0) continue;
            for (std::int64_t k = box.lo[2]; k < box.hi[2]; ++k)
                for (std::int64_t j = box.lo[1]; j < box.hi[1]; ++j) {
                    const float* from = owner.values +
                        ((box.lo[0] - shift[0]) + ox * ((j - shift[1]) + oy * (k - shift[2])));
                    std::copy(from, from + width, values.data() + (box.lo[0] + nx * (j + ny * k)));
                }
        }
    }

    double node_cells(const Node& n) const {
        double cells = 1.0;
        for (int a = 0; a < 3; ++a)
            cells *= double(std::min(n.hi[a] * brick_, grid_.cells[a]) - n.lo[a] * brick_);
        return cells;
    }

    void report_progress(double cells) {
        if (!options_.progress) return;
        std::lock_guard lock(progress_mutex_);
        decided_cells_ += cells;
        const double fraction = std::min(1.0, decided_cells_ / total_cells_);
        // Every percent is plenty for a progress bar.
        if (fraction >= reported_ + 0.01) {
            reported_ = fraction;
            options_.progress(fraction);
        }
    }

    const Tape& tape_;
    const MeshOptions& options_;
    Grid grid_;
    std::int64_t brick_ = 16;
    std::array<std::int64_t, 3> bricks_{1, 1, 1};
    VertexPlacement placement_;
    std::optional<Bounds> cap_;
    double total_cells_ = 1.0;

    tbb::enumerable_thread_specific<BrickScratch> scratch_;
    tbb::enumerable_thread_specific<ThreadTimes> times_;
    std::atomic<std::size_t> interval_evaluations_{0};
    SimplificationCache simplified_tapes_;
    std::mutex pieces_mutex_;
    std::atomic<std::size_t> triangles_found_{0};
    std::vector<SampledBrick> sampled_;
    std::mutex blocks_mutex_;
    // Blocks of values, in huge pages, until the last layer is meshed.
    HugePageArena block_memory_;
    std::vector<float*> free_blocks_;
    std::unique_ptr<LayerState[]> layers_;
    std::size_t layer_count_ = 0;
    tbb::task_group layer_tasks_;
    // A deque: adding a piece moves none, and pieces only move by construction (their
    // arrays are in their thread's arena).
    std::deque<BrickPiece> pieces_;
    std::mutex progress_mutex_;
    double decided_cells_ = 0.0;
    double reported_ = 0.0;
};

}  // namespace

MeshResult mesh_tape(const Tape& tape, const MeshOptions& options) {
    return Mesher(tape, options).run();
}

}  // namespace imp
