#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "field/blends.hpp"
#include "field/custom.hpp"
#include "field/primitives.hpp"
#include "field/transforms.hpp"
#include "field_eval.hpp"

namespace imp {
namespace {

using test::field_at;

// Two fields with values we choose: a = x, b = y, so that at (a, b, 0) the blend
// sees exactly those operands.
struct Operands {
    std::shared_ptr<Graph> g = std::make_shared<Graph>();
    Shape a = make_field_shape(g, g->x());
    Shape b = make_field_shape(g, g->y());
};

double textbook_smooth_min(double a, double b, double k) {
    const double h = std::max(k - std::fabs(a - b), 0.0) / k;
    return std::min(a, b) - h * h * k / 4.0;
}

TEST(SmoothUnion, IsMinMinusAQuarterOfKWhereEqual) {
    Operands o;
    const Shape s = shape_smooth_union(o.a, o.b, 0.4);
    EXPECT_NEAR(field_at(s, {0.3, 0.3, 0}), 0.3 - 0.1, 1e-15);
    EXPECT_NEAR(field_at(s, {-2, -2, 0}), -2.1, 1e-15);
}

TEST(SmoothUnion, MatchesTheTextbookFormEverywhere) {
    Operands o;
    const double k = 0.5;
    const Shape u = shape_smooth_union(o.a, o.b, k);
    const Shape i = shape_smooth_intersection(o.a, o.b, k);
    const Shape d = shape_smooth_difference(o.a, o.b, k);
    for (glm::dvec3 p : test::sample_points(200, 1.0)) {
        EXPECT_NEAR(field_at(u, p), textbook_smooth_min(p.x, p.y, k), 1e-14);
        EXPECT_NEAR(field_at(i, p), -textbook_smooth_min(-p.x, -p.y, k), 1e-14);
        EXPECT_NEAR(field_at(d, p), -textbook_smooth_min(-p.x, p.y, k), 1e-14);
    }
}

TEST(SmoothUnion, IsExactlyMinBeyondTheBlendRadius) {
    Operands o;
    const Shape u = shape_smooth_union(o.a, o.b, 0.1);
    EXPECT_EQ(field_at(u, {0.25, 1.0, 0}), 0.25);
    EXPECT_EQ(field_at(u, {1e6, -3.0, 0}), -3.0);
    EXPECT_EQ(field_at(u, {1e300, -1e300, 0}), -1e300);
}

TEST(SmoothUnion, ZeroRadiusIsSharpAndNegativeIsRejected) {
    Operands o;
    EXPECT_EQ(field_at(shape_smooth_union(o.a, o.b, 0.0), {0.2, 0.5, 0}), 0.2);
    EXPECT_THROW(shape_smooth_union(o.a, o.b, -0.1), ShapeError);
}

double log_sum_exp_union(double a, double b, double p) {
    // -(1/p) ln(e^(-pa) + e^(-pb)), with the larger exponent taken out.
    const double m = std::max(-p * a, -p * b);
    return -(m + std::log(std::exp(-p * a - m) + std::exp(-p * b - m))) / p;
}

TEST(BlendUnion, IsMinusLn2OverPAtTheOrigin) {
    Operands o;
    const Shape u = shape_blend_union(o.a, o.b, 10);
    EXPECT_NEAR(field_at(u, {0, 0, 0}), -0.0693147180559945, 1e-15);
}

TEST(BlendUnion, MatchesTheLabFormulas) {
    Operands o;
    for (double p : {0.5, 3.0, 20.0}) {
        const Shape u = shape_blend_union(o.a, o.b, p);
        const Shape i = shape_blend_intersection(o.a, o.b, p);
        const Shape d = shape_blend_difference(o.a, o.b, p);
        for (glm::dvec3 q : test::sample_points(100, 2.0)) {
            const double a = q.x, b = q.y;
            EXPECT_NEAR(field_at(u, q), -std::log(std::exp(-p * a) + std::exp(-p * b)) / p, 1e-12);
            EXPECT_NEAR(field_at(i, q), std::log(std::exp(p * a) + std::exp(p * b)) / p, 1e-12);
            EXPECT_NEAR(field_at(d, q), std::log(std::exp(p * a) + std::exp(-p * b)) / p, 1e-12);
        }
    }
}

TEST(BlendUnion, NeverOverflowsForFiniteInputs) {
    Operands o;
    const double p = 100;
    const Shape u = shape_blend_union(o.a, o.b, p);
    const Shape i = shape_blend_intersection(o.a, o.b, p);
    const Shape d = shape_blend_difference(o.a, o.b, p);
    const glm::dvec3 cases[] = {{1000, 1000, 0},  {1000, 1000.01, 0}, {-1000, 1000, 0},
                                {1000, -1000, 0}, {-1000, -1000, 0},  {1e300, -1e300, 0},
                                {1e300, 1e300, 0}};
    for (glm::dvec3 q : cases) {
        const double a = q.x, b = q.y;
        for (const Shape* s : {&u, &i, &d}) EXPECT_TRUE(std::isfinite(field_at(*s, q))) << q.x << " " << q.y;
        if (std::fabs(a) < 1e10) {
            EXPECT_NEAR(field_at(u, q), log_sum_exp_union(a, b, p), 1e-12);
            EXPECT_NEAR(field_at(i, q), -log_sum_exp_union(-a, -b, p), 1e-12);
            EXPECT_NEAR(field_at(d, q), -log_sum_exp_union(-a, b, p), 1e-12);
        }
    }
    EXPECT_NEAR(field_at(u, {1000, 1000, 0}), 1000 - std::numbers::ln2 / p, 1e-12);
    EXPECT_THROW(shape_blend_union(o.a, o.b, 0.0), ShapeError);
}

TEST(Blends, PadBoxesByTheirReach) {
    auto g = std::make_shared<Graph>();
    const Shape a = make_sphere(g, 1.0, {-1, 0, 0});
    const Shape b = make_sphere(g, 1.0, {1, 0, 0});
    const Shape s = shape_smooth_union(a, b, 0.4);
    EXPECT_NEAR(s.bounds.hi.x, 2.1, 1e-12);
    EXPECT_NEAR(s.bounds.hi.y, 1.1, 1e-12);
    const Shape p = shape_blend_union(a, b, 10);
    EXPECT_NEAR(p.bounds.lo.x, -2 - std::numbers::ln2 / 10, 1e-12);
    const Shape d = shape_smooth_difference(a, b, 0.4);
    EXPECT_EQ(d.bounds.hi.x, 0.0);
    // Growth 1/2 (a sphere stretched to twice its length) doubles the padding.
    const Shape stretched = scale_shape(make_sphere(g, 1.0), {2, 1, 1});
    const Shape wide = shape_smooth_union(stretched, make_sphere(g, 1.0), 0.4);
    EXPECT_NEAR(wide.bounds.hi.x, 2.2, 1e-12);
    EXPECT_NEAR(wide.bounds.hi.y, 1.2, 1e-12);
}

}  // namespace
}  // namespace imp
