#include "mesh/deviation.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include "mesh/mesh_field.hpp"

namespace imp {

namespace {

constexpr int kSamples = 4;   // the three edge midpoints and the centroid
constexpr std::size_t kChunk = 4096;   // triangles per task

struct Samples {
    std::vector<float> xs, ys, zs, value, gx, gy, gz;
    void resize(std::size_t n) {
        for (auto* v : {&xs, &ys, &zs, &value, &gx, &gy, &gz}) v->resize(n);
    }
};

double worst_of(const Tape& tape, const std::optional<Bounds>& cap, Samples& s, std::size_t n) {
    if (n == 0) return 0.0;
    MeshField field(tape, cap);
    field.gradients(s.xs.data(), s.ys.data(), s.zs.data(), n, s.value.data(), s.gx.data(), s.gy.data(), s.gz.data());
    double worst = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double g = std::sqrt(double(s.gx[i]) * s.gx[i] + double(s.gy[i]) * s.gy[i] + double(s.gz[i]) * s.gz[i]);
        const double d = std::fabs(s.value[i]) / g;
        if (std::isfinite(d)) worst = std::max(worst, d);
    }
    return worst;
}

}  // namespace

double largest_deviation(const Mesh& mesh, const Tape& tape, std::span<const VertexTapeRun> runs,
                         std::optional<Bounds> cap) {
    const std::size_t triangles = mesh.triangle_count();
    tbb::combinable<double> worst([] { return 0.0; });
    tbb::parallel_for(std::size_t{0}, (triangles + kChunk - 1) / kChunk, [&](std::size_t chunk) {
        const std::size_t begin = chunk * kChunk, end = std::min(triangles, begin + kChunk);
        // Points by the tape they take: their triangle's run's, or the whole tape's.
        std::vector<std::pair<const Tape*, glm::vec3>> points;
        points.reserve((end - begin) * kSamples);
        for (std::size_t t = begin; t < end; ++t) {
            const std::uint32_t* ix = &mesh.indices[3 * t];
            const glm::vec3 a = mesh.positions[ix[0]], b = mesh.positions[ix[1]], c = mesh.positions[ix[2]];
            const VertexTapeRun* run = nullptr;
            if (!runs.empty()) {
                auto after = std::upper_bound(runs.begin(), runs.end(), ix[0],
                                              [](std::uint32_t v, const VertexTapeRun& r) { return v < r.first; });
                if (after != runs.begin()) run = &*std::prev(after);
            }
            for (const glm::vec3& p : {(a + b) * 0.5f, (b + c) * 0.5f, (c + a) * 0.5f, (a + b + c) / 3.0f}) {
                const glm::dvec3 q(p);
                const bool in_run = run && glm::all(glm::greaterThanEqual(q, run->lo)) && glm::all(glm::lessThanEqual(q, run->hi));
                points.push_back({in_run ? run->tape.get() : &tape, p});
            }
        }
        std::stable_sort(points.begin(), points.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
        Samples s;
        double local = 0.0;
        for (std::size_t from = 0; from < points.size();) {
            std::size_t to = from;
            while (to < points.size() && points[to].first == points[from].first) ++to;
            s.resize(to - from);
            for (std::size_t i = from; i < to; ++i) {
                s.xs[i - from] = points[i].second.x;
                s.ys[i - from] = points[i].second.y;
                s.zs[i - from] = points[i].second.z;
            }
            local = std::max(local, worst_of(*points[from].first, cap, s, to - from));
            from = to;
        }
        worst.local() = std::max(worst.local(), local);
    });
    return worst.combine([](double x, double y) { return std::max(x, y); });
}

}  // namespace imp
