// The dual mesher on shapes with sharp edges and corners, thin walls and close sheets:
// its vertices on the features, and its mesh a closed manifold without slivers or
// self-intersections, the same on any thread count.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "field/csg.hpp"
#include "field/primitives.hpp"
#include "field/quadrics.hpp"
#include "field/transforms.hpp"
#include "mesh/closest_pair.hpp"
#include "mesh/mesher.hpp"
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

// The box [-h, h]^3 turned by `degrees` about `axis`: the field at p is the box's at
// R^T p.
Field rotated_cube(double h, glm::dvec3 axis, double degrees) {
    Field f;
    Graph& g = *f.graph;
    const glm::dmat3 r(glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::normalize(axis)));
    NodeId coordinate[3];
    for (int a = 0; a < 3; ++a) {
        // Row a of R^T is column a of R.
        NodeId sum = g.mul(g.x(), g.constant(r[a][0]));
        sum = g.add(sum, g.mul(g.y(), g.constant(r[a][1])));
        coordinate[a] = g.add(sum, g.mul(g.z(), g.constant(r[a][2])));
    }
    const NodeId k = g.constant(h);
    f.root = g.max(g.max(g.sub(g.abs(coordinate[0]), k), g.sub(g.abs(coordinate[1]), k)),
                   g.sub(g.abs(coordinate[2]), k));
    f.compile();
    return f;
}

// (sphere(1) & box(1.5)) minus three cylinders of radius 0.5 along the axes.
Field pierced_ball() {
    Field f;
    Graph& g = *f.graph;
    NodeId part = g.max(test::sphere_node(g, glm::dvec3(0.0), 1.0), test::cube_node(g, 0.75));
    for (int axis = 0; axis < 3; ++axis) part = g.max(part, g.neg(test::cylinder_node(g, axis, 0.5)));
    f.root = part;
    f.compile();
    return f;
}

// A slab |z - c| < t / 2.
NodeId slab_node(Graph& g, double c, double t) {
    return g.sub(g.abs(g.sub(g.z(), g.constant(c))), g.constant(t / 2));
}

NodeId inside_cube(Graph& g, NodeId a, double half) { return g.max(a, test::cube_node(g, half)); }

// The largest |f| / |grad f| over each triangle's corners, edge midpoints and centroid,
// in cells: for these fields (distances, or their min and max) how far the mesh
// strays from the surface.
double worst_deviation(const Field& f, const MeshResult& r) {
    GradientEvaluator eval(f.tape);
    const auto& ix = r.mesh.indices;
    double worst = 0.0;
    for (std::size_t t = 0; t < ix.size(); t += 3) {
        const glm::dvec3 a(r.mesh.positions[ix[t]]), b(r.mesh.positions[ix[t + 1]]), c(r.mesh.positions[ix[t + 2]]);
        for (const glm::dvec3& p : {a, b, c, (a + b) / 2.0, (b + c) / 2.0, (c + a) / 2.0, (a + b + c) / 3.0}) {
            const Gradient g = eval.eval(p);
            worst = std::max(worst, std::fabs(g.value) / glm::length(g.grad));
        }
    }
    return worst / r.stats.cell_size;
}

// The same over 45 points of each triangle (a barycentric grid of eighths), for
// vertices a hair off a crease, whose triangles stray most between the sample points
// above; only over the triangles whose centroid `keep` takes.
template <class Keep>
double worst_deviation_dense(const Field& f, const MeshResult& r, Keep keep) {
    GradientEvaluator eval(f.tape);
    const auto& ix = r.mesh.indices;
    double worst = 0.0;
    constexpr int k = 8;
    for (std::size_t t = 0; t < ix.size(); t += 3) {
        const glm::dvec3 a(r.mesh.positions[ix[t]]), b(r.mesh.positions[ix[t + 1]]), c(r.mesh.positions[ix[t + 2]]);
        if (!keep((a + b + c) / 3.0)) continue;
        for (int i = 0; i <= k; ++i)
            for (int j = 0; i + j <= k; ++j) {
                const glm::dvec3 p = (double(i) * a + double(j) * b + double(k - i - j) * c) / double(k);
                const Gradient g = eval.eval(p);
                worst = std::max(worst, std::fabs(g.value) / glm::length(g.grad));
            }
    }
    return worst / r.stats.cell_size;
}

double worst_deviation_dense(const Field& f, const MeshResult& r) {
    return worst_deviation_dense(f, r, [](glm::dvec3) { return true; });
}

// A shape from the library, compiled.
Field field_of(const Shape& s) {
    Field f;
    f.graph = s.graph;
    f.root = s.node;
    f.compile();
    return f;
}

// The dual mesh of f in [-half, half]^3, in cells of `cell`, uniform.
MeshResult dual_mesh_in_cells(const Field& f, double half, double cell) {
    MeshOptions o;
    o.box = Bounds::box(glm::dvec3(-half), glm::dvec3(half));
    o.cell_size = cell;
    o.method = MeshMethod::dual;
    return mesh_tape(f.tape, o);
}

double nearest_vertex(const Mesh& mesh, glm::dvec3 p) {
    double nearest = INFINITY;
    for (const glm::vec3& v : mesh.positions) nearest = std::min(nearest, glm::distance(glm::dvec3(v), p));
    return nearest;
}

using test::describe;

