// 2D profiles: their exact distances (the polygon against brute force over its
// edges), extrude and revolve against the primitives they make, and the rule that a
// profile stays in its plane.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "box_checks.hpp"
#include "field/shapes.hpp"
#include "field_eval.hpp"

namespace imp {
namespace {

using test::expect_box_and_growth_hold;
using test::field_at;

constexpr double kPi = std::numbers::pi;

double segment_distance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 e = b - a;
    const double t = std::clamp(glm::dot(p - a, e) / glm::dot(e, e), 0.0, 1.0);
    return glm::length(p - a - t * e);
}

// Brute force: the distance to the nearest edge, negative inside by the even-odd rule.
double brute_polygon(const std::vector<glm::dvec2>& v, glm::dvec2 p) {
    double d = INFINITY;
    bool inside = false;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
        d = std::min(d, segment_distance(p, v[j], v[i]));
        if ((v[i].y > p.y) != (v[j].y > p.y) &&
            p.x < (v[j].x - v[i].x) * (p.y - v[i].y) / (v[j].y - v[i].y) + v[i].x)
            inside = !inside;
    }
    return inside ? -d : d;
}

// A random star-shaped polygon: simple by construction.
std::vector<glm::dvec2> star(int n, unsigned seed, bool clockwise) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> radius(0.4, 1.5), jitter(0.0, 0.9);
    std::vector<glm::dvec2> v;
    for (int i = 0; i < n; ++i) {
        const double angle = 2 * kPi * (i + jitter(rng)) / n * (clockwise ? -1 : 1);
        const double r = radius(rng);
        v.push_back({0.3 + r * std::cos(angle), -0.2 + r * std::sin(angle)});
    }
    return v;
}

void expect_polygon_matches_brute_force(const Shape& s, const std::vector<glm::dvec2>& v) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-2.5, 2.5);
    for (int k = 0; k < 2000; ++k) {
        const glm::dvec2 p(u(rng), u(rng));
        const double expected = brute_polygon(v, p);
        ASSERT_NEAR(field_at(s, {p, 7.0}), expected, 1e-12) << p.x << ", " << p.y;
    }
    // On vertices and edge midpoints: 0.
    for (std::size_t i = 0; i < v.size(); ++i) {
        EXPECT_NEAR(field_at(s, {v[i], 0.0}), 0.0, 1e-12);
        EXPECT_NEAR(field_at(s, {(v[i] + v[(i + 1) % v.size()]) / 2.0, 0.0}), 0.0, 1e-12);
    }
}

class Profiles : public ::testing::Test {
protected:
    std::shared_ptr<Graph> g = std::make_shared<Graph>();
};

