#pragma once
// Whether some direction d leads into every one of a set of half-spaces at once:
// n . d > 0 for every n given (zero and non-finite vectors ignored). The branch search
// asks it of the choices a crease's side takes at its ties: a side exists only where
// some neighbourhood of the point takes all of them together.

#include <span>

#include <glm/glm.hpp>

namespace imp {

bool common_direction(std::span<const glm::dvec3> normals);

}  // namespace imp
