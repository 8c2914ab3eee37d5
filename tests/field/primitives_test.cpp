#include <gtest/gtest.h>

#include <cmath>

#include "field/primitives.hpp"
#include "field_eval.hpp"

namespace imp {
namespace {

using test::field_at;

constexpr double kTol = 1e-12;

TEST(Sphere, IsTheDistanceToItsSurface) {
    auto g = std::make_shared<Graph>();
    const Shape s = make_sphere(g, 2.0);
    EXPECT_NEAR(field_at(s, {0, 0, 0}), -2.0, kTol);
    EXPECT_NEAR(field_at(s, {3, 4, 0}), 3.0, kTol);
    EXPECT_NEAR(field_at(s, {0, 0, 1.5}), -0.5, kTol);
    EXPECT_EQ(s.kind, "sphere");
    EXPECT_EQ(s.growth, 1.0);
    EXPECT_EQ(s.bounds.lo, glm::dvec3(-2.0));
    EXPECT_EQ(s.bounds.hi, glm::dvec3(2.0));
}

TEST(Sphere, WithACentreIsMoved) {
    auto g = std::make_shared<Graph>();
    const Shape s = make_sphere(g, 1.0, {1, 2, 3});
    EXPECT_NEAR(field_at(s, {1, 2, 3}), -1.0, kTol);
    EXPECT_NEAR(field_at(s, {1, 2, 5}), 1.0, kTol);
    EXPECT_EQ(s.bounds.lo, glm::dvec3(0, 1, 2));
    EXPECT_EQ(s.bounds.hi, glm::dvec3(2, 3, 4));
}

TEST(Sphere, RejectsANonPositiveRadius) {
    auto g = std::make_shared<Graph>();
    EXPECT_THROW(make_sphere(g, -1.0), ShapeError);
    EXPECT_THROW(make_sphere(g, 0.0), ShapeError);
    EXPECT_THROW(make_sphere(g, std::nan("")), ShapeError);
    try {
        make_sphere(g, -1.0);
    } catch (const ShapeError& e) {
        EXPECT_STREQ(e.what(), "radius must be a positive number (got -1)");
    }
}

TEST(Box, IsExactOutsideAtFacesEdgesAndCorners) {
    auto g = std::make_shared<Graph>();
    const Shape b = make_box(g, {2, 4, 6});   // half-extents 1, 2, 3
    EXPECT_NEAR(field_at(b, {3, 0, 0}), 2.0, kTol);                      // face
    EXPECT_NEAR(field_at(b, {2, 3, 0}), std::sqrt(2.0), kTol);           // edge
    EXPECT_NEAR(field_at(b, {2, 3, 4}), std::sqrt(3.0), kTol);           // corner
    EXPECT_NEAR(field_at(b, {0, 0, 0}), -1.0, kTol);                     // nearest face x
    EXPECT_NEAR(field_at(b, {0.5, 1.9, 0}), -0.1, kTol);                 // nearest face y
    EXPECT_EQ(b.bounds.lo, glm::dvec3(-1, -2, -3));
    EXPECT_EQ(b.bounds.hi, glm::dvec3(1, 2, 3));
}

TEST(Box, RejectsANonPositiveSide) {
    auto g = std::make_shared<Graph>();
    EXPECT_THROW(make_box(g, {1, 0, 1}), ShapeError);
    EXPECT_THROW(make_box(g, {1, -2, 1}), ShapeError);
}

TEST(RoundedBox, RoundsEdgesWithTheRadius) {
    auto g = std::make_shared<Graph>();
    const Shape b = make_rounded_box(g, {2, 2, 2}, 0.25);
    EXPECT_NEAR(field_at(b, {2, 0, 0}), 1.0, kTol);   // faces stay where they were
    // Near a corner the surface is a sphere of radius 0.25 about (0.75, 0.75, 0.75).
    const glm::dvec3 corner(0.75);
    const glm::dvec3 p = corner + glm::normalize(glm::dvec3(1, 1, 1)) * 0.5;
    EXPECT_NEAR(field_at(b, p), 0.25, kTol);
    EXPECT_NEAR(field_at(b, {0, 0, 0}), -1.0, kTol);
    EXPECT_EQ(b.bounds.hi, glm::dvec3(1.0));
    EXPECT_THROW(make_rounded_box(g, {2, 2, 0.4}, 0.3), ShapeError);
    EXPECT_THROW(make_rounded_box(g, {2, 2, 2}, -0.1), ShapeError);
}

TEST(Cylinder, InfiniteAlongZ) {
    auto g = std::make_shared<Graph>();
    const Shape c = make_infinite_cylinder(g, 1.0);
    EXPECT_NEAR(field_at(c, {3, 4, 100}), 4.0, kTol);
    EXPECT_NEAR(field_at(c, {0.5, 0, -7}), -0.5, kTol);
    EXPECT_FALSE(c.bounds.is_bounded());
    EXPECT_EQ(c.bounds.open_axes(), "z");
    EXPECT_EQ(c.bounds.hi.x, 1.0);
}

TEST(Cylinder, CappedIsExactAtSideCapAndRim) {
    auto g = std::make_shared<Graph>();
    const Shape c = make_capped_cylinder(g, 1.0, 2.0);
    EXPECT_NEAR(field_at(c, {2, 0, 0}), 1.0, kTol);                  // side
    EXPECT_NEAR(field_at(c, {0, 0.5, 3}), 2.0, kTol);                // cap
    EXPECT_NEAR(field_at(c, {0, 4, 5}), 5.0, kTol);                  // rim: (3, 4)
    EXPECT_NEAR(field_at(c, {0, 0.2, 0.9}), -0.1, kTol);             // inside, near the cap
    EXPECT_NEAR(field_at(c, {0.7, 0, 0}), -0.3, kTol);               // inside, near the side
    EXPECT_EQ(c.bounds.lo, glm::dvec3(-1, -1, -1));
    EXPECT_THROW(make_capped_cylinder(g, 1.0, 0.0), ShapeError);
}

TEST(Capsule, IsTheDistanceToASegment) {
    auto g = std::make_shared<Graph>();
    const Shape c = make_capsule(g, {-1, 0, 0}, {1, 0, 0}, 0.5);
    EXPECT_NEAR(field_at(c, {0, 2, 0}), 1.5, kTol);          // beside the segment
    EXPECT_NEAR(field_at(c, {4, 4, 0}), 4.5, kTol);          // beyond an end: (3, 4)
    EXPECT_NEAR(field_at(c, {-1, 0, 0}), -0.5, kTol);
    EXPECT_EQ(c.bounds.lo, glm::dvec3(-1.5, -0.5, -0.5));
    EXPECT_EQ(c.bounds.hi, glm::dvec3(1.5, 0.5, 0.5));
    // Equal end points make a sphere.
    const Shape s = make_capsule(g, {1, 1, 1}, {1, 1, 1}, 1.0);
    EXPECT_NEAR(field_at(s, {1, 1, 3}), 1.0, kTol);
}

TEST(Torus, IsTheDistanceToItsTube) {
    auto g = std::make_shared<Graph>();
    const Shape t = make_torus(g, 2.0, 0.5);
    EXPECT_NEAR(field_at(t, {2, 0, 0}), -0.5, kTol);
    EXPECT_NEAR(field_at(t, {0, 3, 0}), 0.5, kTol);
    EXPECT_NEAR(field_at(t, {0, 0, 0}), 1.5, kTol);
    EXPECT_NEAR(field_at(t, {0, 2, 1}), 0.5, kTol);
    EXPECT_EQ(t.bounds.lo, glm::dvec3(-2.5, -2.5, -0.5));
    EXPECT_THROW(make_torus(g, 0.0, 1.0), ShapeError);
}

TEST(Plane, IsTheSignedDistanceForAnyNormalLength) {
    auto g = std::make_shared<Graph>();
    const Shape p = make_plane(g, {0, 0, 2}, 4);   // 2z <= 4, i.e. z <= 2
    EXPECT_NEAR(field_at(p, {5, 5, 3}), 1.0, kTol);
    EXPECT_NEAR(field_at(p, {0, 0, 0}), -2.0, kTol);
    EXPECT_EQ(p.bounds.hi.z, 2.0);
    EXPECT_EQ(p.bounds.open_axes(), "x, y, -z");
    const Shape q = make_plane(g, {-1, 0, 0}, 1);  // x >= -1
    EXPECT_EQ(q.bounds.lo.x, -1.0);
    EXPECT_EQ(q.bounds.open_axes(), "+x, y, z");
    const Shape d = make_plane(g, {1, 1, 0}, 0);
    EXPECT_NEAR(field_at(d, {1, 1, 0}), std::sqrt(2.0), kTol);
    EXPECT_EQ(d.bounds.open_axes(), "x, y, z");
    EXPECT_THROW(make_plane(g, {0, 0, 0}, 1), ShapeError);
    const Shape huge = make_plane(g, {0, 1e308, 1e308}, 1e308);   // y + z <= 1
    EXPECT_NEAR(field_at(huge, {0, 1, 0}), 0.0, 1e-12);
    try {
        make_sphere(g, std::nan(""));
    } catch (const ShapeError& e) {
        EXPECT_STREQ(e.what(), "radius must be a positive number (got nan)");
    }
}

}  // namespace
}  // namespace imp
