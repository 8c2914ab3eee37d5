#pragma once
// Sharp CSG on shapes: union = min, intersection = max, difference = max(a, -b),
// complement = -a. Operands on different graphs are adopted into the first one's.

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

// Growth rate of an intersection's box: for axis-aligned boxes A and B,
// distance(p, A n B) <= sqrt(2) max(distance(p, A), distance(p, B)).
double intersection_growth(double a, double b);

}  // namespace imp
