#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "field/primitives.hpp"
#include "field/quadrics.hpp"
#include "field/transforms.hpp"
#include "field_eval.hpp"

namespace imp {
namespace {

using test::field_at;

glm::dvec3 apply(const glm::dmat4& m, glm::dvec3 p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); }

// True when every node under root is a leaf, +, -, *, negation or a square.
bool only_polynomial_ops(const Graph& g, NodeId root) {
    std::vector<NodeId> stack{root};
    while (!stack.empty()) {
        const Node& n = g.node(stack.back());
        stack.pop_back();
        switch (n.op) {
        case Op::Const: case Op::X: case Op::Y: case Op::Z: break;
        case Op::Add: case Op::Sub: case Op::Mul: case Op::Neg: case Op::Square:
            stack.push_back(n.a);
            if (n.b != kNoNode) stack.push_back(n.b);
            break;
        default: return false;
        }
    }
    return true;
}

TEST(Transform, EvaluatesTheFieldAtTheInverseImage) {
    auto g = std::make_shared<Graph>();
    const Shape t = make_torus(g, 1.0, 0.25);
    glm::dmat4 m = translation_matrix({1, 2, 3}) * rotation_matrix({1, 1, 0}, 37) *
                   scale_matrix({2, 0.5, 1.5});
    const Shape moved = transform_shape(t, m);
    for (glm::dvec3 p : test::sample_points(25, 2.0))
        EXPECT_NEAR(field_at(moved, apply(m, p)), field_at(t, p), 1e-12);
}

TEST(Transform, MoveRotateScaleMirror) {
    auto g = std::make_shared<Graph>();
    const Shape s = make_sphere(g, 1.0);
    EXPECT_NEAR(field_at(move_shape(s, {3, 0, 0}), {3, 0, 0}), -1.0, 1e-12);
    // A quarter turn about z takes the +x end of a capsule to +y.
    const Shape c = make_capsule(g, {0, 0, 0}, {2, 0, 0}, 0.5);
    const Shape r = rotate_shape(c, {0, 0, 1}, 90);
    EXPECT_NEAR(field_at(r, {0, 2, 0}), -0.5, 1e-12);
    EXPECT_NEAR(field_at(r, {2, 0, 0}), std::sqrt(4.0) - 0.5, 1e-12);
    // scale(s, k) is f(p / k): no longer a distance under non-uniform scale.
    const Shape e = scale_shape(s, {2, 1, 1});
    EXPECT_NEAR(field_at(e, {4, 0, 0}), 1.0, 1e-12);
    EXPECT_NEAR(field_at(e, {0, 2, 0}), 1.0, 1e-12);
    // Mirroring in the x = 0 plane swaps a shifted sphere to the other side.
    const Shape m = mirror_shape(move_shape(s, {2, 0, 0}), {1, 0, 0});
    EXPECT_NEAR(field_at(m, {-2, 0, 0}), -1.0, 1e-12);
    EXPECT_NEAR(field_at(m, {2, 0, 0}), 3.0, 1e-12);
}

TEST(Transform, QuarterTurnsAreExact) {
    const glm::dmat4 r = rotation_matrix({1, 0, 0}, 90);
    EXPECT_EQ(apply(r, {0, 1, 0}), glm::dvec3(0, 0, 1));
    EXPECT_EQ(apply(rotation_matrix({0, 0, 1}, -270), {1, 0, 0}), glm::dvec3(0, 1, 0));
    EXPECT_EQ(apply(rotation_matrix({0, 1, 0}, 180), {1, 0, 0}), glm::dvec3(-1, 0, 0));
}

TEST(Transform, RotationIsCounterClockwiseAboutTheAxis) {
    const glm::dvec3 p = apply(rotation_matrix({0, 0, 1}, 30), {1, 0, 0});
    EXPECT_NEAR(p.x, std::cos(std::numbers::pi / 6), 1e-15);
    EXPECT_NEAR(p.y, std::sin(std::numbers::pi / 6), 1e-15);
}

TEST(Transform, QuadricStaysAnExactQuadric) {
    auto g = std::make_shared<Graph>();
    const Shape e = make_ellipsoid(g, 1, 2, 3);
    const glm::dmat4 m = translation_matrix({1, -2, 0.5}) * rotation_matrix({1, 2, 3}, 40) *
                         scale_matrix({1.5, 0.5, 2});
    const Shape t = transform_shape(e, m);
    ASSERT_TRUE(t.quadric.has_value());
    const glm::dmat4 inv = glm::inverse(m);
    const glm::dmat4 expected = glm::transpose(inv) * *e.quadric * inv;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR((*t.quadric)[c][r], expected[c][r], 1e-12);
    for (glm::dvec3 p : test::sample_points(20, 3.0)) {
        EXPECT_NEAR(field_at(t, apply(m, p)), field_at(e, p), 1e-11);
        EXPECT_NEAR(field_at(t, p), test::quadric_form(expected, p), 1e-11);
    }
    // Rebuilt from Q', not wrapped around the old graph: ten terms of at most four
    // nodes each (coefficient, monomial, product, sum) plus x, y, z and J.
    EXPECT_LE(g->count_reachable(t.node), 44u);
    EXPECT_TRUE(only_polynomial_ops(*g, t.node));
}

TEST(Transform, QuadricBoxIsRecomputedExactly) {
    auto g = std::make_shared<Graph>();
    // A sphere of radius 2 as an ellipsoid, rotated: its box stays +-2 about the centre.
    const Shape e = make_ellipsoid(g, 2, 2, 2);
    const Shape t = move_shape(rotate_shape(e, {1, 1, 1}, 33), {5, 0, 0});
    EXPECT_NEAR(t.bounds.lo.x, 3.0, 1e-12);
    EXPECT_NEAR(t.bounds.hi.x, 7.0, 1e-12);
    EXPECT_NEAR(t.bounds.hi.z, 2.0, 1e-12);
}

TEST(Transform, BoxesMapCornersAndKeepOpenSidesOpen) {
    auto g = std::make_shared<Graph>();
    const Shape c = make_infinite_cylinder(g, 1.0);
    const Shape r = rotate_shape(c, {1, 0, 0}, 90);   // axis along y now
    EXPECT_EQ(r.bounds.open_axes(), "y");
    EXPECT_EQ(r.bounds.lo.z, -1.0);
    EXPECT_EQ(r.bounds.hi.x, 1.0);
    const Shape tilted = rotate_shape(c, {1, 0, 0}, 45);
    EXPECT_EQ(tilted.bounds.open_axes(), "y, z");
    const Shape p = move_shape(make_paraboloid(g), {0, 0, -0.9});
    EXPECT_EQ(p.bounds.lo.z, -0.9);
    const Shape b = rotate_shape(make_box(g, {2, 2, 2}), {0, 0, 1}, 45);
    EXPECT_NEAR(b.bounds.hi.x, std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(b.bounds.hi.z, 1.0, 1e-12);
}

TEST(Transform, GrowthShrinksWithTheLargestStretch) {
    auto g = std::make_shared<Graph>();
    const Shape s = scale_shape(make_sphere(g, 1.0), {4, 1, 2});
    EXPECT_NEAR(s.growth, 0.25, 1e-12);
    EXPECT_NEAR(move_shape(make_sphere(g, 1.0), {1, 1, 1}).growth, 1.0, 1e-12);
}

TEST(Transform, HugeAxesStillGiveRotations) {
    const glm::dmat4 r = rotation_matrix({1e308, 1e308, 0}, 90);
    const glm::dmat4 same = rotation_matrix({1, 1, 0}, 90);
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(r[c][k], same[c][k], 1e-15);
}

TEST(Transform, RejectsSingularAndNonAffineMatrices) {
    auto g = std::make_shared<Graph>();
    const Shape s = make_sphere(g, 1.0);
    EXPECT_THROW(scale_shape(s, {1, 0, 1}), ShapeError);
    glm::dmat4 flat(1.0);
    flat[2][2] = 0.0;
    EXPECT_THROW(transform_shape(s, flat), ShapeError);
    glm::dmat4 projective(1.0);
    projective[0][3] = 0.5;   // last row (0.5, 0, 0, 1)
    EXPECT_THROW(transform_shape(s, projective), ShapeError);
    EXPECT_THROW(rotate_shape(s, {0, 0, 0}, 10), ShapeError);
    EXPECT_THROW(mirror_shape(s, {0, 0, 0}), ShapeError);
}

}  // namespace
}  // namespace imp
