#include <cmath>

#include <gtest/gtest.h>

#include "eval/operators.hpp"
#include "eval_helpers.hpp"
#include "field/graph.hpp"

namespace imp {
namespace {

using testing::eval;

TEST(Operators, Arithmetic) {
    EXPECT_EQ(eval("1 + 2 * 3 - 4 / 8"), "6.5");
    EXPECT_EQ(eval("7 % 3"), "1");
    EXPECT_EQ(eval("-7 % 3"), "2");   // floored, like the graph's Mod
    EXPECT_EQ(eval("1 / 0"), "inf");
    EXPECT_EQ(eval("\"ab\" + \"cd\""), "abcd");
}

TEST(Operators, Comparisons) {
    EXPECT_EQ(eval("[1 < 2, 2 <= 2, 3 > 4, 4 >= 5, 1 == 1, 1 != 1]"), "[true, true, false, false, true, false]");
    EXPECT_EQ(eval("[1, \"a\"] == [1, \"a\"]"), "true");
    EXPECT_EQ(eval("1 == \"1\""), "false");
    EXPECT_EQ(eval("\"a\" < \"b\""), "error: `<` needs two numbers, got string and string");
}

TEST(Operators, TypeErrorsNameTheOperatorAndTypes) {
    EXPECT_EQ(eval("1 | 2"), "error: `|` needs two shapes, got number and number");
    EXPECT_EQ(eval("[1] & 2"), "error: `&` needs two shapes, got vector and number");
    EXPECT_EQ(eval("true + 1"), "error: `+` needs two numbers, fields or vectors (or two strings), got bool and number");
    EXPECT_EQ(eval("\"a\" - 1"), "error: `-` needs two numbers, fields or vectors, got string and number");
    EXPECT_EQ(eval("[1, 2] + 1"),
              "error: `+` cannot combine a vector with a number; both sides must be vectors of the same length");
    EXPECT_EQ(eval("[1, 2] + [1]"), "error: `+` needs vectors of the same length, got 2 and 1 (it adds item by "
                                    "item; to join two vectors write `a ++ b`)");
    EXPECT_EQ(eval("[1, 2] - [1]"), "error: `-` needs vectors of the same length, got 2 and 1");
    EXPECT_EQ(eval("[1] * [2]"), "error: `*` cannot multiply two vectors; use dot(a, b) or cross(a, b)");
    EXPECT_EQ(eval("2 / [1]"), "error: `/` needs numbers or fields, or a vector divided by a number, got number and vector");
    EXPECT_EQ(eval("!1"), "error: `!` needs a bool, got number");
    EXPECT_EQ(eval("-\"a\""), "error: `-` needs a number, field, vector or shape, got string");
    EXPECT_EQ(eval("x < 1"),
              "error: `<` needs two numbers, got field and number; fields have no value until evaluated at a point");
}

TEST(Operators, UnionAndIntersectionSpeltAsOtherToolsDoSuggestImpsOperators) {
    EXPECT_EQ(eval("sphere(1) + sphere(2)"),
              "error: `+` needs two numbers, fields or vectors (or two strings), got shape and shape; "
              "for the union of two shapes write `a | b`");
    EXPECT_EQ(eval("sphere(1) * sphere(2)"),
              "error: `*` needs numbers or fields, or a vector and a number, got shape and shape; "
              "for the intersection of two shapes write `a & b`");
    EXPECT_EQ(eval("sphere(1) || sphere(2)"),
              "error: `||` needs two bools, got shape on the left; for the union of two shapes write `a | b`");
    EXPECT_EQ(eval("sphere(1) && sphere(2)"),
              "error: `&&` needs two bools, got shape on the left; for the intersection of two shapes "
              "write `a & b`");
    // A shape with something else gets no hint: the union would not work either.
    EXPECT_EQ(eval("sphere(1) + 1"),
              "error: `+` needs two numbers, fields or vectors (or two strings), got shape and number");
    EXPECT_EQ(eval("sphere(2) - sphere(1)").substr(0, 16), "difference shape");
}

TEST(Operators, FieldsMixWithNumbers) {
    auto g = std::make_shared<Graph>();
    Value fx = Value::field({g, g->x()});
    Value r = apply_binary(BinaryOp::Multiply, Value::number(2), fx, Span{});
    ASSERT_TRUE(r.is_field());
    const Node& n = g->node(r.as_field().node);
    EXPECT_EQ(n.op, Op::Mul);
    Value m = apply_binary(BinaryOp::Modulo, fx, Value::number(3), Span{});
    EXPECT_EQ(g->node(m.as_field().node).op, Op::Mod);
    Value neg = apply_unary(UnaryOp::Negate, fx, Span{});
    EXPECT_EQ(g->node(neg.as_field().node).op, Op::Neg);
    // Field vectors scale element-wise.
    Value v = apply_binary(BinaryOp::Multiply, Value::vector({fx, Value::number(1)}), Value::number(2), Span{});
    EXPECT_TRUE(v.as_vector()[0].is_field());
    EXPECT_EQ(v.as_vector()[1].as_number(), 2.0);
}

Shape test_shape(const std::shared_ptr<Graph>& g, double offset) {
    Shape s;
    s.graph = g;
    s.node = g->sub(g->x(), g->constant(offset));
    s.bounds = Bounds::box({-1, -1, -1}, {offset, 1, 1});
    s.kind = "half";
    return s;
}

TEST(Operators, ShapesCombineWithCsg) {
    auto g = std::make_shared<Graph>();
    Value a = Value::shape(test_shape(g, 1));
    Value b = Value::shape(test_shape(g, 2));
    Value u = apply_binary(BinaryOp::Union, a, b, Span{});
    EXPECT_EQ(u.as_shape().kind, "union");
    EXPECT_EQ(g->node(u.as_shape().node).op, Op::Min);
    EXPECT_EQ(u.as_shape().bounds.hi.x, 2.0);
    Value i = apply_binary(BinaryOp::Intersect, a, b, Span{});
    EXPECT_EQ(g->node(i.as_shape().node).op, Op::Max);
    Value d = apply_binary(BinaryOp::Subtract, a, b, Span{});
    EXPECT_EQ(d.as_shape().kind, "difference");
    Value c = apply_unary(UnaryOp::Negate, a, Span{});
    EXPECT_EQ(c.as_shape().kind, "complement");
    EXPECT_THROW(apply_binary(BinaryOp::Subtract, a, Value::number(1), Span{}), ScriptError);
    try {
        apply_binary(BinaryOp::Union, Value::number(1), a, Span{});
    } catch (const ScriptError& e) {
        EXPECT_EQ(e.diagnostic.message, "`|` needs two shapes, got number and shape");
    }
}

}  // namespace
}  // namespace imp
