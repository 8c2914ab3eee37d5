// Simplifying the dual mesher's meshes: far fewer triangles on flat and gently curved
// surfaces, every point of the mesh still within the tolerance of the surface, the
// corners and creases kept, and the mesh as sound as before: closed, of the same
// topology, without slivers, crowded vertices or self-intersections, the same on any
// thread count.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <tbb/task_arena.h>

#include "mesh/closest_pair.hpp"
#include "mesh/corner_table.hpp"
#include "mesh/mesh_field.hpp"
#include "mesh/mesher.hpp"
#include "mesh/simplify.hpp"
#include "mesh/topology.hpp"
#include "self_intersection.hpp"
#include "tape/evaluators.hpp"
#include "describe_topology.hpp"
#include "dual_mesh.hpp"
#include "test_shapes.hpp"

namespace imp {
namespace {

using test::Field;

using test::cube_box;
using test::dual_mesh;
using test::merged_mesh;

SimplifyReport simplify(const Field& f, MeshResult& r, double cells, int threads = 0, bool flat_only = false) {
    SimplifyOptions o;
    o.tolerance = cells * r.stats.cell_size;
    o.cell = r.stats.cell_size;
    o.threads = threads;
    o.flat_only = flat_only;
    return simplify_mesh(r.mesh, r.vertex_tapes, f.tape, o);
}

// The largest |f| / |grad f| over a lattice of 28 points on each triangle (sixths of
// its edges, corners included) and its centroid, in cells: denser than the stage's own
// sampling of a triangle up to several cells across.
double worst_deviation(const Field& f, const Mesh& mesh, double cell) {
    GradientEvaluator eval(f.tape);
    const auto& ix = mesh.indices;
    double worst = 0.0;
    constexpr int n = 6;
    for (std::size_t t = 0; t < ix.size(); t += 3) {
        const glm::dvec3 a(mesh.positions[ix[t]]), b(mesh.positions[ix[t + 1]]), c(mesh.positions[ix[t + 2]]);
        auto measure = [&](glm::dvec3 p) {
            const Gradient g = eval.eval(p);
            worst = std::max(worst, std::fabs(g.value) / glm::length(g.grad));
        };
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j)
                measure((double(i) * a + double(j) * b + double(n - i - j) * c) / double(n));
        measure((a + b + c) / 3.0);
    }
    return worst / cell;
}

double nearest_vertex(const Mesh& mesh, glm::dvec3 p) {
    double nearest = INFINITY;
    for (const glm::vec3& v : mesh.positions) nearest = std::min(nearest, glm::distance(glm::dvec3(v), p));
    return nearest;
}

using test::describe;

// What the simplified mesh must still be, as the dual mesher made it: a closed
// oriented manifold of the same Euler characteristic, every vertex used, none two
// within 1e-4 of a cell, no triangle thinner than 1e-8 of a cell's face, none passing
// through another, and unit normals.
void expect_sound(const Mesh& mesh, double cell, long long euler) {
    const TopologyReport t = analyze_topology(mesh);
    EXPECT_TRUE(t.closed_manifold()) << describe(t);
    EXPECT_EQ(t.euler_characteristic, euler) << describe(t);
    EXPECT_GT(t.signed_volume, 0.0) << "triangles face inwards";
    EXPECT_EQ(t.unreferenced_vertices, 0u);
    const ClosestPair pair = closest_vertex_pair(mesh);
    EXPECT_GE(pair.distance, 1e-4 * cell) << "vertices " << pair.a << " and " << pair.b;
    EXPECT_GE(t.smallest_triangle_area, 1e-8 * cell * cell);
    const auto crossings = test::self_intersections(mesh);
    EXPECT_TRUE(crossings.empty()) << crossings.size() << " pairs, the first triangles " << crossings[0].first
                                   << " and " << crossings[0].second;
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    for (const glm::vec3& n : mesh.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

// The octahedron with vertices at +-x (0, 1), +-y (2, 3), +-z (4, 5), counter-clockwise
// seen from outside.
Mesh octahedron() {
    Mesh m;
    m.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    m.normals = m.positions;
    m.indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
    return m;
}

TEST(Simplify, CornerTableWalksFansAndCollapsesEdges) {
    const Mesh m = octahedron();
    CornerTable table(m.indices, m.positions.size());
    Fan fan;
    ASSERT_TRUE(table.fan(4, fan));
    // Around +z, counter-clockwise seen from above: +x, +y, -x, -y.
    ASSERT_EQ(fan.size, 4);
    const int start = fan.find(0);
    ASSERT_GE(start, 0);
    EXPECT_EQ(fan.at[fan.next(start)], 2u);
    EXPECT_EQ(fan.at[fan.next(fan.next(start))], 1u);
    EXPECT_EQ(fan.at[fan.previous(start)], 3u);
    // +z into +x: the two triangles on the edge go, the others take +x.
    table.collapse(4, fan, start);
    std::size_t live = 0;
    Mesh after;
    after.positions = m.positions;
    for (std::uint32_t t = 0; t < table.triangle_count(); ++t) {
        if (!table.live(t)) continue;
        ++live;
        for (int c = 0; c < 3; ++c) after.indices.push_back(table.corners()[3 * t + c]);
    }
    EXPECT_EQ(live, 6u);
    // +x lost two triangles and took two of +z's; +y and -y lost one each.
    EXPECT_EQ(table.valence(0), 4u);
    EXPECT_EQ(table.valence(2), 3u);
    EXPECT_EQ(table.valence(3), 3u);
    EXPECT_EQ(table.valence(4), 0u);
    ASSERT_TRUE(table.fan(0, fan));
    EXPECT_EQ(fan.size, 4);
    EXPECT_GE(fan.find(1), 0) << "-x is now a neighbour of +x";
    EXPECT_EQ(fan.find(4), -1);
    const TopologyReport t = analyze_topology(after);
    EXPECT_TRUE(t.closed_manifold()) << describe(t);
    EXPECT_EQ(t.unreferenced_vertices, 1u);
    EXPECT_EQ(t.euler_characteristic, 2);
    EXPECT_GT(t.signed_volume, 0.0);
}

// The cube of half-size 1, simplified from `before` triangles: at most 300, sound,
// within 1e-3 of a cell of the cube, every corner a vertex to 1e-6.
void expect_a_few_hundred_exact(const Field& f, const Mesh& mesh, double cell, std::size_t before) {
    EXPECT_LE(mesh.triangle_count(), 300u) << "from " << before;
    expect_sound(mesh, cell, 2);
    EXPECT_LE(worst_deviation(f, mesh, cell), 1e-3);
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 corner(c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, c & 4 ? 1.0 : -1.0);
        EXPECT_LT(nearest_vertex(mesh, corner), 1e-6) << c;
    }
}

TEST(Simplify, BoxComesOutInAFewHundredTriangles) {
    const Field f = test::cube(1.0);
    MeshResult r = dual_mesh(f, cube_box(1.3), 40);
    const std::size_t before = r.mesh.triangle_count();
    const double cell = r.stats.cell_size;
    const SimplifyReport report = simplify(f, r, 1e-3);
    EXPECT_EQ(report.collapses, r.stats.vertices - r.mesh.positions.size());
    expect_a_few_hundred_exact(f, r.mesh, cell, before);
}

TEST(Simplify, CornerTableOfAPartClosesOnlyTheFansItHoldsWhole) {
    // The octahedron less its two triangles at -x and -z (1 and 5): +z and +x keep
    // their fans, the others have triangles outside and none.
    const Mesh m = octahedron();
    std::vector<std::uint32_t> part, outside(6, 0);
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const bool out = (m.indices[t] == 1 || m.indices[t + 1] == 1 || m.indices[t + 2] == 1) &&
                         (m.indices[t] == 5 || m.indices[t + 1] == 5 || m.indices[t + 2] == 5);
        for (int c = 0; c < 3; ++c) {
            if (out) ++outside[m.indices[t + c]];
            else part.push_back(m.indices[t + c]);
        }
    }
    ASSERT_EQ(part.size(), 18u);
    CornerTable table(part, m.positions.size(), outside);
    Fan fan;
    for (std::uint32_t v : {1u, 2u, 3u, 5u}) EXPECT_FALSE(table.fan(v, fan)) << v;
    for (std::uint32_t v = 0; v < 6; ++v) EXPECT_EQ(table.valence(v), 4u) << v;
    ASSERT_TRUE(table.fan(0, fan));
    ASSERT_TRUE(table.fan(4, fan));
    // +z into +x: +y and -y lose a triangle each, -x keeps its four.
    table.collapse(4, fan, fan.find(0));
    EXPECT_EQ(table.valence(0), 4u);
    EXPECT_EQ(table.valence(1), 4u);
    EXPECT_EQ(table.valence(2), 3u);
    EXPECT_EQ(table.valence(3), 3u);
    EXPECT_EQ(table.valence(4), 0u);
    EXPECT_FALSE(table.fan(1, fan));
    ASSERT_TRUE(table.fan(0, fan));
    EXPECT_EQ(fan.size, 4);
    EXPECT_GE(fan.find(1), 0) << "-x is now a neighbour of +x";
}

TEST(Simplify, FlatOnlyTakesABoxToAFewHundredTriangles) {
    // What imp mesh does by default: a box's faces are flat, so nearly all of its
    // vertices may go, and those along its edges slide along them.
    const Field f = test::cube(1.0);
    MeshResult r = merged_mesh(f, cube_box(1.3), 40, 0.05);
    const std::size_t before = r.mesh.triangle_count();
    ASSERT_GT(before, 3000u);
    const double cell = r.stats.cell_size;
    simplify(f, r, 0.05, 0, true);
    expect_a_few_hundred_exact(f, r.mesh, cell, before);
}

TEST(Simplify, FlatOnlyLeavesCurvedSurfacesAsTheyAre) {
    // A sphere has no flat triangles: the mesh stays as it is, bit for bit.
    const Field sphere = test::sphere(0.8, {0.1, -0.05, 0.02});
    MeshResult r = merged_mesh(sphere, cube_box(1.0), 48, 0.05);
    const Mesh before = r.mesh;
    EXPECT_EQ(simplify(sphere, r, 0.05, 0, true).collapses, 0u);
    EXPECT_TRUE(test::same_mesh(r.mesh, before));
    // The pierced cube: only vertices on its faces go. Every vertex off them stays
    // (with its normal, in the same order), and so does every triangle none of whose
    // corners went.
    const Field pierced = test::pierced_cube(0.8, 0.4);
    MeshResult p = merged_mesh(pierced, cube_box(1.0), 64, 0.05);
    const Mesh was = p.mesh;
    const double cell = p.stats.cell_size;
    const double deviation = worst_deviation(pierced, was, cell);
    simplify(pierced, p, 0.05, 0, true);
    EXPECT_LE(p.mesh.triangle_count() * 3, was.triangle_count() * 2) << p.mesh.triangle_count() << " of " << was.triangle_count();
    expect_sound(p.mesh, cell, -8);
    EXPECT_LE(worst_deviation(pierced, p.mesh, cell), std::max(0.05, deviation) * (1.0 + 1e-3));
    const auto on_a_face = [](glm::vec3 v) {
        return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}) > 0.8f - 1e-6f;
    };
    std::vector<std::uint32_t> now(was.positions.size(), UINT32_MAX);   // each old vertex's id now
    std::size_t at = 0;
    for (std::size_t v = 0; v < was.positions.size() && at < p.mesh.positions.size(); ++v) {
        if (was.positions[v] != p.mesh.positions[at]) continue;
        EXPECT_EQ(was.normals[v], p.mesh.normals[at]);
        now[v] = std::uint32_t(at++);
    }
    ASSERT_EQ(at, p.mesh.positions.size()) << "the vertices left are not the mesher's, in order";
    std::size_t kept_off_faces = 0;
    for (std::size_t v = 0; v < was.positions.size(); ++v) {
        if (on_a_face(was.positions[v])) continue;
        EXPECT_NE(now[v], UINT32_MAX) << "vertex " << v << " off the faces went";
        ++kept_off_faces;
    }
    EXPECT_GT(kept_off_faces, 1000u);
    std::vector<std::array<std::uint32_t, 3>> triangles_now;
    for (std::size_t t = 0; t < p.mesh.indices.size(); t += 3)
        triangles_now.push_back({p.mesh.indices[t], p.mesh.indices[t + 1], p.mesh.indices[t + 2]});
    std::sort(triangles_now.begin(), triangles_now.end());
    for (std::size_t t = 0; t < was.indices.size(); t += 3) {
        const std::array<std::uint32_t, 3> kept = {now[was.indices[t]], now[was.indices[t + 1]], now[was.indices[t + 2]]};
        if (std::find(kept.begin(), kept.end(), UINT32_MAX) != kept.end()) continue;
        if (on_a_face(was.positions[was.indices[t]]) && on_a_face(was.positions[was.indices[t + 1]]) &&
            on_a_face(was.positions[was.indices[t + 2]]))
            continue;   // may have changed where its neighbours went
        EXPECT_TRUE(std::binary_search(triangles_now.begin(), triangles_now.end(), kept)) << "triangle " << t / 3;
    }
}

