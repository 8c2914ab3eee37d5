#include <gtest/gtest.h>

#include <cmath>

#include "field/quadrics.hpp"
#include "field_eval.hpp"

namespace imp {
namespace {

using test::field_at;
using test::quadric_form;

TEST(Quadric, CoefficientsFillTheSymmetricMatrix) {
    const glm::dmat4 q = quadric_matrix({1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
    // Row-major reading: | A B C D | B E F G | C F H I | D G I J |
    EXPECT_EQ(q[0][1], 2.0);
    EXPECT_EQ(q[1][0], 2.0);
    EXPECT_EQ(q[3][2], 9.0);
    EXPECT_EQ(q[2][3], 9.0);
    EXPECT_EQ(q[3][3], 10.0);
}

TEST(Quadric, FieldIsThePolynomialWithDoubledCrossTerms) {
    auto g = std::make_shared<Graph>();
    const double A = 1, B = -0.5, C = 0.25, D = 2, E = 3, F = 0.75, G = -1, H = -2, I = 0.5, J = -4;
    const Shape s = make_quadric(g, {A, B, C, D, E, F, G, H, I, J});
    ASSERT_TRUE(s.quadric.has_value());
    for (glm::dvec3 p : test::sample_points(20, 3.0)) {
        const double x = p.x, y = p.y, z = p.z;
        const double expected = A * x * x + 2 * B * x * y + 2 * C * x * z + 2 * D * x + E * y * y +
                                2 * F * y * z + 2 * G * y + H * z * z + 2 * I * z + J;
        EXPECT_NEAR(field_at(s, p), expected, 1e-11);
        EXPECT_NEAR(quadric_form(*s.quadric, p), expected, 1e-11);
    }
}

TEST(Quadric, LeavesOutZeroTerms) {
    auto g = std::make_shared<Graph>();
    // x^2 + y^2 - 1: x, y, their squares, the sum, the constant and the sum with it.
    const Shape c = make_quadric(g, {1, 0, 0, 0, 1, 0, 0, 0, 0, -1});
    EXPECT_EQ(g->count_reachable(c.node), 7u);
}

TEST(Quadric, RejectsAnAsymmetricMatrixNamingTheEntries) {
    auto g = std::make_shared<Graph>();
    glm::dmat4 q(1.0);
    q[2][0] = 0.5;   // row 1, column 3
    try {
        make_quadric(g, q);
        FAIL() << "an asymmetric matrix was accepted";
    } catch (const ShapeError& e) {
        EXPECT_STREQ(e.what(),
                     "quadric matrix must be symmetric: row 1, column 3 is 0.5 but row 3, column 1 is 0");
    }
    EXPECT_THROW(make_quadric(g, glm::dmat4(0.0)), ShapeError);
}

TEST(Quadric, NamedQuadricsUseTheLabMatrices) {
    auto g = std::make_shared<Graph>();
    const glm::dvec3 p(0.3, -1.2, 0.7);
    const double x = p.x, y = p.y, z = p.z;
    EXPECT_NEAR(field_at(make_ellipsoid(g, 1, 2, 3), p), x * x + y * y / 4 + z * z / 9 - 1, 1e-12);
    EXPECT_NEAR(field_at(make_cone(g), p), x * x + y * y - z * z, 1e-12);
    EXPECT_NEAR(field_at(make_cone(g, 2.0), p), x * x + y * y - 4 * z * z, 1e-12);
    EXPECT_NEAR(field_at(make_paraboloid(g), p), x * x + y * y - z, 1e-12);
    EXPECT_NEAR(field_at(make_hyperboloid(g), p), x * x + y * y - z * z - 1, 1e-12);
    EXPECT_NEAR(field_at(make_hyperboloid(g, 2), p), x * x + y * y - z * z + 1, 1e-12);
    EXPECT_EQ((*make_paraboloid(g).quadric)[3][2], -0.5);
    EXPECT_EQ((*make_paraboloid(g).quadric)[2][3], -0.5);
    EXPECT_THROW(make_hyperboloid(g, 3), ShapeError);
    EXPECT_THROW(make_ellipsoid(g, 1, 0, 1), ShapeError);
    EXPECT_THROW(make_cone(g, -1), ShapeError);
}

TEST(Quadric, EllipsoidBoxIsExact) {
    auto g = std::make_shared<Graph>();
    const Shape e = make_ellipsoid(g, 1, 2, 3);
    EXPECT_NEAR(e.bounds.lo.x, -1, 1e-12);
    EXPECT_NEAR(e.bounds.hi.y, 2, 1e-12);
    EXPECT_NEAR(e.bounds.hi.z, 3, 1e-12);
    EXPECT_GT(e.growth, 0.0);
}

TEST(Quadric, GeneralEllipsoidBoxFollowsCentreAndTilt) {
    // A tilted ellipsoid: A = 1, B = 1/2, D = -1, E = 1, G = -1/2, H = 1, J = 0. Its
    // half-widths are sqrt(k (A^-1)_ii), here with k = b^T A^-1 b - J = 1.
    auto g = std::make_shared<Graph>();
    const Shape s = make_quadric(g, {1, 0.5, 0, -1, 1, 0, -0.5, 1, 0, 0});
    // Centre: solve [1 .5; .5 1] c = (1, .5): c = (1, 0).
    const double wx = std::sqrt(4.0 / 3.0);
    EXPECT_NEAR(s.bounds.lo.x, 1 - wx, 1e-12);
    EXPECT_NEAR(s.bounds.hi.x, 1 + wx, 1e-12);
    EXPECT_NEAR(s.bounds.hi.y, wx, 1e-12);
    EXPECT_NEAR(s.bounds.hi.z, 1, 1e-12);
    // The extreme point along x lies on the surface.
    EXPECT_NEAR(field_at(s, {1 + wx, -wx / 2, 0}), 0.0, 1e-12);
}

TEST(Quadric, WithoutInsideIsEmpty) {
    auto g = std::make_shared<Graph>();
    EXPECT_TRUE(make_quadric(g, {1, 0, 0, 0, 1, 0, 0, 1, 0, 1}).bounds.is_empty());
}

TEST(Quadric, UnboundedOnesAreOpen) {
    auto g = std::make_shared<Graph>();
    EXPECT_EQ(make_cone(g).bounds.open_axes(), "x, y, z");
    EXPECT_EQ(make_hyperboloid(g).bounds.open_axes(), "x, y, z");
    EXPECT_EQ(make_hyperboloid(g, 2).bounds.open_axes(), "x, y, z");
    const Shape p = make_paraboloid(g);
    EXPECT_EQ(p.bounds.open_axes(), "x, y, +z");
    EXPECT_EQ(p.bounds.lo.z, 0.0);
    // A cylinder written as a quadric is not definite: no box from the matrix.
    EXPECT_EQ(make_quadric(g, {1, 0, 0, 0, 1, 0, 0, 0, 0, -1}).bounds.open_axes(), "x, y, z");
}

}  // namespace
}  // namespace imp
