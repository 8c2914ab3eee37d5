#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "mesh/mesher.hpp"
#include "mesh/topology.hpp"
#include "tape/evaluators.hpp"
#include "describe_topology.hpp"
#include "dual_mesh.hpp"
#include "test_shapes.hpp"

namespace imp {
namespace {

using test::Csg;
using test::Field;

Bounds cube_box(double h) { return Bounds::box(glm::dvec3(-h), glm::dvec3(h)); }

// The method the running test meshes with: each suite's tests run for both.
MeshMethod method_under_test = MeshMethod::dual;

MeshOptions options() {
    MeshOptions o;
    o.method = method_under_test;
    return o;
}

class Mesher : public ::testing::TestWithParam<MeshMethod> {
protected:
    void SetUp() override { method_under_test = GetParam(); }
};
class MesherStress : public Mesher {};
// What only marching cubes does: vertices on the cell edges, edges bevelled.
class CubesMesher : public ::testing::Test {
protected:
    void SetUp() override { method_under_test = MeshMethod::cubes; }
};

std::string method_name(const ::testing::TestParamInfo<MeshMethod>& info) {
    return info.param == MeshMethod::dual ? "dual" : "cubes";
}
INSTANTIATE_TEST_SUITE_P(Methods, Mesher, ::testing::Values(MeshMethod::dual, MeshMethod::cubes), method_name);
INSTANTIATE_TEST_SUITE_P(Methods, MesherStress, ::testing::Values(MeshMethod::dual, MeshMethod::cubes), method_name);

MeshResult mesh_of(const Field& f, Bounds box, int resolution, MeshOptions o = options()) {
    o.box = box;
    o.resolution = resolution;
    return mesh_tape(f.tape, o);
}

using test::describe;

void expect_closed(const Mesh& mesh, long long euler) {
    const TopologyReport r = analyze_topology(mesh);
    EXPECT_TRUE(r.closed_manifold()) << describe(r);
    EXPECT_EQ(r.euler_characteristic, euler) << describe(r);
    EXPECT_GT(r.signed_volume, 0.0) << "triangles face inwards";
    EXPECT_EQ(r.unreferenced_vertices, 0u);
    EXPECT_EQ(mesh.normals.size(), mesh.positions.size());
}

// The largest |f| / |grad f| over the vertices, in units of the cell size.
double worst_refinement(const Field& f, const MeshResult& r) {
    GradientEvaluator eval(f.tape);
    double worst = 0.0;
    for (const glm::vec3& p : r.mesh.positions) {
        const Gradient g = eval.eval(glm::dvec3(p));
        worst = std::max(worst, std::fabs(g.value) / glm::length(g.grad) / r.stats.cell_size);
    }
    return worst;
}

TEST_P(Mesher, SphereIsAClosedSphere) {
    const Field f = test::sphere(1.0);
    const MeshResult r = mesh_of(f, cube_box(1.3), 40);
    expect_closed(r.mesh, 2);
    EXPECT_NEAR(analyze_topology(r.mesh).signed_volume, 4.0 / 3.0 * std::numbers::pi, 0.02);
}

TEST_P(Mesher, StopsOnceCancelled) {
    const Field f = test::sphere(1.0);
    std::atomic<bool> cancel{true};
    MeshOptions o = options();
    o.cancel = &cancel;
    EXPECT_THROW(mesh_of(f, cube_box(1.3), 40, o), MeshCancelled);
    // Turned on while the layers run (from the progress callback, as a signal would).
    cancel = false;
    int calls = 0;
    o.progress = [&](double) {
        if (++calls == 2) cancel = true;
    };
    EXPECT_THROW(mesh_of(f, cube_box(1.3), 64, o), MeshCancelled);
    cancel = false;
    o.progress = nullptr;
    expect_closed(mesh_of(f, cube_box(1.3), 40, o).mesh, 2);
}

TEST_P(Mesher, StopsOnceTheTrianglesPassTheMemoryLimit) {
    const Field f = test::sphere(1.0);
    MeshOptions o = options();
    // A sphere at resolution 40 has several thousand triangles; room for a hundred.
    o.max_memory = static_cast<std::size_t>(100 * kMeshBytesPerTriangle);
    try {
        mesh_of(f, cube_box(1.3), 40, o);
        FAIL() << "the mesher ignored max_memory";
    } catch (const std::length_error& e) {
        EXPECT_EQ(std::string(e.what()).find("mesh: the mesh passed "), 0u) << e.what();
        EXPECT_NE(std::string(e.what()).find("raise --max-memory"), std::string::npos) << e.what();
    }
    o.max_memory = static_cast<std::size_t>(1e6 * kMeshBytesPerTriangle);
    EXPECT_GT(mesh_of(f, cube_box(1.3), 40, o).mesh.triangle_count(), 100u);
}

TEST_F(CubesMesher, SphereVerticesLieOnTheSphereAtResolution64) {
    const Field f = test::sphere(0.8, {0.1, -0.05, 0.02});
    const MeshResult r = mesh_of(f, cube_box(1.0), 64);
    expect_closed(r.mesh, 2);
    double worst = 0.0;
    for (const glm::vec3& p : r.mesh.positions)
        worst = std::max(worst, std::fabs(glm::length(glm::dvec3(p) - glm::dvec3(0.1, -0.05, 0.02)) - 0.8));
    EXPECT_LT(worst, 1e-5);
    EXPECT_GT(r.mesh.positions.size(), 10000u);
}

TEST_P(Mesher, NormalsAreUnitAndPointOutwards) {
    const Field f = test::sphere(1.0);
    const MeshResult r = mesh_of(f, cube_box(1.25), 32);
    ASSERT_EQ(r.mesh.normals.size(), r.mesh.positions.size());
    for (std::size_t v = 0; v < r.mesh.positions.size(); ++v) {
        const glm::dvec3 n = r.mesh.normals[v];
        EXPECT_NEAR(glm::length(n), 1.0, 1e-6);
        EXPECT_GT(glm::dot(n, glm::normalize(glm::dvec3(r.mesh.positions[v]))), 1.0 - 1e-6);
    }
    EXPECT_EQ(r.stats.normal_fallbacks, 0u);
}

TEST_P(Mesher, TorusHasEulerCharacteristicZero) {
    const Field f = test::torus(1.0, 0.35);
    const MeshResult r = mesh_of(f, Bounds::box({-1.5, -1.5, -0.5}, {1.5, 1.5, 0.5}), 60);
    expect_closed(r.mesh, 0);
    EXPECT_NEAR(analyze_topology(r.mesh).signed_volume,
                2.0 * std::numbers::pi * std::numbers::pi * 1.0 * 0.35 * 0.35, 0.03);
}

TEST_P(Mesher, PiercedCubeHasEulerCharacteristicMinusEight) {
    const Field f = test::pierced_cube(0.6, 0.3);
    const MeshResult r = mesh_of(f, cube_box(0.8), 48);
    expect_closed(r.mesh, -8);
}

TEST_P(Mesher, TwoSphereCsgGivesSpheres) {
    for (Csg op : {Csg::Union, Csg::Intersection, Csg::Difference}) {
        SCOPED_TRACE(static_cast<int>(op));
        const Field f = test::two_spheres(op);
        const MeshResult r = mesh_of(f, Bounds::box({-1.8, -1.2, -1.2}, {1.8, 1.2, 1.2}), 54);
        expect_closed(r.mesh, 2);
    }
}

TEST_P(Mesher, RefinementPutsVerticesOnTheSurface) {
    // Not a distance field: linear interpolation alone is off by a good part of a cell.
    const Field f = test::ellipsoid(1.0, 0.6, 0.4);
    const MeshResult r = mesh_of(f, cube_box(1.1), 24);
    expect_closed(r.mesh, 2);
    EXPECT_LT(worst_refinement(f, r), 1e-4);
}

TEST_P(Mesher, EveryTriangleFacesAlongTheGradient) {
    // Counter-clockwise from outside: each triangle's normal points where f grows.
    for (const Field& f : {test::ellipsoid(1.0, 0.6, 0.4), test::torus(0.7, 0.25)}) {
        const MeshResult r = mesh_of(f, cube_box(1.1), 48);
        GradientEvaluator eval(f.tape);
        std::size_t against = 0;
        for (std::size_t t = 0; t < r.mesh.indices.size(); t += 3) {
            const glm::dvec3 a = r.mesh.positions[r.mesh.indices[t]];
            const glm::dvec3 b = r.mesh.positions[r.mesh.indices[t + 1]];
            const glm::dvec3 c = r.mesh.positions[r.mesh.indices[t + 2]];
            const glm::dvec3 grad = eval.eval((a + b + c) / 3.0).grad;
            if (glm::dot(glm::cross(b - a, c - a), grad) <= 0.0) ++against;
        }
        EXPECT_EQ(against, 0u);
        EXPECT_GT(r.mesh.triangle_count(), 5000u);
    }
}

TEST_F(CubesMesher, BoxFacesOnGridPlanesStayManifold) {
    // Half-side 0.75 with cells of 0.05 from -1: every face lies on a grid plane, so the
    // field is 0 (up to float rounding) at whole sheets of grid points.
    const Field f = test::cube(0.75);
    MeshOptions o = options();
    o.box = cube_box(1.0);
    o.cell_size = 0.05;
    const MeshResult r = mesh_tape(f.tape, o);
    EXPECT_EQ(r.stats.cells, (std::array<std::int64_t, 3>{40, 40, 40}));
    expect_closed(r.mesh, 2);
    // Marching cubes bevels the twelve sharp edges: each loses a prism of about half a
    // cell squared in section.
    const double bevels = 12 * 1.5 * 0.05 * 0.05 / 2;
    EXPECT_NEAR(analyze_topology(r.mesh).signed_volume, 1.5 * 1.5 * 1.5 - bevels, 0.1 * bevels);
    for (const glm::vec3& p : r.mesh.positions) {
        const float far = std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
        EXPECT_NEAR(far, 0.75f, 1e-5f);
    }
}

TEST_F(CubesMesher, VerticesSettleInFloatBatches) {
    // A sphere, and a cube whose faces lie on grid planes (roots exactly at the outside
    // end of an edge): the float steps place every vertex within 1e-4 cells of the
    // surface, and none is left to double Newton. On the sphere that takes under three
    // evaluations a vertex (the cube's face vertices take one more, at the point kept a
    // hair inside the edge).
    const Field sphere = test::sphere(0.8, {0.1, -0.05, 0.02});
    const Field cube = test::cube(0.75);
    for (const Field* f : {&sphere, &cube}) {
        MeshOptions o = options();
        o.box = cube_box(1.0);
        o.cell_size = 0.05;
        const MeshResult r = mesh_tape(f->tape, o);
        ASSERT_GT(r.stats.vertices, 1000u);
        EXPECT_EQ(r.stats.refined_in_double, 0u);
        EXPECT_LT(worst_refinement(*f, r), 1e-4);
        if (f == &sphere) {
            EXPECT_LT(double(r.stats.refine_evaluations), 3.0 * double(r.stats.vertices));
        }
    }
}

TEST_P(Mesher, PlanesThroughGridPointsStayManifold) {
    // Two spheres touching the grid in many points, and a slab whose faces lie on grid
    // planes, at several brick sizes so some sheets of zeros fall on brick faces.
    Field f;
    Graph& g = *f.graph;
    const NodeId slab = g.sub(g.abs(g.sub(g.z(), g.constant(0.25))), g.constant(0.5));
    f.root = g.max(slab, test::sphere_node(g, glm::dvec3(0.0), 1.0));
    f.compile();
    for (int brick : {4, 5, 16}) {
        SCOPED_TRACE(brick);
        MeshOptions o = options();
        o.box = cube_box(1.25);
        o.cell_size = 0.125;
        o.brick_cells = brick;
        expect_closed(mesh_tape(f.tape, o).mesh, 2);
    }
}

TEST_P(Mesher, ShapeCutByTheBoxIsOpenAndCapClosesIt) {
    // The lower half of the box cuts a unit sphere through its equator: an open
    // hemisphere, which the cap closes with a disc on z = 0.
    const Field f = test::sphere(1.0);
    const Bounds box = Bounds::box({-1.25, -1.25, 0.0}, {1.25, 1.25, 1.25});
    MeshOptions o = options();
    o.box = box;
    o.resolution = 40;
    const MeshResult open = mesh_tape(f.tape, o);
    const TopologyReport ro = analyze_topology(open.mesh);
    EXPECT_TRUE(ro.manifold_with_boundary()) << describe(ro);
    EXPECT_GT(ro.boundary_edges, 0u);
    EXPECT_EQ(ro.euler_characteristic, 1);   // a disc
    for (const glm::vec3& p : open.mesh.positions) EXPECT_GE(p.z, 0.0f);

    o.cap = true;
    const MeshResult capped = mesh_tape(f.tape, o);
    expect_closed(capped.mesh, 2);
    EXPECT_NEAR(analyze_topology(capped.mesh).signed_volume, 2.0 / 3.0 * std::numbers::pi, 0.02);
    for (const glm::vec3& p : capped.mesh.positions) {
        EXPECT_GE(p.z, -1e-6f);
        EXPECT_LE(glm::length(glm::dvec3(p)), 1.0 + 1e-5);
    }
}

TEST_P(Mesher, OpenMeshEndsExactlyOnTheBox) {
    // 0.95 high is 15.2 cells of 0.0625: the last cell stretches to end on the box, so
    // the band cut from the sphere ends exactly on both faces.
    const Field f = test::sphere(1.0);
    MeshOptions o = options();
    o.box = Bounds::box({-1.25, -1.25, -0.37}, {1.25, 1.25, 0.58});
    o.resolution = 40;
    const MeshResult open = mesh_tape(f.tape, o);
    EXPECT_EQ(open.stats.cells[2], 15);
    const TopologyReport ro = analyze_topology(open.mesh);
    EXPECT_TRUE(ro.manifold_with_boundary()) << describe(ro);
    EXPECT_EQ(ro.euler_characteristic, 0);   // an annulus
    float lowest = 1.0f, highest = -1.0f;
    for (const glm::vec3& p : open.mesh.positions) {
        lowest = std::min(lowest, p.z);
        highest = std::max(highest, p.z);
    }
    EXPECT_NEAR(lowest, -0.37f, 1e-6f);
    EXPECT_NEAR(highest, 0.58f, 1e-6f);

    o.cap = true;
    const MeshResult capped = mesh_tape(f.tape, o);
    expect_closed(capped.mesh, 2);
    // The slice of the ball between the two planes: pi * [z - z^3 / 3] from -0.37 to 0.58.
    auto primitive = [](double z) { return z - z * z * z / 3.0; };
    EXPECT_NEAR(analyze_topology(capped.mesh).signed_volume,
                std::numbers::pi * (primitive(0.58) - primitive(-0.37)), 0.02);
}

TEST_P(Mesher, CapClosesAShapeLargerThanTheBox) {
    // A sphere bigger than the whole box: the cap alone makes the box's surface.
    const Field f = test::sphere(5.0);
    MeshOptions o = options();
    o.box = Bounds::box({-1.0, -0.5, -0.25}, {1.0, 0.5, 0.25});
    o.resolution = 16;
    o.cap = true;
    const MeshResult r = mesh_tape(f.tape, o);
    expect_closed(r.mesh, 2);
    // Less what marching cubes bevels off the box's edges (a fraction of a cell each).
    const double volume = analyze_topology(r.mesh).signed_volume;
    EXPECT_LT(volume, 1.0);
    EXPECT_GT(volume, 1.0 - 4 * (2.0 + 1.0 + 0.5) * 0.125 * 0.125 / 2);
}

using test::same_mesh;

TEST_P(Mesher, OutputIsTheSameForAnyThreadCount) {
    const Field f = test::pierced_cube(0.6, 0.3);
    MeshOptions o = options();
    o.brick_cells = 4;
    o.threads = 1;
    const MeshResult one = mesh_of(f, cube_box(0.8), 40, o);
    for (int threads : {2, 3}) {
        o.threads = threads;
        EXPECT_TRUE(same_mesh(one.mesh, mesh_of(f, cube_box(0.8), 40, o).mesh)) << threads;
    }
}

// Spheres stacked along z, with whole layers of bricks between them pruned away:
// layers are meshed as tasks that start one another, and neither the gaps nor the
// thread count may change the mesh.
TEST_P(Mesher, LayersWithGapsBetweenThemMeshAsOne) {
    std::vector<test::Ball> balls;
    for (double z : {-0.75, -0.3, 0.05, 0.7}) balls.push_back({{0.1 * z, -0.05, z}, 0.17});
    const Field f = test::union_of(balls);
    MeshOptions o = options();
    o.box = cube_box(1.0);
    o.cell_size = 0.03125;
    o.brick_cells = 3;
    o.prune = false;
    o.threads = 1;
    const MeshResult brute = mesh_tape(f.tape, o);
    expect_closed(brute.mesh, 8);
    o.prune = true;
    for (int threads : {1, 2, 4}) {
        o.threads = threads;
        const MeshResult pruned = mesh_tape(f.tape, o);
        EXPECT_TRUE(same_mesh(brute.mesh, pruned.mesh)) << threads << " threads";
        EXPECT_LT(pruned.stats.bricks_sampled, brute.stats.bricks / 10) << "the gaps were not pruned";
    }
}

TEST_P(Mesher, PruningNeverChangesTheMesh) {
    const std::vector<Field> fields = {test::sphere(0.7, {0.1, 0.0, -0.1}), test::torus(0.6, 0.2),
                                       test::pierced_cube(0.5, 0.25), test::two_spheres(Csg::Difference),
                                       test::cube(0.5), test::sphere_cloud(30, 99)};
    for (std::size_t i = 0; i < fields.size(); ++i) {
        SCOPED_TRACE(i);
        for (int brick : {2, 4, 7}) {
            MeshOptions o = options();
            o.box = cube_box(1.0 + 0.6 * (i == 3));
            o.cell_size = 0.0625;
            o.brick_cells = brick;
            o.prune = false;
            const MeshResult brute = mesh_tape(fields[i].tape, o);
            o.prune = true;
            o.simplify = false;
            const MeshResult pruned = mesh_tape(fields[i].tape, o);
            o.simplify = true;
            const MeshResult simplified = mesh_tape(fields[i].tape, o);
            EXPECT_TRUE(same_mesh(brute.mesh, pruned.mesh)) << "brick " << brick;
            EXPECT_TRUE(same_mesh(brute.mesh, simplified.mesh)) << "brick " << brick;
            EXPECT_EQ(brute.stats.bricks_sampled, brute.stats.bricks);
            EXPECT_LT(pruned.stats.bricks_sampled, brute.stats.bricks) << "nothing was pruned";
            EXPECT_GT(brute.mesh.triangle_count(), 100u);
        }
    }
}

TEST_P(Mesher, WeldingByOwnersGivesTheMergeOrderNumbering) {
    // Vertices numbered on all cores by the brick that owns them get exactly the ids
    // that numbering brick after brick gives; the fast way is taken for all of these.
    const std::vector<Field> fields = {test::sphere(0.7, {0.1, 0.0, -0.1}), test::torus(0.6, 0.2),
                                       test::pierced_cube(0.5, 0.25), test::two_spheres(Csg::Difference),
                                       test::cube(0.5), test::sphere_cloud(30, 99)};
    for (std::size_t i = 0; i < fields.size(); ++i) {
        for (int brick : {2, 5, 16}) {
            SCOPED_TRACE(std::to_string(i) + ", brick " + std::to_string(brick));
            MeshOptions o = options();
            o.box = cube_box(1.0 + 0.6 * (i == 3));
            o.cell_size = 0.05;
            o.brick_cells = brick;
            const MeshResult owners = mesh_tape(fields[i].tape, o);
            o.weld_serially = true;
            const MeshResult serial = mesh_tape(fields[i].tape, o);
            EXPECT_FALSE(owners.stats.welded_serially);
            EXPECT_TRUE(serial.stats.welded_serially);
            EXPECT_TRUE(same_mesh(owners.mesh, serial.mesh));
            EXPECT_GT(owners.mesh.triangle_count(), 100u);
        }
    }
}

TEST_P(Mesher, BrickSizeDoesNotChangeTheSurface) {
    // Bricks change the order vertices are found in, not which vertices exist.
    const Field f = test::torus(0.6, 0.25);
    auto sorted_positions = [&](int brick) {
        MeshOptions o = options();
        o.brick_cells = brick;
        auto p = mesh_of(f, cube_box(1.0), 30, o).mesh.positions;
        std::sort(p.begin(), p.end(), [](glm::vec3 a, glm::vec3 b) {
            return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
        });
        return p;
    };
    const auto whole = sorted_positions(128);
    EXPECT_EQ(whole, sorted_positions(3));
    EXPECT_EQ(whole, sorted_positions(16));
}

TEST_P(Mesher, BricksOfMoreThan65536VerticesKeepTheirTriangles) {
    // A dense gyroid in one brick of 128^3 cells: its piece needs 32-bit indices, where
    // bricks of 16 use 16-bit ones. The triangles, as triples of positions, must agree.
    test::Field f;
    Graph& g = *f.graph;
    auto sc = [&](NodeId a, NodeId b) {
        const NodeId k = g.constant(12.0);
        return g.mul(g.unary(Op::Sin, g.mul(a, k)), g.unary(Op::Cos, g.mul(b, k)));
    };
    f.root = g.add(g.add(sc(g.x(), g.y()), sc(g.y(), g.z())), sc(g.z(), g.x()));
    f.compile();
    auto triangles = [&](int brick) {
        MeshOptions o = options();
        o.brick_cells = brick;
        const Mesh mesh = mesh_of(f, cube_box(1.0), 128, o).mesh;
        std::vector<std::array<glm::vec3, 3>> out;
        const auto less = [](glm::vec3 a, glm::vec3 b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); };
        for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
            std::array<glm::vec3, 3> tri = {mesh.positions[mesh.indices[t]], mesh.positions[mesh.indices[t + 1]],
                                            mesh.positions[mesh.indices[t + 2]]};
            // The same triangle starts at its least corner, whatever the numbering.
            const auto first = std::min_element(tri.begin(), tri.end(), less);
            std::rotate(tri.begin(), first, tri.end());
            out.push_back(tri);
        }
        std::sort(out.begin(), out.end(), [&](const auto& a, const auto& b) {
            return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), less);
        });
        return std::make_pair(mesh.positions.size(), out);
    };
    const auto [whole_vertices, whole] = triangles(128);
    EXPECT_GT(whole_vertices, 65536u);
    EXPECT_EQ(whole, triangles(16).second);
}

