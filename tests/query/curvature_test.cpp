// Exact curvature against the reference page's closed forms (to 1e-9), on plain,
// transformed and combined shapes.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "field/shapes.hpp"
#include "query/curvature.hpp"
#include "query/point_queries.hpp"
#include "query/tape_memo.hpp"
#include "query_test_util.hpp"

namespace imp {
namespace {

constexpr double kTol = 1e-9;

struct Expected {
    double mean, gauss;
};

void expect_curvature(const Shape& s, glm::dvec3 p, Expected e) {
    const auto c = curvatures(compile_tape(s), p);
    ASSERT_TRUE(c) << c.why();
    EXPECT_NEAR(c->mean, e.mean, kTol);
    EXPECT_NEAR(c->gauss, e.gauss, kTol);
    // Principal curvatures agree with H and K, largest first.
    EXPECT_GE(c->k1, c->k2);
    EXPECT_NEAR(c->k1 + c->k2, 2 * e.mean, kTol);
    EXPECT_NEAR(c->k1 * c->k2, e.gauss, kTol);
}

class Curvature : public ::testing::Test {
protected:
    std::shared_ptr<Graph> g = std::make_shared<Graph>();
};

TEST_F(Curvature, SphereIsOneOverR) {
    const Shape s = make_sphere(g, 2.0);
    expect_curvature(s, {2, 0, 0}, {0.5, 0.25});
    expect_curvature(s, glm::normalize(glm::dvec3(1, -2, 3)) * 2.0, {0.5, 0.25});
    // Off the surface the level set through p is a sphere of radius |p|.
    expect_curvature(s, {0, 0, 4}, {0.25, 0.0625});
    const auto c = curvatures(compile_tape(s), {0, 2, 0});
    EXPECT_NEAR(c->k1, 0.5, kTol);
    EXPECT_NEAR(c->k2, 0.5, kTol);
}

TEST_F(Curvature, CylinderIsHalfOverR) {
    expect_curvature(make_infinite_cylinder(g, 0.5), {0, 0.5, 7}, {1.0, 0.0});
    // The same cylinder as the lab's quadric x^2 + y^2 - 1.
    const Shape q = make_quadric(g, {1, 0, 0, 0, 1, 0, 0, 0, 0, -1});
    expect_curvature(q, {std::sqrt(0.5), std::sqrt(0.5), -3}, {0.5, 0.0});
    const auto c = curvatures(compile_tape(q), {1, 0, 0});
    EXPECT_NEAR(c->k1, 1.0, kTol);
    EXPECT_NEAR(c->k2, 0.0, kTol);
}

TEST_F(Curvature, TorusAtEquatorsTopAndAGenericPoint) {
    const double R = 2.0, r = 0.5;
    const Shape t = make_torus(g, R, r);
    for (double angle : {0.0, std::numbers::pi, std::numbers::pi / 2, 0.7, 2.3}) {
        const double c = std::cos(angle);
        const glm::dvec3 p(R + r * c, 0, r * std::sin(angle));
        expect_curvature(t, p, {(1 / r + c / (R + r * c)) / 2, c / (r * (R + r * c))});
    }
    // Generic also in azimuth: rotate the tube point about z.
    const double c = std::cos(1.1), phi = 0.4;
    const double rho = R + r * c;
    expect_curvature(t, {rho * std::cos(phi), rho * std::sin(phi), r * std::sin(1.1)},
                     {(1 / r + c / rho) / 2, c / (r * rho)});
}

TEST_F(Curvature, ReferenceQuadrics) {
    expect_curvature(make_cone(g), {1, 0, 1}, {0.353553390593, 0.0});
    expect_curvature(make_paraboloid(g), {1, 0, 1}, {0.536656314600, 0.16});
    expect_curvature(make_hyperboloid(g), {1, 0, 0}, {0.0, -1.0});
    // Two sheets: at the vertex (0, 0, 1) the sheet is locally a unit sphere.
    expect_curvature(make_hyperboloid(g, 2), {0, 0, 1}, {1.0, 1.0});
}

// Mean and Gaussian curvature of x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 at a surface point.
Expected ellipsoid_curvature(double a, double b, double c, glm::dvec3 p) {
    const double h2 = p.x * p.x / std::pow(a, 4) + p.y * p.y / std::pow(b, 4) + p.z * p.z / std::pow(c, 4);
    const double abc2 = a * a * b * b * c * c;
    const double mean = (a * a + b * b + c * c - glm::dot(p, p)) / (2 * abc2 * std::pow(h2, 1.5));
    return {mean, 1 / (abc2 * h2 * h2)};
}

glm::dvec3 on_ellipsoid(double a, double b, double c, double u, double v) {
    return {a * std::cos(u) * std::cos(v), b * std::sin(u) * std::cos(v), c * std::sin(v)};
}

TEST_F(Curvature, Ellipsoid) {
    const Shape e = make_ellipsoid(g, 1, 2, 3);
    expect_curvature(e, {1, 0, 0}, {(1.0 / 4 + 1.0 / 9) / 2, 1.0 / 36});
    const glm::dvec3 p = on_ellipsoid(1, 2, 3, 0.8, -0.3);
    expect_curvature(e, p, ellipsoid_curvature(1, 2, 3, p));
}

TEST_F(Curvature, GeneralQuadricLiteral) {
    // The ellipsoid (1, 2, 3) rotated 30 degrees about z and moved by (1, -1, 2),
    // written out as its ten coefficients: Q' = M^-T Q M^-1 by hand.
    const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
    const double ia = 1.0, ib = 0.25, ic = 1.0 / 9;
    // Rotated quadratic form R diag R^T.
    const double A = ia * c * c + ib * s * s, B = (ia - ib) * c * s, E = ia * s * s + ib * c * c;
    const double H = ic;
    const glm::dvec3 t(1, -1, 2);
    // Linear terms: -(upper block) t; constant: t^T (block) t - 1.
    const double D = -(A * t.x + B * t.y), G = -(B * t.x + E * t.y), I = -H * t.z;
    const double J = A * t.x * t.x + 2 * B * t.x * t.y + E * t.y * t.y + H * t.z * t.z - 1;
    const Shape q = make_quadric(g, {A, B, 0, D, E, 0, G, H, I, J});
    const glm::dvec3 local = on_ellipsoid(1, 2, 3, 0.8, -0.3);
    const glm::dvec3 world = glm::dvec3(c * local.x - s * local.y, s * local.x + c * local.y, local.z) + t;
    expect_curvature(q, world, ellipsoid_curvature(1, 2, 3, local));
    // And it is the same shape as the transformed named ellipsoid.
    const Shape same = move_shape(rotate_shape(make_ellipsoid(g, 1, 2, 3), {0, 0, 1}, 30), t);
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row)
            EXPECT_NEAR((*same.quadric)[col][row], (*q.quadric)[col][row], 1e-12);
}

TEST_F(Curvature, TransformedCopies) {
    const double R = 1.0, r = 0.3;
    const double angle = 0.9, cs = std::cos(angle);
    const glm::dvec3 local(R + r * cs, 0, r * std::sin(angle));
    const Expected torus{(1 / r + cs / (R + r * cs)) / 2, cs / (r * (R + r * cs))};
    // Rigid motions keep curvature.
    const glm::dmat4 m = translation_matrix({3, -1, 2}) * rotation_matrix({1, 2, 2}, 63);
    const Shape moved = transform_shape(make_torus(g, R, r), m);
    expect_curvature(moved, glm::dvec3(m * glm::dvec4(local, 1)), torus);
    // A non-uniformly scaled sphere is an ellipsoid.
    const Shape stretched = scale_shape(make_sphere(g, 1.0), {1, 2, 3});
    const glm::dvec3 p = on_ellipsoid(1, 2, 3, 2.1, 0.6);
    expect_curvature(stretched, p, ellipsoid_curvature(1, 2, 3, p));
    // Uniform scale by k divides curvature by k.
    expect_curvature(scale_shape(make_torus(g, R, r), {2, 2, 2}), 2.0 * local,
                     {torus.mean / 2, torus.gauss / 4});
    // A non-uniformly scaled paraboloid stays a quadric: x^2/4 + y^2 - z/3 (A = 1/4,
    // E = 1, I = -1/6), with the same curvature as that literal everywhere.
    const Shape squashed = scale_shape(make_paraboloid(g), {2, 1, 3});
    const Tape literal = compile_tape(make_quadric(g, {0.25, 0, 0, 0, 1, 0, 0, 0, -1.0 / 6, 0}));
    ASSERT_TRUE(squashed.quadric.has_value());
    for (glm::dvec3 q : {glm::dvec3(1, 0.5, 0.6), glm::dvec3(-2, 1, 2), glm::dvec3(0.3, -0.2, 0.1)}) {
        const auto a = curvatures(compile_tape(squashed), q), b = curvatures(literal, q);
        ASSERT_TRUE(a && b);
        EXPECT_NEAR(a->mean, b->mean, kTol);
        EXPECT_NEAR(a->gauss, b->gauss, kTol);
    }
    // A rotated paraboloid keeps the reference values at the rotated point.
    const Shape turned = rotate_shape(make_paraboloid(g), {1, 0, 0}, 90);
    expect_curvature(turned, {1, -1, 0}, {0.536656314600, 0.16});
}

TEST_F(Curvature, CsgAwayFromCreasesIsTheNearerShapes) {
    const Shape a = make_sphere(g, 1.0, {-0.5, 0, 0});
    const Shape b = make_sphere(g, 2.0, {2.5, 0, 0});
    expect_curvature(shape_union(a, b), {-1.5, 0, 0}, {1.0, 1.0});
    expect_curvature(shape_union(a, b), {4.5, 0, 0}, {0.5, 0.25});
    expect_curvature(shape_difference(b, a), {2.5, 0, 2}, {0.5, 0.25});
    // The difference's cut surface faces inwards: curvature -1 on the bite.
    const Shape bite = shape_difference(make_sphere(g, 2.0), make_sphere(g, 1.0, {2, 0, 0}));
    expect_curvature(bite, {1, 0, 0}, {-1.0, 1.0});
    // Blends beyond their reach are exactly the sharp operation.
    expect_curvature(shape_smooth_union(a, b, 0.2), {-1.5, 0, 0}, {1.0, 1.0});
    expect_curvature(shape_blend_union(a, b, 50), {-1.5, 0, 0}, {1.0, 1.0});
}

// The smooth union of two unit spheres at (+-c, 0, 0) with radius k, on its
// symmetry plane x = 0 where the two fields are equal: there f is
// (a + b)/2 - k/4 - (a - b)^2/(4k), so its gradient and Hessian follow from the
// spheres' own, and the curvature from the reference formula.
Expected smooth_neck(double c, double k, glm::dvec3 p) {
    const glm::dvec3 pa = p - glm::dvec3(-c, 0, 0), pb = p - glm::dvec3(c, 0, 0);
    const double la = glm::length(pa), lb = glm::length(pb);
    const glm::dvec3 na = pa / la, nb = pb / lb;
    auto hess = [](glm::dvec3 n, double l) { return (glm::dmat3(1.0) - glm::outerProduct(n, n)) / l; };
    const glm::dvec3 grad = 0.5 * (na + nb);
    const glm::dvec3 dd = na - nb;   // gradient of a - b (a - b = 0 here)
    const glm::dmat3 h = 0.5 * (hess(na, la) + hess(nb, lb)) - glm::outerProduct(dd, dd) / (2 * k);
    Jet jet;
    jet.grad = grad;
    jet.hess = h;
    const auto cv = curvatures_from_jet(jet, p);
    return {cv->mean, cv->gauss};
}

TEST_F(Curvature, SmoothUnionNeckWhereTheFieldsAreEqual) {
    const double c = 0.9, k = 0.5;
    const Shape u = shape_smooth_union(make_sphere(g, 1.0, {-c, 0, 0}), make_sphere(g, 1.0, {c, 0, 0}), k);
    // On x = 0 both fields are sqrt(c^2 + y^2) - 1; the surface is where that is k/4.
    const double y = std::sqrt(std::pow(1 + k / 4, 2) - c * c);
    const glm::dvec3 p(0, y, 0);
    EXPECT_NEAR(value(compile_tape(u), p), 0.0, 1e-12);
    const Expected e = smooth_neck(c, k, p);
    EXPECT_LT(e.gauss, 0.0);   // a saddle
    expect_curvature(u, p, e);
    // Same answer when the spheres are given the other way round.
    const Shape v = shape_smooth_union(make_sphere(g, 1.0, {c, 0, 0}), make_sphere(g, 1.0, {-c, 0, 0}), k);
    expect_curvature(v, p, e);
}

TEST_F(Curvature, BlendUnionNeckIsFiniteAndMatchesTheDiscreteOperator) {
    const Tape u =
        compile_tape(shape_blend_union(make_sphere(g, 1.0, {-0.9, 0, 0}), make_sphere(g, 1.0, {0.9, 0, 0}), 8));
    // Where the fields are equal the blend is a - ln(2)/p.
    const double y = std::sqrt(std::pow(1 + std::numbers::ln2 / 8, 2) - 0.81);
    const glm::dvec3 p(0, y, 0);
    EXPECT_NEAR(value(u, p), 0.0, 1e-12);
    const auto c = curvatures(u, p);
    ASSERT_TRUE(c) << c.why();
    EXPECT_TRUE(std::isfinite(c->mean) && std::isfinite(c->gauss));
    // The discrete operator's error is c h^2 + O(h^4): extrapolating two steps removes
    // the h^2 term.
    const double h = 1e-3;
    const double coarse = *mean_curvature_discrete(u, p, h), fine = *mean_curvature_discrete(u, p, h / 2);
    EXPECT_NEAR(c->mean, (4 * fine - coarse) / 3, 1e-7);
    EXPECT_LT(c->gauss, 0.0);
}

TEST_F(Curvature, UndefinedWhereTheGradientVanishes) {
    const auto apex = curvatures(compile_tape(make_cone(g)), {0, 0, 0});
    ASSERT_FALSE(apex);
    EXPECT_EQ(apex.why(), "curvature is undefined at (0, 0, 0): the gradient vanishes there");
    EXPECT_THROW(apex.value(), QueryError);
    // The centre of a sphere: |p| is not differentiable at 0.
    const auto centre = curvatures(compile_tape(make_sphere(g, 1.0)), {0, 0, 0});
    ASSERT_FALSE(centre);
    EXPECT_NE(centre.why().find("not differentiable"), std::string::npos);
    // A saddle point of a custom field: x^2 - y^2 at the origin.
    Graph& gr = *g;
    const Tape saddle = compile_tape(make_field_shape(g, gr.sub(gr.square(gr.x()), gr.square(gr.y()))));
    EXPECT_FALSE(curvatures(saddle, {0, 0, 0}));
    EXPECT_FALSE(mean_curvature_discrete(compile_tape(make_cone(g)), {0, 0, 0}, 1e-3));
}

TEST(Adjugate, TimesTheMatrixIsTheDeterminant) {
    const glm::dmat3 a(2, -1, 0.5, 3, 1, -2, 0.25, 4, 1);
    const glm::dmat3 prod = adjugate(a) * a;
    const double det = glm::determinant(a);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(prod[c][r], c == r ? det : 0.0, 1e-12);
    // Defined for singular matrices too: adj(diag(1, 1, 0)) = diag(0, 0, 1).
    const glm::dmat3 adj = adjugate(glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0.0)));
    EXPECT_EQ(adj[2][2], 1.0);
    EXPECT_EQ(adj[0][0], 0.0);
}

}  // namespace
}  // namespace imp

