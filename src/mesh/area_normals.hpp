#pragma once
// The area-weighted normal at each vertex, the fallback wherever a vertex has no normal
// of its own (the weld, where the exact gradient vanished; the writers, for meshes from
// elsewhere).

#include <vector>

#include <glm/glm.hpp>

#include "mesh/mesh.hpp"

namespace imp {

// Per vertex, the sum of its triangles' cross products (b - a) x (c - a): twice their
// areas, facing outwards. Zero at a vertex no triangle with area uses.
std::vector<glm::dvec3> area_normal_sums(const Mesh& mesh);

}  // namespace imp
