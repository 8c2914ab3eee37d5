// Interval-tightened bounds and the tape memo.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "field/shapes.hpp"
#include "query/point_queries.hpp"
#include "query/tape_memo.hpp"
#include "query/tighten_bounds.hpp"

namespace imp {
namespace {

class Query : public ::testing::Test {
protected:
    std::shared_ptr<Graph> g = std::make_shared<Graph>();
    // A custom field, which has no box from the rules.
    Shape custom(NodeId n) { return make_field_shape(g, n); }
};

Bounds tightened(const Shape& s) { return tightened_bounds(compile_tape(s), s.bounds); }

void expect_contains(const Bounds& outer, glm::dvec3 lo, glm::dvec3 hi, double slack) {
    for (int i = 0; i < 3; ++i) {
        EXPECT_LE(outer.lo[i], lo[i]) << "axis " << i;
        EXPECT_GE(outer.hi[i], hi[i]) << "axis " << i;
        EXPECT_GE(outer.lo[i], lo[i] - slack) << "axis " << i;
        EXPECT_LE(outer.hi[i], hi[i] + slack) << "axis " << i;
    }
}

TEST_F(Query, TightensADifferenceToWhatIsLeft) {
    // A unit sphere minus everything above z = -0.5: the rule box is the sphere's.
    const Shape s = shape_difference(make_sphere(g, 1.0), make_box(g, {4, 4, 3}, {0, 0, 1}));
    EXPECT_EQ(s.bounds.hi.z, 1.0);
    const Bounds b = tightened(s);
    const double r = std::sqrt(1 - 0.25);   // radius of the cut circle
    expect_contains(b, {-r, -r, -1}, {r, r, -0.5}, 0.05);
}

TEST_F(Query, FindsTheBoxOfACustomField) {
    Graph& gr = *g;
    // x^2 + y^2/4 + z^2/9 - 1 written by hand, moved to (100, 0, 0).
    const NodeId x = gr.sub(gr.x(), gr.constant(100));
    const NodeId f = gr.sub(gr.add(gr.add(gr.square(x), gr.div(gr.square(gr.y()), gr.constant(4))),
                                   gr.div(gr.square(gr.z()), gr.constant(9))),
                            gr.constant(1));
    const Bounds b = tightened(custom(f));
    ASSERT_TRUE(b.is_bounded()) << b.open_axes();
    expect_contains(b, {99, -2, -3}, {101, 2, 3}, 0.1);
}

TEST_F(Query, NamesTheOpenAxesOfUnboundedFields) {
    Graph& gr = *g;
    const Bounds half = tightened(custom(gr.sub(gr.z(), gr.constant(1))));   // z <= 1
    EXPECT_EQ(half.open_axes(), "x, y, -z");
    EXPECT_GE(half.hi.z, 1.0);
    EXPECT_LE(half.hi.z, 1.1);
    EXPECT_EQ(tightened(make_gyroid(g, 1.0, 0.1)).open_axes(), "x, y, z");
    // x^2 + y^2 - z: inside the domain |x| stays below sqrt(1e6), but it grows with z.
    const NodeId bowl = gr.sub(gr.add(gr.square(gr.x()), gr.square(gr.y())), gr.z());
    const Bounds p = tightened(custom(bowl));
    EXPECT_EQ(p.open_axes(), "x, y, +z");
    EXPECT_LE(p.lo.z, 0.0);
    EXPECT_GE(p.lo.z, -0.01);
    // A cylinder from the rules stays open along z only, with its x and y sides.
    const Bounds c = tightened(make_infinite_cylinder(g, 2.0));
    EXPECT_EQ(c.open_axes(), "z");
    EXPECT_LE(c.hi.x, 2.0);
    EXPECT_GE(c.hi.x, 1.9);
}

TEST_F(Query, EmptyShapesHaveEmptyBounds) {
    const Shape apart = shape_intersection(make_sphere(g, 1.0), make_sphere(g, 1.0, {0, 0, 3}));
    EXPECT_TRUE(tightened(apart).is_empty());
    Graph& gr = *g;
    EXPECT_TRUE(tightened(custom(gr.add(gr.square(gr.x()), gr.constant(1)))).is_empty());
}

TEST_F(Query, TightenedBoundsAreConservative) {
    const Shape s = shape_smooth_union(rotate_shape(make_torus(g, 1.0, 0.3), {1, 0, 0}, 40),
                                       make_capsule(g, {0, 0, 0}, {1.5, 0.5, 0}, 0.2), 0.3);
    const Bounds b = tightened(s);
    ASSERT_TRUE(b.is_bounded());
    const Tape field = compile_tape(s);
    // Every sampled point outside the box is outside the shape.
    int outside = 0;
    for (int i = -30; i <= 30; ++i)
        for (int j = -30; j <= 30; ++j)
            for (int k = -30; k <= 30; ++k) {
                const glm::dvec3 p(i * 0.07, j * 0.07, k * 0.07);
                const bool in = p.x >= b.lo.x && p.x <= b.hi.x && p.y >= b.lo.y && p.y <= b.hi.y &&
                                p.z >= b.lo.z && p.z <= b.hi.z;
                if (in) continue;
                ++outside;
                ASSERT_GE(value(field, p), 0.0);
            }
    EXPECT_GT(outside, 1000);
    // And it is no larger than the rule box.
    for (int i = 0; i < 3; ++i) {
        EXPECT_GE(b.lo[i], s.bounds.lo[i]);
        EXPECT_LE(b.hi[i], s.bounds.hi[i]);
    }
}

TEST_F(Query, RepeatedQueriesReuseTheCompiledTape) {
    TapeMemo tapes;
    const Shape s = make_sphere(g, 1.0);
    for (int i = 0; i < 10; ++i) value(*tapes.tape_for(s), {0.1 * i, 0, 0});
    gradient(*tapes.tape_for(s), {1, 0, 0});
    EXPECT_EQ(tapes.size(), 1u);
    EXPECT_EQ(tapes.tape_for(s), tapes.tape_for(s));
    value(*tapes.tape_for(make_sphere(g, 2.0)), {0, 0, 0});
    EXPECT_EQ(tapes.size(), 2u);
    // A graph that is gone drops out of the memo.
    {
        auto other = std::make_shared<Graph>();
        value(*tapes.tape_for(make_sphere(other, 1.0)), {0, 0, 0});
        EXPECT_EQ(tapes.size(), 3u);
    }
    value(*tapes.tape_for(s), {0, 0, 0});
    EXPECT_EQ(tapes.size(), 2u);
    // Each memo keeps its own tapes.
    TapeMemo another;
    EXPECT_NE(another.tape_for(s), tapes.tape_for(s));
    tapes.clear();
    EXPECT_EQ(tapes.size(), 0u);
    EXPECT_EQ(another.size(), 1u);
}

TEST_F(Query, AShapeWithoutAFieldIsAQueryError) {
    TapeMemo tapes;
    EXPECT_THROW(tapes.tape_for(Shape{}), QueryError);
    EXPECT_THROW(compile_tape(Shape{}), QueryError);
    EXPECT_EQ(tapes.size(), 0u);
}

}  // namespace
}  // namespace imp