// What every dual mesh must be: a closed oriented manifold of the given Euler
// characteristic, whose vertices keep 1e-4 of a cell apart (so that a weld by position
// changes nothing), with no triangle thinner than 1e-8 of a cell's face and none
// passing through another.
void expect_sound(const MeshResult& r, long long euler) {
    const TopologyReport t = analyze_topology(r.mesh);
    EXPECT_TRUE(t.closed_manifold()) << describe(t);
    EXPECT_EQ(t.euler_characteristic, euler) << describe(t);
    EXPECT_GT(t.signed_volume, 0.0) << "triangles face inwards";
    EXPECT_EQ(t.unreferenced_vertices, 0u);
    const double cell = r.stats.cell_size;
    const ClosestPair pair = closest_vertex_pair(r.mesh);
    EXPECT_GE(pair.distance, 1e-4 * cell) << "vertices " << pair.a << " and " << pair.b;
    EXPECT_GE(t.smallest_triangle_area, 1e-8 * cell * cell);
    const auto crossings = test::self_intersections(r.mesh);
    EXPECT_TRUE(crossings.empty()) << crossings.size() << " pairs, the first triangles " << crossings[0].first
                                   << " and " << crossings[0].second;
}

TEST(DualMesher, BoxEdgesAndCornersAreExact) {
    // Faces off the grid planes, and on them.
    for (double half_box : {1.3, 1.25}) {
        SCOPED_TRACE(half_box);
        const Field f = test::cube(1.0);
        const MeshResult r = dual_mesh(f, cube_box(half_box), 40);
        expect_sound(r, 2);
        EXPECT_LT(worst_deviation(f, r), 1e-3);
        // Off the grid planes the corners are where the fits put them; on them, the
        // vertices keep their sliver off the cells' faces.
        const double corner_tolerance = half_box == 1.3 ? 1e-6 : 4e-4 * r.stats.cell_size;
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 corner(c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, c & 4 ? 1.0 : -1.0);
            EXPECT_LT(nearest_vertex(r.mesh, corner), corner_tolerance) << c;
        }
    }
}

TEST(DualMesher, FlatFacesTakeFewTrianglesPerCellAndNoMore) {
    // Uniform cells: a face of n x n cells is 2 n^2 triangles, as marching cubes' is.
    const Field f = test::cube(1.0);
    const MeshResult r = dual_mesh(f, cube_box(1.3), 26);
    EXPECT_LT(r.mesh.triangle_count(), 6u * 2u * 21u * 21u);
}

// The fraction of triangles whose centroid lies within `cells` of the surface.
double share_within(const Field& f, const MeshResult& r, double cells) {
    PointEvaluator eval(f.tape);
    const auto& ix = r.mesh.indices;
    std::size_t near = 0;
    for (std::size_t t = 0; t < ix.size(); t += 3) {
        const glm::dvec3 a(r.mesh.positions[ix[t]]), b(r.mesh.positions[ix[t + 1]]), c(r.mesh.positions[ix[t + 2]]);
        near += std::fabs(eval.eval((a + b + c) / 3.0)) <= cells * r.stats.cell_size ? 1 : 0;
    }
    return double(near) / double(ix.size() / 3);
}

TEST(DualMesher, RotatedBoxEdgesAreExact) {
    // Where an edge passes just outside a cell whose polygon sees both its faces, or a
    // corner pokes into a cell without taking a grid point, the cell's fit lies in the
    // cell beside it, and held on its own side it cut the edge by a quarter of a cell;
    // it now goes to the edge there. And where the edge cuts a cell's corner off, the
    // fan check took the exact fit for a fold.
    const Field f = rotated_cube(0.5, {1.0, 1.0, 0.0}, 30.0);
    const MeshResult r = dual_mesh(f, cube_box(1.0), 48);
    expect_sound(r, 2);
    EXPECT_LT(worst_deviation(f, r), 1e-3);
    EXPECT_EQ(share_within(f, r, 1e-3), 1.0);
    // At 96 some of those edges pass cells by across a seam between bricks: their
    // vertices go to the cell across once the pieces are welded (0.35 of a cell while
    // they stayed held), the same on any number of threads.
    const MeshResult fine = dual_mesh(f, cube_box(1.0), 96);
    expect_sound(fine, 2);
    EXPECT_LT(worst_deviation(f, fine), 1e-3);
    for (int threads : {1, 4})
        EXPECT_TRUE(test::same_mesh(fine.mesh, dual_mesh(f, cube_box(1.0), 96, threads).mesh)) << threads;
    MeshOptions o;
    o.box = cube_box(1.0);
    o.resolution = 48;
    o.method = MeshMethod::cubes;
    const MeshResult cubes = mesh_tape(f.tape, o);
    // Marching cubes bevels every edge by half a cell.
    EXPECT_LT(share_within(f, cubes, 1e-3), 0.95);
    EXPECT_GT(worst_deviation(f, cubes), 0.45);
}

glm::dmat3 turning(glm::dvec3 axis, double degrees) {
    return glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::normalize(axis)));
}

// imp mesh's own box for rotated_cube(0.5, ...) turned by `turn`: its bounds padded by
// two cells, a cell being the longest side over `resolution`.
MeshOptions own_box_of_turned_cube(const glm::dmat3& turn, int resolution) {
    glm::dvec3 extent(0.0);
    for (int a = 0; a < 3; ++a)
        for (int k = 0; k < 3; ++k) extent[a] += 0.5 * std::fabs(turn[k][a]);
    MeshOptions o;
    o.cell_size = 2.0 * std::max({extent.x, extent.y, extent.z}) / resolution;
    o.box = Bounds::box(-extent - 2.0 * o.cell_size, extent + 2.0 * o.cell_size);
    o.method = MeshMethod::dual;
    return o;
}

