#include <gtest/gtest.h>

#include "eval/value.hpp"

namespace imp {
namespace {

TEST(FormatNumber, ShortestRoundTrip) {
    EXPECT_EQ(format_number(14), "14");
    EXPECT_EQ(format_number(0.5), "0.5");
    EXPECT_EQ(format_number(-0.25), "-0.25");
    EXPECT_EQ(format_number(0.1 + 0.2), "0.30000000000000004");
    EXPECT_EQ(format_number(1e20), "1e+20");
    EXPECT_EQ(format_number(-0.0), "0");
    EXPECT_EQ(format_number(1.0 / 0.0), "inf");
    EXPECT_EQ(format_number(-1.0 / 0.0), "-inf");
}

TEST(Value, TypesAndAccessors) {
    EXPECT_TRUE(Value().is_nil());
    EXPECT_EQ(Value::number(2).as_number(), 2.0);
    EXPECT_EQ(Value::string("s").type_name(), "string");
    EXPECT_EQ(Value::vec3({1, 2, 3}).to_vec3(), glm::dvec3(1, 2, 3));
    EXPECT_FALSE(Value::vector({Value::number(1)}).to_vec3());
    EXPECT_FALSE(Value::vector({Value::number(1), Value::string("a"), Value::number(2)}).to_vec3());
}

TEST(Value, DisplayAndFormat) {
    Value v = Value::vector({Value::number(2), Value::string("a"), Value::boolean(true), Value()});
    EXPECT_EQ(display_value(v), "[2, \"a\", true, nil]");
    EXPECT_EQ(display_value(Value::string("plain")), "plain");
    EXPECT_EQ(format_value(Value::string("q\"")), "\"q\\\"\"");
}

TEST(Value, ShapeSummary) {
    auto g = std::make_shared<Graph>();
    Shape s;
    s.graph = g;
    s.node = g->sub(g->sqrt(g->add(g->square(g->x()), g->square(g->y()))), g->constant(1));
    s.kind = "cylinder";
    s.bounds = Bounds::box({-1, -1, -std::numeric_limits<double>::infinity()},
                           {1, 1, std::numeric_limits<double>::infinity()});
    EXPECT_EQ(shape_summary(s), "cylinder shape, 8 nodes, unbounded (z)");
    s.bounds = Bounds::box({-1, -1, -1}, {1, 1, 0.5});
    EXPECT_EQ(display_value(Value::shape(s)), "cylinder shape, 8 nodes, bounds [[-1, -1, -1], [1, 1, 0.5]]");
    EXPECT_EQ(format_value(Value::vector({Value::shape(s)})),
              "[<cylinder shape, 8 nodes, bounds [[-1, -1, -1], [1, 1, 0.5]]>]");
}

TEST(Value, Equality) {
    EXPECT_TRUE(values_equal(Value::vector({Value::number(1)}), Value::vector({Value::number(1)})));
    EXPECT_FALSE(values_equal(Value::number(1), Value::string("1")));
    EXPECT_FALSE(values_equal(Value::vector({}), Value::vector({Value()})));
    auto g = std::make_shared<Graph>();
    EXPECT_TRUE(values_equal(Value::field({g, g->add(g->x(), g->y())}), Value::field({g, g->add(g->y(), g->x())})));
}

}  // namespace
}  // namespace imp
