// Domain operations and profiles through the query API (the tape's jets): values and
// exact gradients against closed forms worked out by hand, to 1e-9, and curvatures
// of revolved and extruded circles against the torus and the cylinder they make.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "field/shapes.hpp"
#include "query/curvature.hpp"
#include "query/point_queries.hpp"
#include "query/tape_memo.hpp"
#include "query_test_util.hpp"

namespace imp {
namespace {

constexpr double kTol = 1e-9;
constexpr double kPi = std::numbers::pi;

std::vector<glm::dvec3> points(int n, glm::dvec3 lo, glm::dvec3 hi, unsigned seed = 3) {
    std::mt19937 rng(seed);
    std::vector<glm::dvec3> out;
    for (int i = 0; i < n; ++i) {
        glm::dvec3 p;
        for (int k = 0; k < 3; ++k) p[k] = std::uniform_real_distribution<double>(lo[k], hi[k])(rng);
        out.push_back(p);
    }
    return out;
}

void expect_value_and_gradient(const Shape& s, glm::dvec3 p, double f, glm::dvec3 grad) {
    EXPECT_NEAR(value(compile_tape(s), p), f, kTol) << describe_point(p);
    const auto g = gradient(compile_tape(s), p);
    ASSERT_TRUE(g) << g.why();
    EXPECT_VEC_NEAR(*g, grad, kTol);
}

class WarpQueries : public ::testing::Test {
protected:
    std::shared_ptr<Graph> g = std::make_shared<Graph>();
};

TEST_F(WarpQueries, TwistedSphereIsAHelixOfSpheres) {
    // sphere(r) at (a, 0, 0) twisted by k radians per unit: the sphere at height z is
    // centred at (a cos kz, a sin kz, 0), so f = |p - (a cos kz, a sin kz, 0)| - r.
    const double a = 1.2, r = 0.4, degrees = 35.0, k = degrees * kPi / 180.0;
    const Shape s = twist_shape(make_sphere(g, r, {a, 0, 0}), degrees);
    for (glm::dvec3 p : points(50, {-2, -2, -1}, {2, 2, 1})) {
        const double t = k * p.z;
        const glm::dvec3 d(p.x - a * std::cos(t), p.y - a * std::sin(t), p.z);
        const double len = glm::length(d);
        const glm::dvec3 grad(d.x / len, d.y / len, (d.x * a * k * std::sin(t) - d.y * a * k * std::cos(t) + d.z) / len);
        expect_value_and_gradient(s, p, len - r, grad);
    }
}

TEST_F(WarpQueries, BentSphereThroughTheBendsCoordinates) {
    // q = (R theta, y, R - rho) with theta = atan2(x, R - z), rho = |(x, R - z)|; f =
    // |q - c| - r, and grad f = J^T e with e = (q - c) / |q - c|.
    const double degrees = 25.0, R = 180.0 / (kPi * degrees), r = 0.5;
    const glm::dvec3 c(0.7, 0.2, 0.3);
    const Shape s = bend_shape(make_sphere(g, r, c), degrees);
    for (glm::dvec3 p : points(50, {-2, -1, -1}, {2, 1, 1})) {
        const double h = R - p.z, rho = std::hypot(p.x, h), theta = std::atan2(p.x, h);
        const glm::dvec3 q(R * theta, p.y, R - rho);
        const double len = glm::length(q - c);
        const glm::dvec3 e = (q - c) / len;
        const glm::dvec3 grad(e.x * R * h / (rho * rho) - e.z * p.x / rho, e.y,
                              e.x * R * p.x / (rho * rho) + e.z * h / rho);
        expect_value_and_gradient(s, p, len - r, grad);
    }
}

TEST_F(WarpQueries, TaperedSphereScalesItsSections) {
    // f = |(x / k, y / k, z)| - r with k = 1 + a z (z within the sphere's range).
    const double a = -0.4, r = 1.0;
    const Shape s = taper_shape(make_sphere(g, r), a);
    for (glm::dvec3 p : points(50, {-1.5, -1.5, -0.99}, {1.5, 1.5, 0.99})) {
        const double k = 1 + a * p.z;
        const glm::dvec3 q(p.x / k, p.y / k, p.z);
        const double len = glm::length(q);
        const glm::dvec3 e = q / len;
        const glm::dvec3 grad(e.x / k, e.y / k, -e.x * p.x * a / (k * k) - e.y * p.y * a / (k * k) + e.z);
        expect_value_and_gradient(s, p, len - r, grad);
    }
}

TEST_F(WarpQueries, RepeatedSphereIsTheNearestCopy) {
    // Spheres every (1.5, 2, 0): f = |p - c| - r with c the nearest centre; for the
    // finite row of 4 along x the nearest of the four.
    const double r = 0.3;
    const Shape ball = make_sphere(g, r);
    const Shape endless = repeat_shape(ball, {1.5, 2.0, 0.0});
    const Shape row = repeat_shape(ball, {1.5, 0.0, 0.0}, {4, 1, 1});
    for (glm::dvec3 p : points(100, {-5, -5, -1}, {8, 5, 1})) {
        const glm::dvec3 c(1.5 * std::round(p.x / 1.5), 2.0 * std::round(p.y / 2.0), 0.0);
        expect_value_and_gradient(endless, p, glm::length(p - c) - r, glm::normalize(p - c));
        const glm::dvec3 nearest(1.5 * std::clamp(std::round(p.x / 1.5), 0.0, 3.0), 0.0, 0.0);
        expect_value_and_gradient(row, p, glm::length(p - nearest) - r, glm::normalize(p - nearest));
    }
}

TEST_F(WarpQueries, PolarArrayGradientIsTheTurnedCopys) {
    const double R = 2.0, r = 0.2;
    const int n = 64;
    const Shape s = polar_array_shape(make_sphere(g, r, {R, 0, 0}), n);
    for (glm::dvec3 p : points(100, {-3, -3, -1}, {3, 3, 1})) {
        const double k = std::round(std::atan2(p.y, p.x) / (2 * kPi / n));
        const glm::dvec3 c(R * std::cos(2 * kPi * k / n), R * std::sin(2 * kPi * k / n), 0.0);
        expect_value_and_gradient(s, p, glm::length(p - c) - r, glm::normalize(p - c));
    }
}

struct Expected {
    double mean, gauss;
};

void expect_curvature(const Shape& s, glm::dvec3 p, Expected e) {
    const auto c = curvatures(compile_tape(s), p);
    ASSERT_TRUE(c) << c.why();
    EXPECT_NEAR(c->mean, e.mean, kTol) << describe_point(p);
    EXPECT_NEAR(c->gauss, e.gauss, kTol) << describe_point(p);
}

TEST_F(WarpQueries, RevolvedCircleCurvesLikeItsTorus) {
    const double R = 2.0, r = 0.5;
    const Shape s = revolve_profile(make_circle(g, r, {R, 0}));
    for (double t : {0.0, 0.7, kPi / 2, 2.3, kPi, 4.0}) {
        for (double phi : {0.0, 0.4, 2.5}) {
            const double c = std::cos(t), rho = R + r * c;
            const glm::dvec3 p(rho * std::cos(phi), rho * std::sin(phi), r * std::sin(t));
            expect_curvature(s, p, {(1 / r + c / rho) / 2, c / (r * rho)});
        }
    }
}

TEST_F(WarpQueries, RevolvedDiscIsASphereAlsoOnTheAxis) {
    // The poles lie on the axis, where the distance from it is kept off 0 by a hair.
    const Shape s = revolve_profile(make_circle(g, 1.5));
    expect_curvature(s, {0, 0, 1.5}, {1 / 1.5, 1 / 2.25});
    expect_curvature(s, {0, 0, -1.5}, {1 / 1.5, 1 / 2.25});
    expect_curvature(s, {0.9, 0.0, 1.2}, {1 / 1.5, 1 / 2.25});
    const auto n = normal(compile_tape(s), {0, 0, 1.5});
    ASSERT_TRUE(n) << n.why();
    EXPECT_VEC_NEAR(*n, glm::dvec3(0, 0, 1), kTol);
}

TEST_F(WarpQueries, ExtrudedCircleCurvesLikeTheCylinder) {
    const double r = 0.75;
    const Shape s = extrude_profile(make_circle(g, r), 3.0);
    for (double phi : {0.0, 1.0, 2.0, 4.0}) {
        const glm::dvec3 p(r * std::cos(phi), r * std::sin(phi), 1.2);
        expect_curvature(s, p, {1 / (2 * r), 0.0});
        EXPECT_VEC_NEAR(*gradient(compile_tape(s), p), glm::dvec3(std::cos(phi), std::sin(phi), 0), kTol);
    }
    expect_curvature(s, {0.2, 0.1, 3.0}, {0.0, 0.0});   // the flat top
}

TEST_F(WarpQueries, PolygonGradientPointsAwayFromTheNearestEdge) {
    // A concave polygon: the gradient is the unit vector from the nearest boundary
    // point (outwards), as a brute force over the edges finds it.
    const std::vector<glm::dvec2> v = {{0, 0}, {3, 0}, {3, 2}, {2, 2}, {1.5, 0.8}, {1, 2}, {0, 2}};
    const Shape s = make_polygon(g, v).region;
    for (glm::dvec3 p : points(200, {-1, -1, 0}, {4, 3, 0})) {
        const glm::dvec2 q(p);
        double best = INFINITY;
        glm::dvec2 nearest(0.0);
        for (std::size_t i = 0; i < v.size(); ++i) {
            const glm::dvec2 a = v[i], e = v[(i + 1) % v.size()] - a;
            const glm::dvec2 c = a + std::clamp(glm::dot(q - a, e) / glm::dot(e, e), 0.0, 1.0) * e;
            if (glm::length(q - c) < best) best = glm::length(q - c), nearest = c;
        }
        const double f = value(compile_tape(s), p);
        EXPECT_NEAR(std::fabs(f), best, kTol);
        const glm::dvec2 outward = (q - nearest) / best * (f < 0 ? -1.0 : 1.0);
        EXPECT_VEC_NEAR(*gradient(compile_tape(s), p), glm::dvec3(outward, 0.0), kTol);
    }
}

}  // namespace
}  // namespace imp
