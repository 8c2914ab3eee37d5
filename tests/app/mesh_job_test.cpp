// `imp mesh`'s job end to end: mesh a shape, colour it by curvature, write a .glb,
// and read the file back to check what a viewer will see.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <tiny_gltf.h>

#include "app/mesh_job.hpp"
#include "app/meshable.hpp"
#include "eval/interpreter.hpp"
#include "color/colormap.hpp"
#include "field/shapes.hpp"
#include "query/curvature.hpp"
#include "query/tape_memo.hpp"

namespace imp::cli {
namespace {

namespace fs = std::filesystem;

class MeshJobTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("imp_mesh_job_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    tinygltf::Model run_and_load(const Shape& s, MeshRequest request) {
        std::ostringstream out, err;
        request.quiet = true;
        EXPECT_EQ(run_mesh_job(s, request, out, err), 0) << err.str();
        tinygltf::Model model;
        tinygltf::TinyGLTF loader;
        std::string error, warning;
        EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, request.output)) << error;
        return model;
    }

    // The float values of an accessor (tightly packed, as imp writes them).
    static std::vector<float> floats(const tinygltf::Model& m, int accessor_index) {
        const auto& a = m.accessors[accessor_index];
        const auto& view = m.bufferViews[a.bufferView];
        const auto& buffer = m.buffers[view.buffer];
        int components = tinygltf::GetNumComponentsInType(a.type);
        std::vector<float> out(a.count * components);
        std::memcpy(out.data(), buffer.data.data() + view.byteOffset + a.byteOffset, out.size() * sizeof(float));
        return out;
    }

    fs::path dir_;
};

TEST_F(MeshJobTest, SphereCurvatureIsOneOverRAtEveryVertex) {
    auto g = std::make_shared<Graph>();
    const double r = 2.0;
    MeshRequest request;
    request.output = (dir_ / "sphere.glb").string();
    request.resolution = 64;
    tinygltf::Model m = run_and_load(make_sphere(g, r), request);

    ASSERT_EQ(m.meshes.size(), 1u);
    const auto& attributes = m.meshes[0].primitives[0].attributes;
    ASSERT_TRUE(attributes.count("_CURVATURE"));
    ASSERT_TRUE(attributes.count("POSITION"));
    std::vector<float> curvature = floats(m, attributes.at("_CURVATURE"));
    std::vector<float> positions = floats(m, attributes.at("POSITION"));
    ASSERT_EQ(curvature.size() * 3, positions.size());
    ASSERT_GT(curvature.size(), 1000u);
    for (std::size_t i = 0; i < curvature.size(); ++i) {
        ASSERT_NEAR(curvature[i], 1.0 / r, 1e-6) << "vertex " << i;
        double radius = std::sqrt(positions[3 * i] * positions[3 * i] + positions[3 * i + 1] * positions[3 * i + 1] +
                                  positions[3 * i + 2] * positions[3 * i + 2]);
        ASSERT_NEAR(radius, r, 1e-5) << "vertex " << i;
    }
    // The legend a viewer draws: the kind, the map and the range, from the asset.
    ASSERT_TRUE(m.asset.extras.Has("curvature"));
    EXPECT_EQ(m.asset.extras.Get("curvature").Get<std::string>(), "mean");
    EXPECT_EQ(m.asset.extras.Get("colormap").Get<std::string>(), "coolwarm");
}

TEST_F(MeshJobTest, GaussianCurvatureOfATorusMatchesTheClosedForm) {
    auto g = std::make_shared<Graph>();
    const double R = 1.0, r = 0.4;
    MeshRequest request;
    request.output = (dir_ / "torus.glb").string();
    request.resolution = 48;
    request.coloring.by = ColorBy::gauss;
    tinygltf::Model m = run_and_load(make_torus(g, R, r), request);
    const auto& attributes = m.meshes[0].primitives[0].attributes;
    std::vector<float> curvature = floats(m, attributes.at("_CURVATURE"));
    std::vector<float> p = floats(m, attributes.at("POSITION"));
    bool saw_negative = false, saw_positive = false;
    for (std::size_t i = 0; i < curvature.size(); ++i) {
        // K = cos t / (r (R + r cos t)) with cos t = (rho - R) / r.
        double rho = std::hypot(p[3 * i], p[3 * i + 1]);
        double cos_t = (rho - R) / r;
        double expected = cos_t / (r * (R + r * cos_t));
        ASSERT_NEAR(curvature[i], expected, 2e-3) << "vertex " << i;
        saw_negative |= curvature[i] < -0.5;
        saw_positive |= curvature[i] > 0.5;
    }
    EXPECT_TRUE(saw_negative && saw_positive);
    EXPECT_EQ(m.asset.extras.Get("curvature").Get<std::string>(), "gauss");
}