TEST(DualMesher, CornersOnAGridPlaneAreKept) {
    // imp mesh's own box is the shape's bounds padded by two cells, so grid planes pass
    // through the turned box's highest and lowest corners. No cell there sees all
    // three of a corner's faces: each edge kept its vertices, and the corner was cut
    // by a quarter of a cell. The planes of the cells around meet at it. (And the quads
    // with three vertices on an edge split so that none is a triangle of no area; and
    // at 64 a held vertex whose edge point lies by the vertex already on that edge
    // takes the edge's point nearest its own place, where it stayed held, 0.09 of a
    // cell off.)
    const glm::dvec3 axis(1.0, 1.0, 0.0);
    const Field f = rotated_cube(0.5, axis, 30.0);
    const glm::dmat3 turn = turning(axis, 30.0);
    for (const int resolution : {48, 64, 100}) {
        SCOPED_TRACE(resolution);
        const MeshOptions o = own_box_of_turned_cube(turn, resolution);
        const MeshResult r = mesh_tape(f.tape, o);
        expect_sound(r, 2);
        EXPECT_LT(worst_deviation(f, r), 1e-3);
        for (const double side : {-0.5, 0.5})
            EXPECT_LT(nearest_vertex(r.mesh, turn * glm::dvec3(-side, side, side)), 1e-3 * o.cell_size);
    }
}

TEST(DualMesher, ACornerAcrossASeamIsKept) {
    // At 80 a corner of this box, on a grid plane, lies in the first cell of the next
    // brick, where the cells around see only some of its faces; the cells of this
    // brick find it, and one vertex goes there once the pieces are welded.
    const glm::dvec3 axis(1.0, 2.0, 3.0);
    const Field f = rotated_cube(0.5, axis, 37.0);
    const MeshResult r = mesh_tape(f.tape, own_box_of_turned_cube(turning(axis, 37.0), 80));
    expect_sound(r, 2);
    EXPECT_LT(worst_deviation(f, r), 1e-3);
}

// The turned box as box(1).rotate(axis, degrees) makes it, the field imp mesh meshes: an
// exact distance, where rotated_cube's is its faces' maximum, and the meshes differ.
Field library_turned_box(glm::dvec3 axis, double degrees) {
    return field_of(rotate_shape(make_box(std::make_shared<Graph>(), glm::dvec3(1.0)), axis, degrees));
}

struct Turn {
    glm::dvec3 axis;
    double degrees;
    int resolution;
};

MeshResult mesh_in_own_box(const Field& f, const Turn& t) {
    return mesh_tape(f.tape, own_box_of_turned_cube(turning(t.axis, t.degrees), t.resolution));
}

// Each turned box, in imp mesh's own box, sound and within 1e-3 of a cell everywhere.
void expect_exact(std::initializer_list<Turn> turns) {
    for (const Turn& t : turns) {
        SCOPED_TRACE(t.resolution);
        const Field f = library_turned_box(t.axis, t.degrees);
        const MeshResult r = mesh_in_own_box(f, t);
        expect_sound(r, 2);
        EXPECT_LT(worst_deviation_dense(f, r), 1e-3);
    }
}

TEST(DualMesher, TwoVerticesCloseOnAnEdgeMakeNoFold) {
    // Where an edge crosses a grid plane at a shallow angle, the cells on either side
    // both fit their vertex by the crossing, close together on the edge, in a quad with
    // a third vertex on it: both splits leave a sliver, and the one of the three
    // vertices on the edge folds, which sent them off it (0.054 of a cell at 40 for the
    // first turn, 0.30 at 94 for the second).
    expect_exact({Turn{{1.0, 1.0, 0.0}, 30.0, 40}, Turn{{1.0, 2.0, 3.0}, 37.0, 94}});
}

TEST(DualMesher, AVertexMovedAcrossASeamLeavesNoSliver) {
    // At 74 a vertex held at its brick's side goes to the edge across the seam after
    // its brick split its quads: one of them, split for its held place, became three
    // vertices on the edge, a triangle of no area that folds, and the untangling sent
    // them off the edge (0.33 of a cell). Its diagonal flips.
    expect_exact({Turn{{1.0, 2.0, 3.0}, 37.0, 74}});
}

TEST(DualMesher, ABorrowerAcrossASeamTriesASecondPlace) {
    // A held vertex by two seams whose edge point, across them, lies by the vertex
    // already on the edge there takes the edge's point nearest its own place, as a
    // borrower within a brick does (0.10 of a cell at 134 while it stayed held, 0.005
    // at 110).
    expect_exact({Turn{{1.0, 1.0, 0.0}, 30.0, 134}, Turn{{1.0, 1.0, 0.0}, 30.0, 110}});
}

TEST(DualMesher, ABorrowerWithinABrickTriesASecondPlaceAcrossASeam) {
    // A borrower within a brick that gives its cell back, because its edge point lies
    // by the vertex already on the edge there, tries the edge's point nearest its own
    // place once the pieces are welded, where that lies across a seam (0.065 and 0.084
    // of a cell while it stayed held).
    expect_exact({Turn{{1.0, 2.0, 3.0}, 37.0, 110}, Turn{{1.0, 1.0, 0.0}, 30.0, 118}});
}

