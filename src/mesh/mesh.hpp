#pragma once
// The indexed triangle mesh the mesher produces and the exporters write.

#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "base/huge_pages.hpp"

namespace imp {

// Its arrays, tens of MB for a fine mesh, are written once as the mesher welds its
// pieces: in huge pages they fault in a few at a time (huge_pages.hpp).
struct Mesh {
    HugePageVector<glm::vec3> positions;
    HugePageVector<glm::vec3> normals;        // unit, one per position
    HugePageVector<std::uint32_t> indices;    // triangles, counter-clockwise seen from outside
    std::size_t triangle_count() const { return indices.size() / 3; }
};

// 1 for an equilateral triangle, towards 0 as it thins (0 for three corners in a line).
inline double triangle_quality(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    const glm::dvec3 ab = b - a, ac = c - a, bc = c - b;
    const double squares = glm::dot(ab, ab) + glm::dot(ac, ac) + glm::dot(bc, bc);
    return squares > 0.0 ? 2.0 * std::sqrt(3.0) * glm::length(glm::cross(ab, ac)) / squares : 0.0;
}

// Whether the triangle abc faces against the sum of its corners' normals: folded over
// its neighbours.
inline bool faces_against_normals(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 na, glm::vec3 nb, glm::vec3 nc) {
    const glm::dvec3 facing = glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
    return glm::dot(facing, glm::dvec3(na) + glm::dvec3(nb) + glm::dvec3(nc)) < 0.0;
}

}  // namespace imp
