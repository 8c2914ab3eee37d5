// Meshes as slicers and mesh tools see them: welded by position, not by index. Where
// the surface passes next to grid points (creases, faces on grid planes), marching
// cubes crowds vertices together, and the dual mesher's cells meet at sharp edges;
// neither may leave two vertices closer than 1e-4 of a cell or a triangle smaller
// than 1e-8 of a cell's face, so that a weld by position changes nothing.

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <unordered_map>
#include <utility>

#include <fmt/format.h>

#include "app/mesh_job.hpp"
#include "eval/interpreter.hpp"
#include "mesh/closest_pair.hpp"
#include "mesh/deviation.hpp"
#include "mesh/mesher.hpp"
#include "mesh/topology.hpp"
#include "query/tape_memo.hpp"

namespace imp::cli {
namespace {

struct Case {
    const char* name;
    const char* script;
    double half_box;      // the box [-h, h]^3 to mesh; 0: the mesh job's own box
    int resolution;
    double cell;          // overrides the resolution when > 0
};

// The shapes where crowded vertices were seen: a crease on a grid plane, box faces on
// grid planes, a pierced part, a gyroid.
const Case kCases[] = {
    {"crease_96", "sphere(1) - sphere(1).move(1, 0, 0)", 0.0, 96, 0.0},
    {"crease_100", "sphere(1) - sphere(1).move(1, 0, 0)", 0.0, 100, 0.0},
    {"blended_slab", "smooth_union(box([4, 4, 1]).move(0, 0, 0.5), sphere(2).move(2, 2, 0), 0.125)",
     5.0, 160, 0.0},
    {"pierced_part",
     "(sphere(1) & box(1.5)) - (cylinder(0.5) | cylinder(0.5).rotate_x(90) | cylinder(0.5).rotate_y(90))", 0.0, 0,
     0.021},
    {"gyroid", "gyroid(0.8, 0.08) & sphere(1.2)", 0.0, 96, 0.0},
    {"box_on_grid_planes", "box([2, 2, 2])", 1.5, 48, 0.0},
};

class DisjointSets {
public:
    explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
    std::uint32_t find(std::uint32_t x) {
        while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
        return x;
    }
    void unite(std::uint32_t a, std::uint32_t b) { parent_[find(a)] = find(b); }

private:
    std::vector<std::uint32_t> parent_;
};

// What a slicer does: merge the vertices within `tolerance` of each other (hashed into
// cubes of that size) and drop the triangles that lose a corner.
Mesh welded_by_position(const Mesh& mesh, double tolerance, std::size_t& degenerate) {
    auto cube = [&](glm::vec3 p) { return glm::i64vec3(glm::floor(glm::dvec3(p) / tolerance)); };
    auto key = [](glm::i64vec3 c) {
        return std::uint64_t(c.x) * 0x9E3779B97F4A7C15ull ^ std::uint64_t(c.y) * 0xC2B2AE3D27D4EB4Full ^
               std::uint64_t(c.z) * 0x165667B19E3779F9ull;
    };
    std::unordered_multimap<std::uint64_t, std::uint32_t> cubes;
    for (std::uint32_t v = 0; v < mesh.positions.size(); ++v) cubes.emplace(key(cube(mesh.positions[v])), v);
    DisjointSets sets(mesh.positions.size());
    for (std::uint32_t v = 0; v < mesh.positions.size(); ++v) {
        const glm::i64vec3 c = cube(mesh.positions[v]);
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    const auto [first, last] = cubes.equal_range(key(c + glm::i64vec3(dx, dy, dz)));
                    for (auto it = first; it != last; ++it)
                        if (glm::length(glm::dvec3(mesh.positions[it->second]) - glm::dvec3(mesh.positions[v])) <=
                            tolerance)
                            sets.unite(v, it->second);
                }
    }
    Mesh out = mesh;
    out.indices.clear();
    degenerate = 0;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        const std::uint32_t a = sets.find(mesh.indices[3 * t]), b = sets.find(mesh.indices[3 * t + 1]),
                            c = sets.find(mesh.indices[3 * t + 2]);
        if (a == b || b == c || a == c) {
            ++degenerate;
            continue;
        }
        out.indices.insert(out.indices.end(), {a, b, c});
    }
    return out;
}

class MeshQuality : public ::testing::TestWithParam<Case> {};

