// Profile CSG against its closed forms on two half-spaces meeting at right angles
// (x <= 0 and y <= 0), where the round profile is a circle of radius r and the
// chamfer a line r from the crease along each face; and its boxes.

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

constexpr double kSqrt2 = std::numbers::sqrt2;

class ProfileCsg : public ::testing::Test {
protected:
    std::shared_ptr<Graph> g = std::make_shared<Graph>();
    Shape a = make_plane(g, {1, 0, 0}, 0.0);   // f = x
    Shape b = make_plane(g, {0, 1, 0}, 0.0);   // f = y
    double r = 0.4;
};

TEST_F(ProfileCsg, RoundUnionFillsTheCreaseWithACircle) {
    const Shape u = shape_round_union(a, b, r);
    EXPECT_NEAR(field_at(u, {0, 0, 0}), r - kSqrt2 * r, 1e-15);
    // On the circle of radius r around (r, r), for points in the fillet.
    for (double t : {0.1, 0.5, 0.8, 1.2}) {
        const glm::dvec3 p(r - r * std::cos(t), r - r * std::sin(t), 3.0);
        EXPECT_NEAR(field_at(u, p), 0.0, 1e-15) << t;
    }
    // Where either field is at least r it is the sharp union; where both are below,
    // the fillet's field, below min(a, b).
    EXPECT_NEAR(field_at(u, {0.1, 2.0, 0.0}), 0.1, 1e-15);
    EXPECT_NEAR(field_at(u, {-1.0, 0.5, 0.0}), -1.0, 1e-15);
    EXPECT_NEAR(field_at(u, {1.0, 2.0, 0.0}), 1.0, 1e-15);
    EXPECT_NEAR(field_at(u, {-1.0, 0.2, 0.0}), r - std::hypot(r + 1.0, r - 0.2), 1e-15);
    EXPECT_EQ(shape_round_union(a, b, 0.0).node, shape_union(a, b).node);
}

TEST_F(ProfileCsg, RoundIntersectionRoundsTheEdge) {
    const Shape i = shape_round_intersection(a, b, r);
    EXPECT_NEAR(field_at(i, {0, 0, 0}), kSqrt2 * r - r, 1e-15);
    for (double t : {0.1, 0.5, 0.8, 1.2}) {
        const glm::dvec3 p(-r + r * std::cos(t), -r + r * std::sin(t), -1.0);
        EXPECT_NEAR(field_at(i, p), 0.0, 1e-15) << t;
    }
    EXPECT_NEAR(field_at(i, {-2.0, -0.1, 0.0}), -0.1, 1e-15);
    EXPECT_NEAR(field_at(i, {-2.0, -3.0, 0.0}), -2.0, 1e-15);
    // The difference is the intersection with the complement.
    const Shape d = shape_round_difference(a, b, r);
    EXPECT_NEAR(field_at(d, {0, 0, 0}), kSqrt2 * r - r, 1e-15);
    EXPECT_NEAR(field_at(d, {-r + r * std::cos(0.7), r - r * std::sin(0.7), 0}), 0.0, 1e-15);
}

TEST_F(ProfileCsg, ChamfersCutAtFortyFiveDegrees) {
    const Shape u = shape_chamfer_union(a, b, r);
    EXPECT_NEAR(field_at(u, {0, 0, 0}), -r / kSqrt2, 1e-15);
    EXPECT_NEAR(field_at(u, {r, 0, 0}), 0.0, 1e-15);
    EXPECT_NEAR(field_at(u, {0.25 * r, 0.75 * r, 0}), 0.0, 1e-15);
    EXPECT_NEAR(field_at(u, {1.0, 3.0, 0}), 1.0, 1e-15);
    const Shape i = shape_chamfer_intersection(a, b, r);
    EXPECT_NEAR(field_at(i, {0, 0, 0}), r / kSqrt2, 1e-15);
    EXPECT_NEAR(field_at(i, {-0.3 * r, -0.7 * r, 0}), 0.0, 1e-15);
    const Shape d = shape_chamfer_difference(a, b, r);
    EXPECT_NEAR(field_at(d, {-0.3 * r, 0.7 * r, 0}), 0.0, 1e-15);
}

TEST_F(ProfileCsg, BoxesHold) {
    const Shape plate = make_box(g, {2, 2, 0.5}), pin = make_capped_cylinder(g, 0.4, 2);
    const Shape ball = make_sphere(g, 1.3);
    expect_box_and_growth_hold(shape_round_union(plate, pin, 0.3), "round union");
    expect_box_and_growth_hold(shape_chamfer_union(plate, pin, 0.3), "chamfer union");
    expect_box_and_growth_hold(shape_round_intersection(plate, ball, 0.3), "round intersection");
    expect_box_and_growth_hold(shape_chamfer_intersection(plate, ball, 0.3), "chamfer intersection");
    expect_box_and_growth_hold(shape_round_difference(plate, pin, 0.3), "round difference");
    expect_box_and_growth_hold(shape_chamfer_difference(plate, pin, 0.3), "chamfer difference");
    expect_box_and_growth_hold(round_edges_shape(plate, 0.3), "round edges");
}

TEST_F(ProfileCsg, RoundEdgesOfASmallerBoxIsTheRoundedBox) {
    const Shape rounded = round_edges_shape(make_box(g, {1.4, 1.0, 0.6}), 0.2);
    const Shape reference = make_rounded_box(g, {1.8, 1.4, 1.0}, 0.2);
    for (glm::dvec3 p : test::sample_points(200, 1.5)) EXPECT_NEAR(field_at(rounded, p), field_at(reference, p), 1e-15);
    EXPECT_THROW(round_edges_shape(rounded, 0.0), ShapeError);
    EXPECT_THROW(shape_round_union(a, b, -1.0), ShapeError);
}

}  // namespace
}  // namespace imp
