// Repeats by folding against the unions they stand for: the same values as the union
// of the copies (for spheres, whose nearest copy is the nearest centre), also where
// copies overlap, with a field whose size does not grow with the number of copies.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "box_checks.hpp"
#include "field/shapes.hpp"
#include "field_eval.hpp"

namespace imp {
namespace {

using test::expect_box_and_growth_hold;
using test::field_at;
using test::sample_points;

class Repeats : public ::testing::Test {
protected:
    std::shared_ptr<Graph> g = std::make_shared<Graph>();

    // min over the copies of s moved by i * step for i in [first, last] along each axis.
    double brute_union(const Shape& s, glm::dvec3 step, glm::ivec3 first, glm::ivec3 last, glm::dvec3 p) {
        double best = INFINITY;
        for (int i = first.x; i <= last.x; ++i)
            for (int j = first.y; j <= last.y; ++j)
                for (int k = first.z; k <= last.z; ++k)
                    best = std::min(best, field_at(s, p - glm::dvec3(i, j, k) * step));
        return best;
    }
};

TEST_F(Repeats, InfiniteRepeatIsTheUnionOfAllCopies) {
    // Off the origin, so that the cell must follow the shape.
    const Shape s = make_sphere(g, 0.3, {0.4, -0.2, 0.1});
    const Shape r = repeat_shape(s, {1.0, 1.5, 0.0});
    for (glm::dvec3 p : sample_points(400, 4.0))
        EXPECT_NEAR(field_at(r, p), brute_union(s, {1.0, 1.5, 0.0}, {-8, -6, 0}, {8, 6, 0}, p), 1e-12);
    EXPECT_FALSE(std::isfinite(r.bounds.lo.x));
    EXPECT_FALSE(std::isfinite(r.bounds.hi.y));
    EXPECT_NEAR(r.bounds.lo.z, -0.2, 1e-15);
    EXPECT_NEAR(r.bounds.hi.z, 0.4, 1e-15);
    expect_box_and_growth_hold(r, "infinite repeat");
}

TEST_F(Repeats, OverlappingCopiesStillUnite) {
    // Spheres of radius 0.8 every 0.5: each cell sees copies up to two cells away.
    const Shape s = make_sphere(g, 0.8);
    const Shape r = repeat_shape(s, {0.5, 0, 0});
    const Shape f = repeat_shape(s, {0.5, 0, 0}, {7, 1, 1});
    for (glm::dvec3 p : sample_points(300, 3.0)) {
        EXPECT_NEAR(field_at(r, p), brute_union(s, {0.5, 0, 0}, {-20, 0, 0}, {20, 0, 0}, p), 1e-12);
        EXPECT_NEAR(field_at(f, p), brute_union(s, {0.5, 0, 0}, {0, 0, 0}, {6, 0, 0}, p), 1e-12);
    }
}

TEST_F(Repeats, FiniteRepeatStartsAtTheShape) {
    const Shape s = make_sphere(g, 0.3, {0.2, 0.1, 0.0});
    const Shape r = repeat_shape(s, {1.0, -0.8, 0.0}, {5, 3, 4});
    for (glm::dvec3 p : sample_points(400, 4.0))
        EXPECT_NEAR(field_at(r, p), brute_union(s, {1.0, -0.8, 0.0}, {0, 0, 0}, {4, 2, 0}, p), 1e-12);
    // Four copies along x after the first, two along -y; z is not repeated.
    EXPECT_NEAR(r.bounds.lo.x, -0.1, 1e-15);
    EXPECT_NEAR(r.bounds.hi.x, 4.5, 1e-15);
    EXPECT_NEAR(r.bounds.lo.y, -1.8, 1e-15);
    EXPECT_NEAR(r.bounds.hi.y, 0.4, 1e-15);
    EXPECT_EQ(r.bounds.hi.z, 0.3);
    expect_box_and_growth_hold(r, "finite repeat");
    expect_box_and_growth_hold(offset_shape(r, 0.2), "offset of a finite repeat");
}

TEST_F(Repeats, TheFieldHoldsOneCopyHoweverManyThereAre) {
    const Shape s = make_sphere(g, 0.3);
    const std::size_t one = g->count_reachable(repeat_shape(s, {1, 0, 0}, {3, 1, 1}).node);
    EXPECT_EQ(g->count_reachable(repeat_shape(s, {1, 0, 0}, {1000, 1, 1}).node), one);
    // Small enough to fit in a thousandth of a turn.
    const Shape away = make_sphere(g, 0.001, {3, 0, 0});
    EXPECT_EQ(g->count_reachable(polar_array_shape(away, 1000).node),
              g->count_reachable(polar_array_shape(away, 10).node));
}

TEST_F(Repeats, PolarArrayIsTheUnionOfTurnedCopies) {
    for (int n : {2, 3, 7, 8, 64}) {
        SCOPED_TRACE(n);
        // Off the x axis, so that the sectors must follow the shape.
        const Shape s = make_sphere(g, 0.15, {2.0, 0.5, 0.2});
        const Shape a = polar_array_shape(s, n);
        for (glm::dvec3 p : sample_points(300, 3.0)) {
            double best = INFINITY;
            for (int k = 0; k < n; ++k) best = std::min(best, field_at(rotate_shape(s, {0, 0, 1}, 360.0 * k / n), p));
            ASSERT_NEAR(field_at(a, p), best, 1e-12) << p.x << " " << p.y << " " << p.z;
        }
        expect_box_and_growth_hold(a, "polar array");
    }
}

TEST_F(Repeats, PolarCopiesThatOverlapTheirSectorUnite) {
    // A ring of 12 spheres of radius 0.9 at radius 2: neighbours overlap.
    const Shape s = make_sphere(g, 0.9, {2.0, 0.0, 0.0});
    const Shape a = polar_array_shape(s, 12);
    for (glm::dvec3 p : sample_points(300, 3.0)) {
        double best = INFINITY;
        for (int k = 0; k < 12; ++k) best = std::min(best, field_at(rotate_shape(s, {0, 0, 1}, 30.0 * k), p));
        ASSERT_NEAR(field_at(a, p), best, 1e-12);
    }
    // A shape around the axis: every copy is in every sector, so the copies are unioned.
    const Shape bar = make_box(g, {3, 0.4, 0.4});
    const Shape star = polar_array_shape(bar, 3);
    EXPECT_EQ(star.kind, "polar_array");
    for (glm::dvec3 p : sample_points(100, 2.0)) {
        double best = INFINITY;
        for (int k = 0; k < 3; ++k) best = std::min(best, field_at(rotate_shape(bar, {0, 0, 1}, 120.0 * k), p));
        ASSERT_NEAR(field_at(star, p), best, 1e-12);
    }
    EXPECT_THROW(polar_array_shape(bar, 100), ShapeError);
}

TEST_F(Repeats, PolarArrayAboutOtherAxes) {
    const Shape s = make_sphere(g, 0.2, {0.0, 1.5, 0.3});
    const Shape a = polar_array_shape(s, 5, {1, 0, 0});
    for (glm::dvec3 p : sample_points(200, 2.0)) {
        double best = INFINITY;
        for (int k = 0; k < 5; ++k) best = std::min(best, field_at(rotate_shape(s, {1, 0, 0}, 72.0 * k), p));
        ASSERT_NEAR(field_at(a, p), best, 1e-12);
    }
    expect_box_and_growth_hold(a, "polar array about x");
}

TEST_F(Repeats, BadArgumentsAreShapeErrors) {
    const Shape s = make_sphere(g, 1.0);
    EXPECT_THROW(repeat_shape(s, {0, 0, 0}), ShapeError);
    EXPECT_THROW(repeat_shape(s, {1, 0, 0}, {0, 1, 1}), ShapeError);
    EXPECT_THROW(repeat_shape(make_plane(g, {0, 0, 1}, 0), {1, 0, 0}), ShapeError);   // unbounded along x
    EXPECT_THROW(repeat_shape(s, {0.01, 0, 0}), ShapeError);   // hundreds of copies per cell
    EXPECT_THROW(polar_array_shape(s, 0), ShapeError);
}

}  // namespace
}  // namespace imp
