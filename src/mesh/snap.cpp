#include "mesh/snap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory_resource>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include "base/huge_pages.hpp"

namespace imp {

namespace {

constexpr std::uint32_t kDropped = std::numeric_limits<std::uint32_t>::max();

// The index of the grid plane nearest to coordinate c along an axis.
std::int64_t nearest_plane(const Grid& grid, int axis, double c) {
    const double u = std::floor((c - grid.origin[axis]) / grid.cell);
    const std::int64_t i = u < 0.0 ? 0 : std::min<std::int64_t>(static_cast<std::int64_t>(
                                                std::min(u, double(grid.cells[axis]))), grid.cells[axis] - 1);
    return c - grid.coordinate(axis, i) <= grid.coordinate(axis, i + 1) - c ? i : i + 1;
}

// A vertex within reach of a grid point.
struct Near {
    std::uint64_t point;   // the grid point, as edge_key names it
    std::uint32_t vertex;
    float distance;
    bool operator<(const Near& o) const { return point != o.point ? point < o.point : vertex < o.vertex; }
};

// In blocks of vertices, counted first and then written into one array from huge
// pages: growing arrays per thread, or an array of fresh small pages, cost more in page
// faults than the pass itself. In vertex order, then sorted by point.
class NearGridPoints {
public:
    NearGridPoints(const Mesh& mesh, const Grid& grid, double reach)
        : mesh_(mesh), grid_(grid), reach_(reach), reach_cells_(reach / grid.cell), per_cell_(1.0 / grid.cell) {}

    std::pmr::vector<Near> find(std::pmr::memory_resource& memory) const {
        const std::size_t n = mesh_.positions.size(), blocks = (n + kBlock - 1) / kBlock;
        std::vector<std::size_t> start(blocks + 1, 0);
        tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
            visit(b, [&](const Near&) { ++start[b + 1]; });
        });
        for (std::size_t b = 0; b < blocks; ++b) start[b + 1] += start[b];
        std::pmr::vector<Near> near(start[blocks], &memory);
        tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
            std::size_t at = start[b];
            visit(b, [&](const Near& found) { near[at++] = found; });
        });
        // Most are alone at their point: a face on a grid plane puts one vertex next to
        // each grid point of the face.
        tbb::parallel_sort(near.begin(), near.end());
        return near;
    }

private:
    static constexpr std::size_t kBlock = std::size_t{1} << 14;

    template <class Found>
    void visit(std::size_t block, Found found) const {
        const std::size_t end = std::min(mesh_.positions.size(), (block + 1) * kBlock);
        for (std::size_t v = block * kBlock; v < end; ++v) {
            const glm::dvec3 p(mesh_.positions[v]);
            // First in cells from the origin, which is exact but for the last cell
            // (thicker or thinner than the rest): most vertices are far from any point.
            // u >= -0.5 inside the grid, so truncating u + 0.5 rounds (without libm).
            const glm::dvec3 u = (p - grid_.origin) * per_cell_;
            const glm::dvec3 off = u - glm::dvec3(glm::i64vec3(u + 0.5));
            const bool last = u.x > double(grid_.cells[0] - 1) || u.y > double(grid_.cells[1] - 1) ||
                              u.z > double(grid_.cells[2] - 1);
            if (!last && glm::dot(off, off) >= 1.0001 * reach_cells_ * reach_cells_) continue;
            std::int64_t at[3];
            glm::dvec3 offset;
            for (int a = 0; a < 3; ++a) {
                at[a] = nearest_plane(grid_, a, p[a]);
                offset[a] = p[a] - grid_.coordinate(a, at[a]);
            }
            const double d = glm::length(offset);
            if (d < reach_)
                found(Near{edge_key(at[0], at[1], at[2], 0), static_cast<std::uint32_t>(v), static_cast<float>(d)});
        }
    }

    const Mesh& mesh_;
    const Grid& grid_;
    double reach_, reach_cells_, per_cell_;
};

// The vertices near one grid point, nearest first, and the triangles that use them.
struct Crowd {
    std::vector<std::uint32_t> members;
    std::vector<std::uint32_t> triangles;
};

