// Repeats by folding against the unions they stand for: the same values as the union
// of the copies (for spheres, whose nearest copy is the nearest centre), also where
// copies overlap, with a field whose size does not grow with the number of copies.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "box_checks.hpp"
#include "field/copy_pattern.hpp"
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

// Copies apart (copy_pattern.hpp): each placement takes the first copy onto a copy,
// and the first copy's cell holds it and no other copy.
class CopiesApart : public Repeats {
protected:
    // Whether placement k of the pattern takes the first copy's field to copy k's: the
    // whole field at the placed point equals the first copy's at the point.
    static void expect_placements_hold(const Shape& whole) {
        const CopyPattern* pattern = copies_apart(whole);
        ASSERT_NE(pattern, nullptr);
        EXPECT_EQ(pattern->placements.front(), glm::dmat4(1.0));
        const Bounds& b = pattern->first.bounds;
        const glm::dvec3 centre = (b.lo + b.hi) / 2.0;
        for (std::size_t k = 0; k < pattern->placements.size(); ++k) {
            SCOPED_TRACE(k);
            const glm::dmat4& m = pattern->placements[k];
            for (glm::dvec3 offset : {glm::dvec3(0.0), glm::dvec3(0.05, -0.03, 0.02), glm::dvec3(-0.1, 0.02, 0.04)}) {
                const glm::dvec3 p = centre + offset;
                const glm::dvec3 placed(m * glm::dvec4(p, 1.0));
                EXPECT_NEAR(field_at(whole, placed), field_at(pattern->first, p), 1e-12);
                // The first copy's cell holds its own points and no other copy's.
                EXPECT_EQ(pattern->first_cell_holds(placed, 1e-6), k == 0);
            }
        }
    }
};

TEST_F(CopiesApart, PolarArraysAndFiniteRepeatsOfCopiesApartKnowTheirCopies) {
    const Shape bolt = make_capped_cylinder(g, 0.2, 0.8);
    const Shape ring = polar_array_shape(move_shape(bolt, {2.0, 0.5, 0.0}), 8);
    ASSERT_NE(copies_apart(ring), nullptr);
    EXPECT_EQ(copies_apart(ring)->placements.size(), 8u);
    expect_placements_hold(ring);
    expect_placements_hold(polar_array_shape(move_shape(bolt, {0.0, 2.0, 0.3}), 5, {1, 0, 0}));
    const Shape grid = repeat_shape(make_sphere(g, 0.3, {0.1, 0.0, 0.0}), {1.0, -0.8, 0.0}, {3, 2, 4});
    ASSERT_NE(copies_apart(grid), nullptr);
    EXPECT_EQ(copies_apart(grid)->placements.size(), 6u);   // z is not repeated
    expect_placements_hold(grid);
}

TEST_F(CopiesApart, RigidMovesAndUniformScalesKeepThemAndOtherOpsDoNot) {
    const Shape ring = polar_array_shape(make_sphere(g, 0.3, {2.0, 0.0, 0.0}), 6);
    expect_placements_hold(rotate_shape(ring, {1, 1, 0}, 30));
    expect_placements_hold(move_shape(rotate_shape(ring, {0, 1, 0}, 90), {1, 2, 3}));
    expect_placements_hold(mirror_shape(ring, {1, 0, 0}));
    expect_placements_hold(scale_shape(ring, {2, 2, 2}));
    // A stretch would make the copies differ in shape; CSG makes another field.
    EXPECT_EQ(copies_apart(scale_shape(ring, {2, 1, 1})), nullptr);
    EXPECT_EQ(copies_apart(shape_union(ring, make_sphere(g, 0.5))), nullptr);
    EXPECT_EQ(copies_apart(shape_difference(ring, make_sphere(g, 0.5))), nullptr);
}

TEST_F(CopiesApart, AdoptionIntoAnotherGraphCarriesThem) {
    // A bolt circle from an imported script lives on that script's graph until used.
    const Shape ring = polar_array_shape(make_sphere(g, 0.3, {2.0, 0.0, 0.0}), 6);
    const auto other = std::make_shared<Graph>();
    for (int i = 0; i < 50; ++i) other->constant(i);   // node ids that differ from g's
    const Shape adopted = adopt(ring, other);
    ASSERT_NE(copies_apart(adopted), nullptr);
    EXPECT_EQ(copies_apart(adopted)->first.graph, other);
    expect_placements_hold(adopted);
    // A shape whose pattern names another graph's node speaks for nothing.
    Shape stale = adopted;
    stale.graph = g;
    EXPECT_EQ(copies_apart(stale), nullptr);
}

TEST_F(CopiesApart, CopiesThatReachIntoEachOthersCellsAreNotApart) {
    EXPECT_EQ(copies_apart(polar_array_shape(make_sphere(g, 0.9, {2.0, 0.0, 0.0}), 12)), nullptr);
    EXPECT_EQ(copies_apart(repeat_shape(make_sphere(g, 0.6), {1.0, 0.0, 0.0}, {4, 1, 1})), nullptr);
    EXPECT_EQ(copies_apart(repeat_shape(make_sphere(g, 0.3), {1.0, 0.0, 0.0})), nullptr);   // without end
    EXPECT_EQ(copies_apart(make_sphere(g, 1.0)), nullptr);
}

}  // namespace
}  // namespace imp
