#pragma once
// Profile CSG, after the hg_sdf library's operators: unions, intersections and
// differences whose crease is replaced by a profile of size r, a quarter circle
// (round_*) or a straight 45-degree cut (chamfer_*). Where the two surfaces meet at
// right angles and both fields are distances, the round profile is a circular fillet
// of radius r and the chamfer's legs are r long on each surface. Where either field
// is at least r (for the unions; at most -r for the intersections) the result is the
// sharp operation; nearer the crease the field is not a distance.
//
// With a = f_a, b = f_b:
//   round_union        max(min(a, b), r) - |(max(r - a, 0), max(r - b, 0))|
//   round_intersection min(max(a, b), -r) + |(max(r + a, 0), max(r + b, 0))|
//   chamfer_union        min(a, b, (a + b - r) / sqrt 2)
//   chamfer_intersection max(a, b, (a + b + r) / sqrt 2)
//   *_difference(a, b)   *_intersection(a, -b)
//
// round_edges(s, r) is the offset f - r named for what it does to a distance field:
// every convex edge and corner becomes round with radius r (and the faces move out
// by r).

#include "field/shape.hpp"

namespace imp {

// r >= 0 and finite (r = 0 is the sharp operation); throws ShapeError otherwise.
Shape shape_round_union(const Shape& a, const Shape& b, double r);
Shape shape_round_intersection(const Shape& a, const Shape& b, double r);
Shape shape_round_difference(const Shape& a, const Shape& b, double r);
Shape shape_chamfer_union(const Shape& a, const Shape& b, double r);
Shape shape_chamfer_intersection(const Shape& a, const Shape& b, double r);
Shape shape_chamfer_difference(const Shape& a, const Shape& b, double r);

// r > 0 and finite.
Shape round_edges_shape(const Shape& s, double r);

}  // namespace imp