TEST(DualMesher, ACellBesideATakenCornerPutsItsVertexOnAnEdge) {
    // A cell that sees a corner's three faces while the corner lies in the cell beside
    // (across a seam here), which has its vertex, puts its own on one of the corner's
    // edges through it. Where that edge's point nearest the crossings' mean lay beyond
    // the cell, none was taken, and the vertex stayed on a face by the corner, where
    // its triangles folded and went back to their mean (0.20 of a cell at both).
    expect_exact({Turn{{1.0, 1.0, 0.0}, 30.0, 62}, Turn{{1.0, 1.0, 0.0}, 30.0, 142}});
}

TEST(DualMesher, AFitInItsCellsMarginGoesOntoTheCrease) {
    // An edge that runs along a grid line or plane, within the 2e-4-cell margin a
    // vertex keeps inside its cell, left the vertex that far off it, and its triangles
    // up to 0.0017 of a cell (at 90 for the first turn, 64 in [-1, 1]^3 for the second).
    expect_exact({Turn{{1.0, 1.0, 0.0}, 30.0, 90}, Turn{{1.0, 1.0, 0.0}, 30.0, 32}});
    const Field f = library_turned_box({1.0, 2.0, 3.0}, 37.0);
    const MeshResult r = dual_mesh(f, cube_box(1.0), 64);
    expect_sound(r, 2);
    EXPECT_LT(worst_deviation_dense(f, r), 1e-3);
}

TEST(DualMesher, AnEdgeMissingItsCellByAHairIsBorrowed) {
    // At 66 the first turn's edge passes a cell that sees both its faces a thousandth
    // of a cell beyond the cell's corner. The fit held there was let stay, its planes'
    // mean square distance being under the borrowers' threshold, while their sum was
    // over it, and its triangles cut the edge by 0.0013 of a cell.
    expect_exact({Turn{{1.0, 1.0, 0.0}, 30.0, 66}});
}

TEST(DualMesher, AnEdgeCuttingACellsCornerOffIsTakenInsideTheVertexBox) {
    // At 98 the second turn's edge cuts a corner off a cell that sees both its faces,
    // running through the cell for a hundredth of a cell. The fit held where the edge
    // leaves, clamped into the vertex box, was off the edge, and the fan to the three
    // crossings close by folded: the vertex went to its crossings in the cell's face,
    // 0.015 of a cell off the edge, and its triangles cut the edge by 0.013 of a cell
    // (0.011 at 146, where the crossings lie up to 0.22 of a cell from the point).
    // The edge's point inside the vertex box is exact.
    expect_exact({Turn{{1.0, 2.0, 3.0}, 37.0, 98}, Turn{{1.0, 2.0, 3.0}, 37.0, 146}});
}

TEST(DualMesher, AFlatQuadSplitsByFacingNotRounding) {
    // A quad in one face of the first turn at 85, by its corner, has a corner off the
    // diagonal beyond it: one split folds over. Both splits lie in the face, so both
    // pass as near the crossing but for the floats' rounding, which chose the fold; the
    // untangling sent its vertices back, and the triangles cut the corner's edges by
    // 0.34 of a cell. Within that rounding the split goes by facing.
    expect_exact({Turn{{1.0, 1.0, 0.0}, 30.0, 85}});
}

TEST(DualMesher, AnEdgeWithinFloatsReachOfItsPlanesLineIsBorrowed) {
    // At 159 the second turn's edge passes a cell by, and the point of its planes' line
    // in the cell beside was 1.45e-5 of a cell off the surface, over float's reach
    // there (1.38e-5): the borrow was refused, and the held vertex's triangles cut the
    // edge by 0.034 of a cell. A point within 1e-4 of a cell of the surface takes a
    // Newton step onto it.
    expect_exact({Turn{{1.0, 2.0, 3.0}, 37.0, 159}});
}

TEST(DualMesher, ACornerOnACellsSideIsTheCellsOwn) {
    // At 149 the second turn's lowest corner lies on the grid plane x = 2, on the side
    // of a cell that sees its three faces, with no surface across. Held by rounding,
    // the fit went to an edge's point 0.0064 of a cell from the corner (taking the
    // corner, it came within 0.05 of a cell of the vertex beside and was given back),
    // and its triangles cut the corner by 0.0058 of a cell.
    expect_exact({Turn{{1.0, 2.0, 3.0}, 37.0, 149}});
}

TEST(DualMesher, AnEdgeOnAGridPlaneIsBorrowed) {
    // A held fit's edge point that lies on a grid plane falls in the margin between
    // the two cells' vertex boxes there, and the vertex stayed held: in [-1, 1]^3 at
    // 80 the first turn's edges cross z = +-0.7 (0.17 of a cell); at 72 in its own box
    // the second turn's lowest corner is on one (0.11).
    const Field first = library_turned_box({1.0, 1.0, 0.0}, 30.0);
    const MeshResult r = dual_mesh(first, cube_box(1.0), 80);
    expect_sound(r, 2);
    EXPECT_LT(worst_deviation(first, r), 1e-3);
    expect_exact({Turn{{1.0, 2.0, 3.0}, 37.0, 72}});
}

TEST(DualMesher, ACreasePassingTwoCellsByIsJoinedAlong) {
    // Where an edge passes by two cells side by side, each of which sees one of its
    // faces, the mesh edge between their vertices crosses it, and the two triangles on
    // that edge cut it (0.39 of a cell at 58, 0.25 at 126); it flips to join their
    // corners on the crease.
    expect_exact({Turn{{1.0, 2.0, 3.0}, 37.0, 58}, Turn{{1.0, 2.0, 3.0}, 37.0, 126}});
}

