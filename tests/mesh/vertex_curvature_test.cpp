#include <gtest/gtest.h>

#include <cmath>

#include "mesh/mesher.hpp"
#include "mesh/vertex_curvature.hpp"
#include "query/curvature.hpp"
#include "tape/evaluators.hpp"
#include "test_shapes.hpp"

namespace imp {
namespace {

MeshResult mesh_of(const test::Field& f, double h, int resolution) {
    MeshOptions o;
    o.box = Bounds::box(glm::dvec3(-h), glm::dvec3(h));
    o.resolution = resolution;
    return mesh_tape(f.tape, o);
}

TEST(VertexCurvature, SphereHasMeanCurvatureOneOverItsRadius) {
    const test::Field f = test::sphere(0.8, {0.1, -0.05, 0.02});
    const MeshResult r = mesh_of(f, 1.0, 48);
    ASSERT_GT(r.mesh.positions.size(), 1000u);
    const auto mean = vertex_curvatures(f.tape, r.mesh.positions, CurvatureKind::mean);
    const auto gauss = vertex_curvatures(f.tape, r.mesh.positions, CurvatureKind::gauss);
    const auto k1 = vertex_curvatures(f.tape, r.mesh.positions, CurvatureKind::max);
    const auto k2 = vertex_curvatures(f.tape, r.mesh.positions, CurvatureKind::min);
    ASSERT_EQ(mean.size(), r.mesh.positions.size());
    for (std::size_t v = 0; v < mean.size(); ++v) {
        EXPECT_NEAR(mean[v], 1.25, 1e-4);
        EXPECT_NEAR(gauss[v], 1.5625, 1e-3);
        EXPECT_NEAR(k1[v], 1.25, 1e-2);   // equal principal curvatures: their spread is a
        EXPECT_NEAR(k2[v], 1.25, 1e-2);   // square root of rounding
    }
}

TEST(VertexCurvature, TorusAgreesWithTheDoubleQuery) {
    // Mean and Gauss curvature change sign around a torus: inner and outer sides differ.
    const test::Field f = test::torus(0.6, 0.25);
    const MeshResult r = mesh_of(f, 1.0, 40);
    const auto mean = vertex_curvatures(f.tape, r.mesh.positions, CurvatureKind::mean);
    const auto gauss = vertex_curvatures(f.tape, r.mesh.positions, CurvatureKind::gauss);
    JetEvaluator exact(f.tape);
    std::size_t negative_gauss = 0;
    for (std::size_t v = 0; v < mean.size(); ++v) {
        const glm::dvec3 p(r.mesh.positions[v]);
        const auto want = curvatures_from_jet(exact.eval(p), p);
        ASSERT_TRUE(want.has_value());
        EXPECT_NEAR(mean[v], want->mean, 1e-4 * std::fmax(1.0, std::fabs(want->mean)));
        EXPECT_NEAR(gauss[v], want->gauss, 1e-4 * std::fmax(1.0, std::fabs(want->gauss)));
        negative_gauss += gauss[v] < 0.0 ? 1 : 0;
    }
    EXPECT_GT(negative_gauss, mean.size() / 5);
}

TEST(VertexCurvature, FlatFacesOfABoxDistanceHaveNoCurvature) {
    // The shape library's box distance, which keeps its terms off their kinks with
    // constants of 1e-100 and 1e-200: min(max q, 1e-100) + sqrt(max(sum max(q, 0)^2,
    // 1e-200)), q = |p| - h per axis. In float those constants must not vanish.
    test::Field f;
    Graph& g = *f.graph;
    const NodeId zero = g.constant(0.0);
    NodeId largest = kNoNode, sum = zero;
    for (NodeId c : {g.x(), g.y(), g.z()}) {
        const NodeId q = g.sub(g.abs(c), g.constant(0.5));
        largest = largest == kNoNode ? q : g.max(largest, q);
        sum = g.add(sum, g.square(g.max(q, zero)));
    }
    f.root = g.add(g.min(largest, g.constant(1e-100)), g.sqrt(g.max(sum, g.constant(1e-200))));
    f.compile();
    const MeshResult r = mesh_of(f, 0.8, 32);
    const auto mean = vertex_curvatures(f.tape, r.mesh.positions, CurvatureKind::mean);
    std::size_t on_faces = 0;
    for (std::size_t v = 0; v < mean.size(); ++v) {
        const glm::vec3 p = glm::abs(r.mesh.positions[v]);
        // Away from the edges, on a face.
        if (std::max({p.x, p.y, p.z}) - std::min({p.x, p.y, p.z}) < 0.1f) continue;
        const float second = p.x + p.y + p.z - std::max({p.x, p.y, p.z}) - std::min({p.x, p.y, p.z});
        if (second > 0.4f) continue;
        ++on_faces;
        EXPECT_EQ(mean[v], 0.0) << "at " << p.x << ", " << p.y << ", " << p.z;
    }
    EXPECT_GT(on_faces, 500u);
    EXPECT_EQ(r.stats.normal_fallbacks, 0u);
}

TEST(VertexCurvature, UndefinedWhereTheGradientVanishesAndTheSameForAnyThreadCount) {
    const test::Field f = test::sphere(1.0);
    // The centre (no gradient direction) among ordinary points.
    std::vector<glm::vec3> points(9000, glm::vec3(0.3f, 0.4f, 0.5f));
    points[4500] = glm::vec3(0.0f);
    const auto one = vertex_curvatures(f.tape, points, CurvatureKind::mean, 1);
    const auto two = vertex_curvatures(f.tape, points, CurvatureKind::mean, 2);
    EXPECT_TRUE(std::isnan(one[4500]));
    EXPECT_NEAR(one[0], 1.0 / std::sqrt(0.5), 1e-5);
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (i == 4500) continue;
        EXPECT_EQ(one[i], two[i]);
    }
    EXPECT_TRUE(vertex_curvatures(f.tape, {}, CurvatureKind::mean).empty());
    EXPECT_THROW(vertex_curvatures(f.tape, points, CurvatureKind::mean, -1), std::invalid_argument);
}

}  // namespace
}  // namespace imp