// One rule for `imp mesh` and `:mesh`: a shape, or a field meshed as an unbounded
// shape; anything else says what it is.
TEST_F(MeshJobTest, AFieldIsMeshableAsAShapeAndANumberIsNot) {
    std::ostringstream out;
    Interpreter in({&out});
    RunResult r = in.run_source("t.imp", "f = sqrt(x * x + y * y + z * z) - 1.5\nn = 3\n");
    ASSERT_TRUE(r.ok());
    Meshable field = meshable(*in.lookup(r.module, "f"));
    ASSERT_TRUE(field.shape);
    EXPECT_EQ(field.shape->kind, "field");
    Meshable number = meshable(*in.lookup(r.module, "n"));
    EXPECT_FALSE(number.shape);
    EXPECT_EQ(number.problem, "a number, not a shape or a field");

    MeshRequest request;
    request.output = (dir_ / "field.glb").string();
    request.resolution = 48;
    tinygltf::Model m = run_and_load(*field.shape, request);
    std::vector<float> positions = floats(m, m.meshes[0].primitives[0].attributes.at("POSITION"));
    ASSERT_GT(positions.size(), 3000u);
    for (std::size_t i = 0; i < positions.size(); i += 3)
        ASSERT_NEAR(std::hypot(positions[i], positions[i + 1], positions[i + 2]), 1.5, 1e-5) << "vertex " << i / 3;
}

