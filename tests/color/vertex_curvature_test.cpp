#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "mesh/mesher.hpp"
#include "color/vertex_curvature.hpp"
#include "query/curvature.hpp"
#include "tape/evaluators.hpp"
#include "../mesh/test_shapes.hpp"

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

// The mesher's runs of vertices with the tapes it simplified for them: on a cloud of 60
// spheres most runs take a tape of one or two spheres, and every vertex's curvature is
// the whole tape's, to the bit.
TEST(VertexCurvature, RunsOfSimplifiedTapesGiveTheWholeTapesCurvature) {
    const test::Field f = test::sphere_cloud(60, 7);
    const MeshResult r = mesh_of(f, 1.1, 192);
    const std::vector<VertexTapeRun>& runs = r.vertex_tapes;
    ASSERT_FALSE(runs.empty());
    EXPECT_EQ(runs.front().first, 0u);
    double instructions = 0.0;   // over the vertices, of their runs' tapes
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const std::size_t end = i + 1 < runs.size() ? runs[i + 1].first : r.mesh.positions.size();
        EXPECT_LT(runs[i].first, end);
        ASSERT_TRUE(runs[i].tape);
        instructions += double(end - runs[i].first) * double(runs[i].tape->size());
    }
    // The point: a vertex's tape is a fraction of the whole (899 instructions).
    EXPECT_LT(instructions / double(r.mesh.positions.size()), 0.15 * double(f.tape.size()));
    for (CurvatureKind kind : {CurvatureKind::mean, CurvatureKind::gauss}) {
        const auto whole = vertex_curvatures(f.tape, r.mesh.positions, kind);
        const auto by_runs = vertex_curvatures(f.tape, r.mesh.positions, runs, kind);
        ASSERT_EQ(by_runs.size(), whole.size());
        for (std::size_t v = 0; v < whole.size(); ++v) {
            if (std::isnan(whole[v])) {
                EXPECT_TRUE(std::isnan(by_runs[v])) << v;
            } else {
                ASSERT_EQ(by_runs[v], whole[v]) << v;
            }
        }
    }
}

// A point outside its run's box takes the whole tape: here the runs' tape is another
// shape altogether, so any point evaluated on it would show.
TEST(VertexCurvature, PointsOutsideTheirRunsBoxTakeTheWholeTape) {
    const test::Field f = test::sphere(1.0);
    const glm::dvec3 elsewhere(2.0, 0.0, 0.0);
    const test::Field other = test::sphere(0.25, elsewhere);
    std::vector<glm::vec3> points;
    for (int i = 0; i < 700; ++i) points.emplace_back(0.3f + 0.001f * float(i), 0.4f, 0.5f);
    const std::shared_ptr<const Tape> wrong(std::shared_ptr<const Tape>(), &other.tape);
    // The first run's box holds points 0..99 only; the second run's box holds none.
    const std::vector<VertexTapeRun> runs = {{0, wrong, glm::dvec3(0.0), glm::dvec3(0.3995, 1.0, 1.0)},
                                             {300, wrong, glm::dvec3(5.0), glm::dvec3(6.0)}};
    const auto whole = vertex_curvatures(f.tape, points, CurvatureKind::mean);
    const auto mixed = vertex_curvatures(f.tape, points, runs, CurvatureKind::mean, 2);
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (i < 100) {
            // The other sphere's: its level set through the point has radius |p - centre|.
            EXPECT_NEAR(mixed[i], 1.0 / glm::length(glm::dvec3(points[i]) - elsewhere), 1e-5) << i;
            EXPECT_GT(std::abs(mixed[i] - whole[i]), 0.5) << i;
        } else {
            EXPECT_EQ(mixed[i], whole[i]) << i;
        }
    }
    EXPECT_THROW(vertex_curvatures(f.tape, points, std::span<const VertexTapeRun>(runs).subspan(1),
                                   CurvatureKind::mean),
                 std::invalid_argument);
    const std::vector<VertexTapeRun> backwards = {runs[0], runs[1], {200, wrong, glm::dvec3(0.0), glm::dvec3(1.0)}};
    EXPECT_THROW(vertex_curvatures(f.tape, points, backwards, CurvatureKind::mean), std::invalid_argument);
}

}  // namespace
}  // namespace imp