TEST_P(Mesher, EachGridPointIsEvaluatedOnceInABrick) {
    const Field f = test::sphere(0.9);
    MeshOptions o = options();
    o.prune = false;
    o.brick_cells = 32;
    const MeshResult r = mesh_of(f, cube_box(1.0), 32, o);
    EXPECT_EQ(r.stats.bricks, 1u);
    EXPECT_EQ(r.stats.grid_points_evaluated, 33u * 33u * 33u);
    EXPECT_EQ(r.stats.vertices, r.mesh.positions.size());
    EXPECT_EQ(r.stats.triangles, r.mesh.triangle_count());
}

// Points on faces, edges and corners shared by bricks are evaluated by one of them.
TEST_P(Mesher, EachGridPointIsEvaluatedOnceAcrossBricks) {
    const Field f = test::sphere(0.9);
    MeshOptions o = options();
    o.prune = false;
    o.brick_cells = 8;
    const MeshResult r = mesh_of(f, cube_box(1.0), 32, o);
    EXPECT_EQ(r.stats.bricks, 64u);
    EXPECT_EQ(r.stats.bricks_sampled, 64u);
    EXPECT_EQ(r.stats.grid_points_evaluated, 33u * 33u * 33u);
    // Grids whose last bricks are thinner, and uneven along the axes.
    o.brick_cells = 5;
    const MeshResult uneven = mesh_tape(f.tape, [&] {
        MeshOptions u = o;
        u.box = Bounds::box(glm::dvec3(-1.0, -1.0, -1.0), glm::dvec3(1.0, 0.9, 0.8));
        u.cell_size = 2.0 / 37.0;
        return u;
    }());
    const auto& c = uneven.stats.cells;
    EXPECT_EQ(c[0], 37);
    EXPECT_EQ(uneven.stats.grid_points_evaluated,
              static_cast<std::size_t>((c[0] + 1) * (c[1] + 1) * (c[2] + 1)));
}

