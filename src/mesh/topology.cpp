#include "mesh/topology.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include <glm/glm.hpp>

namespace imp {

namespace {

class DisjointSets {
public:
    explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
    std::size_t find(std::size_t x) {
        while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
        return x;
    }
    void unite(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

private:
    std::vector<std::size_t> parent_;
};

// One use of an undirected edge by a triangle.
struct EdgeUse {
    std::uint32_t lo, hi;       // the edge's vertices, smaller first
    std::uint32_t triangle;
    bool forward;               // the triangle goes lo -> hi
};

}  // namespace

bool TopologyReport::manifold_with_boundary() const {
    return nonmanifold_edges == 0 && misoriented_edges == 0 && nonmanifold_vertices == 0 &&
           degenerate_triangles == 0 && bad_indices == 0;
}

bool TopologyReport::closed_manifold() const {
    return manifold_with_boundary() && boundary_edges == 0 && triangles > 0;
}

std::string TopologyReport::summary() const {
    std::string s = closed_manifold()          ? "closed manifold"
                    : manifold_with_boundary() ? "manifold with boundary"
                                               : "not a manifold";
    s += ", " + std::to_string(components) + (components == 1 ? " component" : " components");
    s += ", chi " + std::to_string(euler_characteristic);
    if (closed_manifold()) {
        // Each closed orientable component contributes 2 - 2g.
        const long long genus = (2 * static_cast<long long>(components) - euler_characteristic) / 2;
        s += ", genus " + std::to_string(genus);
    }
    return s;
}

TopologyReport analyze_topology(const Mesh& mesh) {
    TopologyReport r;
    const std::size_t n_vertices = mesh.positions.size();
    const std::size_t n_triangles = mesh.indices.size() / 3;
    r.triangles = n_triangles;

    std::vector<EdgeUse> uses;
    uses.reserve(n_triangles * 3);
    std::vector<bool> referenced(n_vertices, false);
    std::vector<bool> usable(n_triangles, true);
    for (std::uint32_t t = 0; t < n_triangles; ++t) {
        const std::uint32_t* v = &mesh.indices[3 * t];
        if (v[0] >= n_vertices || v[1] >= n_vertices || v[2] >= n_vertices) {
            ++r.bad_indices;
            usable[t] = false;
            continue;
        }
        const glm::dvec3 a = mesh.positions[v[0]], b = mesh.positions[v[1]], c = mesh.positions[v[2]];
        const glm::dvec3 cross = glm::cross(b - a, c - a);
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2] || cross == glm::dvec3(0.0))
            ++r.degenerate_triangles;
        r.area += 0.5 * glm::length(cross);
        r.smallest_triangle_area = std::min(r.smallest_triangle_area, 0.5 * glm::length(cross));
        r.signed_volume += glm::dot(a, glm::cross(b, c)) / 6.0;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t p = v[k], q = v[(k + 1) % 3];
            referenced[p] = true;
            uses.push_back({std::min(p, q), std::max(p, q), t, p < q});
        }
    }
    for (bool used : referenced) (used ? r.vertices : r.unreferenced_vertices) += 1;

    std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
        return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.triangle < y.triangle;
    });

    // Corners (triangle, vertex) that meet across an edge belong to the same fan
    // around that vertex; a vertex is manifold when all its corners form one fan.
    auto corner = [&](std::uint32_t t, std::uint32_t vertex) {
        const std::uint32_t* v = &mesh.indices[3 * t];
        return 3 * std::size_t{t} + (v[0] == vertex ? 0 : v[1] == vertex ? 1 : 2);
    };
    DisjointSets fans(3 * n_triangles);
    DisjointSets pieces(n_vertices);
    for (std::size_t i = 0; i < uses.size();) {
        std::size_t j = i;
        while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
        ++r.edges;
        const std::size_t count = j - i;
        pieces.unite(uses[i].lo, uses[i].hi);
        if (count == 1) {
            ++r.boundary_edges;
        } else if (count > 2) {
            ++r.nonmanifold_edges;
        } else {
            if (uses[i].forward == uses[i + 1].forward) ++r.misoriented_edges;
            for (std::uint32_t end : {uses[i].lo, uses[i].hi})
                fans.unite(corner(uses[i].triangle, end), corner(uses[i + 1].triangle, end));
        }
        i = j;
    }

    // Count the distinct fans at each vertex.
    std::vector<std::size_t> first_fan(n_vertices, SIZE_MAX);
    std::vector<bool> flagged(n_vertices, false);
    for (std::uint32_t t = 0; t < n_triangles; ++t) {
        if (!usable[t]) continue;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = mesh.indices[3 * t + k];
            const std::size_t fan = fans.find(3 * std::size_t{t} + k);
            if (first_fan[v] == SIZE_MAX) first_fan[v] = fan;
            else if (first_fan[v] != fan && !flagged[v]) {
                flagged[v] = true;
                ++r.nonmanifold_vertices;
            }
        }
    }

    for (std::size_t v = 0; v < n_vertices; ++v)
        if (referenced[v] && pieces.find(v) == v) ++r.components;
    r.euler_characteristic = static_cast<long long>(r.vertices) - static_cast<long long>(r.edges) +
                             static_cast<long long>(r.triangles - r.bad_indices);
    return r;
}

}  // namespace imp
