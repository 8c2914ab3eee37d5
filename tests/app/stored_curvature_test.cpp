// Every vertex's stored curvature against the point query at the vertex's stored
// position: glTF's _CURVATURE, its COLOR_0 through the legend's colormap, and PLY's
// curvature property, for each kind of curvature, on 1 and 2 threads.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <tiny_gltf.h>

#include "app/mesh_job.hpp"
#include "gltf_arrays.hpp"
#include "eval/interpreter.hpp"
#include "export/vertex_colors.hpp"
#include "query/curvature.hpp"
#include "query/tape_memo.hpp"
#include "tape/evaluators.hpp"

namespace imp::cli {
namespace {

namespace fs = std::filesystem;

struct Case {
    const char* name;
    const char* script;   // its value is the shape; empty: the file below
    const char* file;     // relative to the source tree
    int resolution;
};

// The shapes whose curvature went wrong, or could: distance terms with a face
// (capped cylinder, box), transforms, seams, blends, periodic fields, placed copies.
const Case kCases[] = {
    {"capped_cylinder", "cylinder(0.8, 1.4)", nullptr, 64},
    {"torus_off_axis", "torus(1, 0.3).rotate([1, 2, 0.5], 35)", nullptr, 56},
    {"scaled_sphere", "sphere(1).scale([1.6, 1, 0.6])", nullptr, 56},
    {"capsules", "capsule([-1, 0, 0], [1, 0.4, 0], 0.35) | capsule([0, -1, -0.5], [0, 1, 0.6], 0.3)", nullptr, 64},
    {"smooth_union", "smooth_union(sphere(0.8), box([1.2, 1.2, 1.2]).move(0.9, 0, 0), 0.35)", nullptr, 64},
    {"smooth_difference", "smooth_difference(box([2, 1.6, 1.2]), cylinder(0.5).rotate_x(90), 0.2)", nullptr, 64},
    {"blend", "blend_union(sphere(0.6).move(-0.45, 0, 0), cylinder(0.3, 1.6).move(0.45, 0, 0), 7)", nullptr, 64},
    {"gyroid_in_sphere", "gyroid(0.8, 0.08) & sphere(1.2)", nullptr, 72},
    {"machined_part", nullptr, "examples/machined_part.imp", 96},
    // Flat faces that collapse, and the edges between them.
    {"bored_box", "box([2.1, 1.6, 1.2]) - cylinder(0.4, 2)", nullptr, 64},
    // Its merged mesh hardly grows with the resolution: 128 for the 500 vertices asked.
    {"turned_box", "box(1).rotate([1, 1, 0], 30)", nullptr, 128},
    // Copies apart, meshed once and placed: each copy stores the first's values.
    {"placed_copies",
     "polar_array(smooth_union(cylinder(0.2, 0.8), sphere(0.3).move(0, 0, 0.4), 0.1).move(1.2, 0, 0), 6)"
     ".rotate([1, 1, 0], 25)",
     nullptr, 64},
};

struct Kind {
    ColorBy by;
    const char* name;
};
const Kind kKinds[] = {{ColorBy::mean, "mean"}, {ColorBy::gauss, "gauss"}, {ColorBy::kmax, "kmax"},
                       {ColorBy::kmin, "kmin"}};

double query_value(const Curvatures& c, ColorBy by) {
    switch (by) {
    case ColorBy::gauss: return c.gauss;
    case ColorBy::kmax: return c.k1;
    case ColorBy::kmin: return c.k2;
    case ColorBy::mean: case ColorBy::none: break;
    }
    return c.mean;
}

// A stored float within 1e-5 of the query, relative to the larger of |query| and 1
// (the shapes are about unit size, so curvatures of order 1; K = 0 on a cylinder).
bool agrees(double stored, double query) {
    return std::fabs(stored - query) <= 1e-5 * std::max(std::fabs(query), 1.0);
}

Shape shape_of(Interpreter& interpreter, const Case& c) {
    RunResult run = c.script ? interpreter.run_source(std::string("<") + c.name + ">", c.script)
                             : interpreter.run_file(std::string(IMP_SOURCE_DIR) + "/" + c.file);
    if (!run.ok() || !run.value || !run.value->is_shape())
        throw std::runtime_error(std::string(c.name) + ": the script did not give a shape");
    return run.value->as_shape();
}


// A binary little-endian PLY's vertex positions and curvature property.
struct PlyVertices {
    std::vector<glm::vec3> positions;
    std::vector<float> curvature;
};

PlyVertices read_ply(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string line, element;
    std::size_t count = 0, stride = 0, curvature_at = 0;
    // The vertex element comes first: its properties give the stride and where the
    // curvature lies in a vertex.
    while (std::getline(in, line) && line != "end_header") {
        std::istringstream words(line);
        std::string word, type, name;
        words >> word;
        if (word == "element") {
            words >> element;
            if (element == "vertex") words >> count;
        } else if (word == "property" && element == "vertex") {
            words >> type >> name;
            if (name == "curvature") curvature_at = stride;
            stride += type == "uchar" ? 1 : 4;
        }
    }
    std::vector<char> bytes(count * stride);
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    PlyVertices v;
    for (std::size_t i = 0; i < count; ++i) {
        const char* at = bytes.data() + i * stride;
        glm::vec3 p;
        float k = 0.0f;
        std::memcpy(&p, at, sizeof p);
        std::memcpy(&k, at + curvature_at, sizeof k);
        v.positions.push_back(p);
        v.curvature.push_back(k);
    }
    return v;
}

class StoredCurvature : public ::testing::TestWithParam<Case> {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               fmt::format("imp_stored_curvature_{}_{}", ::getpid(), GetParam().name);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path mesh(const Shape& shape, ColorBy by, int threads, const char* extension,
                  std::optional<double> tolerance = std::nullopt, int resolution = 0) {
        MeshRequest request;
        request.output = (dir_ / fmt::format("{}_{}_{}.{}", static_cast<int>(by), threads, tolerance ? "t" : "d",
                                             extension)).string();
        request.tolerance = tolerance;
        request.resolution = resolution > 0 ? resolution : GetParam().resolution;
        request.threads = threads;
        request.coloring.by = by;
        request.quiet = true;
        std::ostringstream out, err;
        EXPECT_EQ(run_mesh_job(shape, request, out, err), 0) << err.str();
        return request.output;
    }

