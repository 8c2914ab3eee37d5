#include "color/vertex_curvature.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "query/curvature.hpp"
#include "tape/evaluators.hpp"

namespace imp {

namespace {

// Points go to the evaluator this many at a time: a few of its batches, so that a
// worker's buffers stay a few KiB (jets are over 100 bytes each) and in cache.
constexpr std::size_t kChunk = 4 * BatchJetEvaluator::kBatch;

// One worker's evaluators and buffers, reused across its blocks of points: one for the
// whole tape, one for the tape of the run at hand (remade when the run's tape changes).
struct Worker {
    explicit Worker(const Tape& tape) : whole(tape) {}
    BatchJetEvaluator whole;
    const Tape* local_tape = nullptr;
    std::optional<BatchJetEvaluator> local;
    std::array<float, kChunk> xs, ys, zs;
    std::array<Jet, kChunk> out;
    std::array<std::size_t, kChunk> which;   // the points in the chunk's batch

    BatchJetEvaluator& evaluator_for(const Tape& tape) {
        if (local_tape != &tape) {
            local.emplace(tape);
            local_tape = &tape;
        }
        return *local;
    }
};

double curvature_or_nan(const Jet& jet, CurvatureKind kind) {
    return curvature_from_jet(jet, kind).value_or(std::numeric_limits<double>::quiet_NaN());
}

// The curvature at the points `which[0, n)` (indices into points), through `jets`.
void curvatures_of(BatchJetEvaluator& jets, std::span<const glm::vec3> points, Worker& w, std::size_t n,
                   CurvatureKind kind, double* result) {
    for (std::size_t k = 0; k < n; ++k) {
        const glm::vec3 p = points[w.which[k]];
        w.xs[k] = p.x;
        w.ys[k] = p.y;
        w.zs[k] = p.z;
    }
    jets.eval(w.xs.data(), w.ys.data(), w.zs.data(), n, w.out.data());
    for (std::size_t k = 0; k < n; ++k) result[w.which[k]] = curvature_or_nan(w.out[k], kind);
}

// A stretch of points [begin, end) of one run.
struct Stretch {
    std::size_t run, begin, end;
};

}  // namespace

HugePageVector<double> vertex_curvatures(const Tape& tape, std::span<const glm::vec3> points,
                                         CurvatureKind kind, int threads) {
    const VertexTapeRun whole{0, std::shared_ptr<const Tape>(std::shared_ptr<const Tape>(), &tape),
                              glm::dvec3(-INFINITY), glm::dvec3(INFINITY)};
    return vertex_curvatures(tape, points, std::span<const VertexTapeRun>(&whole, 1), kind, threads);
}

HugePageVector<double> vertex_curvatures(const Tape& tape, std::span<const glm::vec3> points,
                                         std::span<const VertexTapeRun> runs, CurvatureKind kind,
                                         int threads) {
    if (threads < 0) throw std::invalid_argument("vertex curvature: the thread count must not be negative");
    HugePageVector<double> result(points.size());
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
                BatchJetEvaluator& jets = run.tape && run.tape.get() != &tape ? w.evaluator_for(*run.tape) : w.whole;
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
                    curvatures_of(jets, points, w, inside, kind, result.data());
                    if (inside == last - first) continue;
                    std::size_t outside = 0;
                    for (std::size_t i = first; i < last; ++i) {
                        if (!in_box(i)) w.which[outside++] = i;
                    }
                    curvatures_of(w.whole, points, w, outside, kind, result.data());
                }
            }
        });
    });
    return result;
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

HugePageVector<double> vertex_curvatures_for(const Tape& tape, const MeshResult& meshed, ColorBy by,
                                             int threads) {
    if (by == ColorBy::none) return {};
    return vertex_curvatures(tape, meshed.mesh.positions, meshed.vertex_tapes, kind_of(by), threads);
}

}  // namespace imp