// The plane z = height.
Field plane_at(double height) {
    Field f;
    Graph& g = *f.graph;
    f.root = g.sub(g.z(), g.constant(height));
    f.compile();
    return f;
}

// With pruning, the sampled bricks are one or two layers of z, and their points are
// counted once: a layer of b cells has b + 1 planes of points, two have 2b + 1.
TEST_P(Mesher, PrunedBricksShareTheirPointsToo) {
    MeshOptions o = options();
    o.brick_cells = 8;   // 4 bricks along each axis of 32 cells, 0.5 thick
    const MeshResult one = mesh_of(plane_at(0.1), cube_box(1.0), 32, o);
    EXPECT_EQ(one.stats.bricks_sampled, 16u);
    EXPECT_EQ(one.stats.grid_points_evaluated, 33u * 33u * 9u);
    const MeshResult two = mesh_of(plane_at(0.0), cube_box(1.0), 32, o);
    EXPECT_EQ(two.stats.bricks_sampled, 32u);
    EXPECT_EQ(two.stats.grid_points_evaluated, 33u * 33u * 17u);
    // The mesh is the one sampling every brick gives.
    o.prune = false;
    const MeshResult all = mesh_of(plane_at(0.0), cube_box(1.0), 32, o);
    EXPECT_EQ(all.stats.grid_points_evaluated, 33u * 33u * 33u);
    EXPECT_EQ(two.mesh.positions, all.mesh.positions);
    EXPECT_EQ(two.mesh.indices, all.mesh.indices);
    EXPECT_GT(two.stats.triangles, 0u);
}

