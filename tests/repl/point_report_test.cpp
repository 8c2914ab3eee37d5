// :at's table against closed forms (reference: sphere, cylinder, cone, paraboloid).

#include <gtest/gtest.h>

#include <memory>

#include "field/csg.hpp"
#include "field/graph.hpp"
#include "field/primitives.hpp"
#include "query/tape_memo.hpp"
#include "repl/point_report.hpp"

namespace imp {
namespace {

// x^2 + y^2 + c z^2 + d z + e as a shape.
Shape quadric_field(double c, double d, double e) {
    auto g = std::make_shared<Graph>();
    NodeId f = g->add(g->add(g->square(g->x()), g->square(g->y())), g->mul(g->constant(c), g->square(g->z())));
    f = g->add(g->add(f, g->mul(g->constant(d), g->z())), g->constant(e));
    Shape s;
    s.graph = g;
    s.node = f;
    s.kind = "quadric";
    return s;
}

std::string row(const PointReport& r, const std::string& label) {
    for (const auto& row : r.rows)
        if (row.label == label) return row.text;
    return "(missing)";
}

TEST(PointReport, SphereOfRadiusTwo) {
    PointReport r = point_report(compile_tape(quadric_field(1, 0, -4)), {0, 0, 2});
    EXPECT_EQ(row(r, "value"), "0");
    EXPECT_EQ(row(r, "gradient"), "[0, 0, 4]");
    EXPECT_EQ(row(r, "normal"), "[0, 0, 1]");
    EXPECT_EQ(row(r, "mean curvature H"), "0.5");
    EXPECT_EQ(row(r, "Gaussian curvature K"), "0.25");
    EXPECT_EQ(row(r, "principal k1, k2"), "0.5, 0.5");
}

TEST(PointReport, RimOfABoreIsAnEdgeWithTheBoresCurvature) {
    auto g = std::make_shared<Graph>();
    const Shape bored = shape_difference(make_box(g, {2, 2, 2}), make_infinite_cylinder(g, 0.5));
    PointReport r = point_report(compile_tape(bored), {0.5, 0, 1});
    EXPECT_EQ(row(r, "crease"), "edge: the sharper side's curvatures");
    EXPECT_EQ(row(r, "mean curvature H"), "-1");
    EXPECT_EQ(row(r, "principal k1, k2"), "0, -2");
    // Off the rim, on the top face: no crease row.
    PointReport face = point_report(compile_tape(bored), {0.8, 0.1, 1});
    EXPECT_EQ(row(face, "crease"), "(missing)");
    EXPECT_EQ(row(face, "mean curvature H"), "0");
}

TEST(PointReport, Cylinder) {
    PointReport r = point_report(compile_tape(quadric_field(0, 0, -1)), {1, 0, 5});
    EXPECT_EQ(row(r, "mean curvature H"), "0.5");
    EXPECT_EQ(row(r, "Gaussian curvature K"), "0");
    EXPECT_EQ(row(r, "principal k1, k2"), "1, 0");
}

TEST(PointReport, ParaboloidMatchesReference) {
    PointReport r = point_report(compile_tape(quadric_field(0, -1, 0)), {1, 0, 1});
    EXPECT_NEAR(std::stod(row(r, "mean curvature H")), 0.536656314600, 1e-9);
    EXPECT_NEAR(std::stod(row(r, "Gaussian curvature K")), 0.16, 1e-9);
}

TEST(PointReport, ConeApexIsUndefinedNotNaN) {
    PointReport r = point_report(compile_tape(quadric_field(-1, 0, 0)), {0, 0, 0});
    EXPECT_EQ(row(r, "value"), "0");
    EXPECT_EQ(row(r, "gradient"), "[0, 0, 0]");
    EXPECT_EQ(row(r, "normal"), "undefined (gradient vanishes)");
    EXPECT_EQ(row(r, "mean curvature H"), "undefined (gradient vanishes)");
    EXPECT_EQ(row(r, "principal k1, k2"), "undefined (gradient vanishes)");
}

TEST(PointReport, NotDifferentiable) {
    // |p| - 1 at the origin: sqrt's derivative at 0 is infinite.
    auto g = std::make_shared<Graph>();
    NodeId len = g->sqrt(g->add(g->add(g->square(g->x()), g->square(g->y())), g->square(g->z())));
    Shape s;
    s.graph = g;
    s.node = g->sub(len, g->constant(1));
    PointReport r = point_report(compile_tape(s), {0, 0, 0});
    EXPECT_EQ(row(r, "value"), "-1");
    EXPECT_EQ(row(r, "gradient"), "undefined (not differentiable here)");
    EXPECT_EQ(row(r, "normal"), "undefined (not differentiable here)");
    EXPECT_EQ(row(r, "Gaussian curvature K"), "undefined (not differentiable here)");
}

TEST(PointReport, FormatAlignsLabels) {
    PointReport r;
    r.rows = {{"a", "1"}, {"longer", "2"}};
    EXPECT_EQ(format_point_report(r), "  a        1\n  longer   2\n");
}

}  // namespace
}  // namespace imp
