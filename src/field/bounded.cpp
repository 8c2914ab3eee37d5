#include "field/bounded.hpp"

#include "field/field_builders.hpp"

namespace imp {

Shape bounded_shape(const Shape& s, glm::dvec3 lo, glm::dvec3 hi) {
    build::require_finite(lo, "lower corner");
    build::require_finite(hi, "upper corner");
    if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z))
        throw ShapeError("the lower corner " + build::show(lo) +
                         " must be below the upper corner " + build::show(hi) + " on every axis");
    Shape out = s;
    out.meshing_box = Bounds::box(lo, hi);
    return out;
}

}  // namespace imp