TEST(DualMesher, AnEdgeGrazingACellFaceKeepsItsSheetsApart) {
    // At 64 an edge passes a third of a cell below a cell face that sees both of its
    // faces, with the face's two outside corners diagonal. Joined across the face, as
    // a fixed rule would join them, the two sheets shared one vertex, 0.34 of a cell
    // off the edge; the field at the face's centre says the inside joins there. And
    // where the edge runs through three of a quad's four cells, the quad splits so that
    // its three vertices on the edge make no fold (which sent them off the edge).
    const Field f = rotated_cube(0.5, {1.0, 1.0, 0.0}, 30.0);
    const MeshResult r = dual_mesh(f, cube_box(1.0), 64);
    expect_sound(r, 2);
    EXPECT_LT(worst_deviation(f, r), 0.3);
    EXPECT_EQ(r.stats.vertices_untangled, 0u);
    EXPECT_GT(share_within(f, r, 1e-3), 0.99);
}

TEST(DualMesher, RimsOnAGridPlaneKeepTheirVertices) {
    // In [-1.05, 1.05]^3 at 112 the box's faces lie on grid planes, and so do the
    // holes' rims there. The edges in those planes cross the surface at their grid
    // points, and the fan over such crossings, edge-on, took the fit on the rim for a
    // fold: the cell's vertex went to its crossings' mean, a quarter of a cell below.
    const Field f = pierced_ball();
    const MeshResult r = dual_mesh(f, cube_box(1.05), 112);
    expect_sound(r, -8);
    EXPECT_LT(worst_deviation(f, r), 0.03);
}

TEST(DualMesher, ACurvedRimOnAGridPlaneKeepsItsVertices) {
    // lab_quadrics' hyperboloid in box(2), at a cell of 1/16: the box's top lies on a
    // grid plane, and so does the rim where the hyperboloid meets it. A cell beside
    // the rim holds its fit at its corner, and the rim's point on the planes' line,
    // in the cell beside, misses the curved rim by a few thousandths of a cell: Newton
    // steps kept in that cell meet the rim (0.98 of a cell without them, by this
    // measure, which for a quadric is not a distance).
    const auto g = std::make_shared<Graph>();
    const Field f =
        field_of(shape_intersection(scale_shape(make_hyperboloid(g), glm::dvec3(0.5)), make_box(g, glm::dvec3(2.0))));
    const MeshResult r = dual_mesh_in_cells(f, 1.125, 0.0625);
    expect_sound(r, 2);
    EXPECT_LT(worst_deviation(f, r), 0.5);
    // At resolution 96 (a cell of 1/48) the line's point nearest the mean lies in the
    // margin beside the face, a hair inside it, where the only gradient is the face's:
    // a step along the face has nothing left, and a step onto it finds the rim there
    // (0.78 of a cell when such points gave up).
    const MeshResult fine = dual_mesh_in_cells(f, 50.0 / 48.0, 1.0 / 48.0);
    expect_sound(fine, 2);
    EXPECT_LT(worst_deviation(f, fine), 0.1);
}

TEST(DualMesher, ARimThatLeavesItsPlanesLineIsFoundFromTheCellBeside) {
    // lab_quadrics' cone in box(2), in the bounds `imp mesh` gives it at resolution
    // 64: the box's top and bottom lie on grid planes, and so do the rims where the
    // cone meets them, at 45 degrees. The solid's wedge there is thinner than a cell
    // and takes no grid point, so the cells inside the rim hold their fits at their
    // corners. Newton steps from the planes' line onto the rim, clamped to the cell
    // beside, lost half their way at each step and ran out; from the line's point
    // nearest the mean, two cells off where the line runs past the rim, the rim was
    // out of reach. Their triangles cut the rim by half a cell (0.96 by this measure,
    // which for a quadric is not a distance).
    // At resolution 48 the cell is 1/24 and the planes' coordinates are not exact in
    // binary: the box's faces came out a rounding error inside them, and were meshed
    // from the cells below the top plane as well as above, where the rim's borrowers
    // lie (336 triangles over a tenth of a cell); values within that rounding are 0.
    const auto g = std::make_shared<Graph>();
    const Field f = field_of(shape_intersection(make_cone(g), make_box(g, glm::dvec3(2.0))));
    for (const auto& [half, cell] : {std::pair{1.0625, 1.0 / 32.0}, std::pair{26.0 / 24.0, 1.0 / 24.0}}) {
        SCOPED_TRACE(cell);
        const MeshResult r = dual_mesh_in_cells(f, half, cell);
        expect_sound(r, 4);
        // The triangles within two cells of a rim's plane.
        std::size_t near_rim = 0;
        const double worst = worst_deviation_dense(f, r, [&, cell = cell](glm::dvec3 centroid) {
            const bool near = std::fabs(centroid.z) >= 1.0 - 2.0 * cell;
            near_rim += near ? 1 : 0;
            return near;
        });
        EXPECT_GT(near_rim, 1000u);
        EXPECT_LT(worst, 1e-2);
    }
}

TEST(DualMesher, PiercedBallKeepsItsRims) {
    // Genus 5. Curved faces stray by their chords (about c^2 / 8R, a hundredth of a
    // cell here); the rims, where marching cubes cuts half a cell, stay close.
    const Field f = pierced_ball();
    const MeshResult r = dual_mesh(f, cube_box(1.05), 48);
    expect_sound(r, -8);
    MeshOptions o;
    o.box = cube_box(1.05);
    o.resolution = 48;
    o.method = MeshMethod::cubes;
    const double cubes = worst_deviation(f, mesh_tape(f.tape, o));
    const double dual = worst_deviation(f, r);
    EXPECT_GT(cubes, 0.3);
    EXPECT_LT(dual, 0.5 * cubes);
    // At 64 the rims' quads have three vertices on a rim: split the other way, they
    // folded into a triangle of no area and cut the rim by a fifth of a cell.
    EXPECT_LT(worst_deviation(f, dual_mesh(f, cube_box(1.05), 64)), 0.05);
}

