#include "color/vertex_curvature.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "query/creases.hpp"
#include "query/curvature.hpp"
#include "tape/evaluators.hpp"

namespace imp {

namespace {

// Points go to the evaluator this many at a time: a few of its batches, so that a
// worker's buffers stay a few KiB (jets are over 100 bytes each) and in cache.
constexpr std::size_t kChunk = 4 * BatchJetEvaluator::kBatch;

// One worker's evaluators and buffers, reused across its blocks of points: one for the
// whole tape, one for the tape of the run at hand (remade when the run's tape changes),
// and the same for the branch search at marked points, made when first needed.
struct Worker {
    explicit Worker(const Tape& tape) : whole(tape) {}
    BatchJetEvaluator whole;
    const Tape* local_tape = nullptr;
    std::optional<BatchJetEvaluator> local;
    std::optional<BranchJetEvaluator> whole_branches;
    const Tape* branch_tape = nullptr;
    std::optional<BranchJetEvaluator> local_branches;
    std::array<float, kChunk> xs, ys, zs;
    std::array<double, kChunk> tolerance;
    std::array<std::uint8_t, kChunk> tied;
    std::array<Jet, kChunk> out;
    std::array<std::size_t, kChunk> which;   // the points in the chunk's batch

    BatchJetEvaluator& evaluator_for(const Tape& tape) {
        if (local_tape != &tape) {
            local.emplace(tape);
            local_tape = &tape;
        }
        return *local;
    }