std::vector<Crowd> crowds_of(const Mesh& mesh, const std::pmr::vector<Near>& near, std::pmr::memory_resource& memory) {
    std::vector<Crowd> crowds;
    // (vertex, crowd), sorted by vertex, for the pass over the triangles.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> crowd_of;
    for (std::size_t i = 0; i < near.size();) {
        std::size_t j = i;
        while (j < near.size() && near[j].point == near[i].point) ++j;
        if (j - i >= 2) {
            // The nearest to the point first (the lowest index among equals): it stays.
            const auto first = near.begin() + i, last = near.begin() + j;
            const auto nearest =
                std::min_element(first, last, [](const Near& a, const Near& b) { return a.distance < b.distance; });
            Crowd c;
            c.members.push_back(nearest->vertex);
            for (auto k = first; k != last; ++k)
                if (k != nearest) c.members.push_back(k->vertex);
            for (std::uint32_t v : c.members) crowd_of.emplace_back(v, static_cast<std::uint32_t>(crowds.size()));
            crowds.push_back(std::move(c));
        }
        i = j;
    }
    if (crowds.empty()) return crowds;
    std::sort(crowd_of.begin(), crowd_of.end());

    // Bytes, not bits: the pass below reads one per corner of every triangle.
    std::pmr::vector<std::uint8_t> crowded(mesh.positions.size(), 0, &memory);
    for (const auto& [v, c] : crowd_of) crowded[v] = 1;
    tbb::enumerable_thread_specific<std::vector<std::pair<std::uint32_t, std::uint32_t>>> uses;
    const std::size_t triangles = mesh.triangle_count();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangles, 1 << 14),
                      [&](const tbb::blocked_range<std::size_t>& range) {
        auto& mine = uses.local();
        for (std::size_t t = range.begin(); t != range.end(); ++t) {
            const std::uint32_t* corners = &mesh.indices[3 * t];
            if (!(crowded[corners[0]] | crowded[corners[1]] | crowded[corners[2]])) continue;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = corners[k];
                if (!crowded[v]) continue;
                const auto it = std::lower_bound(crowd_of.begin(), crowd_of.end(), std::make_pair(v, 0u));
                mine.emplace_back(it->second, static_cast<std::uint32_t>(t));
            }
        }
    });
    std::vector<std::pair<std::uint32_t, std::uint32_t>> all;
    for (auto& mine : uses) all.insert(all.end(), mine.begin(), mine.end());
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    for (const auto& [c, t] : all) crowds[c].triangles.push_back(t);
    return crowds;
}

// Merges a crowd into its first member, adding the triangles that vanish to `dropped`,
// if the mesh stays a manifold there; otherwise changes nothing and returns false.
class CrowdMerge {
public:
    CrowdMerge(Mesh& mesh, const Crowd& crowd) : mesh_(mesh), crowd_(crowd) {}

    bool run(std::vector<std::uint32_t>& dropped) {
        if (!plan()) return false;
        const std::uint32_t keep = crowd_.members.front();
        for (std::uint32_t t : kept_) {
            for (int k = 0; k < 3; ++k) {
                std::uint32_t& v = mesh_.indices[3 * t + k];
                if (member(v)) v = keep;
            }
        }
        for (std::uint32_t t : dropped_) {
            for (int k = 0; k < 3; ++k) mesh_.indices[3 * t + k] = kDropped;
            dropped.push_back(t);
        }
        return true;
    }

private:
    bool member(std::uint32_t v) const {
        return std::find(crowd_.members.begin(), crowd_.members.end(), v) != crowd_.members.end();
    }

    using Edge = std::pair<std::uint32_t, std::uint32_t>;

    // Sorts the crowd's triangles into those that vanish (two or more corners in the
    // crowd) and those that keep one corner, and checks what merging would leave.
    bool plan() {
        std::vector<Edge> link;           // the fan's outer edges, a -> b in the triangles' order
        std::vector<Edge> edges_before;   // the edges at the crowd, once per triangle using them
        std::vector<std::uint32_t> others;   // the vertices around the crowd
        for (std::uint32_t t : crowd_.triangles) {
            const std::uint32_t* v = &mesh_.indices[3 * t];
            if (v[0] == kDropped) continue;   // another crowd dropped it
            int inside = 0, first = 0;
            for (int k = 0; k < 3; ++k) {
                if (member(v[k])) {
                    if (inside++ == 0) first = k;
                } else {
                    others.push_back(v[k]);
                }
                const std::uint32_t a = v[k], b = v[(k + 1) % 3];
                if (member(a) || member(b)) edges_before.emplace_back(std::min(a, b), std::max(a, b));
            }
            if (inside >= 2) {
                dropped_.push_back(t);
            } else {
                kept_.push_back(t);
                link.emplace_back(v[(first + 1) % 3], v[(first + 2) % 3]);
            }
        }
        sort_unique(others);
        std::sort(edges_before.begin(), edges_before.end());
        // An edge used by one triangle lies on the mesh's boundary.
        bool boundary = false;
        for (std::size_t i = 0; i < edges_before.size(); ++i) {
            const bool repeated = (i > 0 && edges_before[i] == edges_before[i - 1]) ||
                                  (i + 1 < edges_before.size() && edges_before[i] == edges_before[i + 1]);
            boundary = boundary || !repeated;
        }
        sort_unique(edges_before);
        if (!single_fan(link, boundary)) return false;

        // Every vertex around the crowd still has an edge to the merged vertex...
        std::vector<std::uint32_t> around;
        for (const auto& [a, b] : link) {
            around.push_back(a);
            around.push_back(b);
        }
        sort_unique(around);
        if (around != others) return false;
        // ...and V - E + F is unchanged: as many edges go as vertices and triangles.
        const std::size_t vertices_gone = crowd_.members.size() - 1;
        return edges_before.size() - around.size() == vertices_gone + dropped_.size();
    }

    template <class T>
    static void sort_unique(std::vector<T>& v) {
        std::sort(v.begin(), v.end());
        v.erase(std::unique(v.begin(), v.end()), v.end());
    }