// A row of spheres well apart: the boxes around one sphere all drop the others, and
// share one tape between them rather than each making its own copy. The mesh is the
// one the whole tape gives.
TEST_P(Mesher, BoxesThatProveTheSameChoicesShareOneTape) {
    std::vector<test::Ball> balls;
    for (int i = 0; i < 6; ++i) balls.push_back({{-1.5 + 0.6 * i, 0.0, 0.0}, 0.2});
    const Field f = test::union_of(balls);
    MeshOptions o = options();
    o.box = Bounds::box(glm::dvec3(-1.9, -0.4, -0.4), glm::dvec3(1.9, 0.4, 0.4));
    o.cell_size = 1.0 / 64.0;
    o.brick_cells = 4;
    const MeshResult shared = mesh_tape(f.tape, o);
    const MeshStats& s = shared.stats;
    EXPECT_GT(s.tapes_simplified, 0u);
    // Each tape serves many boxes on average.
    EXPECT_GT(s.tapes_reused, 4 * s.tapes_simplified) << s.tapes_simplified << " tapes, " << s.tapes_reused << " reused";
    std::vector<const Tape*> distinct;
    for (const VertexTapeRun& run : shared.vertex_tapes) distinct.push_back(run.tape.get());
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    EXPECT_LE(distinct.size(), s.tapes_simplified + 1);   // those made, and perhaps the whole tape
    o.simplify = false;
    const MeshResult whole = mesh_tape(f.tape, o);
    EXPECT_EQ(whole.stats.tapes_simplified + whole.stats.tapes_reused, 0u);
    EXPECT_TRUE(same_mesh(whole.mesh, shared.mesh));
    expect_closed(shared.mesh, 12);
}