namespace imp {
namespace {

TEST(CurvatureFromJet, EachKindIsTheFullQuerysValueBitForBit) {
    // Jets of a torus at points on and off it, and jets where curvature is undefined.
    auto g = std::make_shared<Graph>();
    const Tape torus = compile_tape(make_torus(g, 1.0, 0.3));
    JetEvaluator eval(torus);
    std::vector<Jet> jets;
    for (int i = 0; i < 200; ++i) {
        const double a = 0.1 * i, b = 0.37 * i;
        jets.push_back(eval.eval({(1.0 + 0.3 * std::cos(b)) * std::cos(a), (1.0 + 0.3 * std::cos(b)) * std::sin(a),
                                  0.3 * std::sin(b) + 0.01 * (i % 7)}));
    }
    jets.push_back(Jet{});                                          // no gradient
    jets.push_back(Jet{0.0, glm::dvec3(NAN, 0.0, 1.0), glm::dmat3(0.0)});
    jets.push_back(Jet{0.0, glm::dvec3(0.0, 0.0, 1.0), glm::dmat3(INFINITY)});
    for (const Jet& jet : jets) {
        const auto all = curvatures_from_jet(jet, glm::dvec3(0.0));
        for (CurvatureKind kind : {CurvatureKind::mean, CurvatureKind::gauss, CurvatureKind::max, CurvatureKind::min}) {
            const auto one = curvature_from_jet(jet, kind);
            ASSERT_EQ(one.has_value(), all.has_value());
            if (!one) continue;
            const double want = kind == CurvatureKind::mean    ? all->mean
                                : kind == CurvatureKind::gauss ? all->gauss
                                : kind == CurvatureKind::max   ? all->k1
                                                               : all->k2;
            EXPECT_EQ(std::bit_cast<std::uint64_t>(*one), std::bit_cast<std::uint64_t>(want));
        }
    }
}

}  // namespace
}  // namespace imp