    // Whether the outer edges form one closed cycle of three or more, or, where the
    // crowd touches the mesh's boundary, one open path. Each vertex must start at most
    // one edge and end at most one; the walk from the start must then cover them all.
    static bool single_fan(std::vector<Edge> link, bool boundary) {
        if (link.empty()) return false;
        std::sort(link.begin(), link.end());
        std::vector<std::uint32_t> heads;
        for (std::size_t i = 0; i < link.size(); ++i) {
            if (i > 0 && link[i].first == link[i - 1].first) return false;
            heads.push_back(link[i].second);
        }
        std::sort(heads.begin(), heads.end());
        if (std::adjacent_find(heads.begin(), heads.end()) != heads.end()) return false;
        auto next = [&](std::uint32_t from) -> const Edge* {
            const auto it = std::lower_bound(link.begin(), link.end(), Edge(from, 0));
            return it != link.end() && it->first == from ? &*it : nullptr;
        };
        // An open path starts where an edge starts that none ends.
        const Edge* start = &link.front();
        bool open = false;
        for (const Edge& e : link) {
            if (!std::binary_search(heads.begin(), heads.end(), e.first)) {
                start = &e;
                open = true;
                break;
            }
        }
        if (open && !boundary) return false;
        std::size_t steps = 0;
        for (const Edge* e = start; e != nullptr && steps <= link.size(); e = next(e->second)) {
            ++steps;
            if (!open && e->second == start->first) break;
        }
        return steps == link.size() && (open || link.size() >= 3);
    }

    Mesh& mesh_;
    const Crowd& crowd_;
    std::vector<std::uint32_t> kept_, dropped_;
};

// Moves each vertex of a crowd along the line from its grid point (its cell edge) to
// `distance` from the point.
void spread(Mesh& mesh, const Crowd& crowd, const Grid& grid, double distance) {
    for (std::uint32_t v : crowd.members) {
        const glm::dvec3 p(mesh.positions[v]);
        glm::dvec3 point;
        for (int a = 0; a < 3; ++a) point[a] = grid.coordinate(a, nearest_plane(grid, a, p[a]));
        const double away = glm::length(p - point);
        if (away > 0.0) mesh.positions[v] = glm::vec3(point + (p - point) * (distance / away));
    }
}

// Takes the removed vertices' places with the last vertices, and the dropped
// triangles' places with the last triangles.
void compact(Mesh& mesh, std::vector<std::uint32_t> removed, std::vector<std::uint32_t> dropped) {
    std::sort(dropped.begin(), dropped.end());
    std::size_t triangles = mesh.triangle_count();
    for (auto hole = dropped.begin(), last = dropped.end(); hole != last; ++hole) {
        // The last triangle that stays fills the earliest hole.
        while (triangles > 0 && mesh.indices[3 * (triangles - 1)] == kDropped) --triangles;
        if (*hole >= triangles) break;
        std::copy_n(&mesh.indices[3 * (triangles - 1)], 3, &mesh.indices[3 * *hole]);
        --triangles;
    }
    while (triangles > 0 && mesh.indices[3 * (triangles - 1)] == kDropped) --triangles;
    mesh.indices.resize(3 * triangles);

    std::sort(removed.begin(), removed.end());
    const std::size_t old_count = mesh.positions.size();
    const std::size_t new_count = old_count - removed.size();
    // moved[v - new_count]: where vertex v (past the new end) went.
    std::vector<std::uint32_t> moved(old_count - new_count, kDropped);
    std::size_t from = old_count;
    for (std::uint32_t hole : removed) {
        if (hole >= new_count) break;
        do --from;
        while (std::binary_search(removed.begin(), removed.end(), static_cast<std::uint32_t>(from)));
        mesh.positions[hole] = mesh.positions[from];
        mesh.normals[hole] = mesh.normals[from];
        moved[from - new_count] = hole;
    }
    mesh.positions.resize(new_count);
    mesh.normals.resize(new_count);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.indices.size(), 1 << 16),
                      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
            std::uint32_t& v = mesh.indices[i];
            if (v >= new_count) v = moved[v - new_count];
        }
    });
}

}  // namespace

SnapReport snap_to_grid_points(Mesh& mesh, const Grid& grid, double reach, double spread_to) {
    SnapReport report;
    HugePageArena memory;
    const std::vector<Crowd> crowds = crowds_of(mesh, NearGridPoints(mesh, grid, reach).find(memory), memory);
    if (crowds.empty()) return report;
    std::vector<std::uint32_t> removed, dropped;
    for (const Crowd& crowd : crowds) {
        if (!CrowdMerge(mesh, crowd).run(dropped)) {
            spread(mesh, crowd, grid, spread_to);
            ++report.crowds_spread;
            continue;
        }
        ++report.crowds_merged;
        removed.insert(removed.end(), crowd.members.begin() + 1, crowd.members.end());
    }
    report.vertices_removed = removed.size();
    report.triangles_removed = dropped.size();
    if (!removed.empty() || !dropped.empty()) compact(mesh, std::move(removed), std::move(dropped));
    return report;
}

}  // namespace imp