TEST_F(Profiles, PrimitivesAreExactDistances) {
    const Shape c = make_circle(g, 0.5, {1, 0}).region;
    EXPECT_NEAR(field_at(c, {4, 4, -3}), 4.5, 1e-15);
    const Shape r = make_rect(g, {2, 1}).region;
    EXPECT_NEAR(field_at(r, {2, 1.5, 9}), std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(field_at(r, {0.2, 0, 0}), -0.5, 1e-15);
    const Shape rr = make_rounded_rect(g, {2, 1}, 0.25, {0, 1}).region;
    EXPECT_NEAR(field_at(rr, {1, 1.5, 0}), std::sqrt(2.0) * 0.25 - 0.25, 1e-15);
    EXPECT_NEAR(field_at(rr, {0, 1, 0}), -0.5, 1e-15);
    EXPECT_FALSE(std::isfinite(r.bounds.lo.z));
    EXPECT_EQ(r.bounds.hi.x, 1.0);
    EXPECT_THROW(make_rounded_rect(g, {2, 1}, 0.6), ShapeError);
    EXPECT_THROW(make_rect(g, {2, 0}), ShapeError);
}

TEST_F(Profiles, PolygonIsTheExactSignedDistance) {
    for (int n : {3, 5, 12, 40}) {
        for (bool clockwise : {false, true}) {
            SCOPED_TRACE(testing::Message() << n << (clockwise ? " clockwise" : ""));
            const auto v = star(n, 100 + n, clockwise);
            expect_polygon_matches_brute_force(make_polygon(g, v).region, v);
        }
    }
    // Concave: a comb with three teeth, and its box.
    const std::vector<glm::dvec2> comb = {{-1.5, -1}, {1.5, -1}, {1.5, 1}, {1, 1},  {1, -0.5}, {0.25, -0.5},
                                          {0.25, 1},  {-0.25, 1}, {-0.25, -0.5}, {-1, -0.5}, {-1, 1}, {-1.5, 1}};
    const Shape s = make_polygon(g, comb).region;
    expect_polygon_matches_brute_force(s, comb);
    // On the vertical lines through the vertices, where the polygon's inside is cut
    // into pieces: still the signed distance.
    for (glm::dvec2 corner : comb)
        for (double y = -1.25; y <= 1.25; y += 0.125)
            EXPECT_NEAR(field_at(s, {corner.x, y, 0}), brute_polygon(comb, {corner.x, y}), 1e-12) << corner.x << ", " << y;
    EXPECT_NEAR(field_at(s, {0.25, -0.75, 0}), -0.25, 1e-15);
    EXPECT_EQ(s.bounds.lo, glm::dvec3(-1.5, -1, -INFINITY));
    EXPECT_EQ(s.bounds.hi, glm::dvec3(1.5, 1, INFINITY));
    expect_box_and_growth_hold(s, "polygon");
}

TEST_F(Profiles, BadPolygonsAreShapeErrors) {
    const std::vector<glm::dvec2> bowtie = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
    try {
        make_polygon(g, bowtie);
        FAIL() << "a crossing polygon was accepted";
    } catch (const ShapeError& e) {
        EXPECT_STREQ(e.what(), "the polygon crosses itself: the edge from point 1 meets the edge from point 3; "
                               "points must go round the outline once");
    }
    EXPECT_THROW(make_polygon(g, std::vector<glm::dvec2>{{0, 0}, {1, 0}}), ShapeError);
    EXPECT_THROW(make_polygon(g, std::vector<glm::dvec2>{{0, 0}, {1, 0}, {1, 0}, {0, 1}}), ShapeError);
    EXPECT_THROW(make_polygon(g, std::vector<glm::dvec2>{{0, 0}, {2, 0}, {1, 0}, {0, 1}}), ShapeError);
    EXPECT_THROW(make_polygon(g, std::vector<glm::dvec2>{{0, 0}, {1, 0}, {NAN, 1}}), ShapeError);
    // A closing point equal to the first is dropped.
    EXPECT_NO_THROW(make_polygon(g, std::vector<glm::dvec2>{{0, 0}, {1, 0}, {0, 1}, {0, 0}}));
}

TEST_F(Profiles, ExtrudedCircleIsTheCappedCylinder) {
    const Shape e = extrude_profile(make_circle(g, 0.5), 2.0);
    const Shape c = move_shape(make_capped_cylinder(g, 0.5, 2.0), {0, 0, 1});
    for (glm::dvec3 p : test::sample_points(300, 2.0)) EXPECT_NEAR(field_at(e, p), field_at(c, p), 1e-15);
    EXPECT_EQ(e.bounds.lo, glm::dvec3(-0.5, -0.5, 0.0));
    EXPECT_EQ(e.bounds.hi, glm::dvec3(0.5, 0.5, 2.0));
    EXPECT_EQ(e.growth, 1.0);
}

TEST_F(Profiles, TwistedAndScaledExtrusionsTurnAndScaleTheTop) {
    const Profile p = make_rect(g, {1.0, 0.4}, {0.2, 0.1});
    const Shape e = extrude_profile(p, 2.0, 90.0, 0.5);
    for (glm::dvec3 q : test::sample_points(200, 1.0)) {
        // The section at height z: the profile scaled by 1 - z/4 and turned by 45 z degrees.
        const double z = 1.0 + q.z, k = 1.0 - 0.25 * z;
        const Shape section = rotate_shape(scale_shape(p.region, {k, k, 1}), {0, 0, 1}, 45.0 * z);
        const double across = field_at(section, {q.x, q.y, z}), along = std::fabs(z - 1) - 1;
        const double slab = across <= 0 && along <= 0 ? std::max(across, along)
                                                      : std::hypot(std::max(across, 0.0), std::max(along, 0.0));
        EXPECT_NEAR(field_at(e, {q.x, q.y, z}), slab, 1e-12);
    }
    expect_box_and_growth_hold(e, "twisted extrusion");
    expect_box_and_growth_hold(extrude_profile(make_circle(g, 1.0), 1.0, 0.0, 0.0), "extrusion to a point");
    EXPECT_THROW(extrude_profile(p, 0.0), ShapeError);
    EXPECT_THROW(extrude_profile(p, 1.0, 0.0, -1.0), ShapeError);
}

TEST_F(Profiles, RevolvedCircleIsTheTorus) {
    const Shape r = revolve_profile(make_circle(g, 0.25, {1, 0}));
    const Shape t = make_torus(g, 1.0, 0.25);
    for (glm::dvec3 p : test::sample_points(300, 1.5)) EXPECT_NEAR(field_at(r, p), field_at(t, p), 1e-12);
    EXPECT_EQ(r.bounds.lo, t.bounds.lo);
    EXPECT_EQ(r.bounds.hi, t.bounds.hi);
    // A profile across the axis: only its part at x >= 0 turns.
    const Shape ball = revolve_profile(make_circle(g, 1.0));
    EXPECT_NEAR(field_at(ball, {0, 0, 1}), 0.0, 1e-15);
    EXPECT_NEAR(field_at(ball, {0.6, 0, 0.8}), 0.0, 1e-15);
    expect_box_and_growth_hold(revolve_profile(make_rect(g, {0.5, 2}, {1, 0.5})), "revolved rectangle");
    EXPECT_THROW(revolve_profile(make_circle(g, 0.5, {-1, 0})), ShapeError);
}

TEST_F(Profiles, ProfilesStayInTheirPlane) {
    const Profile c = make_circle(g, 0.5, {1, 0});
    EXPECT_NO_THROW(profile_from_shape(rotate_shape(c.region, {0, 0, 1}, 30)));
    EXPECT_NO_THROW(profile_from_shape(shape_round_union(c.region, make_rect(g, {1, 1}).region, 0.1)));
    EXPECT_THROW(profile_from_shape(rotate_shape(c.region, {1, 0, 0}, 30)), ShapeError);
    EXPECT_THROW(profile_from_shape(make_sphere(g, 1.0)), ShapeError);
    EXPECT_TRUE(depends_on_z(*g, extrude_profile(c, 1.0).node));
    EXPECT_FALSE(depends_on_z(*g, polar_array_shape(c.region, 6).node));
}

}  // namespace
}  // namespace imp
