#pragma once
// Sharp CSG on shapes: union = min, intersection = max, difference = max(a, -b).

#include "field/shape.hpp"

namespace imp {

Shape shape_union(const Shape& a, const Shape& b);
Shape shape_intersection(const Shape& a, const Shape& b);
Shape shape_difference(const Shape& a, const Shape& b);
Shape shape_complement(const Shape& a);

}  // namespace imp
