#pragma once
// Sharp CSG on shapes: union = min, intersection = max, difference = max(a, -b),
// complement = -a. Operands on different graphs are adopted into the first one's.

#include <optional>
#include <span>

#include "field/shape.hpp"

namespace imp {

Shape shape_union(const Shape& a, const Shape& b);
Shape shape_intersection(const Shape& a, const Shape& b);
Shape shape_difference(const Shape& a, const Shape& b);
Shape shape_complement(const Shape& a);

// Any number (at least one) of shapes; throws ShapeError for none.
Shape shape_union(std::span<const Shape> shapes);
Shape shape_intersection(std::span<const Shape> shapes);

// The meshing box (see bounded()) of a combination of a and b, where either has one:
// the union or intersection of their meshing boxes, a shape without one counting with
// its bounds. None when neither has one, or when the result would be unbounded.
enum class Combine { Union, Intersection, Difference };
std::optional<Bounds> combined_meshing_box(const Shape& a, const Shape& b, Combine how);

// Growth rate of an intersection's box: for axis-aligned boxes A and B,
// distance(p, A n B) <= sqrt(2) max(distance(p, A), distance(p, B)).
double intersection_growth(double a, double b);

}  // namespace imp
