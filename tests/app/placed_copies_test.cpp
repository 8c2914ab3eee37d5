// Copies apart meshed once and placed (app/mesh_copies.hpp), end to end: the file
// holds every copy, each the first's mesh turned or moved, closed, apart from the
// others and on the whole shape's surface; shapes whose copies meet, and clipped ones,
// are meshed whole.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <filesystem>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <tiny_gltf.h>

#include "app/mesh_copies.hpp"
#include "gltf_arrays.hpp"
#include "app/mesh_job.hpp"
#include "eval/interpreter.hpp"
#include "field/copy_pattern.hpp"
#include "mesh/closest_pair.hpp"
#include "mesh/topology.hpp"
#include "query/tape_memo.hpp"
#include "self_intersection.hpp"
#include "tape/evaluators.hpp"

namespace imp::cli {
namespace {

namespace fs = std::filesystem;

class PlacedCopies : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / fmt::format("imp_placed_copies_{}_{}", ::getpid(),
                                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    Shape shape(const std::string& script) {
        RunResult run = interpreter_.run_source("<copies>", script);
        if (!run.ok() || !run.value || !run.value->is_shape()) throw std::runtime_error("not a shape: " + script);
        return run.value->as_shape();
    }

    // The mesh of the written .glb, and what --stats printed.
    struct Written {
        Mesh mesh;
        std::string stats;
    };
    Written mesh(const Shape& s, MeshRequest request) {
        request.output = (dir_ / "out.glb").string();
        request.quiet = true;
        request.stats = true;
        std::ostringstream out, err;
        EXPECT_EQ(run_mesh_job(s, request, out, err), 0) << err.str();
        tinygltf::Model m;
        tinygltf::TinyGLTF loader;
        std::string error, warning;
        EXPECT_TRUE(loader.LoadBinaryFromFile(&m, &error, &warning, request.output)) << error;
        const auto& primitive = m.meshes.at(0).primitives.at(0);
        Written w;
        w.stats = out.str();
        const std::vector<float> positions = test::gltf_floats(m, primitive.attributes.at("POSITION"));
        w.mesh.positions.resize(positions.size() / 3);
        std::memcpy(w.mesh.positions.data(), positions.data(), positions.size() * sizeof(float));
        for (const std::uint32_t index : test::gltf_indices(m, primitive.indices)) w.mesh.indices.push_back(index);
        return w;
    }

    Interpreter interpreter_;
    fs::path dir_;
};

bool placed(const std::string& stats, std::size_t copies) {
    return stats.find(fmt::format("copies         {} placed", copies)) != std::string::npos;
}

TEST_F(PlacedCopies, APolarArrayOfCopiesApartIsItsFirstCopyTurned) {
    // A blended boss, eight times about an axis that is not z, moved off the origin.
    const Shape ring = shape("polar_array(smooth_union(cylinder(0.2, 0.8), sphere(0.3).move(0, 0, 0.4), 0.1)"
                             ".move(1.5, 0, 0), 8).rotate([1, 1, 0], 25).move(0.3, -0.2, 0.1)");
    const CopyPattern* pattern = copies_apart(ring);
    ASSERT_NE(pattern, nullptr);
    MeshRequest request;
    request.resolution = 96;
    const Written w = mesh(ring, request);
    EXPECT_TRUE(placed(w.stats, 8)) << w.stats;

    // Eight closed copies, each in one piece, apart from each other.
    const TopologyReport topology = analyze_topology(w.mesh);
    ASSERT_TRUE(topology.closed_manifold()) << topology.summary();
    EXPECT_EQ(topology.components, 8u);
    EXPECT_EQ(topology.euler_characteristic, 16);
    EXPECT_TRUE(test::self_intersections(w.mesh).empty());
    const Tape whole = compile_tape(ring);
    const MeshBox where = choose_mesh_box(ring, whole, request);
    EXPECT_GT(closest_vertex_pair(w.mesh).distance, 1e-4 * where.cell);

    // Copy k is the first's vertices placed by its map, and every vertex lies on the
    // whole shape's surface as closely as float positions allow.
    const std::size_t per_copy = w.mesh.positions.size() / 8;
    ASSERT_EQ(per_copy * 8, w.mesh.positions.size());
    ASSERT_EQ(w.mesh.indices.size() % 8, 0u);
    PointEvaluator field(whole);
    double farthest = 0.0, off_surface = 0.0;
    for (std::size_t k = 0; k < 8; ++k)
        for (std::size_t v = 0; v < per_copy; ++v) {
            const glm::dvec3 first(w.mesh.positions[v]), copy(w.mesh.positions[k * per_copy + v]);
            const glm::dvec3 want(pattern->placements[k] * glm::dvec4(first, 1.0));
            farthest = std::max(farthest, glm::distance(want, copy));
            off_surface = std::max(off_surface, std::fabs(field.eval(copy)));
        }
    EXPECT_LT(farthest, 1e-6);
    EXPECT_LT(off_surface, 1e-5);
    for (std::size_t i = 0; i < w.mesh.indices.size() / 8; ++i)
        ASSERT_EQ(w.mesh.indices[w.mesh.indices.size() / 8 * 3 + i], w.mesh.indices[i] + 3 * per_copy);
}

TEST_F(PlacedCopies, AFiniteRepeatOfCopiesApartIsItsFirstCopyMoved) {
    const Shape grid = shape("repeat(torus(0.3, 0.1), [1, 0.9, 0], [4, 3, 1])");
    const Written w = mesh(grid, MeshRequest{});
    EXPECT_TRUE(placed(w.stats, 12)) << w.stats;
    const TopologyReport topology = analyze_topology(w.mesh);
    ASSERT_TRUE(topology.closed_manifold()) << topology.summary();
    EXPECT_EQ(topology.components, 12u);
    EXPECT_EQ(topology.euler_characteristic, 0);   // twelve tori
    const Tape tape = compile_tape(grid);
    PointEvaluator field(tape);
    for (glm::vec3 p : w.mesh.positions) ASSERT_LT(std::fabs(field.eval(glm::dvec3(p))), 1e-5);
}

TEST_F(PlacedCopies, CopiesThatMeetAndClippedShapesAreMeshedWhole) {
    // Spheres that overlap their neighbours: one ring, not twelve copies.
    const Written ring = mesh(shape("polar_array(sphere(0.6).move(2, 0, 0), 12)"), MeshRequest{});
    EXPECT_EQ(ring.stats.find("copies"), std::string::npos) << ring.stats;
    const TopologyReport topology = analyze_topology(ring.mesh);
    EXPECT_TRUE(topology.closed_manifold()) << topology.summary();
    EXPECT_EQ(topology.components, 1u);
    EXPECT_EQ(topology.euler_characteristic, 0);   // a ring: genus 1

    // --bounds cuts the copies where it cuts them, so the whole shape is meshed.
    MeshRequest clipped;
    clipped.bounds = Bounds::box({-3, -3, -1}, {3, 0, 1});
    clipped.cap = true;
    const Written half = mesh(shape("polar_array(sphere(0.3).move(2, 0, 0), 8)"), clipped);
    EXPECT_EQ(half.stats.find("copies"), std::string::npos) << half.stats;
    EXPECT_LT(analyze_topology(half.mesh).components, 8u);
}

TEST_F(PlacedCopies, AFirstCopyMeshedPastItsSectorIsNotPlaced) {
    // The check behind the fallback to meshing whole: a vertex of the first copy's mesh
    // past its sector's side, or within the margin of it, would meet the next copy.
    const Shape ring = shape("polar_array(sphere(0.3).move(2, 0, 0), 8)");
    const CopyPattern* pattern = copies_apart(ring);
    ASSERT_NE(pattern, nullptr);
    const double cell = 0.01;
    const double side = std::tan(std::numbers::pi / 8) * 2.0;   // the sector's side at x = 2
    Mesh first;
    first.positions = {{2.0f, 0.0f, 0.0f}, {2.0f, static_cast<float>(side - 0.01), 0.0f}};
    EXPECT_TRUE(first_copy_stays_in_its_cell(first, *pattern, cell));
    first.positions.push_back({2.0f, static_cast<float>(side - 1e-6), 0.0f});
    EXPECT_FALSE(first_copy_stays_in_its_cell(first, *pattern, cell));
    first.positions.back() = {2.0f, static_cast<float>(side + 0.01), 0.0f};
    EXPECT_FALSE(first_copy_stays_in_its_cell(first, *pattern, cell));
}

}  // namespace
}  // namespace imp::cli