    fs::path dir_;
};

TEST_P(StoredCurvature, EveryVertexStoresTheQueryAtItsPosition) {
    Interpreter interpreter;
    const Shape shape = shape_of(interpreter, GetParam());
    for (const Kind& kind : kKinds) {
        for (int threads : {1, 2}) {
            SCOPED_TRACE(fmt::format("{} on {} thread(s)", kind.name, threads));
            tinygltf::Model m;
            tinygltf::TinyGLTF loader;
            std::string error, warning;
            ASSERT_TRUE(loader.LoadBinaryFromFile(&m, &error, &warning, mesh(shape, kind.by, threads, "glb").string()))
                << error;
            const auto& attributes = m.meshes.at(0).primitives.at(0).attributes;
            const std::vector<float> stored = test::gltf_floats(m, attributes.at("_CURVATURE"));
            const std::vector<float> positions = test::gltf_floats(m, attributes.at("POSITION"));
            const std::vector<float> colors = test::gltf_floats(m, attributes.at("COLOR_0"));
            const auto& legend = m.asset.extras;
            const Colormap map = parse_colormap(legend.Get("colormap").Get<std::string>());
            const ColorRange range{legend.Get("range").Get(0).GetNumberAsDouble(),
                                   legend.Get("range").Get(1).GetNumberAsDouble()};
            ASSERT_GT(stored.size(), 500u);

            std::size_t wrong = 0, wrong_colour = 0;
            std::string first;
            const Tape field = compile_tape(shape);
            for (std::size_t i = 0; i < stored.size(); ++i) {
                const glm::dvec3 p(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
                const auto query = curvatures(field, p);
                // Where the query is undefined the file stores 0, coloured grey.
                const double want = query ? query_value(*query, kind.by) : NAN;
                const bool ok = query ? agrees(stored[i], want) : stored[i] == 0.0f;
                if (!ok && wrong++ == 0)
                    first = fmt::format("vertex {} at ({}, {}, {}) stores {}, the query gives {}", i, p.x, p.y,
                                        p.z, stored[i], want);
                const glm::vec3 colour = linear_light(value_srgb(map, range, want));
                const glm::vec3 got(colors[3 * i], colors[3 * i + 1], colors[3 * i + 2]);
                if (glm::any(glm::greaterThan(glm::abs(got - colour), glm::vec3(2e-3f)))) ++wrong_colour;
            }
            EXPECT_EQ(wrong, 0u) << "of " << stored.size() << " vertices; the first: " << first;
            EXPECT_EQ(wrong_colour, 0u) << "colours off the colormap of the query, of " << stored.size();
        }
    }
}

TEST_P(StoredCurvature, PlyStoresTheQueryAtEveryVertex) {
    Interpreter interpreter;
    const Shape shape = shape_of(interpreter, GetParam());
    for (int threads : {1, 2}) {
        SCOPED_TRACE(fmt::format("{} thread(s)", threads));
        const PlyVertices ply = read_ply(mesh(shape, ColorBy::mean, threads, "ply"));
        ASSERT_GT(ply.positions.size(), 500u);
        std::size_t wrong = 0;
        const Tape field = compile_tape(shape);
        for (std::size_t i = 0; i < ply.positions.size(); ++i) {
            const auto query = curvatures(field, glm::dvec3(ply.positions[i]));
            if (query ? !agrees(ply.curvature[i], query->mean) : ply.curvature[i] != 0.0f) ++wrong;
        }
        EXPECT_EQ(wrong, 0u) << "of " << ply.positions.size() << " vertices";
    }
}

// Merged cells' vertices lie on smooth sheets: their curvature is about what the
// uniform mesh's vertices have (a point between them may reach a little past their
// extremes), never a crease's singular value (a vertex next to an edge, not on it).
TEST_P(StoredCurvature, MergedCellsStayWithinTheUniformMeshsRange) {
    Interpreter interpreter;
    const Shape shape = shape_of(interpreter, GetParam());
    auto range_of = [&](std::optional<double> tolerance) {
        // The examples' resolution, at which an edge block on the machined part's
        // counterbore floor would put its vertex next to the crease.
        const PlyVertices ply = read_ply(mesh(shape, ColorBy::mean, 2, "ply", tolerance, 128));
        const auto [lo, hi] = std::minmax_element(ply.curvature.begin(), ply.curvature.end());
        return std::pair<double, double>(*lo, *hi);
    };
    const auto uniform = range_of(0.0);
    const auto merged = range_of(std::nullopt);
    const double slack = 0.01 * (uniform.second - uniform.first) + 1e-6;
    EXPECT_GE(merged.first, uniform.first - slack);
    EXPECT_LE(merged.second, uniform.second + slack);
}

// What a viewer shows inside a triangle is its corners' values interpolated: the
// colour, and the normal it shades with. Larger triangles (merged cells, flat faces
// collapsed) must not spread a curvature or a normal where the surface has another.
// The area where the interpolated mean curvature at a triangle's centroid is off the
// query there by a quarter of the legend's range or more, and the area where the
// interpolated normal is more than 10 degrees off the field's, stay about the uniform
// mesh's, which has such places only where the curvature or the normal jumps within a
// cell (seams, creases).
TEST_P(StoredCurvature, InterpolatedColoursAndNormalsStayAsRightAsTheUniformMeshs) {
    Interpreter interpreter;
    const Shape shape = shape_of(interpreter, GetParam());
    const Tape field = compile_tape(shape);
    struct Wrong {
        double colour = 0.0, normal = 0.0;   // shares of the area
    };
    auto wrong_area = [&](std::optional<double> tolerance) {
        tinygltf::Model m;
        tinygltf::TinyGLTF loader;
        std::string error, warning;
        EXPECT_TRUE(loader.LoadBinaryFromFile(&m, &error, &warning, mesh(shape, ColorBy::mean, 2, "glb", tolerance).string()))
            << error;
        const auto& primitive = m.meshes.at(0).primitives.at(0);
        const std::vector<float> stored = test::gltf_floats(m, primitive.attributes.at("_CURVATURE"));
        const std::vector<float> positions = test::gltf_floats(m, primitive.attributes.at("POSITION"));
        const std::vector<float> normals = test::gltf_floats(m, primitive.attributes.at("NORMAL"));
        const double span = m.asset.extras.Get("range").Get(1).GetNumberAsDouble() -
                            m.asset.extras.Get("range").Get(0).GetNumberAsDouble();
        const std::vector<std::uint32_t> index = test::gltf_indices(m, primitive.indices);
        GradientEvaluator gradient(field);
        const double min_cos = std::cos(10.0 * std::acos(-1.0) / 180.0);
        Wrong wrong;
        double total = 0.0;
        for (std::size_t t = 0; t < index.size(); t += 3) {
            glm::dvec3 p[3], n(0.0);
            double h = 0.0;
            for (int c = 0; c < 3; ++c) {
                const std::size_t v = index[t + std::size_t(c)];
                p[c] = glm::dvec3(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
                n += glm::dvec3(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]);
                h += stored[v] / 3.0;
            }
            const double area = glm::length(glm::cross(p[1] - p[0], p[2] - p[0])) / 2.0;
            const glm::dvec3 centroid = (p[0] + p[1] + p[2]) / 3.0;
            total += area;
            const auto query = curvatures(field, centroid);
            if (query && std::fabs(query->mean - h) >= 0.25 * span) wrong.colour += area;
            const glm::dvec3 g = gradient.eval(centroid).grad;
            if (glm::dot(g, n) < min_cos * glm::length(g) * glm::length(n)) wrong.normal += area;
        }
        wrong.colour /= total;
        wrong.normal /= total;
        return wrong;
    };
    const Wrong uniform = wrong_area(0.0);
    const Wrong by_default = wrong_area(std::nullopt);
    EXPECT_LE(by_default.colour, 1.5 * uniform.colour + 1e-3) << "of the area against " << uniform.colour;
    EXPECT_LE(by_default.normal, 1.5 * uniform.normal + 1e-3) << "of the area against " << uniform.normal;
}

INSTANTIATE_TEST_SUITE_P(Shapes, StoredCurvature, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace imp::cli