struct CurvedCase {
    const char* name;
    Field field;
    Bounds box;
    int resolution;
    long long euler;
    double fewer;   // at least this many times fewer triangles
};

TEST(Simplify, CurvedShapesStayWithinTheTolerance) {
    const CurvedCase cases[] = {
        {"sphere", test::sphere(0.8, {0.1, -0.05, 0.02}), cube_box(1.0), 64, 2, 4.0},
        {"torus", test::torus(1.0, 0.35), Bounds::box({-1.5, -1.5, -0.5}, {1.5, 1.5, 0.5}), 64, 0, 3.0},
        {"pierced cube", test::pierced_cube(0.8, 0.4), cube_box(1.0), 64, -8, 10.0},
    };
    constexpr double kCells = 0.05;
    for (const CurvedCase& c : cases) {
        SCOPED_TRACE(c.name);
        MeshResult r = dual_mesh(c.field, c.box, c.resolution);
        const double cell = r.stats.cell_size;
        const std::size_t before = r.mesh.triangle_count();
        const double was = worst_deviation(c.field, r.mesh, cell);
        simplify(c.field, r, kCells);
        const double now = worst_deviation(c.field, r.mesh, cell);
        EXPECT_LE(double(r.mesh.triangle_count()) * c.fewer, double(before)) << r.mesh.triangle_count();
        EXPECT_LE(now, std::max(kCells, was) * (1.0 + 1e-3));
        expect_sound(r.mesh, cell, c.euler);
    }
}

