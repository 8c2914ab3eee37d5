#pragma once
// The indexed triangle mesh the mesher produces and the exporters write.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace imp {

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;        // unit, one per position
    std::vector<std::uint32_t> indices;    // triangles, counter-clockwise seen from outside
    std::size_t triangle_count() const { return indices.size() / 3; }
};

}  // namespace imp
