#include "mesh/closest_pair.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

namespace imp {

namespace {

// The shortest edge of any triangle: the closest pair is no farther apart.
double shortest_edge(const Mesh& mesh) {
    double shortest = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 a(mesh.positions[mesh.indices[t + k]]);
            const glm::dvec3 b(mesh.positions[mesh.indices[t + (k + 1) % 3]]);
            shortest = std::min(shortest, glm::length(a - b));
        }
    }
    return shortest;
}

double cube_size(const Mesh& mesh) {
    const double edge = shortest_edge(mesh);
    if (std::isfinite(edge)) return edge;
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    return glm::length(hi - lo) / std::cbrt(double(mesh.positions.size()));
}

std::uint64_t cube_key(glm::i64vec3 c) {
    // Distinct cubes may share a key: that only adds pairs to compare.
    return std::uint64_t(c.x) * 0x9E3779B97F4A7C15ull ^ std::uint64_t(c.y) * 0xC2B2AE3D27D4EB4Full ^
           std::uint64_t(c.z) * 0x165667B19E3779F9ull;
}

}  // namespace

ClosestPair closest_vertex_pair(const Mesh& mesh) {
    ClosestPair best;
    const std::size_t n = mesh.positions.size();
    if (n < 2) return best;
    const double size = cube_size(mesh);
    if (size == 0.0) {
        // Two corners of a triangle coincide, or all the points do.
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
            for (int k = 0; k < 3; ++k)
                if (mesh.positions[mesh.indices[t + k]] == mesh.positions[mesh.indices[t + (k + 1) % 3]])
                    return {0.0, mesh.indices[t + k], mesh.indices[t + (k + 1) % 3]};
        return {0.0, 0, 1};
    }
    auto cube_of = [&](std::uint32_t v) { return glm::i64vec3(glm::floor(glm::dvec3(mesh.positions[v]) / size)); };
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
    for (std::uint32_t v = 0; v < n; ++v) keyed[v] = {cube_key(cube_of(v)), v};
    std::sort(keyed.begin(), keyed.end());
    std::unordered_map<std::uint64_t, std::uint32_t> first;   // key -> its first entry in keyed
    first.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i)
        if (i == 0 || keyed[i].first != keyed[i - 1].first) first.emplace(keyed[i].first, i);

    for (std::uint32_t v = 0; v < n; ++v) {
        const glm::i64vec3 c = cube_of(v);
        const glm::dvec3 p(mesh.positions[v]);
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    const std::uint64_t key = cube_key(c + glm::i64vec3(dx, dy, dz));
                    const auto it = first.find(key);
                    if (it == first.end()) continue;
                    for (std::uint32_t i = it->second; i < n && keyed[i].first == key; ++i) {
                        const std::uint32_t w = keyed[i].second;
                        if (w <= v) continue;   // each pair once
                        const double d = glm::length(glm::dvec3(mesh.positions[w]) - p);
                        if (d < best.distance) best = {d, v, w};
                    }
                }
    }
    return best;
}

}  // namespace imp
