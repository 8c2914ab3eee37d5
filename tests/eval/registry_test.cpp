// The registry as another module uses it: a custom builtin set with a shape-like
// builtin, its signature, docs, argument checking and errors.

#include <gtest/gtest.h>

#include <sstream>

#include "eval/builtins.hpp"
#include "eval/interpreter.hpp"

namespace imp {
namespace {

BuiltinRegistry test_registry() {
    BuiltinRegistry r;
    register_math_builtins(r);
    r.add({"ball(r, center = [0, 0, 0])", "shapes", "A test ball.", "ball(1)",
           [](const Arguments& args, CallContext& ctx) -> Value {
               double radius = args.number(0);
               if (radius <= 0) args.fail(0, "`ball` needs a positive radius");
               glm::dvec3 c = args.vec3_or(1, glm::dvec3(0.0));
               Graph& g = ctx.graph();
               NodeId dx = g.sub(g.x(), g.constant(c.x));
               NodeId dy = g.sub(g.y(), g.constant(c.y));
               NodeId dz = g.sub(g.z(), g.constant(c.z));
               Shape s;
               s.graph = ctx.graph_ptr();
               s.node = g.sub(g.sqrt(g.add(g.add(g.square(dx), g.square(dy)), g.square(dz))), g.constant(radius));
               s.bounds = Bounds::box(c - radius, c + radius);
               s.kind = "ball";
               return Value::shape(std::move(s));
           }});
    r.add({"apply(f, v)", "test", "Calls f with v.", "apply(sqrt, 4)",
           [](const Arguments& args, CallContext& ctx) { return ctx.call(args.function(0), {args.get(1)}); }});
    r.add({"quadric(coefficients)", "shapes", "Test quadric: returns the number of coefficients.", "",
           [](const Arguments& args, CallContext&) {
               return Value::number(static_cast<double>(args.vector(0).size()));
           }});
    return r;
}

std::string run_with(const BuiltinRegistry& registry, const std::string& text) {
    std::ostringstream out;
    InterpreterOptions options;
    options.out = &out;
    options.builtins = &registry;
    Interpreter in(options);
    RunResult r = in.run_source("t.imp", text);
    if (!r.ok()) return "error: " + r.errors.front().message;
    return r.value ? display_value(*r.value) : "(no value)";
}

TEST(Registry, ParsesSignatures) {
    BuiltinRegistry r = test_registry();
    const Builtin* ball = r.find("ball");
    ASSERT_NE(ball, nullptr);
    ASSERT_EQ(ball->params.size(), 2u);
    EXPECT_EQ(ball->params[0].name, "r");
    EXPECT_FALSE(ball->params[0].optional);
    EXPECT_EQ(ball->params[1].name, "center");
    EXPECT_TRUE(ball->params[1].optional);
    EXPECT_EQ(ball->required_count(), 1u);
    const Builtin* pi = r.find("pi");
    ASSERT_NE(pi, nullptr);
    EXPECT_TRUE(pi->is_constant);
    const Builtin* min = r.find("min");
    EXPECT_TRUE(min->is_variadic());
}

TEST(Registry, IsListableByNameAndCategory) {
    BuiltinRegistry r = test_registry();
    auto all = r.list();
    EXPECT_TRUE(std::is_sorted(all.begin(), all.end(),
                               [](const Builtin* a, const Builtin* b) { return a->name < b->name; }));
    auto shapes = r.list("shapes");
    ASSERT_EQ(shapes.size(), 2u);
    EXPECT_EQ(shapes[0]->name, "ball");
    EXPECT_EQ(shapes[0]->doc, "A test ball.");
    EXPECT_EQ(shapes[0]->signature, "ball(r, center = [0, 0, 0])");
    auto categories = r.categories();
    EXPECT_NE(std::find(categories.begin(), categories.end(), "fields"), categories.end());
}

TEST(Registry, RejectsMistakesInDefinitions) {
    BuiltinRegistry r;
    auto fn = [](const Arguments&, CallContext&) { return Value(); };
    EXPECT_THROW(r.add({"bad(a = 1, b)", "t", "", "", fn}), std::invalid_argument);
    EXPECT_THROW(r.add({"bad(a..., b)", "t", "", "", fn}), std::invalid_argument);
    EXPECT_THROW(r.add({"1bad(a)", "t", "", "", fn}), std::invalid_argument);
    EXPECT_THROW(r.add({"nofn(a)", "t", "", "", nullptr}), std::invalid_argument);
    r.add({"once(a)", "t", "", "", fn});
    EXPECT_THROW(r.add({"once(b)", "t", "", "", fn}), std::invalid_argument);
}

TEST(Registry, ArgumentErrorsNameTheBuiltinAndParameter) {
    BuiltinRegistry r = test_registry();
    EXPECT_EQ(run_with(r, "ball([1, 2])"), "error: `ball` expects a number for `r`, got vector");
    EXPECT_EQ(run_with(r, "ball(1, center: 2)"), "error: `ball` expects a vector of 3 numbers for `center`, got number");
    EXPECT_EQ(run_with(r, "ball(1, [1, 2])"),
              "error: `ball` expects a vector of 3 numbers for `center`, got a vector of 2 values");
    EXPECT_EQ(run_with(r, "ball(-1)"), "error: `ball` needs a positive radius");
    EXPECT_EQ(run_with(r, "ball()"), "error: `ball` needs an argument for `r`");
    EXPECT_EQ(run_with(r, "ball(1, centre: [0, 0, 0])"), "error: `ball` has no parameter `centre`; did you mean `center`?");
    EXPECT_EQ(run_with(r, "bal(1)"), "error: unknown name `bal`; did you mean `ball`?");
}

TEST(Registry, ShapesFromBuiltinsCombineAndPrint) {
    BuiltinRegistry r = test_registry();
    EXPECT_EQ(run_with(r, "ball(1)"), "ball shape, 11 nodes, bounds [[-1, -1, -1], [1, 1, 1]]");
    EXPECT_EQ(run_with(r, "ball(1) | ball(1, center: [3, 0, 0])"),
              "union shape, 19 nodes, bounds [[-1, -1, -1], [4, 1, 1]]");
    EXPECT_EQ(run_with(r, "ball(1) | 2"), "error: `|` needs two shapes, got shape and number");
    EXPECT_EQ(run_with(r, "a = ball(1)\na - a == a - a"), "true");
}

TEST(Registry, BuiltinsCanCallFunctions) {
    BuiltinRegistry r = test_registry();
    EXPECT_EQ(run_with(r, "fn twice(v) = 2 * v\napply(twice, 21)"), "42");
    EXPECT_EQ(run_with(r, "apply(sqrt, 16)"), "4");
    EXPECT_EQ(run_with(r, "apply(1, 2)"), "error: `apply` expects a function for `f`, got number");
}

TEST(Registry, QuadricLiteralCallsTheQuadricBuiltin) {
    BuiltinRegistry r = test_registry();
    EXPECT_EQ(run_with(r, "quadric[1, 0, 0, 0, 1, 0, 0, 1, 0, -1]"), "10");
    EXPECT_EQ(run_with(r, "quadric[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, -1]]"), "4");
}

}  // namespace
}  // namespace imp