TEST_P(Mesher, VertexTapesOnlyWhenAskedFor) {
    const Field f = test::sphere_cloud(20, 3);
    MeshOptions o = options();
    o.brick_cells = 8;
    const MeshResult with = mesh_of(f, cube_box(1.1), 48, o);
    ASSERT_FALSE(with.vertex_tapes.empty());
    EXPECT_EQ(with.vertex_tapes.front().first, 0u);
    o.vertex_tapes = false;
    const MeshResult without = mesh_of(f, cube_box(1.1), 48, o);
    EXPECT_TRUE(without.vertex_tapes.empty());
    EXPECT_TRUE(same_mesh(with.mesh, without.mesh));
}

TEST_P(Mesher, PruningSamplesOnlyBricksNearTheSurface) {
    const Field f = test::sphere(1.0);
    MeshOptions o = options();
    o.brick_cells = 8;
    const MeshResult r = mesh_of(f, cube_box(1.5), 128, o);
    EXPECT_EQ(r.stats.bricks, 16u * 16u * 16u);
    // The sphere's shell of bricks is well under half of them.
    EXPECT_LT(r.stats.bricks_sampled, r.stats.bricks / 4);
    EXPECT_LT(r.stats.grid_points_evaluated, std::size_t{129} * 129 * 129 / 2);
    expect_closed(r.mesh, 2);
}