TEST(DualMesher, VerticesAlongACurvedCreaseStayOnIt) {
    // Where two bores meet (a curved sharp crease), a quad can have three vertices on
    // the crease, a triangle of quality about 0.02: its facing says nothing, and taken
    // for a fold it sent those vertices off the crease, whose triangles then cut it by
    // a quarter of a cell (the cells of `imp mesh --cell 0.0201` on this part).
    const Field f = pierced_ball();
    MeshOptions o;
    o.box = cube_box(0.7902);
    o.cell_size = 0.0201;
    const MeshResult r = mesh_tape(f.tape, o);
    expect_sound(r, -8);
    EXPECT_LT(worst_deviation(f, r), 0.05);
}

TEST(DualMesher, ACreaseOnAGridPlaneIsKept) {
    // Two unioned spheres meet in a circle in the plane x = 0, a grid plane: neither
    // cell beside it holds both spheres' crossings but for those in the plane itself,
    // and where the fit misses the circle the vertex goes between those. (Before, the
    // cells on either side fitted their own sphere and bridged the groove by a third of
    // a cell.) Not yet exact: an eighth of a cell at worst here.
    Field f;
    Graph& g = *f.graph;
    f.root = g.min(test::sphere_node(g, {-0.5, 0.0, 0.0}, 1.0), test::sphere_node(g, {0.5, 0.0, 0.0}, 1.0));
    f.compile();
    const MeshResult r = dual_mesh(f, cube_box(2.0), 64);
    expect_sound(r, 2);
    EXPECT_LT(worst_deviation(f, r), 0.13);
}

TEST(DualMesher, TorusAndSphereAreClosed) {
    expect_sound(dual_mesh(test::torus(1.0, 0.35), Bounds::box({-1.5, -1.5, -0.5}, {1.5, 1.5, 0.5}), 40), 0);
    expect_sound(dual_mesh(test::sphere(0.8, {0.1, -0.05, 0.02}), cube_box(1.0), 33), 2);
}

TEST(DualMesher, ThinWallsAndCloseSheetsStayApart) {
    // A wall a third of a cell thick, and two slabs a third of a cell apart: cells that
    // hold two sheets get a vertex for each.
    const double cell = 2.0 / 32;
    // Grid planes lie at multiples of the cell: each wall and gap holds one.
    for (double shift : {0.0, 0.1 * cell, -0.15 * cell}) {
        SCOPED_TRACE(shift);
        Field wall;
        wall.root = inside_cube(*wall.graph, slab_node(*wall.graph, shift, cell / 3), 0.8);
        wall.compile();
        expect_sound(dual_mesh(wall, cube_box(1.0), 32), 2);

        Field pair;
        Graph& g = *pair.graph;
        const NodeId a = slab_node(g, shift - 0.25, 0.5 - cell / 3);
        const NodeId b = slab_node(g, shift + 0.25, 0.5 - cell / 3);
        pair.root = inside_cube(g, g.min(a, b), 0.8);
        pair.compile();
        expect_sound(dual_mesh(pair, cube_box(1.0), 32), 4);
    }
}

// The bench's gyroid in a ball of radius 3: curved creases where the two meet.
Field gyroid_ball() {
    Field f;
    Graph& g = *f.graph;
    auto s = [&](NodeId p) { return g.unary(Op::Sin, g.mul(p, g.constant(2.0))); };
    auto c = [&](NodeId p) { return g.unary(Op::Cos, g.mul(p, g.constant(2.0))); };
    const NodeId gyroid = g.add(g.add(g.mul(s(g.x()), c(g.y())), g.mul(s(g.y()), c(g.z()))), g.mul(s(g.z()), c(g.x())));
    f.root = g.max(gyroid, test::sphere_node(g, glm::dvec3(0.0), 3.0));
    f.compile();
    return f;
}

// A gyroid shell in a ball: thin curved walls meeting a skin.
Field gyroid_lattice() {
    Field f;
    Graph& g = *f.graph;
    auto wave = [&](NodeId p, double phase) { return g.unary(Op::Sin, g.add(g.mul(p, g.constant(6.0)), g.constant(phase))); };
    auto cosine = [&](NodeId p) { return wave(p, std::acos(0.0)); };
    const NodeId gyroid = g.add(g.add(g.mul(wave(g.x(), 0.0), cosine(g.y())), g.mul(wave(g.y(), 0.0), cosine(g.z()))),
                                g.mul(wave(g.z(), 0.0), cosine(g.x())));
    const NodeId shell = g.sub(g.abs(gyroid), g.constant(0.4));
    f.root = g.max(g.mul(shell, g.constant(1.0 / 6.0)), test::sphere_node(g, glm::dvec3(0.0), 1.0));
    f.compile();
    return f;
}

TEST(DualMesher, GyroidLatticeIsClosed) {
    const Field f = gyroid_lattice();
    const MeshResult r = dual_mesh(f, cube_box(1.1), 44);
    const TopologyReport t = analyze_topology(r.mesh);
    EXPECT_GT(r.mesh.triangle_count(), 10000u);
    expect_sound(r, t.euler_characteristic);
    EXPECT_LT(t.euler_characteristic, -10) << "a lattice has many handles";
}

