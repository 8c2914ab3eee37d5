#include "mesh/weld.hpp"

#include <cmath>
#include <unordered_map>

namespace imp {

std::vector<glm::vec3> face_normals_at_vertices(const Mesh& mesh) {
    std::vector<glm::dvec3> sum(mesh.positions.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::dvec3 a = mesh.positions[mesh.indices[t]];
        const glm::dvec3 b = mesh.positions[mesh.indices[t + 1]];
        const glm::dvec3 c = mesh.positions[mesh.indices[t + 2]];
        const glm::dvec3 area_normal = glm::cross(b - a, c - a);   // twice the area, outward
        for (int k = 0; k < 3; ++k) sum[mesh.indices[t + k]] += area_normal;
    }
    std::vector<glm::vec3> normals(sum.size(), glm::vec3(0.0f));
    for (std::size_t v = 0; v < sum.size(); ++v) {
        const double len = glm::length(sum[v]);
        if (len > 0.0 && std::isfinite(len)) normals[v] = glm::vec3(sum[v] / len);
    }
    return normals;
}

WeldResult weld_pieces(const std::vector<BrickPiece>& pieces) {
    std::size_t vertex_total = 0, index_total = 0;
    for (const auto& p : pieces) {
        vertex_total += p.vertices.size();
        index_total += p.triangles.size();
    }

    // Pass 1: one vertex per key, numbered in merge order.
    std::unordered_map<std::uint64_t, std::uint32_t> by_key;
    by_key.reserve(vertex_total);
    std::vector<const BrickVertex*> firsts;
    firsts.reserve(vertex_total);
    std::vector<std::uint32_t> indices;
    indices.reserve(index_total);
    std::vector<std::uint32_t> local;
    for (const auto& piece : pieces) {
        local.resize(piece.vertices.size());
        for (std::size_t v = 0; v < piece.vertices.size(); ++v) {
            const auto [it, added] =
                by_key.try_emplace(piece.vertices[v].key, static_cast<std::uint32_t>(firsts.size()));
            if (added) firsts.push_back(&piece.vertices[v]);
            local[v] = it->second;
        }
        for (std::size_t t = 0; t + 2 < piece.triangles.size(); t += 3) {
            const std::uint32_t a = local[piece.triangles[t]];
            const std::uint32_t b = local[piece.triangles[t + 1]];
            const std::uint32_t c = local[piece.triangles[t + 2]];
            if (a == b || b == c || a == c) continue;   // collapsed onto a grid point
            indices.insert(indices.end(), {a, b, c});
        }
    }

    // Pass 2: keep only the vertices some triangle uses, in id order.
    std::vector<std::uint32_t> renumber(firsts.size(), ~std::uint32_t{0});
    WeldResult result;
    Mesh& mesh = result.mesh;
    std::vector<bool> has_normal;
    std::vector<bool> referenced(firsts.size(), false);
    for (std::uint32_t i : indices) referenced[i] = true;
    for (std::uint32_t id = 0; id < firsts.size(); ++id) {
        if (!referenced[id]) continue;
        renumber[id] = static_cast<std::uint32_t>(mesh.positions.size());
        mesh.positions.push_back(glm::vec3(firsts[id]->position));
        mesh.normals.push_back(firsts[id]->normal);
        has_normal.push_back(firsts[id]->has_normal);
    }
    for (std::uint32_t& i : indices) i = renumber[i];
    mesh.indices = std::move(indices);

    // Pass 3: where the exact gradient vanished, fall back to the faces around.
    std::size_t missing = 0;
    for (bool ok : has_normal) missing += ok ? 0 : 1;
    if (missing > 0) {
        const std::vector<glm::vec3> faces = face_normals_at_vertices(mesh);
        for (std::size_t v = 0; v < has_normal.size(); ++v) {
            if (has_normal[v]) continue;
            // A vertex whose triangles have no area has no direction at all; any unit
            // vector keeps the normals valid.
            mesh.normals[v] = glm::length(faces[v]) > 0.0f ? faces[v] : glm::vec3(0.0f, 0.0f, 1.0f);
        }
    }
    result.normal_fallbacks = missing;
    return result;
}

}  // namespace imp