TEST_P(Mesher, ProgressRisesToOne) {
    const Field f = test::sphere(1.0);
    std::vector<double> seen;
    MeshOptions o = options();
    o.brick_cells = 4;
    o.threads = 2;
    o.progress = [&](double x) { seen.push_back(x); };
    mesh_of(f, cube_box(1.2), 32, o);
    ASSERT_FALSE(seen.empty());
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_GE(seen.front(), 0.0);
    EXPECT_EQ(seen.back(), 1.0);
}

// A progress callback that throws (a caller giving up) stops the meshing: the error
// comes out of mesh_tape, from whichever layer's task met it, and nothing waits on the
// layers it stopped. Unpruned, all progress is reported as bricks are meshed.
TEST_P(Mesher, AnErrorInProgressStopsTheMeshing) {
    const Field f = test::sphere(1.0);
    for (int threads : {1, 2}) {
        MeshOptions o = options();
        o.brick_cells = 4;
        o.prune = false;
        o.threads = threads;
        int calls = 0;
        o.progress = [&](double x) {
            ++calls;
            if (x > 0.3) throw std::runtime_error("stopped");
        };
        EXPECT_THROW(mesh_of(f, cube_box(1.2), 32, o), std::runtime_error) << threads;
        EXPECT_GT(calls, 1) << threads;
    }
}

