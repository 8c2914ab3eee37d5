#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "field/shapes.hpp"
#include "field_eval.hpp"

namespace imp {
namespace {

using test::field_at;

// The box rule's promise: f >= 0 at every point outside Shape::bounds. Checked by
// sampling a region a few units larger than the box (or around the origin along
// open sides).
void expect_box_is_conservative(const Shape& s, const char* what) {
    std::mt19937 rng(11);
    glm::dvec3 lo, hi;
    for (int i = 0; i < 3; ++i) {
        lo[i] = std::isfinite(s.bounds.lo[i]) ? s.bounds.lo[i] - 3.0 : -6.0;
        hi[i] = std::isfinite(s.bounds.hi[i]) ? s.bounds.hi[i] + 3.0 : 6.0;
    }
    int outside = 0;
    for (int n = 0; n < 20000 && outside < 4000; ++n) {
        glm::dvec3 p;
        for (int i = 0; i < 3; ++i) p[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
        const bool in_box = p.x >= s.bounds.lo.x && p.x <= s.bounds.hi.x && p.y >= s.bounds.lo.y &&
                            p.y <= s.bounds.hi.y && p.z >= s.bounds.lo.z && p.z <= s.bounds.hi.z;
        if (in_box) continue;
        ++outside;
        ASSERT_GE(field_at(s, p), -1e-12) << what << " is negative outside its box at (" << p.x
                                          << ", " << p.y << ", " << p.z << ")";
    }
    EXPECT_GT(outside, 100) << what;
}

TEST(BoundsRules, AreConservativeForEveryKindOfShape) {
    auto g = std::make_shared<Graph>();
    const Shape sphere = make_sphere(g, 1.0);
    const Shape box = make_box(g, {2, 1, 0.5});
    const Shape stretched = scale_shape(sphere, {3, 0.5, 1});
    const Shape turned = rotate_shape(make_torus(g, 1.0, 0.3), {1, 2, 0}, 50);
    const Shape ellipsoid = make_ellipsoid(g, 3, 1, 0.5);
    const Shape big_ellipsoid = make_ellipsoid(g, 10, 10, 10);
    const Shape both = shape_intersection(stretched, turned);

    expect_box_is_conservative(sphere, "sphere");
    expect_box_is_conservative(make_rounded_box(g, {1, 2, 3}, 0.2), "rounded box");
    expect_box_is_conservative(make_capped_cylinder(g, 0.5, 2), "capped cylinder");
    expect_box_is_conservative(make_capsule(g, {-1, 0, 1}, {1, 1, 0}, 0.3), "capsule");
    expect_box_is_conservative(make_plane(g, {0, -1, 0}, 0.5), "plane");
    expect_box_is_conservative(move_shape(make_paraboloid(g), {0, 0, -1}), "paraboloid");
    expect_box_is_conservative(turned, "rotated torus");
    expect_box_is_conservative(stretched, "stretched sphere");
    expect_box_is_conservative(rotate_shape(ellipsoid, {1, 1, 1}, 20), "rotated ellipsoid");
    expect_box_is_conservative(both, "intersection");
    expect_box_is_conservative(shape_difference(box, sphere), "difference");
    expect_box_is_conservative(offset_shape(stretched, 1.0), "offset of a stretched sphere");
    expect_box_is_conservative(offset_shape(both, 0.5), "offset of an intersection");
    expect_box_is_conservative(offset_shape(big_ellipsoid, 1.0), "offset ellipsoid");
    expect_box_is_conservative(shell_shape(stretched, 0.6), "shell");
    expect_box_is_conservative(shape_smooth_union(stretched, box, 1.0), "smooth union");
    expect_box_is_conservative(shape_smooth_intersection(stretched, box, 1.0), "smooth intersection");
    expect_box_is_conservative(shape_smooth_difference(box, stretched, 1.0), "smooth difference");
    expect_box_is_conservative(shape_blend_union(stretched, ellipsoid, 1.5), "blend union");
    expect_box_is_conservative(shape_blend_intersection(ellipsoid, box, 1.5), "blend intersection");
    expect_box_is_conservative(shape_blend_difference(ellipsoid, box, 1.5), "blend difference");
    expect_box_is_conservative(mirror_shape(move_shape(box, {2, 1, 0}), {1, 1, 0}), "mirror");
}

TEST(BoundsRules, OpenAxesAreNamed) {
    Bounds b = Bounds::everything();
    b.lo.z = 0;
    EXPECT_EQ(b.open_axes(), "x, y, +z");
    EXPECT_EQ(Bounds::box({0, 0, 0}, {1, 1, 1}).open_axes(), "");
    EXPECT_TRUE(Bounds::nothing().is_empty());
    EXPECT_TRUE(Bounds::nothing().united(Bounds::box({0, 0, 0}, {1, 1, 1})).is_bounded());
}

TEST(BoundsRules, GrownBoundsNeedsAGrowthRate) {
    const Bounds b = Bounds::box({0, 0, 0}, {1, 1, 1});
    EXPECT_EQ(grown_bounds(b, 0.5, 1.0).hi, glm::dvec3(3.0));
    EXPECT_EQ(grown_bounds(b, 0.0, 1.0).open_axes(), "x, y, z");
    EXPECT_EQ(grown_bounds(b, 0.0, -1.0).hi, glm::dvec3(1.0));
    EXPECT_EQ(grown_bounds(Bounds::nothing(), 1.0, 1.0).open_axes(), "x, y, z");
}

}  // namespace
}  // namespace imp
