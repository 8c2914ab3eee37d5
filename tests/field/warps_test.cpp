// Domain warps against their definitions: the twisted section is the turned one, the
// bent neutral plane keeps its lengths, the tapered section is the scaled one, and
// every box and growth rate holds.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "box_checks.hpp"
#include "field/shapes.hpp"
#include "field_eval.hpp"

namespace imp {
namespace {

using test::expect_box_and_growth_hold;
using test::field_at;
using test::sample_points;

constexpr double kPi = std::numbers::pi;

class Warps : public ::testing::Test {
protected:
    std::shared_ptr<Graph> g = std::make_shared<Graph>();
    // Asymmetric, so that a wrong turn or mirror shows.
    Shape lopsided() {
        return shape_union(make_box(g, {1.2, 0.6, 2.0}, {0.3, 0.1, 0.0}), make_sphere(g, 0.4, {0.6, 0.5, 0.7}));
    }
};

TEST_F(Warps, TwistTurnsEachSectionAsRotateDoes) {
    const Shape s = lopsided();
    const Shape t = twist_shape(s, 40.0);
    for (glm::dvec3 p : sample_points(200, 1.5)) {
        const Shape turned = rotate_shape(s, {0, 0, 1}, 40.0 * p.z);
        EXPECT_NEAR(field_at(t, p), field_at(turned, p), 1e-12);
    }
    EXPECT_EQ(twist_shape(s, 0.0).node, s.node);
    EXPECT_EQ(t.kind, "twist");
}

TEST_F(Warps, TwistAboutAnyAxis) {
    const Shape s = lopsided();
    for (glm::dvec3 axis : {glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(1, 2, 2)}) {
        const Shape t = twist_shape(s, -25.0, axis);
        const glm::dvec3 a = glm::normalize(axis);
        for (glm::dvec3 p : sample_points(100, 1.5)) {
            const Shape turned = rotate_shape(s, a, -25.0 * glm::dot(p, a));
            EXPECT_NEAR(field_at(t, p), field_at(turned, p), 1e-12);
        }
        expect_box_and_growth_hold(t, "twist about an axis");
    }
}

TEST_F(Warps, TwistBoxIsTheDiscOfTheLargestRadius) {
    const Shape t = twist_shape(make_box(g, {2, 1, 4}), 30.0);
    EXPECT_NEAR(t.bounds.hi.x, std::sqrt(1.25), 1e-15);
    EXPECT_NEAR(t.bounds.lo.y, -std::sqrt(1.25), 1e-15);
    EXPECT_EQ(t.bounds.lo.z, -2.0);
    EXPECT_EQ(t.bounds.hi.z, 2.0);
    EXPECT_EQ(t.growth, 1.0);
    expect_box_and_growth_hold(t, "twisted box");
    expect_box_and_growth_hold(offset_shape(t, 0.5), "offset of a twisted box");
}

TEST_F(Warps, BendKeepsLengthsAlongItsNeutralPlane) {
    const Shape s = lopsided();
    const double rate = 20.0, R = 180.0 / (kPi * rate);
    const Shape b = bend_shape(s, rate);
    for (glm::dvec3 q : sample_points(200, 1.5)) {
        // Object point (u, v, w) lies at angle u / R, distance R - w from the centre line.
        const double theta = q.x / R, rho = R - q.z;
        const glm::dvec3 p(rho * std::sin(theta), q.y, R - rho * std::cos(theta));
        EXPECT_NEAR(field_at(b, p), field_at(s, q), 1e-12);
    }
    expect_box_and_growth_hold(b, "bend");
    expect_box_and_growth_hold(offset_shape(b, 0.3), "offset of a bend");
}

TEST_F(Warps, NegativeBendCurlsDownwards) {
    const Shape s = lopsided();
    const double R = 180.0 / (kPi * 20.0);
    const Shape b = bend_shape(s, -20.0);
    for (glm::dvec3 q : sample_points(100, 1.5)) {
        const double theta = q.x / R, rho = R + q.z;
        const glm::dvec3 p(rho * std::sin(theta), q.y, -(R - rho * std::cos(theta)));
        EXPECT_NEAR(field_at(b, p), field_at(s, q), 1e-12);
    }
    expect_box_and_growth_hold(b, "downward bend");
}

TEST_F(Warps, BentBoxHoldsTheArc) {
    // A strip 2 pi R long bent into a full ring of radius R.
    const double R = 2.0, rate = 180.0 / (kPi * R);
    const Bounds box = bent_bounds(Bounds::box({-kPi * R, -1, -0.1}, {kPi * R, 1, 0.1}), rate * kPi / 180.0);
    EXPECT_NEAR(box.lo.x, -2.1, 1e-12);
    EXPECT_NEAR(box.hi.x, 2.1, 1e-12);
    EXPECT_NEAR(box.lo.z, -0.1, 1e-12);
    EXPECT_NEAR(box.hi.z, 4.1, 1e-12);
    // A quarter of it.
    const Bounds quarter = bent_bounds(Bounds::box({0, -1, -0.1}, {kPi * R / 2, 1, 0.1}), 1.0 / R);
    EXPECT_NEAR(quarter.lo.x, 0.0, 1e-12);
    EXPECT_NEAR(quarter.hi.x, 2.1, 1e-12);
    EXPECT_NEAR(quarter.lo.z, -0.1, 1e-12);
    EXPECT_NEAR(quarter.hi.z, 2.0, 1e-12);
}

TEST_F(Warps, TaperScalesEachSection) {
    const Shape s = lopsided();
    const Shape t = taper_shape(s, -0.3);
    for (glm::dvec3 p : sample_points(200, 1.5)) {
        const double z = std::clamp(p.z, s.bounds.lo.z, s.bounds.hi.z);
        const double k = 1.0 - 0.3 * z;
        EXPECT_NEAR(field_at(t, p), field_at(s, {p.x / k, p.y / k, p.z}), 1e-12);
    }
    expect_box_and_growth_hold(t, "taper");
    expect_box_and_growth_hold(shape_smooth_union(t, make_sphere(g, 0.3), 0.4), "smooth union with a taper");
    EXPECT_GT(t.growth, 0.0);
}

TEST_F(Warps, TaperToAPointEndsAtTheApex) {
    // The factor 1 - z/2 reaches 0 at z = 2, inside the cylinder's range [-3, 3].
    const Shape t = taper_shape(make_capped_cylinder(g, 1.0, 6.0), -0.5);
    EXPECT_NEAR(t.bounds.hi.z, 2.0, 1e-15);
    EXPECT_NEAR(t.bounds.hi.x, 2.5, 1e-15);   // the factor at z = -3
    EXPECT_LT(field_at(t, {0, 0, 1.9}), 0.0);
    EXPECT_GT(field_at(t, {0.1, 0, 1.9}), 0.0);   // the section there has radius 0.05
    EXPECT_GT(field_at(t, {0, 0, 2.5}), 0.0);
    EXPECT_TRUE(std::isfinite(field_at(t, {0, 0, 2.0})));
    expect_box_and_growth_hold(t, "taper to a point");
}

TEST_F(Warps, ElongatedSphereIsACapsule) {
    const Shape e = elongate_shape(make_sphere(g, 0.5), {2, 0, 0});
    const Shape c = make_capsule(g, {-1, 0, 0}, {1, 0, 0}, 0.5);
    for (glm::dvec3 p : sample_points(300, 2.0)) EXPECT_NEAR(field_at(e, p), field_at(c, p), 1e-14);
    EXPECT_EQ(e.bounds.lo, glm::dvec3(-1.5, -0.5, -0.5));
    expect_box_and_growth_hold(elongate_shape(lopsided(), {1, 0.5, 2}), "elongate");
    EXPECT_THROW(elongate_shape(e, {-1, 0, 0}), ShapeError);
}

TEST_F(Warps, SymmetricKeepsOneHalfAndItsMirror) {
    const Shape s = lopsided();
    const Shape sx = symmetric_shape(s, {1, 0, 0});
    const Shape sn = symmetric_shape(s, {0, -1, 0});
    const glm::dvec3 n = glm::normalize(glm::dvec3(1, 1, 0));
    const Shape sd = symmetric_shape(s, n);
    for (glm::dvec3 p : sample_points(200, 1.5)) {
        EXPECT_NEAR(field_at(sx, p), field_at(s, {std::fabs(p.x), p.y, p.z}), 1e-15);
        EXPECT_NEAR(field_at(sn, p), field_at(s, {p.x, -std::fabs(p.y), p.z}), 1e-15);
        const double d = glm::dot(n, p);
        EXPECT_NEAR(field_at(sd, p), field_at(s, d >= 0 ? p : p - 2 * d * n), 1e-12);
    }
    EXPECT_EQ(sx.bounds.lo.x, -1.0);
    EXPECT_EQ(sx.bounds.hi.x, 1.0);
    expect_box_and_growth_hold(sx, "symmetric in x");
    expect_box_and_growth_hold(sd, "symmetric in a diagonal plane");
}

TEST_F(Warps, MorphBlendsTheFieldsLinearly) {
    const Shape a = make_sphere(g, 1.0), b = make_box(g, {3, 1, 1}, {1, 0, 0});
    const Shape m = morph_shapes(a, b, 0.25);
    for (glm::dvec3 p : sample_points(100, 2.0))
        EXPECT_NEAR(field_at(m, p), 0.75 * field_at(a, p) + 0.25 * field_at(b, p), 1e-14);
    EXPECT_EQ(morph_shapes(a, b, 0.0).node, a.node);
    EXPECT_EQ(morph_shapes(a, b, 1.0).node, b.node);
    expect_box_and_growth_hold(m, "morph");
    EXPECT_FALSE(morph_shapes(a, b, 1.5).bounds.is_bounded());   // extrapolated: nothing is known
}

TEST_F(Warps, BadArgumentsAreShapeErrors) {
    const Shape s = make_sphere(g, 1.0);
    EXPECT_THROW(twist_shape(s, std::nan(""), {0, 0, 1}), ShapeError);
    EXPECT_THROW(twist_shape(s, 10.0, {0, 0, 0}), ShapeError);
    EXPECT_THROW(bend_shape(s, INFINITY), ShapeError);
    EXPECT_THROW(taper_shape(s, NAN), ShapeError);
    EXPECT_THROW(symmetric_shape(s, {0, 0, 0}), ShapeError);
    EXPECT_THROW(morph_shapes(s, s, INFINITY), ShapeError);
}

}  // namespace
}  // namespace imp
