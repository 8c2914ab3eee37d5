#pragma once
// A mesh of copies apart (field/copy_pattern.hpp): one copy's mesh placed by each of
// the pattern's rigid maps in turn. Positions and normals are turned and moved in
// double and stored in float; triangles keep their winding, since the maps are
// rotations and translations.

#include <span>

#include <glm/glm.hpp>

#include "base/huge_pages.hpp"
#include "mesh/mesh.hpp"

namespace imp {

// first's vertices and triangles, once per placement, in placement order (the
// vertices of copy k are [k V, (k + 1) V), V = first's vertex count). Throws
// std::length_error when the copies would have more vertices than 32-bit indices hold.
Mesh placed_copies(const Mesh& first, std::span<const glm::dmat4> placements);

// Per-vertex values of first's mesh, for the placed copies: the same values once per
// copy (curvature and feature kinds do not change under a rigid map).
template <class T>
HugePageVector<T> repeated_per_copy(const HugePageVector<T>& first, std::size_t copies) {
    HugePageVector<T> out;
    out.reserve(first.size() * copies);
    for (std::size_t k = 0; k < copies; ++k) out.insert(out.end(), first.begin(), first.end());
    return out;
}

}  // namespace imp