// A slab |z - c| < t / 2, cut to the cube [-0.8, 0.8]^3.
NodeId slab_in_cube(Graph& g, double c, double t) {
    return g.max(g.sub(g.abs(g.sub(g.z(), g.constant(c))), g.constant(t / 2)), test::cube_node(g, 0.8));
}

TEST(Simplify, ThinWallsAndCloseSheetsStayApart) {
    // A wall a third of a cell thick, and two slabs a third of a cell apart: at a
    // tolerance of a fifth of a cell, no triangle may cut across to the other sheet.
    const double cell = 2.0 / 32;
    Field wall;
    wall.root = slab_in_cube(*wall.graph, 0.0, cell / 3);
    wall.compile();
    Field pair;
    Graph& g = *pair.graph;
    pair.root = g.min(slab_in_cube(g, -0.25, 0.5 - cell / 3), slab_in_cube(g, 0.25, 0.5 - cell / 3));
    pair.compile();
    for (const auto& [f, euler] : {std::pair{&wall, 2LL}, std::pair{&pair, 4LL}}) {
        MeshResult r = dual_mesh(*f, cube_box(1.0), 32);
        const std::size_t before = r.mesh.triangle_count();
        simplify(*f, r, 0.2);
        EXPECT_LE(r.mesh.triangle_count() * 20, before);
        EXPECT_LE(worst_deviation(*f, r.mesh, cell), 0.2);
        expect_sound(r.mesh, cell, euler);
    }
}

