#pragma once
// Offsets move a surface along the field: offset(a, d) = f - d grows a solid by d
// (shrinks it for d < 0) when f is a distance; shell(a, t) = |f| - t/2 keeps a wall
// of thickness t centred on the surface.

#include "field/shape.hpp"

namespace imp {

// d finite. An offset quadric stays an exact quadric (only J changes).
Shape offset_shape(const Shape& a, double d);
// t > 0.
Shape shell_shape(const Shape& a, double t);

}  // namespace imp
