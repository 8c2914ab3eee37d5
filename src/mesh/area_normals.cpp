#include "mesh/area_normals.hpp"

namespace imp {

std::vector<glm::dvec3> area_normal_sums(const Mesh& mesh) {
    std::vector<glm::dvec3> sums(mesh.positions.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t i = mesh.indices[t], j = mesh.indices[t + 1], k = mesh.indices[t + 2];
        const glm::dvec3 a(mesh.positions[i]), b(mesh.positions[j]), c(mesh.positions[k]);
        const glm::dvec3 n = glm::cross(b - a, c - a);
        sums[i] += n;
        sums[j] += n;
        sums[k] += n;
    }
    return sums;
}

}  // namespace imp
