#include "mesh/simplify.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <memory_resource>
#include <optional>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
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

// The simplifier's arrays, from one arena of huge pages: a virtual machine pays far
// more for fresh memory in small pages than for the work done in it.
template <class T>
using Scratch = std::pmr::vector<T>;

// A mesh's arrays, as the simplifier reads them.
struct MeshArrays {
    std::span<const glm::vec3> positions, normals;
    std::span<const std::uint32_t> indices;
};

// The part of a mesh that collapses may touch, numbered on its own: its vertices and
// triangles (each list increasing, into the mesh), how many triangles each of its
// vertices has outside it, which of its vertices may go, and the runs of tapes
// renumbered to its vertices.
struct MeshPart {
    explicit MeshPart(std::pmr::memory_resource* memory)
        : positions(memory), normals(memory), indices(memory), vertex_of(memory), triangle_of(memory),
          elsewhere(memory), may_go(memory) {}
    Scratch<glm::vec3> positions, normals;
    Scratch<std::uint32_t> indices;
    Scratch<std::uint32_t> vertex_of;
    Scratch<std::uint32_t> triangle_of;
    Scratch<std::uint32_t> elsewhere;
    Scratch<std::uint8_t> may_go;
    std::vector<VertexTapeRun> runs;
};

// For flat_only. A triangle is flat where one of its corners' normals is its own (to
// kFlatAngle), which holds on flat faces and on the creases between them, and nowhere
// the surface bends more than that within a triangle; a vertex is flat where all its
// triangles are. Flat vertices whose neighbours are all flat may go, so that every
// triangle a collapse makes has flat corners only: their curvature is the flat face's
// (or the crease's between flat faces), and the colours interpolated over the larger
// triangles stay right. The part is the flat vertices' triangles. Nothing, where
// under kFlatShare of the triangles have corners whose normals agree: a quick pass
// that spares curved meshes the rest.
std::optional<MeshPart> flat_part(const Mesh& mesh, std::span<const VertexTapeRun> runs,
                                  std::pmr::memory_resource* memory) {
    const float min_cos = static_cast<float>(std::cos(kFlatAngle));
    const std::size_t triangles = mesh.indices.size() / 3;
    const auto corner = [&](std::size_t t, int k) { return mesh.indices[3 * t + std::size_t(k)]; };
    const std::size_t agreeing = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, triangles, 8192), std::size_t(0),
        [&](const tbb::blocked_range<std::size_t>& r, std::size_t count) {
            for (std::size_t t = r.begin(); t != r.end(); ++t) {
                const glm::vec3 a = mesh.normals[corner(t, 0)];
                count += glm::dot(a, mesh.normals[corner(t, 1)]) >= min_cos &&
                         glm::dot(a, mesh.normals[corner(t, 2)]) >= min_cos;
            }
            return count;
        },
        std::plus<>());
    if (double(agreeing) < kFlatShare * double(triangles)) return std::nullopt;
    // Vertices with a triangle that is not flat are rough; their neighbours stay too.
    const std::size_t n = mesh.positions.size();
    Scratch<std::uint8_t> rough(n, 0, memory), stays(n, 0, memory);
    for_each_index(triangles, 8192, [&](std::size_t t) {
        const glm::vec3 a = mesh.positions[corner(t, 0)];
        const glm::vec3 cross = glm::cross(mesh.positions[corner(t, 1)] - a, mesh.positions[corner(t, 2)] - a);
        const float length = glm::length(cross);
        bool flat = false;
        for (int k = 0; k < 3 && length > 0.0f; ++k) flat |= glm::dot(cross, mesh.normals[corner(t, k)]) >= min_cos * length;
        if (flat) return;
        for (int k = 0; k < 3; ++k) std::atomic_ref<std::uint8_t>(rough[corner(t, k)]).store(1, std::memory_order_relaxed);
    });
    for_each_index(triangles, 8192, [&](std::size_t t) {
        if (!rough[corner(t, 0)] && !rough[corner(t, 1)] && !rough[corner(t, 2)]) return;
        for (int k = 0; k < 3; ++k) std::atomic_ref<std::uint8_t>(stays[corner(t, k)]).store(1, std::memory_order_relaxed);
    });
    constexpr std::uint32_t kOut = UINT32_MAX;
    Scratch<std::uint32_t> id(n, kOut, memory);   // in the part
    MeshPart part(memory);
    part.triangle_of.reserve(triangles);   // only what is written is touched
    part.vertex_of.reserve(n);
    for (std::size_t t = 0; t < triangles; ++t) {
        if (rough[corner(t, 0)] && rough[corner(t, 1)] && rough[corner(t, 2)]) continue;
        part.triangle_of.push_back(std::uint32_t(t));
        for (int k = 0; k < 3; ++k) id[corner(t, k)] = 0;
    }
    for (std::uint32_t v = 0; v < n; ++v) {
        if (id[v] == kOut) continue;
        id[v] = std::uint32_t(part.vertex_of.size());
        part.vertex_of.push_back(v);
    }
    const std::size_t count = part.vertex_of.size();
    part.positions.resize(count);
    part.normals.resize(count);
    part.may_go.resize(count);
    for (std::size_t p = 0; p < count; ++p) {
        part.positions[p] = mesh.positions[part.vertex_of[p]];
        part.normals[p] = mesh.normals[part.vertex_of[p]];
        part.may_go[p] = !stays[part.vertex_of[p]];
    }
    part.indices.reserve(3 * part.triangle_of.size());
    for (const std::uint32_t t : part.triangle_of)
        for (int k = 0; k < 3; ++k) part.indices.push_back(id[corner(t, k)]);
    part.elsewhere.assign(count, 0);
    for (std::size_t t = 0, next = 0; t < triangles; ++t) {
        if (next < part.triangle_of.size() && part.triangle_of[next] == t) {
            ++next;
            continue;
        }
        for (int k = 0; k < 3; ++k)
            if (id[corner(t, k)] != kOut) ++part.elsewhere[id[corner(t, k)]];
    }
    // Each run starts at its first vertex in the part; runs with none there go.
    for (std::size_t r = 0; r < runs.size(); ++r) {
        const auto at = [&](std::size_t k) {
            return std::uint32_t(std::lower_bound(part.vertex_of.begin(), part.vertex_of.end(), runs[k].first) -
                                 part.vertex_of.begin());
        };
        const std::uint32_t first = at(r), end = r + 1 < runs.size() ? at(r + 1) : std::uint32_t(count);
        if (end <= first) continue;
        part.runs.push_back(runs[r]);
        part.runs.back().first = first;
    }
    return part;
}