TEST(Simplify, CsgCreasesStayWithinTheTolerance) {
    // The circles where two spheres meet are creases, concave for their difference,
    // convex for their intersection.
    for (const test::Csg op : {test::Csg::Intersection, test::Csg::Difference}) {
        const Field f = test::two_spheres(op);
        MeshResult r = dual_mesh(f, cube_box(1.7), 64);
        const double cell = r.stats.cell_size;
        const double was = worst_deviation(f, r.mesh, cell);
        const long long euler = analyze_topology(r.mesh).euler_characteristic;
        const std::size_t before = r.mesh.triangle_count();
        simplify(f, r, 0.05);
        EXPECT_LE(r.mesh.triangle_count() * 3, before);
        EXPECT_LE(worst_deviation(f, r.mesh, cell), std::max(0.05, was) * (1.0 + 1e-3));
        expect_sound(r.mesh, cell, euler);
    }
}

TEST(Simplify, CappedShapesKeepToTheCappedField) {
    // A sphere cut by the box and closed on its faces: the faces are the field's too.
    const Field f = test::sphere(1.2);
    MeshOptions o;
    o.box = cube_box(1.0);
    o.resolution = 48;
    o.cap = true;
    MeshResult r = mesh_tape(f.tape, o);
    const double cell = r.stats.cell_size;
    const std::size_t before = r.mesh.triangle_count();
    SimplifyOptions so;
    so.tolerance = 0.05 * cell;
    so.cell = cell;
    // Measured against the sphere alone, the faces' rims look far off and stay fine.
    MeshResult uncapped = r;
    simplify_mesh(uncapped.mesh, uncapped.vertex_tapes, f.tape, so);
    so.cap = o.box;
    simplify_mesh(r.mesh, r.vertex_tapes, f.tape, so);
    EXPECT_LE(r.mesh.triangle_count() * 5, before);
    EXPECT_LT(r.mesh.triangle_count() * 5, uncapped.mesh.triangle_count() * 4);
    MeshField capped(f.tape, o.box);
    double worst = 0.0;
    const auto& ix = r.mesh.indices;
    for (std::size_t t = 0; t < ix.size(); t += 3) {
        const glm::dvec3 a(r.mesh.positions[ix[t]]), b(r.mesh.positions[ix[t + 1]]), c(r.mesh.positions[ix[t + 2]]);
        for (const glm::dvec3& p : {(a + b) / 2.0, (b + c) / 2.0, (c + a) / 2.0, (a + b + c) / 3.0}) {
            const Gradient g = capped.gradient(p);
            worst = std::max(worst, std::fabs(g.value) / glm::length(g.grad));
        }
    }
    EXPECT_LE(worst / cell, 0.05 * (1.0 + 1e-3));
    expect_sound(r.mesh, cell, 2);
}

