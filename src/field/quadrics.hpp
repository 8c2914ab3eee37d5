#pragma once
// Algebraic quadric fields f(p) = p^T Q p with p = (x, y, z, 1) and Q symmetric:
//
//   Q = | A B C D |
//       | B E F G |   f = Ax^2 + 2Bxy + 2Cxz + 2Dx + Ey^2 + 2Fyz + 2Gy + Hz^2 + 2Iz + J
//       | C F H I |
//       | D G I J |
//
// These are not distances: they are the lab's fields, kept exact (Shape::quadric
// holds Q, and transforms map it to M^-T Q M^-1).

#include <array>
#include <memory>

#include <glm/glm.hpp>

#include "field/shape.hpp"

namespace imp {

// From the ten coefficients A..J.
glm::dmat4 quadric_matrix(const std::array<double, 10>& coefficients);

// Any symmetric Q with at least one non-zero entry; throws ShapeError naming the
// first asymmetric pair (1-based row, column) otherwise.
Shape make_quadric(std::shared_ptr<Graph> g, const glm::dmat4& q);
Shape make_quadric(std::shared_ptr<Graph> g, const std::array<double, 10>& coefficients);

// x^2/a^2 + y^2/b^2 + z^2/c^2 - 1.
Shape make_ellipsoid(std::shared_ptr<Graph> g, double a, double b, double c);
// x^2 + y^2 - t^2 z^2 (t = 1: the lab's cone x^2 + y^2 - z^2).
Shape make_cone(std::shared_ptr<Graph> g, double t = 1.0);
// x^2 + y^2 - z.
Shape make_paraboloid(std::shared_ptr<Graph> g);
// x^2 + y^2 - z^2 - 1 (one sheet) or x^2 + y^2 - z^2 + 1 (two sheets).
Shape make_hyperboloid(std::shared_ptr<Graph> g, int sheets = 1);

// The graph of p^T Q p, built term by term with zero terms left out.
NodeId quadric_node(Graph& g, const glm::dmat4& q);

// What the matrix alone says about the box: for an ellipsoid-like Q (positive
// definite upper 3x3) the exact box and its growth rate; otherwise everything.
struct QuadricBox {
    Bounds bounds;
    double growth = 0.0;
};
QuadricBox quadric_box(const glm::dmat4& q);

}  // namespace imp
