// Curvature at vertices on creases and singular points (query/creases.hpp), with
// points placed on the features themselves in float, as a mesher that puts vertices on
// edges and corners stores them: a box's corners and edges, a bored box's rim, a cone's
// apex. Smooth vertices keep their values bit for bit.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "color/vertex_curvature.hpp"
#include "field/shapes.hpp"
#include "mesh/mesher.hpp"
#include "query/creases.hpp"
#include "query/tape_memo.hpp"
#include "tape/evaluators.hpp"

namespace imp {
namespace {

constexpr double kCell = 0.05;

std::vector<VertexTapeRun> whole(const Tape& tape) {
    return {{0, std::shared_ptr<const Tape>(std::shared_ptr<const Tape>(), &tape), glm::dvec3(-INFINITY),
             glm::dvec3(INFINITY)}};
}

VertexCurvatures at(const Tape& tape, const std::vector<glm::vec3>& points, CurvatureKind kind) {
    return vertex_curvatures_and_features(tape, points, whole(tape), kind, kCell);
}

class FeatureVertices : public ::testing::Test {
protected:
    std::shared_ptr<Graph> g = std::make_shared<Graph>();
};

TEST_F(FeatureVertices, BoxCornersAndEdgesAreFlatAndMarked) {
    const Tape box = compile_tape(make_box(g, {2, 2, 2}));
    const std::vector<glm::vec3> points = {{1, 1, 1}, {-1, 1, -1}, {1, 1, 0.3f}, {-0.7f, -1, 1}, {1, 0.2f, 0.4f}};
    for (CurvatureKind kind : {CurvatureKind::mean, CurvatureKind::gauss, CurvatureKind::max, CurvatureKind::min}) {
        const VertexCurvatures v = at(box, points, kind);
        EXPECT_EQ(v.features[0], SurfaceFeature::corner);
        EXPECT_EQ(v.features[1], SurfaceFeature::corner);
        EXPECT_EQ(v.features[2], SurfaceFeature::edge);
        EXPECT_EQ(v.features[3], SurfaceFeature::edge);
        EXPECT_EQ(v.features[4], SurfaceFeature::smooth);
        for (double value : v.values) EXPECT_EQ(value, 0.0);
    }
}

TEST_F(FeatureVertices, VerticesHeldJustOffAConvexEdgeTakeTheEdgesValue) {
    // Outside a box's edge its distance is rounded: a point there lies on a level set
    // curved on its own distance. The dual mesher holds vertices 2e-4 of a cell inside
    // their cells, so where the faces lie on grid planes the vertices on the edges sit
    // that far outside them, and are flat edges all the same.
    const Tape box = compile_tape(make_box(g, {2, 2, 2}));
    const float off = static_cast<float>(2e-4 * kCell);
    const std::vector<glm::vec3> points = {
        {1 + off, 1 + off, 0.3f},          // off an edge
        {1 + off, 1 + off, 1 + off},       // off a corner
        {-0.4f, 1 + off, -1 - off},        // off another edge
        {1 + 0.1f * float(kCell), 1, 0.3f},   // a tenth of a cell off: its own, resolved
        {1 + 2e-3f * float(kCell), 1 + 2e-3f * float(kCell), 0.3f},   // too far off to be held
    };
    for (CurvatureKind kind : {CurvatureKind::mean, CurvatureKind::gauss, CurvatureKind::max, CurvatureKind::min}) {
        const VertexCurvatures v = at(box, points, kind);
        EXPECT_EQ(v.features[0], SurfaceFeature::edge);
        EXPECT_EQ(v.features[1], SurfaceFeature::corner);
        EXPECT_EQ(v.features[2], SurfaceFeature::edge);
        for (int i = 0; i < 3; ++i) EXPECT_EQ(v.values[i], 0.0) << i;
        EXPECT_EQ(v.features[3], SurfaceFeature::smooth);
        EXPECT_EQ(v.features[4], SurfaceFeature::singular);
    }
    // A box whose faces lie on grid planes, meshed: every vertex on an edge or corner
    // stores 0, and none is singular.
    MeshOptions o;
    o.box = Bounds::box(glm::dvec3(-1.25), glm::dvec3(1.25));
    o.resolution = 40;
    const MeshResult r = mesh_tape(box, o);
    const VertexCurvatures v = vertex_curvatures_and_features_for(box, r, ColorBy::mean);
    std::size_t on_features = 0;
    for (std::size_t i = 0; i < v.values.size(); ++i) {
        ASSERT_NE(v.features[i], SurfaceFeature::singular) << "vertex " << i << " at " << r.mesh.positions[i].x << ", "
                                                           << r.mesh.positions[i].y << ", " << r.mesh.positions[i].z;
        EXPECT_EQ(v.values[i], 0.0) << i;
        on_features += v.features[i] != SurfaceFeature::smooth;
    }
    EXPECT_GT(on_features, 12u * 30u);
}

TEST_F(FeatureVertices, RoundingOnFlatFacesIsZero) {
    // A turned box's faces: the rotation leaves the Hessians rounding of 1e-9 to 1e-7,
    // which the automatic range would spread over the whole colormap. Where both
    // principal curvatures are below kFlatCurvature / cell, all four are 0.
    const Tape turned = compile_tape(rotate_shape(make_box(g, {1, 1, 1}), {1, 1, 0}, 30.0));
    MeshOptions o;
    o.box = Bounds::box(glm::dvec3(-1), glm::dvec3(1));
    o.resolution = 48;
    const MeshResult r = mesh_tape(turned, o);
    const HugePageVector<double> plain = vertex_curvatures(turned, r.mesh.positions, r.vertex_tapes, CurvatureKind::mean);
    std::size_t rounding = 0;
    for (double h : plain) rounding += h != 0.0 && std::fabs(h) < 1e-6 ? 1 : 0;
    EXPECT_GT(rounding, 100u) << "the faces hold no rounding to clear";
    for (ColorBy by : {ColorBy::mean, ColorBy::gauss, ColorBy::kmax, ColorBy::kmin}) {
        const VertexCurvatures v = vertex_curvatures_and_features_for(turned, r, by);
        for (std::size_t i = 0; i < v.values.size(); ++i) {
            if (v.features[i] == SurfaceFeature::singular) continue;
            ASSERT_EQ(v.values[i], 0.0) << "vertex " << i << " of kind " << static_cast<int>(by);
        }
    }
    // A sphere of a thousand cells' radius is still curved.
    const Tape large = compile_tape(make_sphere(g, 1000 * kCell));
    const std::vector<glm::vec3> points = {{float(1000 * kCell), 0, 0}, {0, 0, float(-1000 * kCell)}};
    for (double h : at(large, points, CurvatureKind::mean).values) EXPECT_NEAR(h, 1.0 / (1000 * kCell), 1e-9);
}

TEST_F(FeatureVertices, RimOfABoreTakesTheBoresCurvature) {
    const Tape bored = compile_tape(shape_difference(make_box(g, {2, 2, 2}), make_infinite_cylinder(g, 0.5)));
    std::vector<glm::vec3> points;
    for (int i = 0; i < 40; ++i) {
        const double t = 2 * std::numbers::pi * i / 40;
        points.emplace_back(0.5 * std::cos(t), 0.5 * std::sin(t), i % 2 ? 1.0 : -1.0);
    }
    points.emplace_back(0.8f, 0.1f, 1.0f);   // on the top face
    points.emplace_back(0.5f, 0.0f, 0.2f);   // on the bore's wall
    const VertexCurvatures mean = at(bored, points, CurvatureKind::mean);
    const VertexCurvatures kmin = at(bored, points, CurvatureKind::min);
    for (std::size_t i = 0; i < 40; ++i) {
        EXPECT_EQ(mean.features[i], SurfaceFeature::edge) << i;
        EXPECT_NEAR(mean.values[i], -1.0, 1e-6) << i;
        EXPECT_NEAR(kmin.values[i], -2.0, 1e-6) << i;
    }
    EXPECT_EQ(mean.features[40], SurfaceFeature::smooth);
    EXPECT_EQ(mean.values[40], 0.0);
    EXPECT_EQ(mean.features[41], SurfaceFeature::smooth);
    EXPECT_NEAR(mean.values[41], -1.0, 1e-6);
}

TEST_F(FeatureVertices, ConesApexIsSingularWithABoundedValue) {
    const Tape cone = compile_tape(make_cone(g));
    // The exact apex, a vertex 1e-6 from it (H = 1 / (2 sqrt 2 d) there: 3.5e5), and one
    // on the cone well away.
    const std::vector<glm::vec3> points = {{0, 0, 0}, {1e-6f, 0, 1e-6f}, {1, 0, 1}};
    const VertexCurvatures mean = at(cone, points, CurvatureKind::mean);
    const VertexCurvatures kmax = at(cone, points, CurvatureKind::max);
    const VertexCurvatures gauss = at(cone, points, CurvatureKind::gauss);
    EXPECT_EQ(mean.features[0], SurfaceFeature::singular);
    EXPECT_TRUE(std::isnan(mean.values[0]));   // no value at all: files write 0
    EXPECT_EQ(mean.features[1], SurfaceFeature::singular);
    // Scaled to the resolution: k1 = kResolvedCurvature / cell, H = k1 / 2, K = 0 stays 0.
    EXPECT_NEAR(kmax.values[1], kResolvedCurvature / kCell, 1e-9);
    EXPECT_NEAR(mean.values[1], kResolvedCurvature / kCell / 2, 1e-6);
    EXPECT_NEAR(gauss.values[1], 0.0, 1e-6);
    EXPECT_EQ(mean.features[2], SurfaceFeature::smooth);
    EXPECT_NEAR(mean.values[2], 0.353553390593, 1e-6);
    // Without a cell size the values are the point query's, unbounded.
    const auto plain = vertex_curvatures(cone, points, CurvatureKind::mean);
    EXPECT_GT(plain[1], 3e5);
    EXPECT_THROW(vertex_curvatures_and_features(cone, points, whole(cone), CurvatureKind::mean, 0.0),
                 std::invalid_argument);
}

TEST_F(FeatureVertices, AVertexNearAMovedConesApexIsFlatAcross) {
    // lab_quadrics' cone, moved to (0, -3, 0), and the vertex its mesh puts 2.6e-5 from
    // the apex. In float, y = -3 + 1.3e-5 is rounded by 1e-7 relative to the cone, so
    // the vertex misses the cone by 1e-6 of a cell and lies on a hyperboloid, the level
    // set through it: its Gaussian curvature cancels to the cone's 0 only on the cone.
    // At this cell it stored K = 3.6e5 and H = 1089, where k1 / 2 is 1000. At the
    // cone's point nearest it, it is scaled as the apex's neighbours are: k1 = 100 /
    // cell, H half of it, K = 0, to what the field's own rounding leaves there (the
    // moved quadric's terms cancel at y = -3 to about 2e-15, whose level set is a
    // hyperboloid still): 2e-6 of k1^2, where it was 0.09, and H to 1e-5 of itself.
    const Tape cone = compile_tape(move_shape(make_cone(g), {0, -3, 0}));
    const std::vector<glm::vec3> points = {{1.26279492e-05f, -2.99998736f, 1.95282209e-05f}};
    const VertexCurvatures mean = at(cone, points, CurvatureKind::mean);
    const VertexCurvatures gauss = at(cone, points, CurvatureKind::gauss);
    EXPECT_EQ(mean.features[0], SurfaceFeature::singular);
    EXPECT_EQ(gauss.features[0], SurfaceFeature::singular);
    const double k1 = kResolvedCurvature / kCell;
    EXPECT_NEAR(mean.values[0], k1 / 2, 1e-5 * k1 / 2);
    EXPECT_NEAR(gauss.values[0], 0.0, 1e-5 * k1 * k1);
}

TEST_F(FeatureVertices, SmoothVerticesOfASphereAreTheOldValuesBitForBit) {
    const Tape sphere = compile_tape(make_sphere(g, 0.8, {0.1, -0.05, 0.02}));
    MeshOptions o;
    o.box = Bounds::box(glm::dvec3(-1), glm::dvec3(1));
    o.resolution = 48;
    const MeshResult r = mesh_tape(sphere, o);
    const HugePageVector<glm::vec3>& positions = r.mesh.positions;
    ASSERT_GT(positions.size(), 1000u);
    // The values as they were computed before creases had a rule: batch jets through
    // curvature_from_jet.
    std::vector<float> xs, ys, zs;
    for (glm::vec3 p : positions) {
        xs.push_back(p.x);
        ys.push_back(p.y);
        zs.push_back(p.z);
    }
    std::vector<Jet> jets(positions.size());
    BatchJetEvaluator(sphere).eval(xs.data(), ys.data(), zs.data(), positions.size(), jets.data());
    for (CurvatureKind kind : {CurvatureKind::mean, CurvatureKind::gauss, CurvatureKind::max, CurvatureKind::min}) {
        const VertexCurvatures v = vertex_curvatures_and_features(sphere, positions, r.vertex_tapes, kind,
                                                                  r.stats.cell_size, 2);
        const HugePageVector<double> plain = vertex_curvatures(sphere, positions, kind);
        for (std::size_t i = 0; i < positions.size(); ++i) {
            const double old = *curvature_from_jet(jets[i], kind);
            ASSERT_EQ(std::memcmp(&v.values[i], &old, sizeof old), 0) << i;
            ASSERT_EQ(std::memcmp(&plain[i], &old, sizeof old), 0) << i;
            ASSERT_EQ(v.features[i], SurfaceFeature::smooth) << i;
        }
    }
}

TEST_F(FeatureVertices, AMeshedConeStoresNothingBeyondTheResolution) {
    const Tape cone = compile_tape(make_cone(g));
    MeshOptions o;
    o.box = Bounds::box(glm::dvec3(-1), glm::dvec3(1));
    o.resolution = 40;
    const MeshResult r = mesh_tape(cone, o);
    const VertexCurvatures v = vertex_curvatures_and_features_for(cone, r, ColorBy::mean);
    const HugePageVector<double> plain = vertex_curvatures(cone, r.mesh.positions, r.vertex_tapes, CurvatureKind::mean);
    double largest_before = 0.0;
    std::size_t singular = 0;
    for (std::size_t i = 0; i < v.values.size(); ++i) {
        largest_before = std::max(largest_before, std::fabs(plain[i]));
        if (v.features[i] == SurfaceFeature::singular) ++singular;
        if (!std::isnan(v.values[i])) {
            EXPECT_LE(std::fabs(v.values[i]), kResolvedCurvature / r.stats.cell_size);
        }
    }
    EXPECT_GT(largest_before, kResolvedCurvature / r.stats.cell_size);
    EXPECT_GE(singular, 1u);
}

}  // namespace
}  // namespace imp
