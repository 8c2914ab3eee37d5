// Profiles, domain operations and profile CSG through the interpreter: what scripts
// see (values, summaries, boxes) and the errors for what cannot be done, above all a
// profile used where a solid is needed.

#include <gtest/gtest.h>

#include "eval_helpers.hpp"

namespace imp {
namespace {

using testing::eval;
using testing::run;

TEST(ProfileBuiltins, AreValuesOfTheirOwnType) {
    EXPECT_EQ(eval("circle(1)"), "circle profile, 8 nodes, bounds [[-1, -1], [1, 1]]");
    EXPECT_EQ(eval("rect([2, 1], [1, 0])").substr(0, 14), "move profile, ");
    EXPECT_EQ(eval("[circle(1)]"), "[<circle profile, 8 nodes, bounds [[-1, -1], [1, 1]]>]");
    EXPECT_EQ(run("c = circle(1)\nc == circle(1)"), "true");
    EXPECT_EQ(run("c = circle(1)\nc == sphere(1)"), "false");
    EXPECT_EQ(eval("bounds(circle(1, [1, 2]))"), "[[0, 1], [2, 3]]");
}

TEST(ProfileBuiltins, CombineWithProfileCsg) {
    EXPECT_EQ(eval("value(rect(2) | circle(0.5, [2, 0]), [2.25, 0, 0])"), "-0.25");
    EXPECT_EQ(eval("value(rect(2) & circle(1.2), [0, 0, 5])"), "-1");
    EXPECT_EQ(eval("value(rect(2) - circle(0.5), [0, 0, 0])"), "0.5");
    EXPECT_EQ(eval("value(-circle(1), [0, 0, 0])"), "1");
    EXPECT_EQ(eval("union(circle(1), rect(1, [3, 0]))").substr(0, 14), "union profile,");
    EXPECT_EQ(eval("offset(circle(1), 0.5)").substr(0, 15), "offset profile,");
    EXPECT_EQ(eval("value(round_union(rect(2), rect(2, [2, 2]), 0.5), [2, 2, 0])"), "-1");
}

TEST(ProfileBuiltins, MoveAndTurnInTheirPlane) {
    EXPECT_EQ(eval("value(circle(1).move(2, 1), [2, 1, 0])"), "-1");
    EXPECT_EQ(eval("value(circle(1).move([2, 1]), [2, 1, 0])"), "-1");
    EXPECT_EQ(eval("value(circle(1).move(2, 0).rotate_z(90), [0, 2, 0])"), "-1");
    EXPECT_EQ(eval("value(rect([2, 1]).scale([2, 1]), [3, 0, 0])"), "0.5");
    EXPECT_EQ(eval("value(circle(0.5, [1, 0]).mirror([1, 0]), [-1, 0, 0])"), "-0.5");
    EXPECT_EQ(eval("circle(1).rotate_x(30)"),
              "error: `rotate_x` cannot turn a profile out of its plane: the result would not lie in the xy plane "
              "(its field would depend on z)");
    EXPECT_EQ(eval("circle(1).move(1)"),
              "error: `move` needs y too when x is a number: move(p, x, y) or move(p, [x, y])");
}

TEST(ProfileBuiltins, BecomeSolidsByExtrudeAndRevolve) {
    EXPECT_EQ(eval("value(extrude(circle(1), 2), [0, 0, 3])"), "1");
    EXPECT_EQ(eval("value(revolve(circle(0.25, [1, 0])), [1, 0, 0.25])"), "0");
    EXPECT_EQ(eval("curvature(revolve(circle(0.25, [1, 0])), [1.25, 0, 0])"), "2.4");
    EXPECT_EQ(eval("extrude(circle(1), 2, twist: 90, scale: 0.5)").substr(0, 14), "extrude shape,");
    EXPECT_EQ(eval("extrude(sphere(1), 2)"),
              "error: `extrude` expects a profile for `profile` (circle, rect, polygon, ...), got shape");
    EXPECT_EQ(eval("revolve(circle(0.5, [-1, 0]))"),
              "error: `revolve` cannot use this `profile`: the profile lies at x <= 0, and revolve turns only its "
              "part at x > 0 about the z axis; move it to positive x");
    EXPECT_EQ(eval("extrude(circle(1), 2, scale: -1)"),
              "error: `extrude` cannot use this `scale`: scale must be a non-negative number (got -1)");
}

TEST(ProfileBuiltins, AreNotSolids) {
    EXPECT_EQ(eval("sphere(1) | circle(1)"),
              "error: `|` cannot combine a shape with a profile; a 2D profile is not a solid: extrude(...) or "
              "revolve(...) it");
    EXPECT_EQ(eval("circle(1) - box(1)"),
              "error: `-` cannot combine a shape with a profile; a 2D profile is not a solid: extrude(...) or "
              "revolve(...) it");
    EXPECT_EQ(eval("twist(circle(1), 10)"),
              "error: `twist` expects a shape for `s`, got profile; a 2D profile is not a solid: extrude(...) or "
              "revolve(...) it");
    EXPECT_EQ(eval("bounded(circle(1), [-1, -1, -1], [1, 1, 1])"),
              "error: `bounded` expects a shape for `s`, got profile; a 2D profile is not a solid: extrude(...) or "
              "revolve(...) it");
    EXPECT_EQ(eval("smooth_union(circle(1), sphere(1), 0.1)"),
              "error: `smooth_union` cannot combine a shape with a profile; a 2D profile is not a solid: "
              "extrude(...) or revolve(...) it");
    EXPECT_EQ(eval("union(circle(1), sphere(1))"),
              "error: `union` cannot combine shapes with profiles; a 2D profile is not a solid: extrude(...) or "
              "revolve(...) it");
    EXPECT_EQ(eval("circle(1) + circle(2)").substr(0, 7), "error: ");
}

TEST(ProfileBuiltins, PolygonArgumentErrors) {
    EXPECT_EQ(eval("value(polygon([[0, 0], [2, 0], [0, 2]]), [0.5, 0.5, 0])"), "-0.5");
    EXPECT_EQ(eval("polygon([[0, 0], [1, 1], [1, 0], [0, 1]])"),
              "error: `polygon` cannot use this `points`: the polygon crosses itself: the edge from point 1 meets "
              "the edge from point 3; points must go round the outline once");
    EXPECT_EQ(eval("polygon([[0, 0], [1, 0]])"),
              "error: `polygon` cannot use this `points`: a polygon needs at least 3 points (got 2)");
    EXPECT_EQ(eval("polygon([[0, 0], [1, 0, 2], [0, 1]])"),
              "error: `polygon` needs points of 2 numbers [x, y] in `points`; item 2 is [1, 0, 2]");
}

TEST(DomainBuiltins, TakeTheirArguments) {
    EXPECT_EQ(eval("abs(value(twist(box([2, 1, 4]), 90), [0, 0.5, 1]) + 0.5) < 1e-15"), "true");
    EXPECT_EQ(eval("abs(value(twist(box([4, 2, 1]), 90, axis: x), [1, 0, 0.5]) + 0.5) < 1e-15"), "true");
    EXPECT_EQ(eval("abs(value(twist(box([4, 2, 1]), 90, axis: [1, 0, 0]), [1, 0, 0.5]) + 0.5) < 1e-15"), "true");
    EXPECT_EQ(eval("twist(box(1), 10, axis: x + y)"),
              "error: `twist` needs an axis for `axis`: x, y, z or a vector, got a field other than those");
    EXPECT_EQ(eval("value(repeat(sphere(0.25), [1, 0, 0], 3), [2, 0, 0])"), "-0.25");
    EXPECT_EQ(eval("value(repeat(sphere(0.25), [1, 0, 0], 3), [3, 0, 0])"), "0.75");
    EXPECT_EQ(eval("value(repeat(circle(0.25), [1, 1]), [7, -3, 9])"), "-0.25");
    EXPECT_EQ(eval("repeat(sphere(1), [1, 0, 0], 0)"),
              "error: `repeat` needs whole numbers from 1 to 1000000 for `count`, got 0");
    EXPECT_EQ(eval("abs(value(polar_array(circle(0.25, [1, 0]), 4), [0, -1, 0]) + 0.25) < 1e-15"), "true");
    EXPECT_EQ(eval("polar_array(sphere(0.1, [1, 0, 0]), 0)"),
              "error: `polar_array` needs a whole number from 1 to 1000000 for `n`, got 0");
    EXPECT_EQ(eval("value(symmetric(sphere(0.5, [1, 0, 0]), x), [-1, 0, 0])"), "-0.5");
    EXPECT_EQ(eval("value(elongate(sphere(1), [2, 0, 0]), [0, 0, 2])"), "1");
    EXPECT_EQ(eval("value(morph(sphere(1), sphere(2), 0.5), [0, 0, 0])"), "-1.5");
    EXPECT_EQ(eval("taper(sphere(1), 1 / 0)"), "error: `taper` needs a finite number for `rate`, got inf");
    EXPECT_EQ(eval("round_union(sphere(1), sphere(1), -1)"),
              "error: `round_union` needs a non-negative number for `r`, got -1");
    EXPECT_EQ(eval("repeat(sphere(1), [0.01, 0, 0])"),
              "error: `repeat` cannot use this `spacing`: the shape is so much wider than the spacing that 201 "
              "copies overlap in each cell (at most 64); widen the spacing");
}

}  // namespace
}  // namespace imp
