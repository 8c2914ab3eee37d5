#include "mesh/simplify.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "base/huge_pages.hpp"
#include "base/stopwatch.hpp"
#include "mesh/collapse_rules.hpp"
#include "mesh/collapse_samples.hpp"
#include "mesh/corner_table.hpp"

namespace imp {

namespace {

// Points on a triangle the field measures lie at most a cell apart (on triangles up to
// eight cells across): the mesher resolves nothing finer.
constexpr double kSpacingInCells = 1.0;
// Targets a vertex's collapse failed the field for, left out until its fan changes.
constexpr int kMaxExcluded = 3;
// The regions simplified apart, on all cores, are cubes this many cells wide; the
// passes shift them by half of that, so what lay on a region's border lies inside one.
constexpr double kRegionCells = 64.0;
constexpr int kRegionPasses = 2;
// Collapses measured together: enough points for full batches of the evaluator.
constexpr std::size_t kBatch = 16;
// See simplify_region.
constexpr std::uint32_t kInterleave = 7;

[[noreturn]] void fail(const char* what) { throw std::invalid_argument(std::string("simplify: ") + what); }

template <typename Body>
void for_each_index(std::size_t n, std::size_t grain, const Body& body) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t k = r.begin(); k != r.end(); ++k) body(k);
    });
}

enum class State : std::uint8_t {
    active,    // looks for a collapse
    dormant,   // has none until its fan changes
    gone,      // collapsed away, or never had triangles
};

// A collapse found for a vertex.
struct Attempt {
    std::uint32_t u = 0;
    Fan fan;               // u's, when it was found
    Collapse collapse;
    float bound = 0.0f;    // how far its new triangles may stray
};

// The vertices one thread simplifies: where it may collapse (none: anywhere), and its
// work.
struct Region {
    std::span<const std::uint32_t> region_of;
    std::uint32_t id = 0;
    std::uint64_t stamp = 0;   // its locks are marks from this on
    std::uint64_t lock = 0;    // the mark of the fans locked now
    std::vector<std::uint32_t> queue;   // vertices to look at, from head on
    std::size_t head = 0;
    std::vector<Attempt> pending;       // collapses waiting for the field
    std::vector<std::uint32_t> blocked; // vertices whose fans met a locked one
    std::vector<float> worst;
    std::size_t collapses = 0;
    std::size_t points = 0;
};

class Simplifier {
public:
    Simplifier(Mesh& mesh, std::vector<VertexTapeRun>& runs, const Tape& tape, const SimplifyOptions& options)
        : mesh_(mesh), runs_(runs), options_(options), table_(mesh.indices, mesh.positions.size()),
          sampler_(tape, runs, mesh.positions.size(), SampleLimits{kSpacingInCells * options.cell, options.cap}) {
        const std::size_t n = mesh.positions.size();
        features_.resize(n);
        crease_.resize(n);
        state_.assign(n, State::active);
        excluded_.resize(n);
        excluded_count_.assign(n, 0);
        mark_.assign(n, 0);
        queued_.assign(n, 0);
    }

    SimplifyReport run() {
        SimplifyReport report;
        classify();
        bound_mesher_triangles(report);
        for (int pass = 0; pass < kRegionPasses; ++pass) simplify_in_regions(pass, report);
        // What the regions' borders held back, on one thread: by now a small part.
        Region everywhere;
        everywhere.stamp = std::uint64_t(kRegionPasses + 1) << 32;
        for (std::uint32_t u = 0; u < vertex_count(); ++u)
            if (state_[u] == State::active) everywhere.queue.push_back(u);
        simplify_region(everywhere);
        add(everywhere, report);
        compact();
        return report;
    }

private:
    std::size_t vertex_count() const { return mesh_.positions.size(); }
    std::span<const glm::vec3> positions() const { return {mesh_.positions.data(), mesh_.positions.size()}; }

    CollapseMesh view(const Region& r) const {
        CollapseMesh m;
        m.positions = positions();
        m.normals = {mesh_.normals.data(), mesh_.normals.size()};
        m.table = &table_;
        m.features = features_;
        m.crease_neighbours = crease_;
        m.tolerance = options_.tolerance;
        m.cell = options_.cell;
        m.region_of = r.region_of;
        m.region = r.id;
        return m;
    }

    static void add(const Region& r, SimplifyReport& report) {
        report.collapses += r.collapses;
        report.points_evaluated += r.points;
    }

    // Features; every vertex but the corners starts active.
    void classify() {
        for_each_index(vertex_count(), 1024, [&](std::size_t u) {
            classify_vertex(std::uint32_t(u), table_, positions(), features_[u], crease_[u]);
            if (table_.valence(std::uint32_t(u)) == 0) state_[u] = State::gone;
            else if (features_[u] == VertexFeature::corner) state_[u] = State::dormant;
        });
    }

