#include "mesh/placed_copies.hpp"

#include <cstdint>
#include <limits>
#include <stdexcept>

#include <tbb/parallel_for.h>

namespace imp {

Mesh placed_copies(const Mesh& first, std::span<const glm::dmat4> placements) {
    const std::size_t vertices = first.positions.size(), indices = first.indices.size();
    const std::size_t copies = placements.size();
    if (vertices * copies > std::numeric_limits<std::uint32_t>::max())
        throw std::length_error("the placed copies would have more vertices than a mesh can index");
    Mesh out;
    out.positions.resize(vertices * copies);
    out.normals.resize(first.normals.empty() ? 0 : vertices * copies);
    out.indices.resize(indices * copies);
    tbb::parallel_for(std::size_t{0}, copies, [&](std::size_t k) {
        const glm::dmat4& m = placements[k];
        const glm::dmat3 turn(m);
        for (std::size_t v = 0; v < vertices; ++v) {
            out.positions[k * vertices + v] = glm::vec3(glm::dvec3(m * glm::dvec4(glm::dvec3(first.positions[v]), 1.0)));
            if (!first.normals.empty())
                out.normals[k * vertices + v] = glm::vec3(turn * glm::dvec3(first.normals[v]));
        }
        const auto offset = static_cast<std::uint32_t>(k * vertices);
        for (std::size_t i = 0; i < indices; ++i) out.indices[k * indices + i] = first.indices[i] + offset;
    });
    return out;
}

}  // namespace imp
