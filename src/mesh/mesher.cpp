#include "mesh/mesher.hpp"

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cstdio>
#include <cmath>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include "base/stopwatch.hpp"
#include "mesh/brick_values.hpp"
#include "mesh/dual_contouring.hpp"
#include "mesh/dual_seams.hpp"
#include "mesh/dual_untangle.hpp"
#include "mesh/marching_cubes.hpp"
#include "mesh/prune.hpp"
#include "mesh/schedule.hpp"
#include "mesh/snap.hpp"
#include "mesh/vertex_tapes.hpp"
#include "mesh/weld.hpp"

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
// Crossings of the dual mesh keep this many cells from the grid points.
constexpr double kDualCrossingMargin = 1e-4;
// Vertices come within this many cells of the surface, in double steps.
constexpr double kExactRootTolerance = 1e-6;

// How far vertices keep from grid points: far enough that distinct vertices stay
// distinct once written as floats, and never more than 1e-5 of a cell.
double vertex_margin(const Grid& grid) {
    const glm::dvec3 far = glm::max(glm::abs(grid.origin), glm::abs(grid.point(
        grid.cells[0], grid.cells[1], grid.cells[2])));
    const double largest = std::max({far.x, far.y, far.z});
    const double relative = 8.0 * FLT_EPSILON * largest / grid.cell;
    return grid.cell * std::clamp(relative, 1e-7, 1e-5);
}

// The layers of z among the bricks (in order, so z slowest): where each begins.
std::vector<std::size_t> layer_begins(std::span<const SurfaceBrick> bricks) {
    std::vector<std::size_t> begins;
    for (std::size_t at = 0; at < bricks.size(); ++at)
        if (at == 0 || bricks[at].range.first[2] != bricks[at - 1].range.first[2]) begins.push_back(at);
    return begins;
}

// Prunes the grid to the bricks that may hold surface, evaluates and extracts them
// layer by layer, and welds and snaps their pieces into one mesh.
class Mesher final : LayerWork {
public:
    Mesher(const Tape& tape, const MeshOptions& options) : tape_(tape), options_(options) {
        const Grid grid = make_grid(options);
        if (options.brick_cells < 1 || options.brick_cells > 128)
            fail("the brick size must be between 1 and 128 cells");
        if (options.threads < 0) fail("the thread count must not be negative");
        if (!(options.merge_tolerance >= 0.0) || !std::isfinite(options.merge_tolerance))
            fail("the merge tolerance must be a distance of 0 or more");
        if (tape.empty()) fail("the shape has no field to mesh");
        bricks_ = BrickGrid(grid, options.brick_cells);
        // The mesh needs vertices within 1e-4 cells of the surface; float steps aim ten
        // times closer, the double fallback a hundred.
        VertexPlacement placement;
        placement.tolerance.batch = 1e-5 * grid.cell;
        placement.tolerance.exact = kExactRootTolerance * grid.cell;
        placement.margin = vertex_margin(grid);
        // The dual mesh keeps a crossing only where a segment does not flip, and snaps
        // none: two on the edges out of one grid point keep 1e-4 cells apart this way.
        if (options.method == MeshMethod::dual) {
            placement.margin = std::max(placement.margin, kDualCrossingMargin * grid.cell);
            placement.decide_faces = true;
        }
        recheck_ = 1e-4 * grid.cell;
        if (options.method == MeshMethod::dual)
            extractor_ = std::make_unique<DualContouring>(bricks_.grid, placement, options.merge_tolerance);
        else
            extractor_ = std::make_unique<MarchingCubes>(bricks_.grid, placement);
        if (options.cap) cap_ = options.box;
        total_cells_ = double(grid.cells[0]) * double(grid.cells[1]) * double(grid.cells[2]);
    }

