// Every domain operation, profile CSG operator and profile solid meshes to a closed,
// outward-facing 2-manifold with the Euler characteristic of what it makes, and
// interval pruning (with the tape simplified per box) gives exactly the brute-force
// mesh on a small grid.

#include <gtest/gtest.h>

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "field/shapes.hpp"
#include "mesh/mesher.hpp"
#include "mesh/topology.hpp"
#include "tape/tape.hpp"

namespace imp {
namespace {

struct Case {
    std::string name;
    std::function<Shape(std::shared_ptr<Graph>)> make;
    long long euler;   // 2 per sphere-like component, 0 per ring, -2 per extra hole
};

// So that test listings (and ctest's names) show the case's name, not its bytes.
void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

std::vector<glm::dvec2> vase_outline() {
    return {{0, 0}, {0.8, 0}, {1.0, 0.4}, {0.7, 1.4}, {0.9, 2.0}, {0.8, 2.0}, {0.6, 1.4}, {0.85, 0.45}, {0.7, 0.1}, {0, 0.1}};
}

const std::vector<Case>& cases() {
    static const std::vector<Case> all = {
        {"twist", [](auto g) { return twist_shape(make_box(g, {1, 1, 3}), 60); }, 2},
        {"twist_about_x", [](auto g) { return twist_shape(make_box(g, {3, 1, 0.6}), 50, {1, 0, 0}); }, 2},
        {"bend", [](auto g) { return bend_shape(make_box(g, {4, 1, 0.4}), 40); }, 2},
        {"bend_down", [](auto g) { return bend_shape(make_torus(g, 1.0, 0.3), -30); }, 0},
        {"taper", [](auto g) { return taper_shape(make_capped_cylinder(g, 1, 3), -0.2); }, 2},
        {"finite_repeat", [](auto g) { return repeat_shape(make_sphere(g, 0.3), {1, 1, 0}, {3, 2, 1}); }, 12},
        {"endless_repeat_cut",
         [](auto g) { return shape_intersection(repeat_shape(make_sphere(g, 0.3), {1, 1, 1}), make_box(g, glm::dvec3(2.9))); },
         54},
        {"polar_array", [](auto g) { return polar_array_shape(make_sphere(g, 0.3, {2, 0, 0}), 8); }, 16},
        {"polar_array_of_rings",
         [](auto g) { return polar_array_shape(move_shape(make_torus(g, 0.3, 0.08), {1.5, 0, 0}), 5); }, 0},
        {"symmetric", [](auto g) { return symmetric_shape(make_sphere(g, 0.5, {1, 0, 0}), {1, 0, 0}); }, 4},
        {"elongate", [](auto g) { return elongate_shape(make_torus(g, 1.0, 0.3), {1, 0, 0}); }, 0},
        {"morph", [](auto g) { return morph_shapes(make_sphere(g, 1), make_box(g, glm::dvec3(1.6)), 0.5); }, 2},
        {"round_union",
         [](auto g) { return shape_round_union(make_box(g, {2, 2, 0.5}), make_capped_cylinder(g, 0.4, 2), 0.2); }, 2},
        {"chamfer_union",
         [](auto g) { return shape_chamfer_union(make_box(g, {2, 2, 0.5}), make_capped_cylinder(g, 0.4, 2), 0.2); }, 2},
        {"round_intersection",
         [](auto g) { return shape_round_intersection(make_box(g, glm::dvec3(2)), make_sphere(g, 1.3), 0.2); }, 2},
        {"chamfer_intersection",
         [](auto g) { return shape_chamfer_intersection(make_box(g, glm::dvec3(2)), make_sphere(g, 1.3), 0.2); }, 2},
        {"round_difference",
         [](auto g) { return shape_round_difference(make_box(g, glm::dvec3(2)), make_infinite_cylinder(g, 0.5), 0.15); },
         0},
        {"chamfer_difference",
         [](auto g) { return shape_chamfer_difference(make_box(g, glm::dvec3(2)), make_infinite_cylinder(g, 0.5), 0.15); },
         0},
        {"round_edges", [](auto g) { return round_edges_shape(make_box(g, {1.6, 1.6, 0.6}), 0.2); }, 2},
        {"extrude_polygon",
         [](auto g) {
             const std::vector<glm::dvec2> comb = {{-1.5, -1}, {1.5, -1}, {1.5, 1}, {1, 1}, {1, -0.5}, {0.25, -0.5},
                                                   {0.25, 1}, {-0.25, 1}, {-0.25, -0.5}, {-1, -0.5}, {-1, 1}, {-1.5, 1}};
             return extrude_profile(make_polygon(g, comb), 0.5);
         },
         2},
        {"extrude_ring",
         [](auto g) {
             const Shape ring = shape_difference(make_rect(g, {2, 2}).region, make_circle(g, 0.5).region);
             return extrude_profile({ring}, 1.0);
         },
         0},
        {"extrude_twisted_scaled", [](auto g) { return extrude_profile(make_rect(g, {1, 0.5}, {0.2, 0}), 2, 120, 0.4); }, 2},
        {"extrude_to_a_point", [](auto g) { return extrude_profile(make_circle(g, 1), 1.5, 0, 0); }, 2},
        {"revolve_circle", [](auto g) { return revolve_profile(make_circle(g, 0.25, {1, 0})); }, 0},
        {"revolve_vase", [](auto g) { return revolve_profile(make_polygon(g, vase_outline())); }, 2},
    };
    return all;
}

class ShapeOpsMesh : public ::testing::TestWithParam<Case> {};

// Vertices whose normal (the field's gradient) points against the area-weighted
// normal of their triangles: the field's sign and its gradient disagree there.
std::size_t normals_against_their_triangles(const Mesh& mesh) {
    std::vector<glm::dvec3> area(mesh.positions.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        const std::uint32_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1], c = mesh.indices[3 * t + 2];
        const glm::dvec3 pa(mesh.positions[a]), pb(mesh.positions[b]), pc(mesh.positions[c]);
        const glm::dvec3 n = glm::cross(pb - pa, pc - pa);
        area[a] += n;
        area[b] += n;
        area[c] += n;
    }
    std::size_t against = 0;
    for (std::size_t v = 0; v < area.size(); ++v)
        if (glm::dot(area[v], glm::dvec3(mesh.normals[v])) < 0.0) ++against;
    return against;
}

// The shape's box with a margin, so that there is empty space for pruning to skip.
Bounds mesh_box(const Shape& s, double margin) {
    const glm::dvec3 size = s.bounds.hi - s.bounds.lo;
    return s.bounds.padded(margin * std::max({size.x, size.y, size.z}));
}

TEST_P(ShapeOpsMesh, IsAClosedManifoldOfTheExpectedTopology) {
    const Shape s = GetParam().make(std::make_shared<Graph>());
    ASSERT_TRUE(s.bounds.is_bounded()) << s.bounds.open_axes();
    const Tape tape = Tape::compile(*s.graph, s.node);
    MeshOptions o;
    o.box = mesh_box(s, 0.05);
    o.resolution = 96;
    const MeshResult r = mesh_tape(tape, o);
    const TopologyReport t = analyze_topology(r.mesh);
    EXPECT_TRUE(t.closed_manifold()) << t.summary();
    EXPECT_EQ(t.euler_characteristic, GetParam().euler) << t.summary();
    EXPECT_GT(t.signed_volume, 0.0) << "triangles face inwards";
    EXPECT_EQ(r.stats.fallback_triangulations, 0u);
    EXPECT_EQ(normals_against_their_triangles(r.mesh), 0u);
}

TEST_P(ShapeOpsMesh, PruningGivesTheBruteForceMesh) {
    const Shape s = GetParam().make(std::make_shared<Graph>());
    const Tape tape = Tape::compile(*s.graph, s.node);
    MeshOptions o;
    o.box = mesh_box(s, 0.25);
    o.resolution = 32;
    o.brick_cells = 4;
    o.prune = false;
    const MeshResult brute = mesh_tape(tape, o);
    o.prune = true;
    const MeshResult pruned = mesh_tape(tape, o);
    EXPECT_EQ(brute.mesh.positions, pruned.mesh.positions);
    EXPECT_EQ(brute.mesh.normals, pruned.mesh.normals);
    EXPECT_EQ(brute.mesh.indices, pruned.mesh.indices);
    EXPECT_GT(brute.mesh.triangle_count(), 100u);
    EXPECT_LT(pruned.stats.bricks_sampled, brute.stats.bricks) << "nothing was pruned";
}

INSTANTIATE_TEST_SUITE_P(Operations, ShapeOpsMesh, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
}  // namespace imp
