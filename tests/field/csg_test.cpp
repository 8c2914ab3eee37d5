#include <gtest/gtest.h>

#include <vector>

#include "field/adopt.hpp"
#include "field/bounded.hpp"
#include "field/csg.hpp"
#include "field/primitives.hpp"
#include "field_eval.hpp"

namespace imp {
namespace {

using test::field_at;

TEST(Csg, UnionIntersectionDifferenceComplement) {
    auto g = std::make_shared<Graph>();
    const Shape a = make_sphere(g, 1.0, {-0.5, 0, 0});
    const Shape b = make_sphere(g, 1.0, {0.5, 0, 0});
    const glm::dvec3 p(1.2, 0.1, 0);
    const double fa = field_at(a, p), fb = field_at(b, p);
    EXPECT_EQ(field_at(shape_union(a, b), p), std::min(fa, fb));
    EXPECT_EQ(field_at(shape_intersection(a, b), p), std::max(fa, fb));
    EXPECT_EQ(field_at(shape_difference(a, b), p), std::max(fa, -fb));
    EXPECT_EQ(field_at(shape_complement(a), p), -fa);
    EXPECT_EQ(shape_complement(a).bounds.open_axes(), "x, y, z");
}

TEST(Csg, BoxesFollowTheOperation) {
    auto g = std::make_shared<Graph>();
    const Shape a = make_sphere(g, 1.0, {-0.5, 0, 0});
    const Shape b = make_sphere(g, 1.0, {0.5, 0, 0});
    EXPECT_EQ(shape_union(a, b).bounds.lo.x, -1.5);
    EXPECT_EQ(shape_union(a, b).bounds.hi.x, 1.5);
    EXPECT_EQ(shape_intersection(a, b).bounds.lo.x, -0.5);
    EXPECT_EQ(shape_intersection(a, b).bounds.hi.x, 0.5);
    EXPECT_EQ(shape_difference(a, b).bounds.hi.x, 0.5);
}

TEST(Csg, ManyShapesFoldLeftToRight) {
    auto g = std::make_shared<Graph>();
    std::vector<Shape> shapes;
    for (int i = 0; i < 4; ++i) shapes.push_back(make_sphere(g, 0.5, {double(i), 0, 0}));
    const Shape u = shape_union(shapes);
    EXPECT_NEAR(field_at(u, {3, 0, 0}), -0.5, 1e-12);
    EXPECT_EQ(u.bounds.hi.x, 3.5);
    const Shape i = shape_intersection(shapes);
    EXPECT_TRUE(i.bounds.is_empty());
    EXPECT_THROW(shape_union(std::span<const Shape>{}), ShapeError);
}

TEST(Csg, SharesNodesThroughHashConsing) {
    auto g = std::make_shared<Graph>();
    const Shape a = make_sphere(g, 1.0);
    const Shape b = make_box(g, {1, 2, 3});
    EXPECT_EQ(shape_union(a, b).node, shape_union(b, a).node);
    EXPECT_EQ(shape_union(a, a).node, a.node);
}

TEST(Csg, AdoptsShapesFromAnotherGraph) {
    auto g1 = std::make_shared<Graph>();
    auto g2 = std::make_shared<Graph>();
    const Shape a = make_sphere(g1, 1.0);
    const Shape b = make_sphere(g2, 1.0, {1, 0, 0});
    const Shape u = shape_union(a, b);
    EXPECT_EQ(u.graph, g1);
    EXPECT_NEAR(field_at(u, {2, 0, 0}), 0.0, 1e-12);
    EXPECT_NEAR(field_at(u, {-1, 0, 0}), 0.0, 1e-12);
    // Adopting into the same graph is the identity; into another, the same field.
    EXPECT_EQ(adopt(a, g1).node, a.node);
    const Shape c = adopt(b, g1);
    EXPECT_NEAR(field_at(c, {1, 0, 0.5}), -0.5, 1e-12);
    // Copying twice yields the same node (hash-consing in the target graph).
    EXPECT_EQ(adopt(b, g1).node, c.node);
}

TEST(Csg, IntersectionGrowthKeepsTheTighterOperand) {
    auto g = std::make_shared<Graph>();
    const Shape box = make_box(g, {2, 2, 2});
    const Shape cylinder = make_infinite_cylinder(g, 5.0);
    // The box lies inside the cylinder's box: the intersection box is the box's own.
    EXPECT_EQ(shape_intersection(box, cylinder).growth, 1.0);
    const Shape sphere = make_sphere(g, 1.0, {0.5, 0, 0});
    EXPECT_NEAR(shape_intersection(box, sphere).growth, 1.0 / std::sqrt(2.0), 1e-15);
}

TEST(Csg, MeshingBoxesCombine) {
    auto g = std::make_shared<Graph>();
    const Shape plane = bounded_shape(make_plane(g, {0, 0, 1}, 0), {-2, -2, -2}, {2, 2, 2});
    const Shape ball = make_sphere(g, 1.0, {3, 0, 0});
    const Shape u = shape_union(plane, ball);
    ASSERT_TRUE(u.meshing_box.has_value());
    EXPECT_EQ(u.meshing_box->hi, glm::dvec3(4, 2, 2));
    const Shape i = shape_intersection(plane, make_sphere(g, 1.0));
    ASSERT_TRUE(i.meshing_box.has_value());
    EXPECT_EQ(i.meshing_box->lo, glm::dvec3(-1, -1, -1));
    EXPECT_EQ(shape_difference(plane, ball).meshing_box->hi, glm::dvec3(2, 2, 2));
    // Without any meshing box, none; with an unbounded partner, none either.
    EXPECT_FALSE(shape_union(ball, make_sphere(g, 1.0)).meshing_box.has_value());
    EXPECT_FALSE(shape_union(plane, make_plane(g, {1, 0, 0}, 0)).meshing_box.has_value());
}

}  // namespace
}  // namespace imp
