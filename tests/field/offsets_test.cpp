#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "field/custom.hpp"
#include "field/offsets.hpp"
#include "field/bounded.hpp"
#include "field/primitives.hpp"
#include "field/quadrics.hpp"
#include "field_eval.hpp"

namespace imp {
namespace {

using test::field_at;

TEST(Offset, SubtractsTheDistance) {
    auto g = std::make_shared<Graph>();
    const Shape s = offset_shape(make_sphere(g, 1.0), 0.5);
    EXPECT_NEAR(field_at(s, {2, 0, 0}), 0.5, 1e-12);
    EXPECT_EQ(s.bounds.hi.x, 1.5);
    const Shape t = offset_shape(make_sphere(g, 1.0), -0.5);
    EXPECT_NEAR(field_at(t, {0, 0.5, 0}), 0.0, 1e-12);
    EXPECT_EQ(t.bounds.hi.x, 1.0);   // shrinking keeps the old box: still conservative
}

TEST(Offset, OfAQuadricStaysAQuadric) {
    auto g = std::make_shared<Graph>();
    const Shape e = offset_shape(make_ellipsoid(g, 10, 10, 10), 1.0);
    ASSERT_TRUE(e.quadric.has_value());
    EXPECT_EQ((*e.quadric)[3][3], -2.0);
    // x^2 / 100 - 1 <= 1 reaches x = sqrt(200), beyond the ellipsoid's box padded by 1.
    EXPECT_NEAR(e.bounds.hi.x, std::sqrt(200.0), 1e-12);
    EXPECT_NEAR(field_at(e, {std::sqrt(200.0), 0, 0}), 0.0, 1e-12);
}

TEST(Offset, WithoutAGrowthRateTheBoxOpens) {
    auto g = std::make_shared<Graph>();
    const Shape custom = make_field_shape(g, g->sub(g->abs(g->x()), g->constant(1.0)));
    EXPECT_EQ(offset_shape(custom, 0.5).bounds.open_axes(), "x, y, z");
}

TEST(Shell, IsAWallOfTheThicknessAroundTheSurface) {
    auto g = std::make_shared<Graph>();
    const Shape s = shell_shape(make_sphere(g, 1.0), 0.2);
    EXPECT_NEAR(field_at(s, {1, 0, 0}), -0.1, 1e-12);
    EXPECT_NEAR(field_at(s, {0, 0, 0}), 0.9, 1e-12);
    EXPECT_NEAR(field_at(s, {0, 1.3, 0}), 0.2, 1e-12);
    EXPECT_NEAR(s.bounds.hi.z, 1.1, 1e-12);
    EXPECT_THROW(shell_shape(make_sphere(g, 1.0), 0.0), ShapeError);
}

TEST(Gyroid, IsTheScaledSheetField) {
    auto g = std::make_shared<Graph>();
    const double period = 2.0, t = 0.1;
    const Shape s = make_gyroid(g, period, t);
    const double k = 2 * std::numbers::pi / period;
    for (glm::dvec3 p : test::sample_points(20, 3.0)) {
        const double v = std::sin(k * p.x) * std::cos(k * p.y) + std::sin(k * p.y) * std::cos(k * p.z) +
                         std::sin(k * p.z) * std::cos(k * p.x);
        EXPECT_NEAR(field_at(s, p), std::fabs(v) / k - t / 2, 1e-12);
    }
    EXPECT_EQ(s.bounds.open_axes(), "x, y, z");
    EXPECT_THROW(make_gyroid(g, 0.0, 0.1), ShapeError);
}

TEST(Bounded, SetsTheMeshingBoxOnly) {
    auto g = std::make_shared<Graph>();
    const Shape p = make_plane(g, {0, 0, 1}, 0);
    const Shape b = bounded_shape(p, {-1, -1, -1}, {1, 1, 1});
    EXPECT_EQ(b.node, p.node);
    ASSERT_TRUE(b.meshing_box.has_value());
    EXPECT_EQ(b.meshing_box->hi, glm::dvec3(1.0));
    EXPECT_THROW(bounded_shape(p, {1, -1, -1}, {1, 1, 1}), ShapeError);
}

}  // namespace
}  // namespace imp
