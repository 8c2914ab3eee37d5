// The dual mesh never passes through itself, by the exact check, on the shapes where
// its fits made triangles cross: small unioned spheres, whose creases the cells
// resolve poorly, and lattices whose thin walls meet a skin. Each was a closed
// manifold already; without the untangling (mesh/dual_untangle.hpp) each has tens to
// hundreds of crossing triangle pairs, and this test fails.

#include <gtest/gtest.h>

#include <string>

#include <fmt/format.h>

#include "app/mesh_job.hpp"
#include "eval/interpreter.hpp"
#include "mesh/closest_pair.hpp"
#include "mesh/mesher.hpp"
#include "mesh/topology.hpp"
#include "query/tape_memo.hpp"
#include "self_intersection.hpp"

namespace imp::cli {
namespace {

struct Case {
    const char* name;
    const char* file;     // under the source tree
    double half_box;      // the box [-h, h]^3 to mesh; 0: the mesh job's own box
    int resolution;       // cells along the longest side
    // How many triangles may face against their corners' normals: the folds of
    // non-fitted vertices are not repaired (-1: not counted).
    int most_folds;
};

const Case kCases[] = {
    {"gyroid_lattice", "examples/gyroid_lattice.imp", 0.0, 128, -1},
    {"chain", "examples/chain.imp", 0.0, 128, -1},
    {"lattice_cube", "examples/lattice_cube.imp", 0.0, 96, 0},
    {"sphere_cloud_128", "bench/sphere_cloud.imp", 1.5, 128, -1},
    {"sphere_cloud_160", "bench/sphere_cloud.imp", 1.5, 160, -1},
};

int folded_triangles(const Mesh& mesh) {
    int folded = 0;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        const std::uint32_t* c = &mesh.indices[3 * t];
        folded += faces_against_normals(mesh.positions[c[0]], mesh.positions[c[1]], mesh.positions[c[2]],
                                        mesh.normals[c[0]], mesh.normals[c[1]], mesh.normals[c[2]]) ? 1 : 0;
    }
    return folded;
}

class UntangledMesh : public ::testing::TestWithParam<Case> {};

TEST_P(UntangledMesh, NoTrianglePassesThroughAnother) {
    const Case& c = GetParam();
    Interpreter interpreter;
    RunResult run = interpreter.run_file(std::string(IMP_SOURCE_DIR) + "/" + c.file);
    ASSERT_TRUE(run.ok() && run.value && run.value->is_shape());
    const Shape& shape = run.value->as_shape();
    MeshRequest request;
    request.resolution = c.resolution;
    if (c.half_box > 0.0) request.bounds = Bounds::box(glm::dvec3(-c.half_box), glm::dvec3(c.half_box));
    const Tape tape = compile_tape(shape);
    const MeshBox where = choose_mesh_box(shape, tape, request);
    for (const int threads : {1, 2}) {
        SCOPED_TRACE(fmt::format("{} thread(s)", threads));
        MeshOptions options;
        options.box = where.box;
        options.cell_size = where.cell;
        options.threads = threads;
        const MeshResult result = mesh_tape(tape, options);
        const TopologyReport topology = analyze_topology(result.mesh);
        EXPECT_TRUE(topology.closed_manifold()) << topology.summary();
        const ClosestPair pair = closest_vertex_pair(result.mesh);
        EXPECT_GE(pair.distance, 1e-4 * result.stats.cell_size) << "vertices " << pair.a << " and " << pair.b;
        EXPECT_EQ(result.stats.crossings_left, 0u);
        const auto crossings = test::self_intersections(result.mesh);
        EXPECT_TRUE(crossings.empty()) << crossings.size() << " pairs, the first triangles " << crossings[0].first
                                       << " and " << crossings[0].second;
        if (c.most_folds >= 0) {
            EXPECT_LE(folded_triangles(result.mesh), c.most_folds);
        }
        // The untangling had work to do here: the test would pass without it only if the
        // fits stopped making crossing triangles on these shapes.
        EXPECT_GT(result.stats.vertices_untangled, 0u);
    }
}

INSTANTIATE_TEST_SUITE_P(Shapes, UntangledMesh, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace imp::cli