TEST(Simplify, ZeroToleranceLeavesTheMeshAsItIs) {
    const Field f = test::pierced_cube(0.8, 0.4);
    const MeshResult r = dual_mesh(f, cube_box(1.0), 24);
    MeshResult same = r;
    const SimplifyReport report = simplify(f, same, 0.0);
    EXPECT_EQ(report.collapses, 0u);
    EXPECT_TRUE(std::equal(r.mesh.positions.begin(), r.mesh.positions.end(), same.mesh.positions.begin(),
                           same.mesh.positions.end()));
    EXPECT_TRUE(std::equal(r.mesh.indices.begin(), r.mesh.indices.end(), same.mesh.indices.begin(),
                           same.mesh.indices.end()));
    EXPECT_EQ(same.vertex_tapes.size(), r.vertex_tapes.size());
}

TEST(Simplify, SameMeshOnOneAndTwoThreads) {
    // Large enough for many cubes of work.
    const Field f = test::pierced_cube(0.8, 0.4);
    const MeshResult meshed = dual_mesh(f, cube_box(1.0), 160);
    for (const bool flat_only : {false, true}) {
        SCOPED_TRACE(flat_only ? "flat only" : "everywhere");
        MeshResult one = meshed;
        simplify(f, one, 0.05, 1, flat_only);
        EXPECT_LT(one.mesh.triangle_count(), meshed.mesh.triangle_count());
        for (int threads : {2, 4}) {
            MeshResult other = meshed;
            simplify(f, other, 0.05, threads, flat_only);
            EXPECT_TRUE(test::same_mesh(one.mesh, other.mesh)) << threads;
        }
    }
}