TEST_P(Mesher, VanishingGradientFallsBackToFaceNormals) {
    // floor() is flat: its gradient is 0 everywhere, and the surface is the plane where
    // it steps from -1 to 0, at x = -0.37; the outside is towards +x.
    Field f;
    Graph& g = *f.graph;
    f.root = g.unary(Op::Floor, g.add(g.x(), g.constant(0.37)));
    f.compile();
    const MeshResult r = mesh_of(f, cube_box(0.5), 10);
    ASSERT_GT(r.mesh.triangle_count(), 0u);
    EXPECT_EQ(r.stats.normal_fallbacks, r.mesh.positions.size());
    for (const glm::vec3& n : r.mesh.normals) {
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
        EXPECT_NEAR(n.x, 1.0f, 1e-5f);
    }
}

TEST_P(Mesher, UndefinedFieldCountsAsOutside) {
    // sqrt(x) - 0.5 is NaN for x < 0: treated as outside, never as a crash or a NaN vertex.
    Field f;
    Graph& g = *f.graph;
    f.root = g.sub(g.sqrt(g.x()), g.constant(0.5));
    f.compile();
    const MeshResult r = mesh_of(f, cube_box(1.0), 16);
    ASSERT_GT(r.mesh.triangle_count(), 0u);
    for (std::size_t v = 0; v < r.mesh.positions.size(); ++v) {
        const glm::vec3 p = r.mesh.positions[v];
        EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
        EXPECT_NEAR(glm::length(r.mesh.normals[v]), 1.0f, 1e-6f);
    }
    const TopologyReport t = analyze_topology(r.mesh);
    EXPECT_TRUE(t.manifold_with_boundary()) << describe(t);
}

TEST_P(Mesher, EmptyAndFullBoxesGiveNoTriangles) {
    const Field f = test::sphere(1.0);
    EXPECT_EQ(mesh_of(f, Bounds::box(glm::dvec3(2.0), glm::dvec3(3.0)), 16).mesh.triangle_count(), 0u);
    EXPECT_EQ(mesh_of(f, cube_box(0.3), 16).mesh.triangle_count(), 0u);
}

