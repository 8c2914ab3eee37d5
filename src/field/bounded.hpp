#pragma once
// bounded(s, lo, hi): the same field, with the box a mesher should cover. Needed for
// unbounded shapes (planes, quadrics, gyroids) and useful to crop any shape.

#include <glm/glm.hpp>

#include "field/shape.hpp"

namespace imp {

// lo < hi on every axis, both finite; throws ShapeError otherwise.
Shape bounded_shape(const Shape& s, glm::dvec3 lo, glm::dvec3 hi);

}  // namespace imp