TEST_P(MeshQuality, WeldingByPositionChangesNothing) {
    const Case& c = GetParam();
    Interpreter interpreter;
    RunResult run = interpreter.run_source(std::string("<") + c.name + ">", c.script);
    ASSERT_TRUE(run.ok() && run.value && run.value->is_shape());
    const Shape& shape = run.value->as_shape();
    MeshRequest request;
    request.resolution = c.resolution;
    request.cell = c.cell;
    if (c.half_box > 0.0) request.bounds = Bounds::box(glm::dvec3(-c.half_box), glm::dvec3(c.half_box));
    const Tape tape = compile_tape(shape);
    const MeshBox where = choose_mesh_box(shape, tape, request);

    struct Run {
        MeshMethod method;
        int threads;
        bool merged;   // cells merged within the default tolerance, as imp mesh does
    };
    for (const Run& r : {Run{MeshMethod::dual, 1, false}, Run{MeshMethod::dual, 2, false}, Run{MeshMethod::dual, 2, true},
                         Run{MeshMethod::cubes, 1, false}, Run{MeshMethod::cubes, 2, false}}) {
        SCOPED_TRACE(fmt::format("{}{}, {} thread(s)", r.method == MeshMethod::dual ? "dual" : "cubes",
                                 r.merged ? " merged" : "", r.threads));
        MeshOptions options;
        options.method = r.method;
        options.box = where.box;
        options.cell_size = where.cell;
        options.threads = r.threads;
        if (r.merged) options.merge_tolerance = mesh_tolerance(request, where.cell);
        const MeshResult result = mesh_tape(tape, options);
        const Mesh& mesh = result.mesh;
        const double cell = result.stats.cell_size;
        const TopologyReport before = analyze_topology(mesh);
        ASSERT_TRUE(before.closed_manifold()) << before.summary();
        EXPECT_EQ(before.unreferenced_vertices, 0u);

        const ClosestPair pair = closest_vertex_pair(mesh);
        EXPECT_GE(pair.distance, 1e-4 * cell) << "vertices " << pair.a << " and " << pair.b;
        EXPECT_GE(before.smallest_triangle_area, 1e-8 * cell * cell);

        // At slicers' 1e-6 and just under the guaranteed spacing.
        for (double tolerance : {1e-6, 0.99e-4 * cell}) {
            std::size_t degenerate = 0;
            const TopologyReport after = analyze_topology(welded_by_position(mesh, tolerance, degenerate));
            EXPECT_EQ(degenerate, 0u) << "welded at " << tolerance;
            EXPECT_EQ(after.euler_characteristic, before.euler_characteristic) << "welded at " << tolerance;
            EXPECT_TRUE(after.closed_manifold()) << "welded at " << tolerance << ": " << after.summary();
        }
    }
}

// An extruded polygon's side faces and its edges, as a CAD user draws them: a hex head
// and an L-shaped profile wound the other way, off the grid lines and on them. Where a grid edge crosses a face on
// the exact zero of its distance, whose guard has no derivative there, the fit still
// needs the face's normal: without it the vertices slide off the prism's edges and the
// mesh strays by a quarter of a cell.
TEST(ExtrudedPolygons, EdgesAndCornersAreExact) {
    const char* scripts[] = {
        "extrude(polygon([[0.45, 0], [0.225, 0.39], [-0.225, 0.39], [-0.45, 0], [-0.225, -0.39], [0.225, -0.39]]), 0.3)",
        "extrude(polygon([[0.013, 0.007], [0.013, 0.807], [0.263, 0.807], [0.263, 0.257], [0.713, 0.257], "
        "[0.713, 0.007]]), 0.4)",
        // The same L with its edges on grid lines (the box, two cells out, starts on
        // a multiple of the cell): a corner's fit lies on its cell's face, among the
        // crossings there, and is kept a sliver inside.
        "extrude(polygon([[0, 0], [0, 0.8], [0.25, 0.8], [0.25, 0.25], [0.7, 0.25], [0.7, 0]]), 0.4)",
    };
    for (const char* script : scripts) {
        SCOPED_TRACE(script);
        Interpreter interpreter;
        RunResult run = interpreter.run_source("<prism>", script);
        ASSERT_TRUE(run.ok() && run.value && run.value->is_shape());
        const Shape& shape = run.value->as_shape();
        const Tape tape = compile_tape(shape);
        MeshRequest request;
        request.cell = 0.02;
        const MeshBox where = choose_mesh_box(shape, tape, request);
        for (bool merged : {false, true}) {
            SCOPED_TRACE(merged ? "merged" : "uniform");
            MeshOptions options;
            options.box = where.box;
            options.cell_size = where.cell;
            options.vertex_tapes = true;
            if (merged) options.merge_tolerance = mesh_tolerance(request, where.cell);
            const MeshResult result = mesh_tape(tape, options);
            const TopologyReport topology = analyze_topology(result.mesh);
            EXPECT_TRUE(topology.closed_manifold()) << topology.summary();
            EXPECT_EQ(topology.euler_characteristic, 2);
            EXPECT_LT(largest_deviation(result.mesh, tape, result.vertex_tapes), 1e-3 * where.cell);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Shapes, MeshQuality, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace imp::cli
