#pragma once
// The indexed triangle mesh the mesher produces and the exporters write.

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

}  // namespace imp
