#pragma once
// Rigid and affine transforms of shapes. A matrix M maps object space to world
// space; the transformed shape evaluates f(M^-1 p). Its gradient, taken through the
// graph, is therefore the world-space one, M^-T grad f, also under non-uniform scale.
// Quadrics stay exact quadrics: their matrix becomes Q' = M^-T Q M^-1.
// Note that f(M^-1 p) of a distance field is a distance only for rigid motions.

#include <string>

#include <glm/glm.hpp>

#include "field/shape.hpp"

namespace imp {

// The general form. Throws ShapeError unless m is an invertible affine map
// (finite, last row 0 0 0 1).
Shape transform_shape(const Shape& s, const glm::dmat4& m, std::string kind = "transform");

Shape move_shape(const Shape& s, glm::dvec3 offset);
// Counter-clockwise by `degrees` looking down `axis` towards the origin.
Shape rotate_shape(const Shape& s, glm::dvec3 axis, double degrees);
// Per-axis factors; each must be non-zero (negative ones mirror).
Shape scale_shape(const Shape& s, glm::dvec3 factors);
// Reflection in the plane through the origin with this normal.
Shape mirror_shape(const Shape& s, glm::dvec3 normal);

// The matrices behind the functions above, for callers that compose them.
glm::dmat4 translation_matrix(glm::dvec3 offset);
glm::dmat4 rotation_matrix(glm::dvec3 axis, double degrees);
glm::dmat4 scale_matrix(glm::dvec3 factors);
glm::dmat4 mirror_matrix(glm::dvec3 normal);

// The axis-aligned box around the image of `box` under m (open sides stay open
// along every world axis they reach).
Bounds transformed_bounds(const Bounds& box, const glm::dmat4& m);

}  // namespace imp