TEST_P(Mesher, BadOptionsAreClearErrors) {
    const Field f = test::sphere(1.0);
    MeshOptions o = options();
    o.resolution = 16;
    o.box = Bounds::everything();
    EXPECT_THROW(mesh_tape(f.tape, o), std::invalid_argument);
    o.box = Bounds::box(glm::dvec3(1.0), glm::dvec3(-1.0));
    EXPECT_THROW(mesh_tape(f.tape, o), std::invalid_argument);
    o.box = cube_box(1.0);
    o.resolution = 0;
    EXPECT_THROW(mesh_tape(f.tape, o), std::invalid_argument);
    o.cell_size = -0.1;
    EXPECT_THROW(mesh_tape(f.tape, o), std::invalid_argument);
    o.cell_size = 1e-9;   // two billion cells along each side
    EXPECT_THROW(mesh_tape(f.tape, o), std::invalid_argument);
    o.cell_size = 0.1;
    o.brick_cells = 0;
    EXPECT_THROW(mesh_tape(f.tape, o), std::invalid_argument);
    o.brick_cells = 16;
    o.threads = -1;
    EXPECT_THROW(mesh_tape(f.tape, o), std::invalid_argument);
    try {
        o.threads = 0;
        o.box = Bounds::box({-1.0, -1.0, -1.0}, {1.0, 1.0, std::numeric_limits<double>::infinity()});
        mesh_tape(f.tape, o);
        FAIL() << "an open box was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("finite"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace imp

namespace imp {
namespace {

TEST_P(MesherStress, ExactZerosEverywhereStillGiveAClosedManifold) {
    // round() of a wavy field is -1, 0 or 1 nearly everywhere: sheets, lines and isolated
    // grid points of exact zeros, and signs that flip between neighbouring points. Capped,
    // every such field must still mesh to a closed, consistently oriented manifold.
    for (int seed = 0; seed < 6; ++seed) {
        SCOPED_TRACE(seed);
        test::Field f;
        Graph& g = *f.graph;
        auto wave = [&](NodeId p, double k, double phase) {
            return g.unary(Op::Sin, g.add(g.mul(p, g.constant(k)), g.constant(phase)));
        };
        const double k = 3.0 + seed;
        const NodeId sum = g.add(g.add(wave(g.x(), k, 0.3 * seed), wave(g.y(), k + 1.0, 1.1)),
                                 wave(g.z(), k + 2.0, 0.7 + seed));
        f.root = g.unary(Op::Round, g.mul(sum, g.constant(0.9)));
        f.compile();
        MeshOptions o = options();
        o.box = Bounds::box(glm::dvec3(-1.0), glm::dvec3(1.0));
        o.cell_size = 0.125;   // grid points on round coordinates
        o.brick_cells = 5;
        o.cap = true;
        const MeshResult r = mesh_tape(f.tape, o);
        const TopologyReport t = analyze_topology(r.mesh);
        EXPECT_TRUE(t.closed_manifold()) << describe(t);
        EXPECT_GT(t.signed_volume, 0.0);
        EXPECT_GT(r.mesh.triangle_count(), 100u);
        EXPECT_EQ(r.stats.fallback_triangulations, 0u);
        o.weld_serially = true;
        EXPECT_TRUE(same_mesh(r.mesh, mesh_tape(f.tape, o).mesh));
        for (const glm::vec3& n : r.mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
    }
}

TEST_P(MesherStress, CloudsOfSpheresAreClosedManifolds) {
    // Cells whose polygon crosses an ambiguous face twice must not triangulate across
    // that face: the neighbour could draw the same diagonal.
    for (unsigned seed : {12345u, 777u, 4242u}) {
        SCOPED_TRACE(seed);
        const test::Field f = test::sphere_cloud(200, seed);
        MeshOptions o = options();
        o.box = Bounds::box(glm::dvec3(-1.2), glm::dvec3(1.2));
        o.resolution = 64;
        o.brick_cells = 8;   // a deeper octree, so bricks get short tapes
        const MeshResult r = mesh_tape(f.tape, o);
        const TopologyReport t = analyze_topology(r.mesh);
        EXPECT_TRUE(t.closed_manifold()) << describe(t);
        EXPECT_GT(t.components, 20u);
        EXPECT_EQ(r.stats.fallback_triangulations, 0u);
    }
}

TEST_P(MesherStress, SurfaceThroughManyGridPointsStaysClosed) {
    // |x| + |y| + |z| - 0.5 (an octahedron) passes exactly through grid points and along
    // grid diagonals when the cell is 1/16.
    test::Field f;
    Graph& g = *f.graph;
    f.root = g.sub(g.add(g.add(g.abs(g.x()), g.abs(g.y())), g.abs(g.z())), g.constant(0.5));
    f.compile();
    for (double cell : {1.0 / 16, 1.0 / 20, 0.1}) {
        SCOPED_TRACE(cell);
        MeshOptions o = options();
        o.box = Bounds::box(glm::dvec3(-1.0), glm::dvec3(1.0));
        o.cell_size = cell;
        o.brick_cells = 6;
        const MeshResult r = mesh_tape(f.tape, o);
        expect_closed(r.mesh, 2);
        EXPECT_NEAR(analyze_topology(r.mesh).signed_volume, 4.0 / 3.0 * 0.125, 0.01);
    }
}

}  // namespace
}  // namespace imp
