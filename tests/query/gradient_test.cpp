// Exact gradients against closed forms, the discrete operators' orders of
// convergence, and normals.

#include <gtest/gtest.h>

#include <cmath>

#include "field/shapes.hpp"
#include "query/curvature.hpp"
#include "query/point_queries.hpp"
#include "query/tape_memo.hpp"
#include "query_test_util.hpp"

namespace imp {
namespace {

class Gradient : public ::testing::Test {
protected:
    std::shared_ptr<Graph> g = std::make_shared<Graph>();
};

TEST_F(Gradient, ValueIsTheField) {
    EXPECT_NEAR(value(compile_tape(make_sphere(g, 1.0)), {3, 0, 4}), 4.0, 1e-15);
    EXPECT_NEAR(value(compile_tape(make_paraboloid(g)), {1, 2, 3}), 2.0, 1e-15);
}

TEST_F(Gradient, ExactForPrimitivesAndQuadrics) {
    const glm::dvec3 p(0.3, -1.1, 0.8);
    EXPECT_VEC_NEAR(*gradient(compile_tape(make_sphere(g, 1.0)), p), glm::normalize(p), 1e-12);
    // Quadric: grad f = 2 (rows 1..3 of Q) (x, y, z, 1).
    const Shape q = make_quadric(g, {1, -0.5, 0.25, 2, 3, 0.75, -1, -2, 0.5, -4});
    const glm::dvec4 h(p, 1.0);
    const glm::dvec3 expected = 2.0 * glm::dvec3(*q.quadric * h);
    EXPECT_VEC_NEAR(*gradient(compile_tape(q), p), expected, 1e-12);
    // Torus: the direction from the tube's centre line.
    const Tape t = compile_tape(make_torus(g, 2.0, 0.5));
    const glm::dvec3 on_ring = 2.0 * glm::normalize(glm::dvec3(p.x, p.y, 0));
    EXPECT_VEC_NEAR(*gradient(t, p), glm::normalize(p - on_ring), 1e-12);
}

TEST_F(Gradient, WorldSpaceUnderNonUniformScale) {
    // sphere(1).scale([a, b, c]) = sqrt((x/a)^2 + (y/b)^2 + (z/c)^2) - 1: its gradient is
    // (x/a^2, y/b^2, z/c^2) / sqrt(...), the inverse transpose applied to the object
    // gradient, not the object gradient itself.
    const glm::dvec3 k(1, 2, 3), p(0.5, 1.5, -2);
    const Tape s = compile_tape(scale_shape(make_sphere(g, 1.0), k));
    const glm::dvec3 u = p / k;
    EXPECT_VEC_NEAR(*gradient(s, p), (p / (k * k)) / glm::length(u), 1e-12);
    // Rotated and moved: the rotated object gradient.
    const glm::dmat4 m = translation_matrix({1, 2, 3}) * rotation_matrix({0, 1, 1}, 70);
    const Shape e = make_ellipsoid(g, 1, 2, 3);
    const Tape moved = compile_tape(transform_shape(e, m));
    const glm::dvec3 local(0.2, -0.4, 1.0);
    const glm::dvec3 object_grad = 2.0 * local / glm::dvec3(1, 4, 9);
    EXPECT_VEC_NEAR(*gradient(moved, glm::dvec3(m * glm::dvec4(local, 1))),
                    glm::dmat3(m) * object_grad, 1e-12);
}

TEST_F(Gradient, NormalIsTheUnitGradient) {
    const Tape e = compile_tape(make_ellipsoid(g, 1, 2, 3));
    const glm::dvec3 p(0.5, 1, 1);
    EXPECT_VEC_NEAR(*normal(e, p), glm::normalize(glm::dvec3(2 * 0.5, 2 * 1 / 4.0, 2 * 1 / 9.0)),
                    1e-12);
    const auto apex = normal(compile_tape(make_cone(g)), {0, 0, 0});
    ASSERT_FALSE(apex);
    EXPECT_EQ(apex.why(), "the normal is undefined at (0, 0, 0): the gradient vanishes there");
    EXPECT_FALSE(gradient(compile_tape(make_sphere(g, 1.0)), {0, 0, 0}));
}

TEST_F(Gradient, BoxesAndCappedCylindersHaveNormalsExactlyOnTheirFaces) {
    const Tape b = compile_tape(make_box(g, {2, 4, 6}));
    EXPECT_VEC_NEAR(*normal(b, {1, 0.2, -0.5}), glm::dvec3(1, 0, 0), 1e-15);
    EXPECT_VEC_NEAR(*normal(b, {0.3, -2, 1}), glm::dvec3(0, -1, 0), 1e-15);
    EXPECT_VEC_NEAR(*normal(b, {0, 0, 3}), glm::dvec3(0, 0, 1), 1e-15);
    // Just inside and just outside agree with the face.
    EXPECT_VEC_NEAR(*gradient(b, {0.999, 0.2, 0}), glm::dvec3(1, 0, 0), 1e-15);
    EXPECT_VEC_NEAR(*gradient(b, {1.001, 0.2, 0}), glm::dvec3(1, 0, 0), 1e-15);
    // Deep inside the gradient is the nearest face's, outside a corner it points away.
    EXPECT_VEC_NEAR(*gradient(b, {0.1, 0.2, 2.5}), glm::dvec3(0, 0, 1), 1e-15);
    EXPECT_VEC_NEAR(*gradient(b, {2, 3, 4}), glm::normalize(glm::dvec3(1, 1, 1)), 1e-15);
    const Tape c = compile_tape(make_capped_cylinder(g, 1.0, 2.0));
    EXPECT_VEC_NEAR(*normal(c, {0.3, 0.2, 1}), glm::dvec3(0, 0, 1), 1e-15);
    EXPECT_VEC_NEAR(*normal(c, {0, -1, 0.4}), glm::dvec3(0, -1, 0), 1e-15);
    const Tape r = compile_tape(make_rounded_box(g, {2, 2, 2}, 0.25));
    EXPECT_VEC_NEAR(*normal(r, {1, 0, 0}), glm::dvec3(1, 0, 0), 1e-15);
    // Curvature on a flat face is 0, on the rounded edge 1/(2 * 0.25).
    EXPECT_NEAR(curvatures(r, {0, 0, 1})->mean, 0.0, 1e-12);
    const glm::dvec3 on_edge = glm::dvec3(0.75, 0.75, 0) + 0.25 * glm::normalize(glm::dvec3(1, 1, 0));
    EXPECT_NEAR(curvatures(r, on_edge)->mean, 2.0, 1e-9);
}

TEST_F(Gradient, ExtrudedRectanglesHaveUnitGradientsExactlyOnTheirFaces) {
    // A slab distance of a slab distance: on the rectangle's faces the inner distance
    // is its guard's tiny value, not 0, and one of the outer guard's terms must still
    // move with the face.
    const Tape e = compile_tape(extrude_profile(make_rect(g, {1.0, 0.78}), 0.3));
    const std::pair<glm::dvec3, glm::dvec3> faces[] = {
        {{0.1, 0.39, 0.1}, {0, 1, 0}},   {{0.1, -0.39, 0.2}, {0, -1, 0}}, {{0.5, 0.1, 0.1}, {1, 0, 0}},
        {{-0.5, -0.2, 0.25}, {-1, 0, 0}}, {{0.1, 0.1, 0.3}, {0, 0, 1}},    {{-0.2, 0.3, 0.0}, {0, 0, -1}},
    };
    for (const auto& [p, n] : faces) {
        EXPECT_VEC_NEAR(*gradient(e, p), n, 1e-15);
        const auto c = curvatures(e, p);
        ASSERT_TRUE(c.has_value()) << p.x << ", " << p.y << ", " << p.z;
        EXPECT_EQ(c->mean, 0.0);
    }
}

TEST_F(Gradient, CentralDifferenceIsExactForQuadrics) {
    const Tape q = compile_tape(make_quadric(g, {1, -0.5, 0.25, 2, 3, 0.75, -1, -2, 0.5, -4}));
    const glm::dvec3 p(0.4, 0.1, -0.6);
    for (double h : {0.5, 0.1, 1e-3})
        EXPECT_VEC_NEAR(*gradient_central(q, p, h), *gradient(q, p), 1e-9);
    // Forward differences are not: they are off by h times the second derivative.
    const glm::dvec3 forward = *gradient_forward(q, p, 0.1);
    EXPECT_NEAR(forward.x - gradient(q, p)->x, 0.1 * 1.0, 1e-9);   // h f_xx / 2, f_xx = 2A
}

// The error of an operator at step h, on a non-polynomial field.
double error_at(const Tape& t, glm::dvec3 p, double h, bool central) {
    const glm::dvec3 approx = central ? *gradient_central(t, p, h) : *gradient_forward(t, p, h);
    return glm::length(approx - *gradient(t, p));
}

TEST_F(Gradient, DiscreteOperatorsConvergeAtTheirOrders) {
    const Tape t = compile_tape(rotate_shape(make_torus(g, 1.0, 0.4), {1, 1, 0}, 25));
    const glm::dvec3 p(1.1, 0.3, 0.2);
    for (double h : {1e-2, 5e-3, 2.5e-3}) {
        // Halving h halves the forward error and quarters the central one.
        EXPECT_NEAR(error_at(t, p, h, false) / error_at(t, p, h / 2, false), 2.0, 0.05);
        EXPECT_NEAR(error_at(t, p, h, true) / error_at(t, p, h / 2, true), 4.0, 0.05);
    }
}

TEST_F(Gradient, DiscreteCurvatureConvergesAtSecondOrder) {
    const Tape t = compile_tape(make_torus(g, 1.0, 0.4));
    const glm::dvec3 p(1.2, 0.5, 0.3);
    const double exact = curvatures(t, p)->mean;
    auto err = [&](double h) { return std::fabs(*mean_curvature_discrete(t, p, h) - exact); };
    for (double h : {2e-2, 1e-2, 5e-3}) EXPECT_NEAR(err(h) / err(h / 2), 4.0, 0.1);
    EXPECT_NEAR(*mean_curvature_discrete(compile_tape(make_sphere(g, 2.0)), {0, 2, 0}, 1e-4), 0.5, 1e-7);
}

TEST_F(Gradient, RejectsABadStep) {
    const Tape s = compile_tape(make_sphere(g, 1.0));
    EXPECT_THROW(gradient_central(s, {1, 0, 0}, 0.0), QueryError);
    EXPECT_THROW(gradient_forward(s, {1, 0, 0}, -1e-3), QueryError);
    EXPECT_THROW(mean_curvature_discrete(s, {1, 0, 0}, std::nan("")), QueryError);
}

TEST_F(Gradient, BlendsStayFiniteFarAway) {
    // p = 100 with the fields 999 and 1999 at p: values, gradients and curvature are
    // finite, and the gradient is the deciding field's.
    const Shape a = make_sphere(g, 1.0);
    const Shape b = make_sphere(g, 1.0, {3000, 0, 0});
    for (const Shape& s : {shape_blend_union(a, b, 100), shape_blend_intersection(a, b, 100),
                           shape_blend_difference(a, b, 100)}) {
        const glm::dvec3 p(1000, 0, 0);
        const double v = value(compile_tape(s), p);
        EXPECT_TRUE(std::isfinite(v));
        const auto grad = gradient(compile_tape(s), p);
        ASSERT_TRUE(grad) << grad.why();
        EXPECT_NEAR(std::fabs(grad->x), 1.0, 1e-12);
        const auto c = curvatures(compile_tape(s), p + glm::dvec3(0, 0.5, 0));
        ASSERT_TRUE(c) << c.why();
        EXPECT_TRUE(std::isfinite(c->mean));
    }
    // And where the two fields are equal and large: 1000 - ln(2)/p, gradient finite.
    const Tape u =
        compile_tape(shape_blend_union(make_sphere(g, 1.0, {-1, 0, 0}), make_sphere(g, 1.0, {1, 0, 0}), 100));
    const glm::dvec3 far(0, 1001, 0);
    const double a_value = glm::length(far - glm::dvec3(-1, 0, 0)) - 1;
    EXPECT_NEAR(value(u, far), a_value - std::log(2.0) / 100, 1e-9);
    const auto grad = gradient(u, far);
    ASSERT_TRUE(grad);
    EXPECT_NEAR(grad->x, 0.0, 1e-12);
    EXPECT_TRUE(curvatures(u, far));
}

}  // namespace
}  // namespace imp