    BranchJetEvaluator& branches_for(const Tape& tape, const Tape& whole_tape) {
        if (&tape == &whole_tape) {
            if (!whole_branches) whole_branches.emplace(whole_tape);
            return *whole_branches;
        }
        if (branch_tape != &tape) {
            local_branches.emplace(tape);
            branch_tape = &tape;
        }
        return *local_branches;
    }
};

// What to compute: the kind, and the mesh's cell size (0: the point query's rule, with
// no singular vertices).
struct Rule {
    CurvatureKind kind;
    double cell;
};

double curvature_or_nan(const Jet& jet, CurvatureKind kind) {
    return curvature_from_jet(jet, kind).value_or(std::numeric_limits<double>::quiet_NaN());
}

double value_of_kind(const Curvatures& c, CurvatureKind kind) {
    switch (kind) {
    case CurvatureKind::gauss: return c.gauss;
    case CurvatureKind::max: return c.k1;
    case CurvatureKind::min: return c.k2;
    case CurvatureKind::mean: break;
    }
    return c.mean;
}

// The value at a point that is on no crease, from its jet, and on a mesh whether it is
// singular.
double off_crease(const Jet& jet, const Rule& rule, SurfaceFeature& feature) {
    if (rule.cell == 0.0) return curvature_or_nan(jet, rule.kind);
    const auto value = curvature_from_jet(jet, rule.kind);
    if (value && surely_resolved(jet, rule.cell) && !may_be_flat(*value, rule.kind, rule.cell)) return *value;
    // The same value from all four curvatures (bit for bit), which singularity and
    // flatness need.
    const auto c = curvatures_from_jet(jet);
    if (c && !unresolved(*c, rule.cell)) return value_of_kind(flattened(*c, rule.cell), rule.kind);
    feature = SurfaceFeature::singular;
    return c ? value_of_kind(resolved(*c, rule.cell), rule.kind) : std::numeric_limits<double>::quiet_NaN();
}

// Where the batch marked a tie: the crease the point lies on, if any. Most marked
// points tie only where the sides share a normal (the guards of distances on their
// faces), which the gradients alone tell.
double at_marked_point(BranchJetEvaluator& branches, glm::dvec3 p, const Jet& jet, const Rule& rule,
                       SurfaceFeature& feature) {
    if (!may_lie_on_crease(branches, p, rule.cell)) return off_crease(jet, rule, feature);
    branches.eval(p, crease_tolerance(p, rule.cell));
    if (const auto crease = crease_after(branches, p, rule.cell)) {
        feature = crease->feature;
        return value_of_kind(flattened(crease->sharpest, rule.cell), rule.kind);
    }
    return off_crease(jet, rule, feature);
}

// How far off the surface a singular vertex may lie and still take the value of the
// surface point nearest it, in cells: the dual mesher holds a vertex 2e-4 of a cell inside
// its cell, off the surface where a face lies on a grid plane.
constexpr double kHeldOffCells = 1e-3;
// Newton steps after the first, while they bring the field nearer 0: near a cone's
// apex the field is quadratic, and one step leaves it a third power of its error.
constexpr int kMoreSteps = 3;

// A singular mesh vertex off the surface by a hair lies on a level set of its own,
// curved where the surface may not be: next to a convex crease, the rounded level set
// of the distance outside it, curved on its own distance; near a cone's apex, where
// the float position misses the cone by rounding, a hyperboloid, whose Gaussian
// curvature the cone's zero does not cancel. It takes the value at the surface point
// nearest it (Newton steps): a crease's there, as a vertex on the crease would, or
// else the surface's, singular or not by the same rule.
std::optional<double> at_nearest_surface_point(BranchJetEvaluator& branches, glm::dvec3 p, const Jet& jet,
                                               const Rule& rule, SurfaceFeature& feature) {
    const double g2 = glm::dot(jet.grad, jet.grad);
    if (!(g2 > 0.0) || jet.value == 0.0) return std::nullopt;
    const glm::dvec3 step = jet.value * jet.grad / g2;
    if (!(glm::length(step) <= kHeldOffCells * rule.cell)) return std::nullopt;
    glm::dvec3 q = p - step;
    Jet on_surface = branches.eval(q, crease_tolerance(q, rule.cell));
    for (int more = 0; more < kMoreSteps; ++more) {
        const double h2 = glm::dot(on_surface.grad, on_surface.grad);
        if (!(h2 > 0.0) || on_surface.value == 0.0) break;
        const glm::dvec3 next = q - on_surface.value * on_surface.grad / h2;
        if (!(glm::distance(next, p) <= kHeldOffCells * rule.cell)) break;
        const Jet at_next = branches.eval(next, crease_tolerance(next, rule.cell));
        if (!(std::fabs(at_next.value) < std::fabs(on_surface.value))) {
            branches.eval(q, crease_tolerance(q, rule.cell));   // the ties crease_after reads are q's
            break;
        }
        q = next;
        on_surface = at_next;
    }
    if (const auto crease = crease_after(branches, q, rule.cell)) {
        feature = crease->feature;
        return value_of_kind(flattened(crease->sharpest, rule.cell), rule.kind);
    }
    // Where no curvature is defined there (on a crease inside a primitive, whose
    // gradient is undefined on it), the vertex keeps its own bound.
    SurfaceFeature there = SurfaceFeature::smooth;
    const double value = off_crease(on_surface, rule, there);
    if (std::isnan(value)) return std::nullopt;
    feature = there;
    return value;
}

// The batch marks ties within this many times the crease tolerance, so that rounding
// in its arithmetic does not hide one the branch search would find.
constexpr double kNominationMargin = 2.0;

// The curvature at the points `which[0, n)` (indices into points), through `jets`,
// whose tape is `tape`.
void curvatures_of(BatchJetEvaluator& jets, const Tape& tape, const Tape& whole_tape,
                   std::span<const glm::vec3> points, Worker& w, std::size_t n, const Rule& rule,
                   VertexCurvatures& result) {
    for (std::size_t k = 0; k < n; ++k) {
        const glm::vec3 p = points[w.which[k]];
        w.xs[k] = p.x;
        w.ys[k] = p.y;
        w.zs[k] = p.z;
        w.tolerance[k] = kNominationMargin * crease_tolerance(glm::dvec3(p), rule.cell);
    }
    jets.eval(w.xs.data(), w.ys.data(), w.zs.data(), n, w.out.data(), w.tolerance.data(), w.tied.data());
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = w.which[k];
        SurfaceFeature& feature = result.features[i];
        result.values[i] = w.tied[k] ? at_marked_point(w.branches_for(tape, whole_tape), glm::dvec3(points[i]),
                                                       w.out[k], rule, feature)
                                     : off_crease(w.out[k], rule, feature);
        if (feature != SurfaceFeature::singular) continue;
        SurfaceFeature nearest = feature;
        if (const auto value = at_nearest_surface_point(w.branches_for(whole_tape, whole_tape), glm::dvec3(points[i]),
                                                        w.out[k], rule, nearest)) {
            result.values[i] = *value;
            feature = nearest;
        }
    }
}

// A stretch of points [begin, end) of one run.
struct Stretch {
    std::size_t run, begin, end;
};

}  // namespace

