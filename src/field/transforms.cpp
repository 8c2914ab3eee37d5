#include "field/transforms.hpp"

#include <algorithm>
#include <cmath>

#include "field/copy_pattern.hpp"
#include "field/field_builders.hpp"
#include "field/linear_algebra.hpp"
#include "field/quadrics.hpp"

namespace imp {

namespace {

// cos and sin of an angle in degrees, exact at multiples of 90 so that quarter
// turns map axes to axes without 6e-17 residues (which would, among other things,
// open a rotated cylinder's box along every axis).
std::pair<double, double> cos_sin_degrees(double degrees) {
    const double turns = std::fmod(degrees, 360.0);
    const double quarter = turns / 90.0;
    if (quarter == std::round(quarter)) {
        switch ((static_cast<int>(std::round(quarter)) % 4 + 4) % 4) {
        case 0: return {1.0, 0.0};
        case 1: return {0.0, 1.0};
        case 2: return {-1.0, 0.0};
        default: return {0.0, -1.0};
        }
    }
    const double radians = turns * (3.14159265358979323846 / 180.0);
    return {std::cos(radians), std::sin(radians)};
}

glm::dvec3 unit(glm::dvec3 v, const char* what) {
    build::require_finite(v, what);
    // Divide by the largest component first, so that |v| cannot overflow (1e308, 1e308, 0).
    const double largest = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    if (!(largest > 0.0)) throw ShapeError(std::string(what) + " must not be the zero vector");
    const glm::dvec3 w = v / largest;
    return w / glm::length(w);
}

}  // namespace

glm::dmat4 translation_matrix(glm::dvec3 offset) {
    glm::dmat4 m(1.0);
    m[3] = glm::dvec4(offset, 1.0);
    return m;
}

glm::dmat4 rotation_matrix(glm::dvec3 axis, double degrees) {
    const glm::dvec3 k = unit(axis, "rotation axis");
    build::require_finite(degrees, "angle");
    const auto [c, s] = cos_sin_degrees(degrees);
    // Rodrigues: R = c I + s [k]x + (1 - c) k k^T, written entry by entry
    // (glm indexes [column][row]).
    glm::dmat4 m(1.0);
    const double t = 1.0 - c;
    m[0][0] = c + t * k.x * k.x;       m[1][0] = t * k.x * k.y - s * k.z; m[2][0] = t * k.x * k.z + s * k.y;
    m[0][1] = t * k.x * k.y + s * k.z; m[1][1] = c + t * k.y * k.y;       m[2][1] = t * k.y * k.z - s * k.x;
    m[0][2] = t * k.x * k.z - s * k.y; m[1][2] = t * k.y * k.z + s * k.x; m[2][2] = c + t * k.z * k.z;
    return m;
}

glm::dmat4 scale_matrix(glm::dvec3 factors) {
    build::require_finite(factors, "scale");
    for (int i = 0; i < 3; ++i)
        if (factors[i] == 0.0)
            throw ShapeError("scale factors must be non-zero (got " + build::show(factors) + ")");
    glm::dmat4 m(1.0);
    for (int i = 0; i < 3; ++i) m[i][i] = factors[i];
    return m;
}

glm::dmat4 mirror_matrix(glm::dvec3 normal) {
    const glm::dvec3 n = unit(normal, "mirror normal");
    glm::dmat4 m(1.0);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) m[c][r] = (r == c ? 1.0 : 0.0) - 2.0 * n[r] * n[c];
    return m;
}

Bounds transformed_bounds(const Bounds& box, const glm::dmat4& m) {
    if (box.is_empty()) return Bounds::nothing();
    // Interval arithmetic on each world coordinate, skipping zero entries so that
    // 0 * infinity never turns up.
    Bounds out;
    for (int i = 0; i < 3; ++i) {
        double lo = m[3][i], hi = m[3][i];
        for (int j = 0; j < 3; ++j) {
            const double a = m[j][i];
            if (a == 0.0) continue;
            lo += std::min(a * box.lo[j], a * box.hi[j]);
            hi += std::max(a * box.lo[j], a * box.hi[j]);
        }
        out.lo[i] = lo;
        out.hi[i] = hi;
    }
    return out;
}

Shape transform_shape(const Shape& s, const glm::dmat4& m, std::string kind) {
    if (!is_invertible_affine(m))
        throw ShapeError("the transform must be an invertible affine matrix (finite, with "
                         "last row 0 0 0 1 and a non-zero determinant)");
    const glm::dmat4 inverse = glm::inverse(m);
    Graph& g = *s.graph;

    Shape out;
    out.graph = s.graph;
    out.kind = std::move(kind);
    out.meshing_box = s.meshing_box ? std::optional(transformed_bounds(*s.meshing_box, m))
                                    : std::nullopt;
    Bounds mapped = transformed_bounds(s.bounds, m);
    double growth = s.growth / largest_singular_value(linear_part(m));

    if (s.quadric) {
        const glm::dmat4 q = glm::transpose(inverse) * *s.quadric * inverse;
        out.quadric = q;
        out.node = quadric_node(g, q);
        const QuadricBox exact = quadric_box(q);
        if (exact.bounds.is_bounded() || exact.bounds.is_empty()) {
            mapped = exact.bounds;
            growth = exact.growth;
        }
    } else {
        // Object coordinates u = M^-1 p, row by row.
        NodeId u[3];
        for (int i = 0; i < 3; ++i)
            u[i] = build::linear(g, {inverse[0][i], inverse[1][i], inverse[2][i]}, inverse[3][i]);
        out.node = g.remap(s.node, u[0], u[1], u[2]);
    }
    out.bounds = mapped;
    out.growth = growth;
    if (const CopyPattern* copies = copies_apart(s)) out.copies = moved_pattern(*copies, m, out.node);
    return out;
}

Shape move_shape(const Shape& s, glm::dvec3 offset) {
    build::require_finite(offset, "offset");
    return transform_shape(s, translation_matrix(offset), "move");
}

Shape rotate_shape(const Shape& s, glm::dvec3 axis, double degrees) {
    return transform_shape(s, rotation_matrix(axis, degrees), "rotate");
}

Shape scale_shape(const Shape& s, glm::dvec3 factors) {
    return transform_shape(s, scale_matrix(factors), "scale");
}

Shape mirror_shape(const Shape& s, glm::dvec3 normal) {
    return transform_shape(s, mirror_matrix(normal), "mirror");
}

}  // namespace imp