TEST(DualMesher, AGyroidMeetingItsSkinMakesNoSpecks) {
    // Where the gyroid's walls meet the ball at a shallow angle, faces with two
    // diagonal inside corners hold a thin wedge of solid. Kept apart there, the inside
    // corners left single grid points outside enclosed: three specks of 12 triangles.
    const Field f = gyroid_ball();
    const MeshResult r = dual_mesh(f, cube_box(3.2), 96);
    const TopologyReport t = analyze_topology(r.mesh);
    EXPECT_EQ(t.components, 1u) << describe(t);
    expect_sound(r, -24);
    EXPECT_LT(worst_deviation(f, r), 0.8);
}

TEST(DualMesher, SameMeshOnOneTwoAndFourThreads) {
    const Field f = pierced_ball();
    const MeshResult one = dual_mesh(f, cube_box(1.05), 40, 1);
    for (int threads : {2, 4}) {
        const MeshResult other = dual_mesh(f, cube_box(1.05), 40, threads);
        EXPECT_TRUE(test::same_mesh(one.mesh, other.mesh)) << threads;
    }
}

TEST(DualMesher, BrickSizeDoesNotChangeTheSurface) {
    // Faces inside bricks and across them are made alike: the same triangles, in
    // another order.
    const Field f = pierced_ball();
    std::vector<std::size_t> triangles;
    for (int brick : {3, 7, 16, 64}) {
        MeshOptions o;
        o.box = cube_box(1.05);
        o.resolution = 30;
        o.brick_cells = brick;
        const MeshResult r = mesh_tape(f.tape, o);
        expect_sound(r, -8);
        triangles.push_back(r.mesh.triangle_count());
    }
    for (std::size_t n : triangles) EXPECT_EQ(n, triangles[0]);
}

// Unions of 30 to 90 small spheres, 1 to 4 cells in radius: creases the cells resolve
// poorly, near-touches, gaps under a cell. The fits once made crossing triangles in a
// third of such meshes; the untangling (dual_untangle.hpp) moves their vertices back.
TEST(DualMesher, SmallSphereCloudsHaveNoCrossingTriangles) {
    std::size_t untangled = 0;
    for (unsigned seed = 1; seed <= 12; ++seed) {
        const int count = 30 + 30 * int(seed % 3);
        const int resolution = 64 + 7 * int(seed % 4);
        SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(count) + " spheres at " +
                     std::to_string(resolution));
        const MeshResult r = dual_mesh(test::sphere_cloud(count, seed), cube_box(1.1), resolution);
        const TopologyReport t = analyze_topology(r.mesh);
        expect_sound(r, t.euler_characteristic);
        EXPECT_EQ(r.stats.crossings_left, 0u);
        untangled += r.stats.vertices_untangled;
    }
    EXPECT_GT(untangled, 0u) << "the clouds no longer need the untangling: find ones that do";
}

TEST(DualMesher, UntanglingIsTheSameOnOneTwoAndFourThreads) {
    const Field f = test::sphere_cloud(90, 4);
    const MeshResult one = dual_mesh(f, cube_box(1.1), 80, 1);
    EXPECT_GT(one.stats.vertices_untangled, 0u) << "pick a cloud the untangling moves vertices of";
    for (int threads : {2, 4}) {
        const MeshResult other = dual_mesh(f, cube_box(1.1), 80, threads);
        EXPECT_EQ(other.stats.vertices_untangled, one.stats.vertices_untangled) << threads;
        EXPECT_TRUE(test::same_mesh(one.mesh, other.mesh)) << threads;
    }
}

// Cells merged into blocks where the surface is flat or gently curved (dual_merge.hpp).


TEST(MergedCells, BoxFacesMergeWhileEdgesAndCornersStayExact) {
    const Field f = test::cube(1.0);
    const MeshResult uniform = dual_mesh(f, cube_box(1.3), 64);
    for (double cells : {0.05, 0.5}) {
        SCOPED_TRACE(cells);
        const MeshResult r = merged_mesh(f, cube_box(1.3), 64, cells);
        expect_sound(r, 2);
        EXPECT_LT(r.mesh.triangle_count() * 2, uniform.mesh.triangle_count());
        // A face crosses 4 cells of a block of 2, 16 of one of 4 and 64 of one of 8:
        // most of it lies in the larger ones.
        EXPECT_GT(r.stats.cells_merged, 6u * r.stats.merged_vertices);
        EXPECT_LT(worst_deviation(f, r), 1e-3);
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 corner(c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, c & 4 ? 1.0 : -1.0);
            EXPECT_LT(nearest_vertex(r.mesh, corner), 1e-6) << c;
        }
    }
}

