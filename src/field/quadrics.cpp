#include "field/quadrics.hpp"

#include <algorithm>
#include <cmath>

#include "field/field_builders.hpp"
#include "field/linear_algebra.hpp"

namespace imp {

namespace {

// Q's entry in row r, column c (Q is symmetric, but transformed matrices may differ
// from symmetric by rounding, so the two halves are averaged).
double entry(const glm::dmat4& q, int r, int c) { return 0.5 * (q[c][r] + q[r][c]); }

Shape quadric_shape(std::shared_ptr<Graph> g, const glm::dmat4& q, Bounds bounds, double growth,
                    std::string kind) {
    Shape s = build::make_shape(g, quadric_node(*g, q), bounds, growth, std::move(kind));
    s.quadric = q;
    return s;
}

glm::dmat4 diagonal_quadric(double a, double e, double h, double j) {
    glm::dmat4 q(0.0);
    q[0][0] = a;
    q[1][1] = e;
    q[2][2] = h;
    q[3][3] = j;
    return q;
}

}  // namespace

glm::dmat4 quadric_matrix(const std::array<double, 10>& k) {
    const auto [A, B, C, D, E, F, G, H, I, J] = k;
    // Symmetric, so glm's column-major layout reads the same as rows.
    return glm::dmat4(A, B, C, D,
                      B, E, F, G,
                      C, F, H, I,
                      D, G, I, J);
}

NodeId quadric_node(Graph& g, const glm::dmat4& q) {
    const NodeId p[4] = {g.x(), g.y(), g.z(), g.constant(1.0)};
    NodeId sum = g.constant(entry(q, 3, 3));
    for (int r = 0; r < 3; ++r) {
        for (int c = r; c < 4; ++c) {
            // Off-diagonal entries appear twice in p^T Q p.
            const double k = (r == c ? 1.0 : 2.0) * entry(q, r, c);
            if (k == 0.0) continue;
            const NodeId term = r == c ? g.square(p[r]) : g.mul(p[r], p[c]);
            sum = g.add(sum, build::scaled(g, k, term));
        }
    }
    return sum;
}

QuadricBox quadric_box(const glm::dmat4& q) {
    glm::dmat3 a;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) a[c][r] = entry(q, r, c);
    const glm::dvec3 eig = symmetric_eigenvalues(a);
    if (!(eig[0] > 1e-14 * std::fabs(eig[2]))) return {Bounds::everything(), 0.0};
    // Positive definite: f = (p - p0)^T A (p - p0) - k with p0 = -A^-1 b. The inside
    // is an ellipsoid whose half-width along axis i is sqrt(k (A^-1)_ii).
    const glm::dvec3 b{entry(q, 0, 3), entry(q, 1, 3), entry(q, 2, 3)};
    const glm::dmat3 inv = glm::inverse(a);
    const glm::dvec3 center = -(inv * b);
    const double k = glm::dot(b, inv * b) - entry(q, 3, 3);
    if (k < 0.0) return {Bounds::nothing(), 0.0};
    glm::dvec3 half;
    for (int i = 0; i < 3; ++i) half[i] = std::sqrt(k * std::max(inv[i][i], 0.0));
    // With g = |p - p0|_A - sqrt(k) >= sqrt(eig0) * distance(p, ellipsoid),
    // f = g (g + 2 sqrt(k)) >= 2 sqrt(k eig0) * distance(p, box).
    return {Bounds::box(center - half, center + half), 2.0 * std::sqrt(k * eig[0])};
}

Shape make_quadric(std::shared_ptr<Graph> g, const glm::dmat4& q) {
    double largest = 0.0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(q[c][r]))
                throw ShapeError("quadric matrix entries must be finite (row " +
                                 std::to_string(r + 1) + ", column " + std::to_string(c + 1) +
                                 " is " + build::show(q[c][r]) + ")");
            largest = std::max(largest, std::fabs(q[c][r]));
        }
    if (largest == 0.0) throw ShapeError("quadric matrix must have a non-zero entry");
    for (int r = 0; r < 4; ++r)
        for (int c = r + 1; c < 4; ++c)
            if (std::fabs(q[c][r] - q[r][c]) > 1e-12 * largest)
                throw ShapeError("quadric matrix must be symmetric: row " + std::to_string(r + 1) +
                                 ", column " + std::to_string(c + 1) + " is " +
                                 build::show(q[c][r]) + " but row " + std::to_string(c + 1) +
                                 ", column " + std::to_string(r + 1) + " is " +
                                 build::show(q[r][c]));
    glm::dmat4 sym;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) sym[c][r] = entry(q, r, c);
    const QuadricBox box = quadric_box(sym);
    return quadric_shape(g, sym, box.bounds, box.growth, "quadric");
}

Shape make_quadric(std::shared_ptr<Graph> g, const std::array<double, 10>& coefficients) {
    return make_quadric(std::move(g), quadric_matrix(coefficients));
}

Shape make_ellipsoid(std::shared_ptr<Graph> g, double a, double b, double c) {
    build::require_positive(a, "semi-axis a");
    build::require_positive(b, "semi-axis b");
    build::require_positive(c, "semi-axis c");
    const glm::dmat4 q = diagonal_quadric(1.0 / (a * a), 1.0 / (b * b), 1.0 / (c * c), -1.0);
    const QuadricBox box = quadric_box(q);
    return quadric_shape(g, q, box.bounds, box.growth, "ellipsoid");
}

Shape make_cone(std::shared_ptr<Graph> g, double t) {
    build::require_positive(t, "slope");
    return quadric_shape(g, diagonal_quadric(1.0, 1.0, -t * t, 0.0), Bounds::everything(), 0.0,
                         "cone");
}

Shape make_paraboloid(std::shared_ptr<Graph> g) {
    glm::dmat4 q = diagonal_quadric(1.0, 1.0, 0.0, 0.0);
    q[3][2] = q[2][3] = -0.5;
    // Inside needs z >= x^2 + y^2 >= 0; below z = 0, f >= -z, the distance to z = 0.
    Bounds box = Bounds::everything();
    box.lo.z = 0.0;
    return quadric_shape(g, q, box, 1.0, "paraboloid");
}

Shape make_hyperboloid(std::shared_ptr<Graph> g, int sheets) {
    if (sheets != 1 && sheets != 2)
        throw ShapeError("sheets must be 1 or 2 (got " + std::to_string(sheets) + ")");
    return quadric_shape(g, diagonal_quadric(1.0, 1.0, -1.0, sheets == 1 ? -1.0 : 1.0),
                         Bounds::everything(), 0.0, "hyperboloid");
}

}  // namespace imp