    MeshResult run() {
        const Stopwatch total;
        // More threads than cores would only queue; TBB caps them anyway.
        const int cores = tbb::info::default_concurrency();
        const int threads = options_.threads > 0 ? std::min(options_.threads, cores) : cores;
        tbb::task_arena arena(threads);
        // The root tape is the caller's; nodes' simplified tapes live as long as a brick uses them.
        const std::shared_ptr<const Tape> root(std::shared_ptr<const Tape>(), &tape_);
        PruneOptions prune{options_.prune, options_.simplify, cap_, options_.cancel, {}};
        if (options_.progress) prune.decided = [this](double cells) { report_progress(cells); };
        arena.execute([&] {
            surface_ = find_surface_bricks(root, bricks_, prune);
            values_.emplace(bricks_, surface_.bricks, recheck_);
            run_layers(layer_begins(surface_.bricks), surface_.bricks.size(), *this);
        });
        // The blocks of values are done with: their memory goes back now, so that the
        // weld's arrays fault in pages just freed rather than fresh ones.
        values_->free_memory();

        // Sorted by reference: the pieces' arrays stay where their threads put them.
        std::vector<const BrickPiece*> in_order;
        in_order.reserve(pieces_.size());
        for (const BrickPiece& p : pieces_) in_order.push_back(&p);
        std::sort(in_order.begin(), in_order.end(),
                  [](const BrickPiece* a, const BrickPiece* b) { return a->order < b->order; });
        MeshResult result;
        MeshStats& s = result.stats;
        const Grid& grid = bricks_.grid;
        const Stopwatch weld_time;
        const WeldNumbering numbering = options_.weld_serially ? WeldNumbering::serial : WeldNumbering::by_owners;
        const bool dual = options_.method == MeshMethod::dual;
        WeldResult welded = arena.execute([&] {
            return weld_pieces(in_order, numbering, dual ? WeldFinish::more_triangles_follow : WeldFinish::complete);
        });
        s.welded_serially = welded.numbered_serially;
        result.mesh = std::move(welded.mesh);
        if (dual) {
            arena.execute([&] {
                const std::vector<std::uint32_t> seams = add_seam_triangles(in_order, welded, bricks_, result.mesh);
                for (const std::uint32_t count : seams) s.seam_triangles += count;
                untangle(in_order, welded, seams, result.mesh, s);
                drop_unused_vertices(result.mesh, welded.first_new);
            });
            welded.normal_fallbacks = fill_missing_normals(result.mesh);
            s.seconds_weld = weld_time.seconds() - s.seconds_untangle;
        } else {
            s.seconds_weld = weld_time.seconds();
            // Dual vertices lie inside cells, away from grid points: only marching cubes crowds them.
            const Stopwatch snap_time;
            const SnapReport snapped = arena.execute(
                [&] { return snap_to_grid_points(result.mesh, grid, kSnapReach * grid.cell, kSpreadTo * grid.cell); });
            s.seconds_snap = snap_time.seconds();
            s.crowds_merged = snapped.crowds_merged;
            s.crowds_spread = snapped.crowds_spread;
        }
        if (options_.vertex_tapes)
            result.vertex_tapes = vertex_tape_runs(in_order, welded.first_new, result.mesh.positions.size(),
                                                   surface_.bricks, grid, tape_);

        s.cells = grid.cells;
        s.cell_size = grid.cell;
        s.bricks = bricks_.count();
        s.bricks_sampled = surface_.bricks.size();
        s.interval_evaluations = surface_.interval_evaluations;
        s.tapes_simplified = surface_.tapes_simplified;
        s.tapes_reused = surface_.tapes_reused;
        s.seconds_prune = surface_.seconds;
        s.normal_fallbacks = welded.normal_fallbacks;
        s.vertices = result.mesh.positions.size();
        s.triangles = result.mesh.triangle_count();
        for (const auto& t : times_) {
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
            s.cells_merged += p.cells_merged;
            s.merged_vertices += p.merged_vertices;
        }
        s.seconds_total = total.seconds();
        if (options_.progress) options_.progress(1.0);
        return result;
    }

private:
    struct ThreadTimes {
        double evaluate = 0.0;
        std::size_t points = 0;
        std::size_t rechecked = 0;
    };

    // The fitted vertices whose triangles pass through others go back to their mean.
    void untangle(std::span<const BrickPiece* const> pieces, const WeldResult& welded,
                  std::span<const std::uint32_t> seams, Mesh& mesh, MeshStats& s) {
        const Stopwatch watch;
        std::vector<FittedVertex> fitted;
        TriangleGroups groups;
        groups.bricks = bricks_;
        std::uint32_t own = 0;
        for (std::size_t p = 0; p < pieces.size(); ++p) {
            for (const FittedVertex& f : pieces[p]->fitted)
                fitted.push_back({welded.vertex_ids[welded.vertex_start[p] + f.vertex], f.mean});
            groups.order.push_back(pieces[p]->order);
            groups.own.push_back(own);
            own += static_cast<std::uint32_t>(pieces[p]->index_count() / 3);
        }
        groups.own.push_back(own);
        std::uint32_t across = own;
        for (const std::uint32_t count : seams) {
            groups.across.push_back(across);
            across += count;
        }
        groups.across.push_back(across);
        MeshField field(tape_, cap_);
        const UntangleReport report = untangle_fitted_vertices(mesh, fitted, groups, field, kDualVertexInset,
                                                               kExactRootTolerance * bricks_.grid.cell);
        s.vertices_fitted = fitted.size();
        s.vertices_untangled = report.vertices_moved;
        s.crossings_left = report.pairs_left;
        s.seconds_untangle = watch.seconds();
    }

    void stop_if_cancelled() const {
        if (options_.cancel && options_.cancel->load(std::memory_order_relaxed)) throw MeshCancelled();
    }

    void evaluate(std::size_t at) override {
        stop_if_cancelled();
        const Stopwatch watch;
        MeshField field(*surface_.bricks[at].tape, cap_);
        const SampleCounts counts = values_->sample(at, field);
        ThreadTimes& t = times_.local();
        t.points += counts.evaluated;
        t.rechecked += counts.rechecked;
        t.evaluate += watch.seconds();
    }

    void mesh(std::size_t at) override {
        stop_if_cancelled();
        const SurfaceBrick& brick = surface_.bricks[at];
        const std::span<const float> values = values_->gather(at);
        MeshField field(*brick.tape, cap_);
        BrickPiece piece = extractor_->extract(brick.range, values, field);
        piece.order = brick.order;
        check_memory(piece.index_count() / 3);
        if (piece.index_count() > 0 || !piece.seam_cells.empty()) {
            std::lock_guard lock(pieces_mutex_);
            pieces_.push_back(std::move(piece));
        }
        const auto& c = brick.range.cells;
        report_progress(double(c[0]) * double(c[1]) * double(c[2]));
    }

    void release(std::size_t begin, std::size_t end) override { values_->release(begin, end); }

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
    BrickGrid bricks_;
    double recheck_ = 0.0;   // samples this close to 0 are evaluated again in double
    std::optional<Bounds> cap_;
    double total_cells_ = 1.0;

    PrunedBricks surface_;
    std::optional<BrickValues> values_;
    // Before the pieces: their arrays live in its memory.
    std::unique_ptr<Extractor> extractor_;
    tbb::enumerable_thread_specific<ThreadTimes> times_;
    std::mutex pieces_mutex_;
    std::atomic<std::size_t> triangles_found_{0};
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
