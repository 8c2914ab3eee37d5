// Curvature on creases (query/creases.hpp): a box's corners and edges, the rim where a
// cylinder is subtracted from a box, a union's seam, against closed forms; points off
// the creases keep the field's own curvature, bit for bit.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "field/shapes.hpp"
#include "query/creases.hpp"
#include "query/curvature.hpp"
#include "query/tape_memo.hpp"
#include "tape/evaluators.hpp"

namespace imp {
namespace {

constexpr double kTol = 1e-9;

struct Expected {
    SurfaceFeature feature;
    double mean, gauss, k1, k2;
};

void expect_crease(const Tape& tape, glm::dvec3 p, const Expected& e) {
    SCOPED_TRACE(testing::Message() << "at (" << p.x << ", " << p.y << ", " << p.z << ")");
    const auto c = curvatures(tape, p);
    ASSERT_TRUE(c) << c.why();
    EXPECT_EQ(feature_name(c->feature), feature_name(e.feature));
    EXPECT_NEAR(c->mean, e.mean, kTol);
    EXPECT_NEAR(c->gauss, e.gauss, kTol);
    EXPECT_NEAR(c->k1, e.k1, kTol);
    EXPECT_NEAR(c->k2, e.k2, kTol);
}

// The field's own curvature at p, as the query gave it before creases had a rule.
void expect_field_curvature(const Tape& tape, glm::dvec3 p) {
    SCOPED_TRACE(testing::Message() << "at (" << p.x << ", " << p.y << ", " << p.z << ")");
    JetEvaluator jets(tape);
    const auto want = curvatures_from_jet(jets.eval(p), p);
    const auto got = curvatures(tape, p);
    ASSERT_EQ(got.has_value(), want.has_value());
    if (!want) return;
    EXPECT_EQ(got->feature, SurfaceFeature::smooth);
    EXPECT_EQ(std::memcmp(&got->mean, &want->mean, sizeof(double)), 0) << got->mean << " " << want->mean;
    EXPECT_EQ(std::memcmp(&got->gauss, &want->gauss, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&got->k1, &want->k1, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&got->k2, &want->k2, sizeof(double)), 0);
}

class Creases : public ::testing::Test {
protected:
    std::shared_ptr<Graph> g = std::make_shared<Graph>();
};

TEST_F(Creases, BoxCornersAndEdgesAreFlatFacesMarked) {
    const Tape box = compile_tape(make_box(g, {2, 2, 2}));
    const Expected corner{SurfaceFeature::corner, 0, 0, 0, 0};
    const Expected edge{SurfaceFeature::edge, 0, 0, 0, 0};
    for (glm::dvec3 p : {glm::dvec3(1, 1, 1), glm::dvec3(-1, 1, -1), glm::dvec3(1, -1, -1)}) expect_crease(box, p, corner);
    for (glm::dvec3 p : {glm::dvec3(1, 1, 0.3), glm::dvec3(-0.7, 1, -1), glm::dvec3(1, -0.25, 1)}) expect_crease(box, p, edge);
    // Stored in float, 1e-8 off the edge, still on it.
    expect_crease(box, glm::dvec3(1, 1 + 1e-8, 0.3), edge);
    expect_crease(box, glm::dvec3(1 - 1e-8, 1 + 1e-8, 1 - 1e-8), corner);
}

TEST_F(Creases, RimOfABoreTakesTheBoresCurvature) {
    // A box with a bore of radius 0.5 along z: on the rim the top face (flat) meets the
    // bore's wall, concave with k = -1/r around it and 0 along it.
    const Tape bored = compile_tape(shape_difference(make_box(g, {2, 2, 2}), make_infinite_cylinder(g, 0.5)));
    const Expected rim{SurfaceFeature::edge, -1.0, 0.0, 0.0, -2.0};
    for (double t : {0.0, 0.4, 2.0, 4.5}) {
        expect_crease(bored, {0.5 * std::cos(t), 0.5 * std::sin(t), 1}, rim);
        expect_crease(bored, {0.5 * std::cos(t), 0.5 * std::sin(t), -1}, rim);
    }
    // A float vertex on the rim: its rounding keeps it within the tolerance.
    const glm::vec3 stored(0.5f * std::cos(0.4f), 0.5f * std::sin(0.4f), 1.0f);
    const auto c = curvatures(bored, glm::dvec3(stored));
    ASSERT_TRUE(c);
    EXPECT_EQ(c->feature, SurfaceFeature::edge);
    EXPECT_NEAR(c->mean, -1.0, 1e-6);
}

TEST_F(Creases, UnionSeamTakesTheSmallerSphere) {
    // Spheres of radius 1 at 0 and 0.5 at (1, 0, 0) meet on the circle x = 0.875.
    const Tape both = compile_tape(shape_union(make_sphere(g, 1.0), make_sphere(g, 0.5, {1, 0, 0})));
    const double rho = std::sqrt(1 - 0.875 * 0.875);
    expect_crease(both, {0.875, rho, 0}, {SurfaceFeature::edge, 2, 4, 2, 2});
    expect_crease(both, {0.875, 0, -rho}, {SurfaceFeature::edge, 2, 4, 2, 2});
}

TEST_F(Creases, OffTheCreasesTheFieldsOwnCurvatureBitForBit) {
    const Tape bored = compile_tape(shape_difference(make_box(g, {2, 2, 2}), make_infinite_cylinder(g, 0.5)));
    for (glm::dvec3 p : {glm::dvec3(0.7, 0.2, 1), glm::dvec3(1, 0.3, -0.2), glm::dvec3(0.5, 0, 0.3),
                         glm::dvec3(1, 1 - 1e-3, 0.3), glm::dvec3(0.5 + 1e-4, 0, 1)})
        expect_field_curvature(bored, p);
    // A capsule's seam, where only the curvature jumps, is no crease.
    const Tape capsule = compile_tape(make_capsule(g, {0, 0, 0}, {2, 0, 0}, 0.5));
    expect_field_curvature(capsule, {0, 0.5, 0});
    expect_field_curvature(capsule, {2, 0, -0.5});
    // The sphere everywhere.
    const Tape sphere = compile_tape(make_sphere(g, 1.3));
    for (double t = 0.0; t < 6.0; t += 0.37)
        expect_field_curvature(sphere, 1.3 * glm::dvec3(std::cos(t) * std::sin(2 * t), std::sin(t) * std::sin(2 * t),
                                                        std::cos(2 * t)));
}

TEST_F(Creases, ConesApexStaysUndefinedForAPointQuery) {
    const auto apex = curvatures(compile_tape(make_cone(g)), {0, 0, 0});
    ASSERT_FALSE(apex);
    EXPECT_EQ(apex.why(), "curvature is undefined at (0, 0, 0): the gradient vanishes there");
}

TEST(CreaseRules, ToleranceSingularAndScaling) {
    EXPECT_DOUBLE_EQ(crease_tolerance({0.5, -3, 2}), 3e-6);
    EXPECT_DOUBLE_EQ(crease_tolerance({0.5, -3, 2}, 0.01), 3e-6);
    EXPECT_DOUBLE_EQ(crease_tolerance({0, 0, 1e-3}, 0.01), 1e-8);
    // A cone's curvature 1e-6 from its apex, on a mesh of cell 0.01: k1 = 1/(sqrt 2 d).
    Curvatures apex{3.5e5, 0.0, 7e5, 0.0};
    EXPECT_TRUE(unresolved(apex, 0.01));
    const Curvatures scaled = resolved(apex, 0.01);
    EXPECT_DOUBLE_EQ(scaled.k1, kResolvedCurvature / 0.01);
    EXPECT_DOUBLE_EQ(scaled.mean, kResolvedCurvature / 0.01 / 2);
    EXPECT_EQ(scaled.k2, 0.0);
    EXPECT_EQ(scaled.gauss, 0.0);
    const Curvatures saddle{0.0, -4e10, 2e5, -2e5};
    const Curvatures s = resolved(saddle, 0.01);
    EXPECT_DOUBLE_EQ(s.k1, 1e4);
    EXPECT_DOUBLE_EQ(s.k2, -1e4);
    EXPECT_DOUBLE_EQ(s.gauss, -1e8);
    // A radius of curvature of a fiftieth of a cell is resolved; a two-hundredth is not.
    EXPECT_FALSE(unresolved({50.0, 0.0, 50.0, 50.0}, 1.0));
    EXPECT_TRUE(unresolved({200.0, 0.0, 200.0, 200.0}, 1.0));
    // A sphere of radius half a cell is resolved.
    const Curvatures small{2.0 / 0.01, 4.0 / 1e-4, 2.0 / 0.01, 2.0 / 0.01};
    EXPECT_FALSE(unresolved(small, 0.01));
    EXPECT_EQ(resolved(small, 0.01).mean, small.mean);
}

TEST(MayLieOnACrease, FacesWhoseGuardsTieAreToldApartFromEdgesByGradients) {
    // A box's face ties in its distance's guards, and every side there has the face's
    // normal: no crease, which the gradients alone tell. On its edge and at its corner
    // they do not, and crease_after finds the crease there.
    auto g = std::make_shared<Graph>();
    const Shape box = make_box(g, {2, 2, 2});
    const Tape tape = compile_tape(box);
    BranchJetEvaluator eval(tape);
    const glm::dvec3 face(1, 0.3, -0.2), edge(1, 1, 0.4), corner(1, 1, 1);
    eval.eval(face, crease_tolerance(face));
    EXPECT_FALSE(eval.ties().empty());
    EXPECT_FALSE(may_lie_on_crease(eval, face));
    for (glm::dvec3 p : {edge, corner}) {
        EXPECT_TRUE(may_lie_on_crease(eval, p));
        eval.eval(p, crease_tolerance(p));
        EXPECT_TRUE(crease_after(eval, p).has_value());
    }
}

}  // namespace
}  // namespace imp