class Simplifier {
public:
    // `elsewhere` as CornerTable's; `may_go`, where given, says which vertices may go.
    Simplifier(const MeshArrays& mesh, std::span<const VertexTapeRun> runs, std::span<const std::uint32_t> elsewhere,
               std::span<const std::uint8_t> may_go, const Tape& tape, const SimplifyOptions& options,
               std::pmr::memory_resource* memory)
        : mesh_(mesh), options_(options), may_go_(may_go), memory_(memory),
          table_(mesh.indices, mesh.positions.size(), elsewhere, memory),
          sampler_(tape, runs, mesh.positions.size(), SampleLimits{kSpacingInCells * options.cell, options.cap}),
          features_(memory), planar_(memory), crease_(memory), bound_(memory), state_(memory), excluded_(memory),
          excluded_count_(memory), mark_(memory), queued_(memory) {
        const std::size_t n = mesh.positions.size();
        features_.resize(n);
        planar_.assign(n, 1);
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
        return report;
    }

    // The mesh as the collapses left it.
    const CornerTable& table() const { return table_; }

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
        m.keep_bands = options_.flat_only;
        return m;
    }

    static void add(const Region& r, SimplifyReport& report) {
        report.collapses += r.collapses;
        report.points_evaluated += r.points;
    }

    // Features; every vertex but the corners starts active.
    void classify() {
        for_each_index(vertex_count(), 1024, [&](std::size_t u) {
            const VertexClass c = classify_vertex(std::uint32_t(u), table_, positions());
            features_[u] = c.feature;
            crease_[u] = c.crease_neighbours;
            planar_[u] = (!options_.flat_only || c.planar) && (may_go_.empty() || may_go_[u]);
            if (table_.valence(std::uint32_t(u)) == 0) state_[u] = State::gone;
            else if (!may_go(std::uint32_t(u))) state_[u] = State::dormant;
        });
    }

    // Corners stay, and in flat_only mode all but the flat vertices that may go.
    bool may_go(std::uint32_t u) const { return features_[u] != VertexFeature::corner && planar_[u]; }

    // A bound on how far each triangle strays from the surface. For those the mesher
    // made on smooth parts, from the curvature their corners' normals show (the
    // sagitta of their edges, and a third more inside, as a quadratic surface gives);
    // the field measures those with a corner on a sharp feature.
    void bound_mesher_triangles(SimplifyReport& report) {
        const std::size_t n = table_.triangle_count();
        const std::span<const std::uint32_t> corners = table_.corners();
        bound_.resize(n);
        Scratch<std::uint8_t> sharp(n, 0, memory_);
        for_each_index(n, 4096, [&](std::size_t t) {
            float sagitta = 0.0f;
            // Only triangles around a vertex that may go are ever read.
            bool read = false;
            for (int k = 0; k < 3; ++k) read |= may_go(corners[3 * t + k]);
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = corners[3 * t + k], b = corners[3 * t + (k + 1) % 3];
                sharp[t] |= read && features_[a] != VertexFeature::smooth ? 1 : 0;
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
        Scratch<std::uint32_t> region_of(vertex_count(), memory_);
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
        Scratch<std::uint32_t> members(first[count], memory_);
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
        if (state_[w] == State::dormant && may_go(w)) state_[w] = State::active;
        if (state_[w] == State::active) enqueue(r, w);
    }

    MeshArrays mesh_;
    const SimplifyOptions& options_;
    std::span<const std::uint8_t> may_go_;
    std::pmr::memory_resource* memory_;
    CornerTable table_;
    TriangleSampler sampler_;
    Scratch<VertexFeature> features_;
    Scratch<std::uint8_t> planar_;   // flat_only: its triangles in one or two planes, and it may go
    Scratch<std::array<std::uint32_t, 2>> crease_;
    Scratch<float> bound_;   // per triangle: how far it may stray from the surface
    Scratch<State> state_;
    Scratch<std::array<std::uint32_t, kMaxExcluded>> excluded_;
    Scratch<std::uint8_t> excluded_count_;
    Scratch<std::uint64_t> mark_;   // the lock that holds it
    Scratch<std::uint8_t> queued_;  // in its region's queue
};

// Writes what `table` left of `part` (none: the whole mesh) back into the mesh, in
// place: the vertices left, in their order, and the triangles left, in theirs, the
// part's as the table has them now.
void put_back(Mesh& mesh, std::vector<VertexTapeRun>& runs, const CornerTable& table, const MeshPart* part,
              std::pmr::memory_resource* memory) {
    const std::size_t n = mesh.positions.size(), triangles = mesh.indices.size() / 3;
    const auto vertex_of = [&](std::uint32_t v) { return part ? part->vertex_of[v] : v; };
    Scratch<std::uint8_t> gone(n, 0, memory);
    const std::size_t table_vertices = part ? part->vertex_of.size() : n;
    for (std::uint32_t v = 0; v < table_vertices; ++v)
        if (table.valence(v) == 0) gone[vertex_of(v)] = 1;
    Scratch<std::uint32_t> new_id(n + 1, 0, memory);   // vertices kept before each
    for (std::size_t v = 0; v < n; ++v) new_id[v + 1] = new_id[v] + (gone[v] ? 0 : 1);
    for (std::size_t v = 0; v < n; ++v) {
        if (gone[v]) continue;
        mesh.positions[new_id[v]] = mesh.positions[v];
        mesh.normals[new_id[v]] = mesh.normals[v];
    }
    mesh.positions.resize(new_id[n]);
    mesh.normals.resize(new_id[n]);
    // Per triangle of the table's, its row there, or none once it died.
    constexpr std::uint32_t kDied = UINT32_MAX;
    Scratch<std::uint32_t> row(table.triangle_count(), kDied, memory);
    for (std::uint32_t t = 0; t < table.triangle_count(); ++t)
        if (table.live(t)) row[table.input_triangle(t)] = t;
    const std::span<const std::uint32_t> corners = table.corners();
    std::size_t to = 0, next = 0;   // next: the part's next triangle
    for (std::size_t t = 0; t < triangles; ++t) {
        const bool in_table = !part || (next < part->triangle_of.size() && part->triangle_of[next] == t);
        if (!in_table) {
            for (int c = 0; c < 3; ++c) mesh.indices[to++] = new_id[mesh.indices[3 * t + std::size_t(c)]];
            continue;
        }
        const std::uint32_t r = row[part ? next++ : t];
        if (r == kDied) continue;
        for (int c = 0; c < 3; ++c) mesh.indices[to++] = new_id[vertex_of(corners[3 * std::size_t(r) + std::size_t(c)])];
    }
    mesh.indices.resize(to);
    // Each run starts at the first vertex kept from it; runs left empty go.
    std::vector<VertexTapeRun> kept;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        const std::uint32_t first = new_id[std::min<std::size_t>(runs[r].first, n)];
        const std::uint32_t end = r + 1 < runs.size() ? new_id[std::min<std::size_t>(runs[r + 1].first, n)] : new_id[n];
        if (end <= first) continue;
        kept.push_back(runs[r]);
        kept.back().first = first;
    }
    runs = std::move(kept);
}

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
    SimplifyReport report = arena.execute([&] {
        HugePageArena memory;
        if (!options.flat_only) {
            Simplifier simplifier({mesh.positions, mesh.normals, mesh.indices}, runs, {}, {}, tape, options, &memory);
            const SimplifyReport done = simplifier.run();
            put_back(mesh, runs, simplifier.table(), nullptr, &memory);
            return done;
        }
        const std::optional<MeshPart> part = flat_part(mesh, runs, &memory);
        if (!part) return SimplifyReport{};
        Simplifier simplifier({part->positions, part->normals, part->indices}, part->runs, part->elsewhere,
                              part->may_go, tape, options, &memory);
        const SimplifyReport done = simplifier.run();
        put_back(mesh, runs, simplifier.table(), &*part, &memory);
        return done;
    });
    report.seconds = watch.seconds();
    return report;
}

}  // namespace imp
