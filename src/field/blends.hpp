#pragma once
// Blended CSG: unions and intersections that round the crease where two surfaces meet.
//
// Smooth CSG is the quadratic polynomial smooth minimum with blend radius k:
//   smooth_min(a, b) = min(a, b) - (k/4) h^2,  h = max(1 - |a - b| / k, 0)
// so that where a = b it is min - k/4, and where |a - b| >= k it is exactly min.
//
// Blend CSG is the lab's super-elliptic blend with sharpness p:
//   blend_union        = -(1/p) ln(e^(-pA) + e^(-pB))
//   blend_intersection =  (1/p) ln(e^(pA)  + e^(pB))
//   blend_difference   =  (1/p) ln(e^(pA)  + e^(-pB))
// evaluated so that nothing overflows for any finite inputs.
//
// Both are written so that their exact derivatives are right at a = b too, where
// min and abs have kinks that the blend smooths over (see blends.cpp).

#include "field/shape.hpp"

namespace imp {

// k >= 0 (k = 0 is the sharp operation); throws ShapeError otherwise.
Shape shape_smooth_union(const Shape& a, const Shape& b, double k);
Shape shape_smooth_intersection(const Shape& a, const Shape& b, double k);
Shape shape_smooth_difference(const Shape& a, const Shape& b, double k);

// p > 0; throws ShapeError otherwise.
Shape shape_blend_union(const Shape& a, const Shape& b, double p);
Shape shape_blend_intersection(const Shape& a, const Shape& b, double p);
Shape shape_blend_difference(const Shape& a, const Shape& b, double p);

// A union-like blend of a and b (on one graph) whose field `node` is at least
// min(a, b) - reach: its box is the union's grown by `reach` field units.
Shape blended_union(const Shape& a, const Shape& b, NodeId node, double reach, const char* kind);

// The fields alone, on graph nodes.
NodeId smooth_min(Graph& g, NodeId a, NodeId b, double k);
NodeId blend_min(Graph& g, NodeId a, NodeId b, double p);

}  // namespace imp