    // A bound on how far each triangle strays from the surface. For those the mesher
    // made on smooth parts, from the curvature their corners' normals show (the
    // sagitta of their edges, and a third more inside, as a quadratic surface gives);
    // the field measures those with a corner on a sharp feature.
    void bound_mesher_triangles(SimplifyReport& report) {
        const std::size_t n = table_.triangle_count();
        const std::span<const std::uint32_t> corners = table_.corners();
        bound_.resize(n);
        HugePageVector<std::uint8_t> sharp(n, 0);
        for_each_index(n, 4096, [&](std::size_t t) {
            float sagitta = 0.0f;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = corners[3 * t + k], b = corners[3 * t + (k + 1) % 3];
                sharp[t] |= features_[a] != VertexFeature::smooth ? 1 : 0;
                const glm::vec3 chord = mesh_.positions[b] - mesh_.positions[a];
                sagitta = std::max(sagitta, std::fabs(glm::dot(chord, mesh_.normals[a] - mesh_.normals[b])) / 8.0f);
            }
            bound_[t] = sagitta * (4.0f / 3.0f);
        });
        std::vector<std::uint32_t> measured;
        for (std::size_t t = 0; t < n; ++t)
            if (sharp[t]) measured.push_back(static_cast<std::uint32_t>(t));
        std::vector<float> worst(measured.size());
        report.points_evaluated += sampler_.measure(
            measured.size(),
            [&](std::size_t k, std::vector<MeasuredTriangle>& out) {
                const std::uint32_t* c = &corners[3 * std::size_t(measured[k])];
                out.push_back({{c[0], c[1], c[2]}, 7, c[0], false, true});
            },
            positions(), worst);
        for (std::size_t k = 0; k < measured.size(); ++k) bound_[measured[k]] = worst[k];
    }

    // The mesh cut into cubes, each simplified on its own, on all cores: a collapse
    // there reads and writes only triangles whose corners all lie in its cube, so the
    // cubes cannot disturb one another, and work on memory their threads keep close.
    void simplify_in_regions(int pass, SimplifyReport& report) {
        const double size = kRegionCells * options_.cell;
        glm::dvec3 lo(INFINITY), hi(-INFINITY);
        for (const glm::vec3& p : mesh_.positions) {
            lo = glm::min(lo, glm::dvec3(p));
            hi = glm::max(hi, glm::dvec3(p));
        }
        lo -= glm::dvec3(0.5 * size * pass);
        const glm::ivec3 cubes = glm::ivec3(glm::floor((hi - lo) / size)) + 1;
        HugePageVector<std::uint32_t> region_of(vertex_count());
        for (std::size_t v = 0; v < vertex_count(); ++v) {
            const glm::ivec3 c = glm::clamp(glm::ivec3(glm::floor((glm::dvec3(mesh_.positions[v]) - lo) / size)),
                                            glm::ivec3(0), cubes - 1);
            region_of[v] = std::uint32_t((c.z * cubes.y + c.y) * cubes.x + c.x);
        }
        // The active vertices of each cube, in order.
        const std::size_t count = std::size_t(cubes.x) * std::size_t(cubes.y) * std::size_t(cubes.z);
        std::vector<std::uint32_t> first(count + 1, 0);
        for (std::size_t v = 0; v < vertex_count(); ++v)
            if (state_[v] == State::active) ++first[region_of[v] + 1];
        for (std::size_t c = 0; c < count; ++c) first[c + 1] += first[c];
        HugePageVector<std::uint32_t> members(first[count]);
        {
            std::vector<std::uint32_t> at(first.begin(), first.end() - 1);
            for (std::uint32_t v = 0; v < vertex_count(); ++v)
                if (state_[v] == State::active) members[at[region_of[v]]++] = v;
        }
        std::vector<std::uint32_t> busy;
        for (std::uint32_t c = 0; c < count; ++c)
            if (first[c + 1] > first[c]) busy.push_back(c);
        std::vector<Region> done(busy.size());
        for_each_index(busy.size(), 1, [&](std::size_t k) {
            const std::uint32_t c = busy[k];
            Region& region = done[k];
            region.region_of = region_of;
            region.id = c;
            region.stamp = std::uint64_t(pass + 1) << 32;
            // Only vertices whose fans lie inside may go: the others keep for a later pass.
            Fan fan;
            for (std::uint32_t at = first[c]; at < first[c + 1]; ++at) {
                const std::uint32_t u = members[at];
                bool inside = table_.fan(u, fan);
                for (int i = 0; inside && i < fan.size; ++i) inside = region_of[fan.at[i]] == c;
                if (inside) region.queue.push_back(u);
            }
            simplify_region(region);
        });
        for (const Region& r : done) add(r, report);
    }

    // The region's collapses, one vertex at a time as they come: in vertex order (which
    // keeps the work on nearby memory: the mesher numbers vertices brick by brick),
    // then as their fans change. A collapse the old triangles' bounds vouch for is made
    // at once. One the field must measure waits in a batch, its closed fan locked so
    // that nothing changes what its rules read, until the batch is full or nothing else
    // can go; then the batch is measured together, and those that pass are made.
    void simplify_region(Region& r) {
        const CollapseMesh m = view(r);
        const float tolerance = static_cast<float>(options_.tolerance);
        r.lock = r.stamp + 1;
        // Vertices one after another in the queue are seldom neighbours, whose
        // collapses would wait on one another: every seventh first, then the next.
        std::stable_sort(r.queue.begin(), r.queue.end(),
                         [](std::uint32_t a, std::uint32_t b) { return a % kInterleave < b % kInterleave; });
        for (const std::uint32_t u : r.queue) queued_[u] = 1;
        while (true) {
            if (r.head == r.queue.size() || r.pending.size() == kBatch) {
                if (r.pending.empty()) break;
                flush(r);
                continue;
            }
            const std::uint32_t u = r.queue[r.head++];
            queued_[u] = 0;
            if (state_[u] != State::active) continue;
            Attempt a;
            a.u = u;
            if (!table_.fan(u, a.fan)) {
                state_[u] = State::dormant;
                continue;
            }
            bool inside = true;
            for (int i = 0; i < a.fan.size && !r.region_of.empty(); ++i) inside &= r.region_of[a.fan.at[i]] == r.id;
            if (!inside) continue;   // for a later pass
            bool free = mark_[u] != r.lock;
            for (int i = 0; i < a.fan.size; ++i) free &= mark_[a.fan.at[i]] != r.lock;
            if (!free) {
                r.blocked.push_back(u);
                continue;
            }
            a.collapse = find_collapse(u, a.fan, m, {excluded_[u].data(), excluded_count_[u]});
            if (a.collapse.target == kNoVertex) {
                state_[u] = State::dormant;
                continue;
            }
            a.bound = fan_bound(a.fan) + static_cast<float>(a.collapse.height);
            if (a.bound <= tolerance) {
                make(r, a);
                continue;
            }
            mark_[u] = r.lock;
            for (int i = 0; i < a.fan.size; ++i) mark_[a.fan.at[i]] = r.lock;
            r.pending.push_back(a);
        }
        r.queue = {};
    }

    void enqueue(Region& r, std::uint32_t u) {
        if (queued_[u]) return;
        queued_[u] = 1;
        r.queue.push_back(u);
    }

    // The waiting collapses measured together; those within the tolerance are made,
    // the others try another target, or sleep after a few.
    void flush(Region& r) {
        const CollapseMesh m = view(r);
        const float tolerance = static_cast<float>(options_.tolerance);
        r.worst.resize(r.pending.size());
        r.points += sampler_.measure_here(
            r.pending.size(),
            [&](std::size_t i, std::vector<MeasuredTriangle>& out) {
                const Attempt& a = r.pending[i];
                collapse_triangles(a.u, a.fan, a.collapse.j, m, out);
            },
            positions(), r.worst);
        ++r.lock;   // unlocks their fans
        for (std::size_t i = 0; i < r.pending.size(); ++i) {
            Attempt& a = r.pending[i];
            if (r.worst[i] <= tolerance) {
                // Within the tolerance at the points, and the old edges as their triangles were.
                a.bound = std::max(r.worst[i], fan_bound(a.fan));
                make(r, a);
            } else if (excluded_count_[a.u] < kMaxExcluded) {
                excluded_[a.u][excluded_count_[a.u]++] = a.collapse.target;
                enqueue(r, a.u);
            } else {
                state_[a.u] = State::dormant;
            }
        }
        r.pending.clear();
        for (const std::uint32_t u : r.blocked) enqueue(r, u);
        r.blocked.clear();
    }

    float fan_bound(const Fan& fan) const {
        float worst = 0.0f;
        for (int i = 0; i < fan.size; ++i) worst = std::max(worst, bound_[fan.corner[i] / 3]);
        return worst;
    }

    // Collapses u into its target; u's neighbours, whose fans changed, forget the
    // targets that failed them and look again.
    void make(Region& r, const Attempt& a) {
        const std::uint32_t u = a.u, v = a.collapse.target;
        for (int i = 0; i < a.fan.size; ++i) bound_[a.fan.corner[i] / 3] = a.bound;
        table_.collapse(u, a.fan, a.collapse.j);
        if (features_[u] == VertexFeature::crease) {
            // The crease w - u - v becomes w - v.
            const std::uint32_t w = crease_[u][0] == v ? crease_[u][1] : crease_[u][0];
            for (const auto& [end, to] : {std::pair{v, w}, std::pair{w, v}}) {
                if (features_[end] != VertexFeature::crease) continue;
                for (std::uint32_t& x : crease_[end])
                    if (x == u) x = to;
            }
        }
        state_[u] = State::gone;
        ++r.collapses;
        for (int i = 0; i < a.fan.size; ++i) wake(r, a.fan.at[i]);
    }

    void wake(Region& r, std::uint32_t w) {
        excluded_count_[w] = 0;
        if (state_[w] == State::dormant && features_[w] != VertexFeature::corner) state_[w] = State::active;
        if (state_[w] == State::active) enqueue(r, w);
    }

    void compact() {
        const std::size_t n = vertex_count();
        std::vector<std::uint32_t> new_id(n + 1, 0);   // kept vertices before each
        for (std::size_t v = 0; v < n; ++v) new_id[v + 1] = new_id[v] + (table_.valence(std::uint32_t(v)) > 0 ? 1 : 0);
        Mesh out;
        out.positions.resize(new_id[n]);
        out.normals.resize(new_id[n]);
        for (std::size_t v = 0; v < n; ++v) {
            if (new_id[v + 1] == new_id[v]) continue;
            out.positions[new_id[v]] = mesh_.positions[v];
            out.normals[new_id[v]] = mesh_.normals[v];
        }
        // The triangles left, in their input order.
        const std::span<const std::uint32_t> corners = table_.corners();
        const std::size_t triangles = table_.triangle_count();
        std::vector<std::uint32_t> place(triangles + 1, 0);
        for (std::uint32_t t = 0; t < triangles; ++t)
            if (table_.live(t)) place[table_.input_triangle(t) + 1] = 1;
        for (std::size_t t = 0; t < triangles; ++t) place[t + 1] += place[t];
        out.indices.resize(3 * std::size_t(place[triangles]));
        for (std::uint32_t t = 0; t < triangles; ++t) {
            if (!table_.live(t)) continue;
            const std::size_t to = place[table_.input_triangle(t)];
            for (int c = 0; c < 3; ++c) out.indices[3 * to + c] = new_id[corners[3 * std::size_t(t) + c]];
        }
        mesh_ = std::move(out);
        // Each run starts at the first vertex kept from it; runs left empty go.
        std::vector<VertexTapeRun> runs;
        for (std::size_t r = 0; r < runs_.size(); ++r) {
            const std::uint32_t first = new_id[std::min<std::size_t>(runs_[r].first, n)];
            const std::uint32_t end = r + 1 < runs_.size() ? new_id[std::min<std::size_t>(runs_[r + 1].first, n)]
                                                           : new_id[n];
            if (end <= first) continue;
            runs.push_back(runs_[r]);
            runs.back().first = first;
        }
        runs_ = std::move(runs);
    }

    Mesh& mesh_;
    std::vector<VertexTapeRun>& runs_;
    const SimplifyOptions& options_;
    CornerTable table_;
    TriangleSampler sampler_;
    HugePageVector<VertexFeature> features_;
    HugePageVector<std::array<std::uint32_t, 2>> crease_;
    HugePageVector<float> bound_;   // per triangle: how far it may stray from the surface
    HugePageVector<State> state_;
    HugePageVector<std::array<std::uint32_t, kMaxExcluded>> excluded_;
    HugePageVector<std::uint8_t> excluded_count_;
    HugePageVector<std::uint64_t> mark_;   // the lock that holds it
    HugePageVector<std::uint8_t> queued_;  // in its region's queue
};

}  // namespace

SimplifyReport simplify_mesh(Mesh& mesh, std::vector<VertexTapeRun>& runs, const Tape& tape,
                             const SimplifyOptions& options) {
    if (!(options.tolerance >= 0.0) || !std::isfinite(options.tolerance))
        fail("the tolerance must be a finite number, 0 or more");
    if (options.threads < 0) fail("the thread count must not be negative");
    if (options.tolerance == 0.0 || mesh.indices.empty()) return {};
    if (mesh.normals.size() != mesh.positions.size()) fail("the mesh must have a normal for every vertex");
    if (!(options.cell > 0.0) || !std::isfinite(options.cell)) fail("the cell size must be a positive number");
    const Stopwatch watch;
    const int cores = tbb::info::default_concurrency();
    tbb::task_arena arena(options.threads > 0 ? std::min(options.threads, cores) : cores);
    SimplifyReport report = arena.execute([&] { return Simplifier(mesh, runs, tape, options).run(); });
    report.seconds = watch.seconds();
    return report;
}

}  // namespace imp
