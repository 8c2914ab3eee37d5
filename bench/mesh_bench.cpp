// imp_bench: meshing the benchmark scenes at 128, 256 and 512 cells on two threads
// (wall-clock time), the same at 512 on one thread and two (how meshing scales),
// simplifying the meshes at 512 to a twentieth and a tenth of a cell, and the batch
// evaluator's throughput on each scene's tape (one thread, counted as instructions x
// points per second).
//
//   imp_bench                                  everything
//   imp_bench --benchmark_filter=Throughput    the evaluator alone
//   imp_bench --benchmark_filter=Threads       one thread against two
//   imp_bench --benchmark_filter=Simplify      simplifying against meshing

#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "mesh/mesher.hpp"
#include "mesh/simplify.hpp"
#include "scenes.hpp"
#include "tape/evaluators.hpp"

namespace imp::bench {

namespace {

// The mesher's thread count: the machine the goals are stated for has two cores.
constexpr int kMeshThreads = 2;

// range(0): cells along the box's longest side; range(1): the mesher's threads.
void mesh_scene(benchmark::State& state, const Scene& scene) {
    const Tape tape = Tape::compile(*scene.shape.graph, scene.shape.node);
    MeshOptions options;
    options.box = scene.box;
    options.resolution = static_cast<int>(state.range(0));
    options.threads = static_cast<int>(state.range(1));
    MeshStats stats;
    for (auto _ : state) {
        MeshResult result = mesh_tape(tape, options);
        benchmark::DoNotOptimize(result.mesh.indices.data());
        stats = result.stats;
    }
    state.counters["triangles"] = static_cast<double>(stats.triangles);
    state.counters["vertices"] = static_cast<double>(stats.vertices);
    state.counters["grid_points"] = static_cast<double>(stats.grid_points_evaluated);
    state.counters["bricks_sampled"] =
        static_cast<double>(stats.bricks_sampled) / static_cast<double>(stats.bricks);
}

// range(0): cells along the box's longest side; range(1): the tolerance in thousandths
// of a cell. Times simplifying alone; the counters give the triangles before and after
// and the meshing's own time for comparison.
void simplify_scene(benchmark::State& state, const Scene& scene) {
    const Tape tape = Tape::compile(*scene.shape.graph, scene.shape.node);
    MeshOptions options;
    options.box = scene.box;
    options.resolution = static_cast<int>(state.range(0));
    options.threads = kMeshThreads;
    const MeshResult meshed = mesh_tape(tape, options);
    SimplifyOptions simplify;
    simplify.cell = meshed.stats.cell_size;
    simplify.tolerance = 1e-3 * static_cast<double>(state.range(1)) * simplify.cell;
    simplify.threads = kMeshThreads;
    std::size_t after = 0;
    for (auto _ : state) {
        state.PauseTiming();
        MeshResult result = meshed;
        state.ResumeTiming();
        simplify_mesh(result.mesh, result.vertex_tapes, tape, simplify);
        after = result.mesh.triangle_count();
    }
    state.counters["triangles"] = static_cast<double>(meshed.stats.triangles);
    state.counters["simplified"] = static_cast<double>(after);
    state.counters["mesh_ms"] = 1e3 * meshed.stats.seconds_total;
}

// Points spread uniformly over the scene's box, the same ones every run.
struct Points {
    std::vector<float> xs, ys, zs;
};

Points random_points(const Bounds& box, std::size_t n) {
    std::mt19937 rng(12345);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    Points p;
    for (std::size_t i = 0; i < n; ++i) {
        p.xs.push_back(static_cast<float>(box.lo.x + (box.hi.x - box.lo.x) * unit(rng)));
        p.ys.push_back(static_cast<float>(box.lo.y + (box.hi.y - box.lo.y) * unit(rng)));
        p.zs.push_back(static_cast<float>(box.lo.z + (box.hi.z - box.lo.z) * unit(rng)));
    }
    return p;
}

void batch_throughput(benchmark::State& state, const Scene& scene) {
    constexpr std::size_t kPoints = 64 * BatchEvaluator::kBatch;
    const Tape tape = Tape::compile(*scene.shape.graph, scene.shape.node);
    const Points p = random_points(scene.box, kPoints);
    std::vector<float> out(kPoints);
    BatchEvaluator eval(tape);
    for (auto _ : state) {
        eval.eval(p.xs.data(), p.ys.data(), p.zs.data(), kPoints, out.data());
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    const double per_iteration = static_cast<double>(tape.size()) * static_cast<double>(kPoints);
    state.counters["instructions"] = static_cast<double>(tape.size());
    state.counters["point_ops_per_s"] =
        benchmark::Counter(per_iteration * static_cast<double>(state.iterations()),
                           benchmark::Counter::kIsRate);
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoints));
}

// Built once: the scenes own their graphs for the whole run.
const std::vector<Scene>& scenes() {
    static const std::vector<Scene> all = {two_spheres(), pierced_part(), gyroid_sphere(),
                                           blended_slab()};
    return all;
}

void register_all() {
    for (const Scene& scene : scenes()) {
        // Issue 4's three scenes; the blended slab is only measured by scripts/bench.
        if (scene.name != "blended_slab") {
            benchmark::RegisterBenchmark(("Mesh/" + scene.name).c_str(), mesh_scene, scene)
                ->ArgNames({"cells", "threads"})
                ->Args({128, kMeshThreads})->Args({256, kMeshThreads})->Args({512, kMeshThreads})
                ->UseRealTime()
                ->Unit(benchmark::kMillisecond)
                ->Iterations(1)
                ->Repetitions(5)
                ->ReportAggregatesOnly(true);
            benchmark::RegisterBenchmark(("Threads/" + scene.name).c_str(), mesh_scene, scene)
                ->ArgNames({"cells", "threads"})
                ->Args({512, 1})->Args({512, 2})
                ->UseRealTime()
                ->Unit(benchmark::kMillisecond)
                ->Iterations(1)
                ->Repetitions(5)
                ->ReportAggregatesOnly(true);
        }
        benchmark::RegisterBenchmark(("Simplify/" + scene.name).c_str(), simplify_scene, scene)
            ->ArgNames({"cells", "tolerance_millicells"})
            ->Args({512, 50})->Args({512, 100})
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond)
            ->Iterations(1)
            ->Repetitions(3)
            ->ReportAggregatesOnly(true);
        benchmark::RegisterBenchmark(("Throughput/" + scene.name).c_str(), batch_throughput, scene)
            ->Unit(benchmark::kMicrosecond)
            ->MinTime(0.3);
    }
}

}  // namespace

}  // namespace imp::bench

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    imp::bench::register_all();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
