#include "mesh/collapse_samples.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <unordered_map>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include "mesh/mesh_field.hpp"

namespace imp {

namespace {

// Groups per chunk of work: enough points for full batches, few enough to spread.
constexpr std::size_t kChunk = 64;
// Inside a triangle the gradient must be within 60 degrees of its normal.
constexpr float kFacingCos = 0.5f;
constexpr std::int32_t kOnEdge = -1;

// The points of one chunk, structure of arrays, and the field's answers at them.
struct Points {
    std::vector<float> x, y, z;
    std::vector<std::uint32_t> group;   // within the chunk
    std::vector<std::int32_t> facet;    // the triangle, within the chunk, or kOnEdge
    std::vector<float> margin;          // what the deviation may peak at near it, over its own
    std::vector<float> value, gx, gy, gz;

    std::size_t count = 0;   // the points in use; the arrays only grow

    void clear() { count = 0; }
    // Room for k more points: the index of the first.
    std::size_t grow(std::size_t k) {
        const std::size_t at = count;
        count += k;
        if (count > x.size()) {
            const std::size_t capacity = std::max(count, 2 * x.size());
            for (auto* v : {&x, &y, &z, &margin, &value, &gx, &gy, &gz}) v->resize(capacity);
            group.resize(capacity);
            facet.resize(capacity);
        }
        return at;
    }
    void set(std::size_t i, glm::dvec3 p, std::uint32_t g, std::int32_t f, float m) {
        x[i] = static_cast<float>(p.x);
        y[i] = static_cast<float>(p.y);
        z[i] = static_cast<float>(p.z);
        group[i] = g;
        facet[i] = f;
        margin[i] = m;
    }
    std::size_t size() const { return count; }
    // The field's values and gradients at points [from, to).
    void evaluate(MeshField& field, std::size_t from, std::size_t to) {
        field.gradients(x.data() + from, y.data() + from, z.data() + from, to - from, value.data() + from,
                        gx.data() + from, gy.data() + from, gz.data() + from);
    }
};

struct Scratch {
    std::unordered_map<const Tape*, std::unique_ptr<MeshField>> fields;
    std::vector<MeasuredTriangle> triangles;
    std::vector<std::uint32_t> group_of;   // per triangle, within the chunk
    Points inside;    // in the box of their triangle's region's tape
    Points outside;   // elsewhere: the whole tape
    std::vector<std::uint32_t> run;   // per point inside: its run
    std::vector<glm::vec3> facets;    // unit normals of the triangles
    std::vector<float> worst;         // per group
};

bool in_box(glm::dvec3 p, const VertexTapeRun& run) {
    return glm::all(glm::greaterThanEqual(p, run.lo)) && glm::all(glm::lessThanEqual(p, run.hi));
}

// An even count, so that the midpoints, where a parabola peaks, are among the points;
// at least four where the deviation may kink.
int divisions(double length, double spacing, bool sharp) {
    const int n = std::clamp(static_cast<int>(std::ceil(length / spacing)), sharp ? 4 : 2, 8);
    return n + (n & 1);
}

// A quadratic deviation peaks at most 1 / n^2 of its peak above its values at points
// 1 / n of the way apart: the margin the points of n divisions leave. Where it may
// kink (a crease's field switching branches) it rises about linearly to its peak,
// which may lie up to 1 / n above them.
float lattice_margin(int n, bool sharp) { return 1.0f + (sharp ? 1.0f / float(n) : 1.0f / float(n * n)); }

void judge(const Points& points, std::size_t from, std::size_t to, Scratch& s) {
    for (std::size_t k = from; k < to; ++k) {
        const glm::vec3 g(points.gx[k], points.gy[k], points.gz[k]);
        const float length = glm::length(g);
        float deviation = std::fabs(points.value[k]) / length * points.margin[k];
        if (points.facet[k] != kOnEdge && !(glm::dot(g, s.facets[points.facet[k]]) >= kFacingCos * length))
            deviation = INFINITY;
        float& worst = s.worst[points.group[k]];
        // NaN (an undefined field, a vanished gradient) counts as too far.
        worst = deviation <= worst ? worst : (deviation > worst ? deviation : INFINITY);
    }
}

}  // namespace

struct TriangleSampler::Workspaces {
    tbb::enumerable_thread_specific<Scratch> scratch;
};

TriangleSampler::~TriangleSampler() = default;

TriangleSampler::TriangleSampler(const Tape& whole, std::span<const VertexTapeRun> runs, std::size_t vertex_count,
                                 const SampleLimits& limits)
    : whole_(whole), runs_(runs), run_of_(vertex_count, 0), limits_(limits),
      workspaces_(std::make_unique<Workspaces>()) {
    for (std::size_t r = 0; r < runs.size(); ++r) {
        const std::size_t end = r + 1 < runs.size() ? runs[r + 1].first : vertex_count;
        for (std::size_t v = runs[r].first; v < std::min(end, vertex_count); ++v) run_of_[v] = std::uint32_t(r);
    }
}

std::size_t TriangleSampler::measure_chunk(std::size_t first, std::size_t last, const TrianglesOf& triangles_of,
                                           std::span<const glm::vec3> positions, std::span<float> worst) const {
    Scratch& s = workspaces_->scratch.local();
    auto field_for = [&](const Tape& tape) -> MeshField& {
        std::unique_ptr<MeshField>& f = s.fields[&tape];
        if (!f) f = std::make_unique<MeshField>(tape, limits_.cap);
        return *f;
    };
    s.triangles.clear();
    s.group_of.clear();
    for (std::size_t g = first; g < last; ++g) {
        triangles_of(g, s.triangles);
        s.group_of.resize(s.triangles.size(), static_cast<std::uint32_t>(g - first));
    }
    s.inside.clear();
    s.outside.clear();
    s.run.clear();
    s.facets.clear();
    s.worst.assign(last - first, 0.0f);
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
        const MeasuredTriangle& tri = s.triangles[t];
        const std::uint32_t group = s.group_of[t];
        const glm::dvec3 c[3] = {glm::dvec3(positions[tri.corners[0]]), glm::dvec3(positions[tri.corners[1]]),
                                 glm::dvec3(positions[tri.corners[2]])};
        // A triangle lies in a box when its corners do.
        const std::uint32_t run = runs_.empty() ? 0 : run_of_[tri.region];
        const bool inside = !runs_.empty() && in_box(c[0], runs_[run]) && in_box(c[1], runs_[run]) &&
                            in_box(c[2], runs_[run]);
        Points& to = inside ? s.inside : s.outside;
        const std::int32_t facet = tri.facing ? static_cast<std::int32_t>(t) : kOnEdge;
        s.facets.push_back(glm::vec3(glm::normalize(glm::cross(c[1] - c[0], c[2] - c[0]))));
        const double longest = std::sqrt(std::max({glm::dot(c[1] - c[0], c[1] - c[0]),
                                                   glm::dot(c[2] - c[1], c[2] - c[1]),
                                                   glm::dot(c[0] - c[2], c[0] - c[2])}));
        const int n = divisions(longest, limits_.spacing, tri.sharp);
        const float margin = lattice_margin(n, tri.sharp);
        const double step = 1.0 / double(n);
        const bool centroid = n % 3 != 0;
        std::size_t at = to.grow(std::size_t((n - 1) * (n - 2) / 2) + (centroid ? 1 : 0));
        const glm::dvec3 e0 = (c[0] - c[2]) * step, e1 = (c[1] - c[2]) * step;
        for (int p = 1; p < n; ++p)
            for (int q = 1; p + q < n; ++q) to.set(at++, c[2] + e0 * double(p) + e1 * double(q), group, facet, margin);
        if (centroid) to.set(at++, (c[0] + c[1] + c[2]) / 3.0, group, facet, margin);
        for (int e = 0; e < 3; ++e) {
            if (!(tri.edges >> e & 1)) continue;
            const glm::dvec3 a = c[e], b = c[(e + 1) % 3];
            const int m = divisions(glm::length(b - a), limits_.spacing, tri.sharp);
            const float edge_margin = lattice_margin(m, tri.sharp);
            at = to.grow(std::size_t(m - 1));
            for (int k = 1; k < m; ++k) to.set(at++, a + (b - a) * (double(k) / double(m)), group, kOnEdge, edge_margin);
        }
        if (inside) s.run.resize(s.inside.size(), run);
    }
    // Points inside come in runs of one tape each.
    for (std::size_t from = 0; from < s.inside.size();) {
        std::size_t to = from;
        while (to < s.inside.size() && s.run[to] == s.run[from]) ++to;
        s.inside.evaluate(field_for(*runs_[s.run[from]].tape), from, to);
        judge(s.inside, from, to, s);
        from = to;
    }
    if (s.outside.size() > 0) {
        s.outside.evaluate(field_for(whole_), 0, s.outside.size());
        judge(s.outside, 0, s.outside.size(), s);
    }
    std::copy(s.worst.begin(), s.worst.end(), worst.begin() + std::ptrdiff_t(first));
    return s.inside.size() + s.outside.size();
}

std::size_t TriangleSampler::measure(std::size_t groups, const TrianglesOf& triangles_of,
                                     std::span<const glm::vec3> positions, std::span<float> worst) const {
    std::atomic<std::size_t> evaluated{0};
    const std::size_t chunks = (groups + kChunk - 1) / kChunk;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t chunk = r.begin(); chunk != r.end(); ++chunk) {
            const std::size_t first = chunk * kChunk;
            evaluated += measure_chunk(first, std::min(groups, first + kChunk), triangles_of, positions, worst);
        }
    }, tbb::simple_partitioner());
    return evaluated.load();
}

std::size_t TriangleSampler::measure_here(std::size_t groups, const TrianglesOf& triangles_of,
                                          std::span<const glm::vec3> positions, std::span<float> worst) const {
    std::size_t evaluated = 0;
    for (std::size_t first = 0; first < groups; first += kChunk)
        evaluated += measure_chunk(first, std::min(groups, first + kChunk), triangles_of, positions, worst);
    return evaluated;
}

}  // namespace imp
