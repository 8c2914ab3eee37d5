#include "mesh/vertex_curvature.hpp"

#include <algorithm>
#include <array>
#include <limits>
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

// One worker's evaluator and buffers, reused across its blocks of points.
struct Worker {
    explicit Worker(const Tape& tape) : jets(tape) {}
    BatchJetEvaluator jets;
    std::array<float, kChunk> xs, ys, zs;
    std::array<Jet, kChunk> out;
};

}  // namespace

std::vector<double> vertex_curvatures(const Tape& tape, std::span<const glm::vec3> points,
                                      CurvatureKind kind, int threads) {
    if (threads < 0) throw std::invalid_argument("vertex curvature: the thread count must not be negative");
    std::vector<double> result(points.size());
    if (points.empty()) return result;
    const int cores = tbb::info::default_concurrency();
    tbb::task_arena arena(threads > 0 ? std::min(threads, cores) : cores);
    tbb::enumerable_thread_specific<Worker> workers([&tape] { return Worker(tape); });
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 4096),
                          [&](const tbb::blocked_range<std::size_t>& block) {
            Worker& w = workers.local();
            for (std::size_t first = block.begin(); first < block.end(); first += kChunk) {
                const std::size_t n = std::min(kChunk, block.end() - first);
                for (std::size_t k = 0; k < n; ++k) {
                    const glm::vec3 p = points[first + k];
                    w.xs[k] = p.x;
                    w.ys[k] = p.y;
                    w.zs[k] = p.z;
                }
                w.jets.eval(w.xs.data(), w.ys.data(), w.zs.data(), n, w.out.data());
                for (std::size_t k = 0; k < n; ++k) {
                    result[first + k] =
                        curvature_from_jet(w.out[k], kind).value_or(std::numeric_limits<double>::quiet_NaN());
                }
            }
        });
    });
    return result;
}

}  // namespace imp