TEST(MergedCells, NoPointStraysFartherThanTheToleranceOrTheUniformMesh) {
    // Where the uniform mesh itself strays (a box edge grazing a cell, chords of a
    // crease), merging must not make it worse; elsewhere it keeps within the tolerance.
    struct Case {
        const char* name;
        Field field;
        Bounds box;
        int resolution;
    };
    std::vector<Case> cases;
    cases.push_back({"sphere", test::sphere(0.8, {0.1, -0.05, 0.02}), cube_box(1.0), 80});
    cases.push_back({"torus", test::torus(1.0, 0.35), Bounds::box({-1.5, -1.5, -0.5}, {1.5, 1.5, 0.5}), 90});
    cases.push_back({"two spheres", test::two_spheres(test::Csg::Union), Bounds::box({-1.7, -1.1, -1.1}, {1.7, 1.1, 1.1}), 120});
    cases.push_back({"pierced ball", pierced_ball(), cube_box(1.05), 64});
    cases.push_back({"rotated box", rotated_cube(0.5, {1.0, 1.0, 0.0}, 30.0), cube_box(1.0), 64});
    cases.push_back({"gyroid ball", gyroid_ball(), cube_box(3.2), 128});
    for (const Case& c : cases) {
        const MeshResult uniform = dual_mesh(c.field, c.box, c.resolution);
        const double uniform_worst = worst_deviation(c.field, uniform);
        for (double cells : {0.05, 0.2}) {
            SCOPED_TRACE(std::string(c.name) + " within " + std::to_string(cells));
            const MeshResult r = merged_mesh(c.field, c.box, c.resolution, cells);
            EXPECT_LT(r.mesh.triangle_count(), uniform.mesh.triangle_count());
            EXPECT_LE(worst_deviation(c.field, r), std::max(cells, uniform_worst * 1.0001));
        }
    }
}

TEST(MergedCells, EveryShapeStaysAClosedManifoldWithoutCrossings) {
    for (double cells : {0.05, 0.5}) {
        SCOPED_TRACE(cells);
        expect_sound(merged_mesh(test::torus(1.0, 0.35), Bounds::box({-1.5, -1.5, -0.5}, {1.5, 1.5, 0.5}), 60, cells), 0);
        expect_sound(merged_mesh(pierced_ball(), cube_box(1.05), 48, cells), -8);
        expect_sound(merged_mesh(rotated_cube(0.5, {1.0, 1.0, 0.0}, 30.0), cube_box(1.0), 48, cells), 2);
        expect_sound(merged_mesh(test::two_spheres(test::Csg::Difference), cube_box(1.7), 64, cells), 2);
        const double cell = 2.0 / 48;
        for (double shift : {0.0, 0.1 * cell}) {
            Field wall;
            wall.root = inside_cube(*wall.graph, slab_node(*wall.graph, shift, cell / 3), 0.8);
            wall.compile();
            expect_sound(merged_mesh(wall, cube_box(1.0), 48, cells), 2);
            Field pair;
            Graph& g = *pair.graph;
            pair.root = inside_cube(g, g.min(slab_node(g, shift - 0.25, 0.5 - cell / 3), slab_node(g, shift + 0.25, 0.5 - cell / 3)), 0.8);
            pair.compile();
            expect_sound(merged_mesh(pair, cube_box(1.0), 48, cells), 4);
        }
        const MeshResult lattice = merged_mesh(gyroid_lattice(), cube_box(1.1), 60, cells);
        const TopologyReport t = analyze_topology(dual_mesh(gyroid_lattice(), cube_box(1.1), 60).mesh);
        expect_sound(lattice, t.euler_characteristic);
        for (unsigned seed : {2u, 5u}) {
            const Field cloud = test::sphere_cloud(60, seed);
            const long long chi = analyze_topology(dual_mesh(cloud, cube_box(1.1), 72).mesh).euler_characteristic;
            expect_sound(merged_mesh(cloud, cube_box(1.1), 72, cells), chi);
        }
    }
}

TEST(MergedCells, AnyBrickSizeAndACapKeepTheMeshSound) {
    // Bricks of 7 leave blocks of 4 at most, bricks of 64 blocks of 16; a cap closes the
    // shape on the box's faces, where no cell merges.
    const Field f = pierced_ball();
    for (int brick : {7, 16, 64}) {
        SCOPED_TRACE(brick);
        MeshOptions o;
        o.box = cube_box(1.05);
        o.resolution = 70;
        o.brick_cells = brick;
        o.merge_tolerance = 0.2 * 2.1 / 70;
        const MeshResult r = mesh_tape(f.tape, o);
        expect_sound(r, -8);
        EXPECT_GT(r.stats.cells_merged, 1000u);
        EXPECT_LE(worst_deviation(f, r), std::max(0.2, worst_deviation(f, dual_mesh(f, cube_box(1.05), 70))));
    }
    MeshOptions capped;
    capped.box = cube_box(0.6);
    capped.resolution = 48;
    capped.cap = true;
    capped.merge_tolerance = 0.2 * 1.2 / 48;
    const MeshResult r = mesh_tape(test::sphere(1.0).tape, capped);
    expect_sound(r, 2);
    EXPECT_GT(r.stats.cells_merged, 0u);
}

TEST(MergedCells, SameMeshOnOneTwoAndFourThreads) {
    const Field f = pierced_ball();
    const MeshResult one = merged_mesh(f, cube_box(1.05), 56, 0.2, 1);
    EXPECT_GT(one.stats.cells_merged, 1000u);
    for (int threads : {2, 4}) {
        const MeshResult other = merged_mesh(f, cube_box(1.05), 56, 0.2, threads);
        EXPECT_TRUE(test::same_mesh(one.mesh, other.mesh)) << threads;
    }
}

TEST(MergedCells, ToleranceZeroKeepsTheUniformMesh) {
    const Field f = pierced_ball();
    const MeshResult merged = merged_mesh(f, cube_box(1.05), 40, 0.0);
    EXPECT_EQ(merged.stats.cells_merged, 0u);
    EXPECT_TRUE(test::same_mesh(merged.mesh, dual_mesh(f, cube_box(1.05), 40).mesh));
}

}  // namespace
}  // namespace imp
