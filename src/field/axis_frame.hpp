#pragma once
// Operations defined about the z axis (twist, polar arrays) work about any axis
// through the origin by turning that axis onto z first and back afterwards. The
// rotation is exact (entries 0 and +-1) for the coordinate axes, so that twisting
// about x costs no rounding.

#include <functional>

#include <glm/glm.hpp>

#include "field/shape.hpp"

namespace imp {

// The rotation (object to world) that takes the unit vector along `axis` to +z.
// Throws ShapeError for a zero or non-finite axis.
glm::dmat4 rotation_taking_to_z(glm::dvec3 axis);

// op applied in a frame whose z axis is `axis`: R^-1 op(R s) with R the rotation
// above. For axis +z it is op(s) itself.
Shape about_axis(const Shape& s, glm::dvec3 axis, const std::function<Shape(const Shape&)>& op);

}  // namespace imp
