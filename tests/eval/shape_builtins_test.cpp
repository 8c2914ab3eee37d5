// Shape and query builtins through the interpreter: small scripts with real numbers,
// and the errors bad arguments give.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "eval/builtins.hpp"
#include "eval_helpers.hpp"

namespace imp {
namespace {

using testing::eval;
using testing::run;

// A number printed by a script, parsed back.
double number(const std::string& text) {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    EXPECT_EQ(used, text.size()) << text;
    return v;
}

TEST(ShapeBuiltins, PrimitivesAreDistances) {
    EXPECT_EQ(eval("value(sphere(1), [3, 0, 4])"), "4");
    EXPECT_EQ(eval("value(sphere(1, [1, 0, 0]), [1, 0, 0])"), "-1");
    EXPECT_EQ(eval("value(box(2), [2, 0, 0])"), "1");
    EXPECT_EQ(eval("value(box([2, 4, 6]), [2, 3, 3])"), "1.4142135623730951");
    EXPECT_EQ(eval("value(cylinder(1), [3, 4, 100])"), "4");
    EXPECT_EQ(eval("value(cylinder(1, 2), [0, 0, 3])"), "2");
    EXPECT_EQ(eval("value(capsule([-1, 0, 0], [1, 0, 0], 0.5), [0, 2, 0])"), "1.5");
    EXPECT_EQ(eval("value(torus(2, 0.5), [0, 3, 0])"), "0.5");
    EXPECT_EQ(eval("value(plane([0, 0, 2], 4), [0, 0, 3])"), "1");
    EXPECT_EQ(eval("value(rounded_box(2, 0.25), [2, 0, 0])"), "1");
}

TEST(ShapeBuiltins, QuadricsUseTheLabMatrices) {
    EXPECT_EQ(eval("value(ellipsoid(1, 2, 4), [1, 2, 4])"), "2");
    EXPECT_EQ(eval("value(cone(), [1, 2, 3])"), "-4");
    EXPECT_EQ(eval("value(cone(2), [1, 2, 3])"), "-31");
    EXPECT_EQ(eval("value(paraboloid(), [1, 2, 3])"), "2");
    EXPECT_EQ(eval("value(hyperboloid(), [1, 2, 3])"), "-5");
    EXPECT_EQ(eval("value(hyperboloid(sheets: 2), [1, 2, 3])"), "-3");
    // The literal: ten coefficients, or four symmetric rows.
    EXPECT_EQ(eval("value(quadric[1, 0, 0, 0, 1, 0, 0, 0, 0, -0.64], [1, 0, 0])"), "0.36");
    EXPECT_EQ(eval("value(quadric[0, 0, 0, 0, 0, 0, 0, 0, 0.5, 0], [0, 0, 3])"), "3");
    EXPECT_EQ(eval("value(quadric[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, -1]], [2, 0, 0])"), "3");
}

TEST(ShapeBuiltins, QuadricLiteralErrors) {
    EXPECT_EQ(eval("quadric[[1, 0, 2, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, -1]]"),
              "error: `quadric` cannot use this `coefficients`: quadric matrix must be symmetric: row 1, "
              "column 3 is 2 but row 3, column 1 is 0");
    EXPECT_EQ(eval("quadric[1, 2, 3]"),
              "error: `quadric` needs 10 coefficients A..J or 4 rows of 4 numbers, got 3 items");
    EXPECT_EQ(eval("quadric[[1, 0, 0], [0, 1, 0], [0, 0, 1]]"),
              "error: `quadric` needs rows of 4 numbers for `coefficients`");
}

TEST(ShapeBuiltins, CustomFieldsAndGyroid) {
    EXPECT_EQ(eval("value(shape(x*x + y*y - z), [1, 2, 3])"), "2");
    EXPECT_EQ(eval("value(shape(sqrt(x*x + y*y + z*z) - 1), [0, 0, 2])"), "1");
    EXPECT_EQ(eval("value(gyroid(6.283185307179586, 0.2), [0, 0, 0])"), "-0.1");
    EXPECT_EQ(eval("shape(\"x\")"), "error: `shape` expects a field or number for `f`, got string");
}

TEST(ShapeBuiltins, CsgAndBlends) {
    EXPECT_EQ(eval("value(union(sphere(1), sphere(1, [3, 0, 0]), sphere(1, [6, 0, 0])), [6, 0, 0])"), "-1");
    EXPECT_EQ(eval("value(union([sphere(1), sphere(2)]), [0, 0, 0])"), "-2");
    EXPECT_EQ(eval("value(intersection(sphere(2), box(2)), [0, 0, 0])"), "-1");
    EXPECT_EQ(eval("value(difference(sphere(2), sphere(1)), [0, 0, 0])"), "1");
    EXPECT_EQ(eval("value(complement(sphere(1)), [0, 0, 0])"), "1");
    // Where the two fields are equal, the blends sit k/4 and ln(2)/p below the sharp union.
    EXPECT_EQ(eval("value(smooth_union(plane([1, 0, 0]), plane([-1, 0, 0]), 0.4), [0, 0, 0])"), "-0.1");
    EXPECT_EQ(eval("value(blend_union(plane([1, 0, 0]), plane([-1, 0, 0]), 10), [0, 0, 0])"),
              "-0.06931471805599453");
    EXPECT_NEAR(number(eval("value(blend_union(sphere(1), sphere(1, [2000, 0, 0]), 100), [1000, 0, 0])")),
                999 - std::log(2.0) / 100, 1e-9);
    EXPECT_EQ(eval("value(offset(sphere(1), 0.5), [2, 0, 0])"), "0.5");
    EXPECT_EQ(eval("value(shell(sphere(1), 0.2), [0, 0, 0])"), "0.9");
    EXPECT_EQ(eval("union()"), "error: `union` needs at least one shape");
    EXPECT_EQ(eval("union(sphere(1), 2)"), "error: `union` expects shapes, got number");
    EXPECT_EQ(eval("smooth_union(sphere(1), sphere(2), -1)"),
              "error: `smooth_union` needs a non-negative number for `k`, got -1");
    EXPECT_EQ(eval("blend_union(sphere(1), sphere(2), 0)"),
              "error: `blend_union` needs a positive number for `p`, got 0");
}

TEST(ShapeBuiltins, TransformsWithMethodSugar) {
    EXPECT_EQ(eval("value(sphere(1).move(1, 0, 0).rotate_z(90), [0, 1, 0])"), "-1");
    EXPECT_EQ(eval("value(sphere(1).move([0, 0, 2]), [0, 0, 2])"), "-1");
    EXPECT_EQ(eval("value(capsule([0, 0, 0], [2, 0, 0], 0.5).rotate([0, 0, 1], 90), [0, 2, 0])"), "-0.5");
    EXPECT_EQ(eval("value(sphere(1).scale(2), [4, 0, 0])"), "1");
    EXPECT_EQ(eval("value(sphere(1).scale([2, 1, 1]), [0, 2, 0])"), "1");
    EXPECT_EQ(eval("value(sphere(1).move(2, 0, 0).mirror([1, 0, 0]), [-2, 0, 0])"), "-1");
    EXPECT_EQ(eval("value(transform(sphere(1), [[2, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]), [5, 0, 0])"),
              "1");
    EXPECT_EQ(eval("sphere(1).move(1, 0)"),
              "error: `move` needs y and z too when x is a number: move(s, x, y, z) or move(s, [x, y, z])");
    EXPECT_EQ(eval("sphere(1).scale([1, 0, 1])"),
              "error: `scale` cannot use this `k`: scale factors must be non-zero (got (1, 0, 1))");
    EXPECT_EQ(eval("transform(sphere(1), [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 1]])"),
              "error: `transform` cannot use this `m`: the transform must be an invertible affine matrix "
              "(finite, with last row 0 0 0 1 and a non-zero determinant)");
    EXPECT_EQ(eval("sphere(1).rotate([0, 0, 0], 30)"),
              "error: `rotate` cannot use this `axis`: rotation axis must not be the zero vector");
}

TEST(ShapeBuiltins, BadSizesNameTheArgument) {
    EXPECT_EQ(eval("sphere(-1)"), "error: `sphere` needs a positive number for `r`, got -1");
    EXPECT_EQ(eval("sphere(\"big\")"), "error: `sphere` expects a number for `r`, got string");
    EXPECT_EQ(eval("box([1, 0, 1])"),
              "error: `box` cannot use this `size`: size must have positive, finite sides (got (1, 0, 1))");
    EXPECT_EQ(eval("torus(1, 0)"), "error: `torus` needs a positive number for `r`, got 0");
    EXPECT_EQ(eval("hyperboloid(sheets: 3)"), "error: `hyperboloid` needs 1 or 2 for `sheets`, got 3");
    EXPECT_EQ(eval("plane([0, 0, 0], 1)"),
              "error: `plane` cannot use this `normal`: normal must not be the zero vector");
    EXPECT_EQ(eval("rounded_box(1, 0.6)"),
              "error: `rounded_box` cannot use this `radius`: radius must be between 0 and half the shortest "
              "side, 0.5 (got 0.6)");
}

TEST(ShapeBuiltins, BoundedSetsTheMeshingBox) {
    std::ostringstream out;
    Interpreter in({&out});
    RunResult r = in.run_source("t.imp", "bounded(plane([0, 0, 1], 0), [-1, -2, -3], [1, 2, 3])");
    ASSERT_TRUE(r.ok()) << r.errors[0].message;
    const Shape& s = r.value->as_shape();
    ASSERT_TRUE(s.meshing_box.has_value());
    EXPECT_EQ(s.meshing_box->lo, glm::dvec3(-1, -2, -3));
    EXPECT_EQ(eval("bounded(sphere(1), [1, 0, 0], [0, 1, 1])"),
              "error: `bounded` cannot use this `hi`: the lower corner (1, 0, 0) must be below the upper "
              "corner (0, 1, 1) on every axis");
}

TEST(QueryBuiltins, GradientsAndNormals) {
    EXPECT_EQ(eval("grad(sphere(1), [0, 2, 0])"), "[0, 1, 0]");
    EXPECT_EQ(eval("grad(paraboloid(), [1, 2, 3])"), "[2, 4, -1]");
    EXPECT_EQ(eval("grad(paraboloid(), [1, 2, 3], eps: 0.5)"), "[2, 4, -1]");
    // Forward differences are off by h f_xx / 2 = 0.05 here.
    EXPECT_NEAR(number(eval("grad_forward(paraboloid(), [1, 2, 3], eps: 0.1)[0]")), 2.1, 1e-12);
    EXPECT_EQ(eval("normal(box(2), [1, 0.2, 0])"), "[1, 0, 0]");
    EXPECT_EQ(eval("normal(cone(), [0, 0, 0])"),
              "error: `normal`: the normal is undefined at (0, 0, 0): the gradient vanishes there");
    EXPECT_EQ(eval("grad(sphere(1), [0, 0, 0])"),
              "error: `grad`: the field is not differentiable at (0, 0, 0)");
    EXPECT_EQ(eval("grad(sphere(1), [1, 0, 0], eps: 0)"),
              "error: `grad` needs a positive number for `eps`, got 0");
    EXPECT_EQ(eval("grad(sphere(1), [1, 0])"),
              "error: `grad` expects a vector of 3 numbers for `p`, got a vector of 2 values");
    // Non-uniform scale: the world-space gradient (x / a^2, ...) / |.|, not the object one.
    EXPECT_EQ(eval("grad(sphere(1).scale([2, 1, 1]), [2, 0, 0])"), "[0.5, 0, 0]");
}

TEST(QueryBuiltins, Curvatures) {
    EXPECT_EQ(eval("curvature(sphere(2), [2, 0, 0])"), "0.5");
    EXPECT_EQ(eval("gauss_curvature(sphere(2), [0, 0, 2])"), "0.25");
    EXPECT_EQ(eval("principal_curvatures(cylinder(0.5), [0.5, 0, 0])[0]"), "2");
    EXPECT_NEAR(number(eval("principal_curvatures(cylinder(0.5), [0.5, 0, 0])[1]")), 0.0, 1e-12);
    EXPECT_EQ(eval("gauss_curvature(hyperboloid(), [1, 0, 0])"), "-1");
    EXPECT_NEAR(number(eval("curvature(cone(), [1, 0, 1])")), 0.353553390593, 1e-9);
    EXPECT_NEAR(number(eval("curvature(paraboloid(), [1, 0, 1])")), 0.536656314600, 1e-9);
    EXPECT_NEAR(number(eval("gauss_curvature(paraboloid(), [1, 0, 1])")), 0.16, 1e-9);
    EXPECT_NEAR(number(eval("curvature(sphere(2), [2, 0, 0], eps: 1e-4)")), 0.5, 1e-6);
    EXPECT_EQ(eval("curvature(cone(), [0, 0, 0])"),
              "error: `curvature`: curvature is undefined at (0, 0, 0): the gradient vanishes there");
    EXPECT_EQ(eval("gauss_curvature(x*x - y*y, [0, 0, 0])"),
              "error: `gauss_curvature`: curvature is undefined at (0, 0, 0): the gradient vanishes there");
    // Fields work as well as shapes.
    EXPECT_EQ(eval("value(x * y, [2, 3, 0])"), "6");
}

TEST(QueryBuiltins, Bounds) {
    EXPECT_EQ(eval("bounds(sphere(1).move(1, 0, 0))"), "[[0, -1, -1], [2, 1, 1]]");
    EXPECT_EQ(eval("bounds(plane([0, 0, 1], 0))"), "unbounded (x, y, -z)");
    EXPECT_EQ(eval("bounds(cylinder(1))"), "unbounded (z)");
    EXPECT_EQ(eval("bounds(sphere(1) & sphere(1, [5, 0, 0]))"), "empty");
    // A custom field gets a box from interval arithmetic: conservative and close.
    std::ostringstream out;
    Interpreter in({&out});
    RunResult r = in.run_source("t.imp", "bounds(shape(x*x + y*y + z*z - 4))");
    ASSERT_TRUE(r.ok()) << r.errors[0].message;
    const auto& box = r.value->as_vector();
    for (int i = 0; i < 3; ++i) {
        const double lo = box[0].as_vector()[i].as_number(), hi = box[1].as_vector()[i].as_number();
        EXPECT_LE(lo, -2.0);
        EXPECT_GE(lo, -2.1);
        EXPECT_GE(hi, 2.0);
        EXPECT_LE(hi, 2.1);
    }
    EXPECT_EQ(eval("bounds(shape(z - 1))").substr(0, 22), "unbounded (x, y, -z)");
}

TEST(QueryBuiltins, EveryShapeAndQueryBuiltinIsDocumented) {
    for (const char* category : {"shapes", "profiles", "operators", "transforms", "queries"}) {
        const auto list = default_builtins().list(category);
        EXPECT_FALSE(list.empty()) << category;
        for (const Builtin* b : list) {
            EXPECT_FALSE(b->doc.empty()) << b->name;
            EXPECT_FALSE(b->example.empty()) << b->name;
        }
    }
}

TEST(QueryBuiltins, EveryExampleRuns) {
    for (const char* category : {"shapes", "profiles", "operators", "transforms", "queries"})
        for (const Builtin* b : default_builtins().list(category)) {
            const std::string result = eval(b->example);
            EXPECT_NE(result.rfind("error", 0), 0u) << b->name << ": " << b->example << " gives " << result;
        }
}

TEST(QueryBuiltins, LanguageDocsShowEverySignature) {
    std::ifstream in(std::string(IMP_SOURCE_DIR) + "/docs/language.md");
    ASSERT_TRUE(in) << "docs/language.md is missing";
    std::stringstream text;
    text << in.rdbuf();
    const std::string docs = text.str();
    for (const char* category : {"shapes", "profiles", "operators", "transforms", "queries"})
        for (const Builtin* b : default_builtins().list(category))
            EXPECT_NE(docs.find("`" + b->signature + "`"), std::string::npos)
                << "docs/language.md does not show `" << b->signature << "`";
}

}  // namespace
}  // namespace imp
