#include "field/axis_frame.hpp"

#include <algorithm>
#include <cmath>

#include "field/field_builders.hpp"
#include "field/transforms.hpp"

namespace imp {

glm::dmat4 rotation_taking_to_z(glm::dvec3 axis) {
    build::require_finite(axis, "axis");
    const double largest = std::max({std::fabs(axis.x), std::fabs(axis.y), std::fabs(axis.z)});
    if (!(largest > 0.0)) throw ShapeError("axis must not be the zero vector");
    const glm::dvec3 w = glm::normalize(axis / largest);
    // u: the coordinate axis least aligned with w, made perpendicular to it; then
    // v = w x u completes a right-handed frame (u x v = w).
    int least = 0;
    for (int i = 1; i < 3; ++i)
        if (std::fabs(w[i]) < std::fabs(w[least])) least = i;
    glm::dvec3 h(0.0);
    h[least] = 1.0;
    const glm::dvec3 u = glm::normalize(h - glm::dot(h, w) * w);
    const glm::dvec3 v = glm::cross(w, u);
    // Rows u, v, w: the map sends w to (0, 0, 1). glm is indexed [column][row].
    glm::dmat4 m(1.0);
    for (int c = 0; c < 3; ++c) {
        m[c][0] = u[c];
        m[c][1] = v[c];
        m[c][2] = w[c];
    }
    return m;
}

Shape about_axis(const Shape& s, glm::dvec3 axis, const std::function<Shape(const Shape&)>& op) {
    const glm::dmat4 to_z = rotation_taking_to_z(axis);
    if (to_z == glm::dmat4(1.0)) return op(s);
    const Shape turned = op(transform_shape(s, to_z));
    return transform_shape(turned, glm::transpose(to_z), turned.kind);
}

}  // namespace imp