TEST(Simplify, VerticesStayWhereTheMesherPutThem) {
    // The vertices left are some of the mesher's, in its order, with its normals.
    const Field f = test::torus(1.0, 0.35);
    const MeshResult meshed = dual_mesh(f, Bounds::box({-1.5, -1.5, -0.5}, {1.5, 1.5, 0.5}), 64);
    MeshResult r = meshed;
    simplify(f, r, 0.1);
    ASSERT_LT(r.mesh.positions.size(), meshed.mesh.positions.size() / 3);
    std::size_t at = 0;
    for (std::size_t v = 0; v < r.mesh.positions.size(); ++v) {
        while (at < meshed.mesh.positions.size() && meshed.mesh.positions[at] != r.mesh.positions[v]) ++at;
        ASSERT_LT(at, meshed.mesh.positions.size()) << "vertex " << v << " is not the mesher's, or out of order";
        EXPECT_EQ(r.mesh.normals[v], meshed.mesh.normals[at]) << v;
        ++at;
    }
}

TEST(Simplify, VertexTapeRunsFollowTheKeptVertices) {
    // The pierced cube's bricks get tapes of their own; after simplifying, each kept
    // vertex's run must still hold a tape that equals the whole one where it lies.
    const Field f = test::pierced_cube(0.8, 0.4);
    for (const bool flat_only : {false, true}) {
    SCOPED_TRACE(flat_only ? "flat only" : "everywhere");
    MeshResult r = dual_mesh(f, cube_box(1.0), 48);
    ASSERT_GT(r.vertex_tapes.size(), 1u);
    const std::size_t before = r.mesh.positions.size();
    simplify(f, r, 0.05, 0, flat_only);
    ASSERT_LT(r.mesh.positions.size(), before);
    const auto& runs = r.vertex_tapes;
    ASSERT_FALSE(runs.empty());
    EXPECT_EQ(runs.front().first, 0u);
    PointEvaluator whole(f.tape);
    std::size_t own_tape = 0;
    for (std::size_t k = 0; k < runs.size(); ++k) {
        if (k + 1 < runs.size()) {
            ASSERT_LT(runs[k].first, runs[k + 1].first);
        }
        const std::size_t end = k + 1 < runs.size() ? runs[k + 1].first : r.mesh.positions.size();
        PointEvaluator local(*runs[k].tape);
        for (std::size_t v = runs[k].first; v < end; ++v) {
            const glm::dvec3 p(r.mesh.positions[v]);
            if (!glm::all(glm::greaterThanEqual(p, runs[k].lo)) || !glm::all(glm::lessThanEqual(p, runs[k].hi)))
                continue;
            ++own_tape;
            ASSERT_EQ(local.eval(p), whole.eval(p)) << "vertex " << v << " of run " << k;
        }
    }
    EXPECT_GT(own_tape, r.mesh.positions.size() / 2);
    }
}

TEST(Simplify, RejectsBadOptions) {
    const Field f = test::sphere(0.8);
    MeshResult r = dual_mesh(f, cube_box(1.0), 16);
    for (double tolerance : {-1.0, double(NAN), double(INFINITY)}) {
        SimplifyOptions o;
        o.tolerance = tolerance;
        o.cell = r.stats.cell_size;
        EXPECT_THROW(simplify_mesh(r.mesh, r.vertex_tapes, f.tape, o), std::invalid_argument) << tolerance;
    }
    SimplifyOptions no_cell;
    no_cell.tolerance = 0.01;
    EXPECT_THROW(simplify_mesh(r.mesh, r.vertex_tapes, f.tape, no_cell), std::invalid_argument);
    SimplifyOptions threads;
    threads.tolerance = 0.01;
    threads.cell = r.stats.cell_size;
    threads.threads = -1;
    EXPECT_THROW(simplify_mesh(r.mesh, r.vertex_tapes, f.tape, threads), std::invalid_argument);
    SimplifyOptions fine;
    fine.tolerance = 0.01;
    fine.cell = r.stats.cell_size;
    Mesh no_normals = r.mesh;
    no_normals.normals.clear();
    EXPECT_THROW(simplify_mesh(no_normals, r.vertex_tapes, f.tape, fine), std::invalid_argument);
}

}  // namespace
}  // namespace imp