TEST_F(MeshJobTest, AFailedRunKeepsTheExistingFile) {
    auto g = std::make_shared<Graph>();
    fs::path target = dir_ / "keep.glb";
    { std::ofstream(target) << "precious"; }
    MeshRequest request;
    request.output = target.string();
    request.quiet = true;
    std::ostringstream out, err;
    // A plane is unbounded: the job fails before writing anything.
    EXPECT_EQ(run_mesh_job(make_plane(g, {0, 0, 1}, 0), request, out, err), 1);
    EXPECT_NE(err.str().find("unbounded along x, y, -z"), std::string::npos) << err.str();
    std::ifstream in(target);
    std::string kept((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(kept, "precious");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(MeshJobTest, BoundsComeFromTheFieldPaddedByTwoCells) {
    auto g = std::make_shared<Graph>();
    MeshRequest request;
    request.resolution = 100;
    const Shape sphere = make_sphere(g, 1.0);
    const Tape tape = compile_tape(sphere);
    MeshBox where = choose_mesh_box(sphere, tape, request);
    EXPECT_NEAR(where.cell, 0.02, 2e-4);
    for (int i = 0; i < 3; ++i) {
        EXPECT_LE(where.box.lo[i], -1.0 - 2 * where.cell + 1e-12);
        EXPECT_GE(where.box.hi[i], 1.0 + 2 * where.cell - 1e-12);
        EXPECT_LT(where.box.hi[i], 1.1);
    }
    request.bounds = Bounds::box({-3, -1, -1}, {3, 1, 1});
    where = choose_mesh_box(sphere, tape, request);
    EXPECT_DOUBLE_EQ(where.cell, 6.0 / 100);
    EXPECT_EQ(where.box.lo.x, -3.0);
}

// --- The automatic colour range on meshed shapes -------------------------------------

// A meshed shape's surface as a viewer sees it: the curvature, the colours (linear
// light) and the legend's range.
struct SeenSurface {
    std::vector<float> curvature;
    std::vector<float> colours;   // 3 per vertex
    double lo = 0.0, hi = 0.0;
};

class AutoRangeTest : public MeshJobTest {
protected:
    SeenSurface mesh_coloured(const Shape& s, ColorBy by, Colormap map, std::optional<Bounds> bounds = {},
                              std::optional<double> tolerance = {}) {
        MeshRequest request;
        request.output = (dir_ / "coloured.glb").string();
        request.resolution = 64;
        request.bounds = bounds;
        request.tolerance = tolerance;
        request.coloring.by = by;
        request.coloring.colormap = map;
        const tinygltf::Model m = run_and_load(s, request);
        const auto& attributes = m.meshes.at(0).primitives.at(0).attributes;
        SeenSurface seen;
        seen.curvature = floats(m, attributes.at("_CURVATURE"));
        seen.colours = floats(m, attributes.at("COLOR_0"));
        seen.lo = m.asset.extras.Get("range").Get(0).GetNumberAsDouble();
        seen.hi = m.asset.extras.Get("range").Get(1).GetNumberAsDouble();
        return seen;
    }

    // Every vertex, of more than `vertices`, has the colour at t on the map, to well
    // below what 8 bits resolve.
    static void expect_one_colour(const SeenSurface& seen, Colormap map, double t, std::size_t vertices = 1000) {
        const glm::dvec3 want = srgb_to_linear(colormap_srgb(map, t));
        ASSERT_GT(seen.curvature.size(), vertices);
        for (std::size_t v = 0; v < seen.curvature.size(); ++v) {
            for (int c = 0; c < 3; ++c) {
                ASSERT_NEAR(seen.colours[3 * v + c], want[c], 1e-5)
                    << colormap_name(map) << ", vertex " << v << " of curvature " << seen.curvature[v]
                    << " in the range [" << seen.lo << ", " << seen.hi << "]";
            }
        }
    }
};

TEST_F(AutoRangeTest, ASphereIsOneColourAtTheTopOfTheMap) {
    auto g = std::make_shared<Graph>();
    // H = 1 everywhere, up to the float noise of vertex curvature.
    const SeenSurface warm = mesh_coloured(make_sphere(g, 1.0), ColorBy::mean, Colormap::coolwarm);
    EXPECT_NEAR(warm.hi, 1.0, 1e-5);
    EXPECT_EQ(warm.lo, -warm.hi);
    expect_one_colour(warm, Colormap::coolwarm, 1.0);   // red: convex
    const SeenSurface jet = mesh_coloured(make_sphere(g, 1.0), ColorBy::mean, Colormap::jet);
    EXPECT_EQ(jet.lo, 0.0);
    EXPECT_NEAR(jet.hi, 1.0, 1e-5);
    expect_one_colour(jet, Colormap::jet, 1.0);
}

TEST_F(AutoRangeTest, ATorusKmaxIsOneColourOnJet) {
    auto g = std::make_shared<Graph>();
    // kmax of a torus of tube radius r is 1/r everywhere.
    const SeenSurface jet = mesh_coloured(make_torus(g, 1.0, 0.4), ColorBy::kmax, Colormap::jet);
    EXPECT_NEAR(jet.hi, 2.5, 2.5e-5);
    expect_one_colour(jet, Colormap::jet, 1.0);
}

TEST_F(AutoRangeTest, SaddlesAreBlueAndConvexPartsRedOnCoolwarm) {
    auto g = std::make_shared<Graph>();
    // coolwarm's lower half has more blue than red, its upper half more red than blue.
    const auto bluish = [](const SeenSurface& s, std::size_t v) { return s.colours[3 * v + 2] > s.colours[3 * v]; };
    // The one-sheet hyperboloid is a saddle everywhere: K < 0.
    const SeenSurface hyperboloid = mesh_coloured(make_hyperboloid(g), ColorBy::gauss, Colormap::coolwarm,
                                                  Bounds::box({-1.5, -1.5, -1.0}, {1.5, 1.5, 1.0}));
    EXPECT_EQ(hyperboloid.lo, -hyperboloid.hi);
    for (std::size_t v = 0; v < hyperboloid.curvature.size(); ++v) {
        ASSERT_LT(hyperboloid.curvature[v], 0.0f) << "vertex " << v;
        ASSERT_TRUE(bluish(hyperboloid, v)) << "vertex " << v << " of K = " << hyperboloid.curvature[v];
    }
    // A torus: saddle-shaped inside (K < 0), convex outside.
    const SeenSurface torus = mesh_coloured(make_torus(g, 1.0, 0.4), ColorBy::gauss, Colormap::coolwarm);
    EXPECT_EQ(torus.lo, -torus.hi);
    for (std::size_t v = 0; v < torus.curvature.size(); ++v) {
        if (std::abs(torus.curvature[v]) < 0.05f) continue;   // near the top and bottom circles
        ASSERT_EQ(bluish(torus, v), torus.curvature[v] < 0.0f) << "vertex " << v << " of K = " << torus.curvature[v];
    }
}

TEST_F(AutoRangeTest, APlaneIsTheMiddleOfTheMap) {
    auto g = std::make_shared<Graph>();
    const Bounds box = Bounds::box({-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0});
    // Uniform cells, and by default, where the plane's inside collapses to large
    // triangles and the vertices left lie mostly where the box cuts it.
    const SeenSurface warm =
        mesh_coloured(make_plane(g, {0.3, 0.2, 1.0}, 0.1), ColorBy::mean, Colormap::coolwarm, box, 0.0);
    expect_one_colour(warm, Colormap::coolwarm, 0.5);   // grey: flat
    const SeenSurface viridis =
        mesh_coloured(make_plane(g, {0.3, 0.2, 1.0}, 0.1), ColorBy::gauss, Colormap::viridis, box, 0.0);
    expect_one_colour(viridis, Colormap::viridis, 0.5);
    const SeenSurface merged = mesh_coloured(make_plane(g, {0.3, 0.2, 1.0}, 0.1), ColorBy::mean, Colormap::coolwarm, box);
    EXPECT_LT(merged.curvature.size(), warm.curvature.size() / 4);
    expect_one_colour(merged, Colormap::coolwarm, 0.5, 200);
}

}  // namespace
}  // namespace imp::cli

namespace imp::cli {
namespace {

TEST_F(MeshJobTest, StatsMeasureACappedMeshAgainstTheCappedField) {
    // A sphere cut by the box and closed on its faces: the caps lie on the box, not on
    // the sphere, and --stats measures them against the field the mesher followed.
    auto g = std::make_shared<Graph>();
    MeshRequest request;
    request.resolution = 48;
    request.bounds = Bounds::box(glm::dvec3(-1.0), glm::dvec3(1.0));
    request.cap = true;
    request.stats = true;
    request.quiet = true;
    request.coloring.by = ColorBy::none;
    request.output = (dir_ / "capped.glb").string();
    std::ostringstream out, err;
    ASSERT_EQ(run_mesh_job(make_sphere(g, 1.2), request, out, err), 0) << err.str();
    const std::string stats = out.str();
    const std::size_t at = stats.find("deviation");
    ASSERT_NE(at, std::string::npos) << stats;
    const std::size_t open = stats.find('(', at);
    const double cells = std::stod(stats.substr(open + 1));
    EXPECT_LT(cells, 0.1) << stats.substr(at, stats.find('\n', at) - at);
}

TEST_F(MeshJobTest, ToleranceMergesCellsAndSimplifyCollapsesTheRest) {
    // A box of uniform cells (--tolerance 0) is tens of thousands of triangles. By
    // default its cells merge within 0.05 of a cell and its flat faces collapse, and
    // the bands along its edges into long triangles: under a thousand; within a
    // thousandth of the box's size, --simplify leaves a few per face.
    auto g = std::make_shared<Graph>();
    const Shape box = make_box(g, {2.0, 2.0, 2.0});
    MeshRequest request;
    request.resolution = 48;
    request.coloring.by = ColorBy::none;
    request.tolerance = 0.0;
    request.output = (dir_ / "uniform.glb").string();
    const tinygltf::Model uniform = run_and_load(box, request);
    request.tolerance.reset();
    request.output = (dir_ / "default.glb").string();
    const tinygltf::Model by_default = run_and_load(box, request);
    request.tolerance = 1e-3;
    request.simplify = true;
    request.output = (dir_ / "merged.glb").string();
    const tinygltf::Model merged = run_and_load(box, request);
    const auto triangles = [](const tinygltf::Model& m) {
        return m.accessors[m.meshes[0].primitives[0].indices].count / 3;
    };
    EXPECT_LE(triangles(by_default) * 25, triangles(uniform));
    EXPECT_LE(triangles(by_default), 1000u);
    EXPECT_GT(triangles(uniform), 20000u);
    EXPECT_LE(triangles(merged), 300u);
    // Every corner is still a vertex (the box's faces lie on grid planes here, so the
    // vertices keep their 2e-4 of a cell, about 1e-5, inside their cells).
    const std::vector<float> p = floats(merged, merged.meshes[0].primitives[0].attributes.at("POSITION"));
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 corner(c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, c & 4 ? 1.0 : -1.0);
        double nearest = INFINITY;
        for (std::size_t i = 0; i < p.size(); i += 3)
            nearest = std::min(nearest, glm::distance(glm::dvec3(p[i], p[i + 1], p[i + 2]), corner));
        EXPECT_LT(nearest, 3e-5) << c;
    }
}

}  // namespace
}  // namespace imp::cli