namespace {

VertexCurvatures curvatures_at(const Tape& tape, std::span<const glm::vec3> points,
                               std::span<const VertexTapeRun> runs, const Rule& rule, int threads) {
    if (threads < 0) throw std::invalid_argument("vertex curvature: the thread count must not be negative");
    VertexCurvatures result;
    result.values.resize(points.size());
    result.features.assign(points.size(), SurfaceFeature::smooth);
    if (points.empty()) return result;
    if (runs.empty() || runs.front().first != 0)
        throw std::invalid_argument("vertex curvature: the runs of tapes must start at the first point");
    for (std::size_t r = 1; r < runs.size(); ++r) {
        if (runs[r].first < runs[r - 1].first)
            throw std::invalid_argument("vertex curvature: the runs of tapes must be in order of their first points");
    }
    // Runs cut into stretches of at most a block, so that a long run (all of a mesh
    // whose tape nothing simplified) still spreads over the cores.
    constexpr std::size_t kBlock = 4096;
    std::vector<Stretch> stretches;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        const std::size_t end = std::min<std::size_t>(r + 1 < runs.size() ? runs[r + 1].first : points.size(), points.size());
        for (std::size_t b = runs[r].first; b < end; b += kBlock) stretches.push_back({r, b, std::min(end, b + kBlock)});
    }
    const int cores = tbb::info::default_concurrency();
    tbb::task_arena arena(threads > 0 ? std::min(threads, cores) : cores);
    tbb::enumerable_thread_specific<Worker> workers([&tape] { return Worker(tape); });
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, stretches.size()),
                          [&](const tbb::blocked_range<std::size_t>& some) {
            Worker& w = workers.local();
            for (std::size_t s = some.begin(); s != some.end(); ++s) {
                const Stretch& st = stretches[s];
                const VertexTapeRun& run = runs[st.run];
                const Tape& run_tape = run.tape ? *run.tape : tape;
                BatchJetEvaluator& jets = &run_tape != &tape ? w.evaluator_for(run_tape) : w.whole;
                const auto in_box = [&](std::size_t i) {
                    const glm::dvec3 p(points[i]);
                    return glm::all(glm::greaterThanEqual(p, run.lo)) && glm::all(glm::lessThanEqual(p, run.hi));
                };
                for (std::size_t first = st.begin; first < st.end; first += kChunk) {
                    const std::size_t last = std::min(kChunk, st.end - first) + first;
                    // The run's tape for the points in its box, the whole tape for the rest.
                    std::size_t inside = 0;
                    for (std::size_t i = first; i < last; ++i) {
                        if (in_box(i)) w.which[inside++] = i;
                    }
                    curvatures_of(jets, run_tape, tape, points, w, inside, rule, result);
                    if (inside == last - first) continue;
                    std::size_t outside = 0;
                    for (std::size_t i = first; i < last; ++i) {
                        if (!in_box(i)) w.which[outside++] = i;
                    }
                    curvatures_of(w.whole, tape, tape, points, w, outside, rule, result);
                }
            }
        });
    });
    return result;
}

VertexTapeRun whole_tape_run(const Tape& tape) {
    return {0, std::shared_ptr<const Tape>(std::shared_ptr<const Tape>(), &tape), glm::dvec3(-INFINITY),
            glm::dvec3(INFINITY)};
}

}  // namespace

HugePageVector<double> vertex_curvatures(const Tape& tape, std::span<const glm::vec3> points,
                                         CurvatureKind kind, int threads) {
    const VertexTapeRun whole = whole_tape_run(tape);
    return vertex_curvatures(tape, points, std::span<const VertexTapeRun>(&whole, 1), kind, threads);
}

HugePageVector<double> vertex_curvatures(const Tape& tape, std::span<const glm::vec3> points,
                                         std::span<const VertexTapeRun> runs, CurvatureKind kind,
                                         int threads) {
    return curvatures_at(tape, points, runs, {kind, 0.0}, threads).values;
}

VertexCurvatures vertex_curvatures_and_features(const Tape& tape, std::span<const glm::vec3> points,
                                                std::span<const VertexTapeRun> runs, CurvatureKind kind,
                                                double cell, int threads) {
    if (!(cell > 0.0) || !std::isfinite(cell))
        throw std::invalid_argument("vertex curvature: the cell size must be positive and finite");
    return curvatures_at(tape, points, runs, {kind, cell}, threads);
}

namespace {

CurvatureKind kind_of(ColorBy by) {
    switch (by) {
    case ColorBy::gauss: return CurvatureKind::gauss;
    case ColorBy::kmax: return CurvatureKind::max;
    case ColorBy::kmin: return CurvatureKind::min;
    case ColorBy::mean: case ColorBy::none: break;
    }
    return CurvatureKind::mean;
}

}  // namespace

VertexCurvatures vertex_curvatures_and_features_for(const Tape& tape, const MeshResult& meshed, ColorBy by,
                                                    int threads) {
    if (by == ColorBy::none) return {};
    return vertex_curvatures_and_features(tape, meshed.mesh.positions, meshed.vertex_tapes, kind_of(by),
                                          meshed.stats.cell_size, threads);
}

HugePageVector<double> vertex_curvatures_for(const Tape& tape, const MeshResult& meshed, ColorBy by,
                                             int threads) {
    return vertex_curvatures_and_features_for(tape, meshed, by, threads).values;
}

}  // namespace imp
