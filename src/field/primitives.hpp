#pragma once
// Primitive solids whose fields are exact Euclidean signed distances, so that
// |grad f| = 1 wherever f is differentiable. Each is centred at the origin unless
// a centre is given; sizes are full edge lengths, radii are radii.
// Every function throws ShapeError for a size that is not positive and finite.

#include <memory>

#include <glm/glm.hpp>

#include "field/shape.hpp"

namespace imp {

// |p - c| - r.
Shape make_sphere(std::shared_ptr<Graph> g, double r, glm::dvec3 center = glm::dvec3(0.0));

// An axis-aligned box with edge lengths `size`.
Shape make_box(std::shared_ptr<Graph> g, glm::dvec3 size, glm::dvec3 center = glm::dvec3(0.0));

// A box of the same outer size whose edges and corners are rounded with `radius`
// (at most half the shortest edge).
Shape make_rounded_box(std::shared_ptr<Graph> g, glm::dvec3 size, double radius,
                       glm::dvec3 center = glm::dvec3(0.0));

// sqrt(x^2 + y^2) - r: infinite along z.
Shape make_infinite_cylinder(std::shared_ptr<Graph> g, double r);

// Radius r, full height h along z, centred at the origin, with flat caps.
Shape make_capped_cylinder(std::shared_ptr<Graph> g, double r, double h);

// All points within r of the segment from a to b.
Shape make_capsule(std::shared_ptr<Graph> g, glm::dvec3 a, glm::dvec3 b, double r);

// A ring around the z axis: tube radius r whose centre line is a circle of radius R.
Shape make_torus(std::shared_ptr<Graph> g, double R, double r);

// The half-space n . p <= offset (n need not be unit length; the field is
// (n . p - offset) / |n|, the distance to the plane).
Shape make_plane(std::shared_ptr<Graph> g, glm::dvec3 normal, double offset);

}  // namespace imp
