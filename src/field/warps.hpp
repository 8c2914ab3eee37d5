#pragma once
// Domain warps: a shape evaluated at a point moved by a non-affine map, f(q(p)).
// Each is built from the graph's ordinary ops, so the tape's jets give its exact
// gradient and curvature and its interval evaluation keeps pruning working.
//
//   twist   the section across the axis at height h turned by rate * h degrees
//   bend    the shape's x direction bent into circular arcs towards +z
//   taper   the sections across z scaled by 1 + rate * z
//   elongate  the shape cut at the origin's planes and pulled apart
//   symmetric  the half on one side of a plane, and its mirror image
//   morph   the linear blend (1 - t) a + t b of two fields
//
// None of these keeps a distance a distance (bend and elongate nearly do, see
// docs/language.md), but each keeps the box and growth rate sound (shape.hpp).

#include <glm/glm.hpp>

#include "field/shape.hpp"

namespace imp {

// Counter-clockwise about `axis` (through the origin) by degrees_per_unit for each
// unit along it, as rotate() turns: the section at axis coordinate h is s's section
// turned by degrees_per_unit * h. Finite rate; 0 gives s.
Shape twist_shape(const Shape& s, double degrees_per_unit, glm::dvec3 axis = {0, 0, 1});

// The plane z = 0 bent into a cylinder of radius R = 1 / k around the line
// x = 0, z = R (k = degrees_per_unit in radians per unit): a point at x = u keeps its
// distance u along the arc, one at height w lies at radius R - w. Negative rates
// bend towards -z. Only |u| < pi R is reached, and nothing beyond the bend's centre
// (w >= R). Finite rate; 0 gives s.
Shape bend_shape(const Shape& s, double degrees_per_unit);

// Sections across z scaled about the z axis by 1 + rate * z (clamped to s's z
// range, so that the factor stays positive where it matters). Where the factor
// reaches 0 (the apex, z = -1 / rate) the shape ends. Finite rate; 0 gives s.
Shape taper_shape(const Shape& s, double rate);

// s cut at x = 0, y = 0 and z = 0 and its halves moved apart by `lengths` (each >= 0,
// finite), the gap filled by the cut's section: f(p - clamp(p, -lengths/2, lengths/2)).
Shape elongate_shape(const Shape& s, glm::dvec3 lengths);

// The part of s where normal . p >= 0, together with its reflection in the plane
// normal . p = 0: f(p - 2 min(n . p, 0) n) for the unit normal n.
Shape symmetric_shape(const Shape& s, glm::dvec3 normal);

// (1 - t) a + t b, for finite t; t = 0 gives a and t = 1 gives b.
Shape morph_shapes(const Shape& a, const Shape& b, double t);

// The boxes these use, exposed for their tests: twist about z, bend with k > 0 in
// radians per unit.
Bounds twisted_bounds(const Bounds& box);
Bounds bent_bounds(const Bounds& box, double k);

}  // namespace imp
