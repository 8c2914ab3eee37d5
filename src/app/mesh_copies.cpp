#include "app/mesh_copies.hpp"

#include <algorithm>

namespace imp {

const CopyPattern* placeable_copies(const Shape& shape, const MeshRequest& request) {
    if (request.bounds || shape.meshing_box) return nullptr;
    const CopyPattern* pattern = copies_apart(shape);
    return pattern && pattern->placements.size() > 1 ? pattern : nullptr;
}

bool first_copy_stays_in_its_cell(const Mesh& first, const CopyPattern& pattern, double cell) {
    return std::all_of(first.positions.begin(), first.positions.end(), [&](glm::vec3 p) {
        return pattern.first_cell_holds(glm::dvec3(p), kCopyMarginCells * cell);
    });
}

}  // namespace imp
