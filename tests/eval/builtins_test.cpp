#include <gtest/gtest.h>

#include "eval/builtins.hpp"
#include "eval_helpers.hpp"

namespace imp {
namespace {

using testing::eval;

TEST(MathBuiltins, OnNumbers) {
    EXPECT_EQ(eval("[sqrt(16), abs(-2.5), floor(-1.5), ceil(1.2), round(2.5), round(-2.5)]"), "[4, 2.5, -2, 2, 3, -3]");
    EXPECT_EQ(eval("[exp(0), log(exp(2)), pow(2, 10), atan2(0, -1) == pi]"), "[1, 2, 1024, true]");
    EXPECT_EQ(eval("[sin(pi / 2), cos(0), abs(tan(pi / 4) - 1) < 1e-12, asin(1) * 2 == pi]"), "[1, 1, true, true]");
    EXPECT_EQ(eval("[acos(1), atan(0)]"), "[0, 0]");
    EXPECT_EQ(eval("sqrt(-1)"), "nan");
}

TEST(MathBuiltins, MinMaxClamp) {
    EXPECT_EQ(eval("[min(3, 1, 2), max(3, 1, 2), min([4, -1]), max([7])]"), "[1, 3, -1, 7]");
    EXPECT_EQ(eval("[clamp(7, 0, 5), clamp(-1, 0, 5), clamp(2, 0, 5)]"), "[5, 0, 2]");
    EXPECT_EQ(eval("min(1)"), "error: `min` needs two or more values, or one vector of them");
    EXPECT_EQ(eval("max([])"), "error: `max` needs at least one value, and the vector is empty");
    EXPECT_EQ(eval("min(1, \"a\")"), "error: `min` expects numbers or fields, got string");
    EXPECT_EQ(eval("clamp(1, 5, 0)"), "error: `clamp` needs lo <= hi, got lo = 5 and hi = 0");
}

TEST(MathBuiltins, ElementWiseOnVectors) {
    EXPECT_EQ(eval("abs([-1, 2, -3])"), "[1, 2, 3]");
    EXPECT_EQ(eval("sqrt(\"4\")"), "error: `sqrt` expects a number, field or vector of numbers for `v`, got string");
}

TEST(MathBuiltins, OnFieldsBuildNodes) {
    std::ostringstream out;
    Interpreter in({&out});
    RunResult r = in.run_source("t.imp", "[sin(x), pow(y, 2), max(x, y, 1), clamp(z, -1, 1), atan2(y, x)]");
    ASSERT_TRUE(r.ok()) << r.errors[0].message;
    const auto& v = r.value->as_vector();
    const Graph& g = *in.graph();
    EXPECT_EQ(g.node(v[0].as_field().node).op, Op::Sin);
    EXPECT_EQ(g.node(v[1].as_field().node).op, Op::Pow);
    EXPECT_EQ(g.node(v[2].as_field().node).op, Op::Max);
    const Node& clamp = g.node(v[3].as_field().node);
    EXPECT_EQ(clamp.op, Op::Max);
    bool has_min = g.node(clamp.a).op == Op::Min || g.node(clamp.b).op == Op::Min;
    EXPECT_TRUE(has_min);
    EXPECT_EQ(g.node(v[4].as_field().node).op, Op::Atan2);
}

TEST(MathBuiltins, PiIsAConstant) {
    EXPECT_EQ(eval("pi"), "3.141592653589793");
    EXPECT_EQ(eval("pi()"), "error: `pi` is a number, not a function; only functions can be called");
}

TEST(VectorBuiltins, Basics) {
    EXPECT_EQ(eval("[dot([1, 2, 3], [4, 5, 6]), length([3, 4]), len([1, 2, 3]), len(\"h\u00e9llo\")]"), "[32, 5, 3, 5]");
    EXPECT_EQ(eval("cross([1, 0, 0], [0, 1, 0])"), "[0, 0, 1]");
    EXPECT_EQ(eval("normalize([3, 0, 4])"), "[0.6, 0, 0.8]");
}

TEST(VectorBuiltins, Errors) {
    EXPECT_EQ(eval("dot([1, 2], [1])"), "error: `dot` needs vectors of the same length, got 2 and 1");
    EXPECT_EQ(eval("cross([1, 2], [1, 2, 3])"), "error: `cross` needs 3-vectors, got a vector of length 2");
    EXPECT_EQ(eval("normalize([0, 0])"), "error: `normalize` cannot normalize a vector of length 0");
    EXPECT_EQ(eval("length(3)"), "error: `length` expects a vector for `v`, got number");
    EXPECT_EQ(eval("length([1, \"a\"])"), "error: `length` expects a vector of numbers or fields for `v`, but it holds a string");
}

TEST(ArgumentChecking, ArityAndNamesOfBuiltins) {
    EXPECT_EQ(eval("sqrt(1, 2)"), "error: `sqrt` takes 1 argument, got 2");
    EXPECT_EQ(eval("atan2(1)"), "error: `atan2` needs an argument for `x`");
    EXPECT_EQ(eval("pow(base: 2, exponent: 3)"), "8");
    EXPECT_EQ(eval("pow(2, exponnt: 3)"), "error: `pow` has no parameter `exponnt`; did you mean `exponent`?");
    EXPECT_EQ(eval("assert(true, \"m\", 3)"), "error: `assert` takes at most 2 arguments, got 3");
}

TEST(QuadricLiteral, NeedsAQuadricBuiltin) {
    // A registry without `quadric`: the literal says so instead of failing oddly.
    BuiltinRegistry math_only;
    register_math_builtins(math_only);
    std::ostringstream out;
    InterpreterOptions options;
    options.out = &out;
    options.builtins = &math_only;
    Interpreter in(options);
    RunResult r = in.run_source("t.imp", "quadric[1, 0, 0, 0, 1, 0, 0, 1, 0, -1]");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].message, "quadric is not available in this build of imp");
}

TEST(QuadricLiteral, CallsTheDefaultQuadricBuiltin) {
    EXPECT_EQ(eval("quadric[1, 0, 0, 0, 1, 0, 0, 1, 0, -1] == quadric([1, 0, 0, 0, 1, 0, 0, 1, 0, -1])"), "true");
}

}  // namespace
}  // namespace imp
