// Round trips through tinygltf's own loader: every attribute, name, extra, material
// and extension the writer puts in comes back out.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <string_view>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "export/encoders.hpp"
#include "base/user_error.hpp"
#include "color/linear_light.hpp"
#include "export/surface_colors.hpp"
#include "export/unit_normals.hpp"
#include "sample_meshes.hpp"

namespace imp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

tinygltf::Model load_glb(const std::string& bytes) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = loader.LoadBinaryFromMemory(&model, &err, &warn,
                                                reinterpret_cast<const unsigned char*>(bytes.data()),
                                                static_cast<unsigned>(bytes.size()));
    EXPECT_TRUE(ok) << err;
    EXPECT_EQ(warn, "");
    return model;
}

tinygltf::Model load_gltf(const std::string& text) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = loader.LoadASCIIFromString(&model, &err, &warn, text.data(),
                                               static_cast<unsigned>(text.size()), "");
    EXPECT_TRUE(ok) << err;
    EXPECT_EQ(warn, "");
    return model;
}

// The JSON chunk of a GLB.
std::string glb_json(const std::string& bytes) {
    std::uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    return bytes.substr(20, length);
}

template <typename T>
std::vector<T> read_accessor(const tinygltf::Model& model, int index, int component_type, int type) {
    const tinygltf::Accessor& a = model.accessors.at(static_cast<std::size_t>(index));
    EXPECT_EQ(a.componentType, component_type);
    EXPECT_EQ(a.type, type);
    const tinygltf::BufferView& view = model.bufferViews.at(static_cast<std::size_t>(a.bufferView));
    EXPECT_EQ(view.byteStride, 0u);   // tightly packed
    EXPECT_EQ((view.byteOffset + a.byteOffset) % 4, 0u);
    EXPECT_EQ(view.byteLength, a.count * sizeof(T));
    const auto& data = model.buffers.at(static_cast<std::size_t>(view.buffer)).data;
    std::vector<T> out(a.count);
    std::memcpy(out.data(), data.data() + view.byteOffset + a.byteOffset, a.count * sizeof(T));
    return out;
}

std::vector<glm::vec3> read_vec3(const tinygltf::Model& m, int index) {
    return read_accessor<glm::vec3>(m, index, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3);
}

std::vector<float> read_floats(const tinygltf::Model& m, int index) {
    return read_accessor<float>(m, index, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR);
}

std::vector<std::uint32_t> read_indices(const tinygltf::Model& m, int index) {
    const tinygltf::Accessor& a = m.accessors.at(static_cast<std::size_t>(index));
    if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
        const auto shorts = read_accessor<std::uint16_t>(m, index, a.componentType, TINYGLTF_TYPE_SCALAR);
        return {shorts.begin(), shorts.end()};
    }
    return read_accessor<std::uint32_t>(m, index, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR);
}

ExportScene sphere_scene(float radius, int subdivisions, SurfaceColoring how = {}) {
    Mesh mesh = test::icosphere(radius, subdivisions);
    HugePageVector<double> h(mesh.positions.size(), 1.0 / radius);
    ExportScene scene;
    scene.surfaces.push_back(colored_surface(std::move(mesh), std::move(h), how, "sphere"));
    return scene;
}

TEST(Gltf, SphereCurvatureIsWrittenAsGivenAtEveryVertex) {
    const ExportScene scene = sphere_scene(2.0f, 3);
    const tinygltf::Model model = load_glb(encode_glb(scene));
    ASSERT_EQ(model.meshes.size(), 1u);
    const tinygltf::Primitive& p = model.meshes[0].primitives.at(0);
    const std::vector<float> k = read_floats(model, p.attributes.at("_CURVATURE"));
    ASSERT_EQ(k.size(), scene.surfaces[0].mesh.positions.size());
    for (float v : k) EXPECT_EQ(v, 0.5f);
    const tinygltf::Accessor& a = model.accessors.at(static_cast<std::size_t>(p.attributes.at("_CURVATURE")));
    EXPECT_EQ(a.minValues, std::vector<double>{0.5});
    EXPECT_EQ(a.maxValues, std::vector<double>{0.5});
}

TEST(Gltf, GlbRoundTripKeepsEveryAttribute) {
    test::TorusSample torus = test::torus(2.0, 0.75, 24, 12);
    torus.mean[5] = kNaN;   // an undefined value: grey, and 0 in _CURVATURE
    const Mesh original = torus.mesh;
    const HugePageVector<double> mean = torus.mean;
    ExportScene scene;
    scene.name = "torus scene";
    scene.surfaces.push_back(colored_surface(torus.mesh, torus.mean, {ColorBy::mean, Colormap::viridis,
                                                                      RangeSpec::automatic()}, "torus"));
    const TrianglePart& part = scene.surfaces[0];
    const std::string bytes = encode_glb(scene);
    ASSERT_EQ(bytes.substr(0, 4), "glTF");
    EXPECT_EQ(glb_json(bytes).find("null"), std::string::npos);
    const tinygltf::Model model = load_glb(bytes);

    // Names, scene, nodes: the part's node under the root that stands it upright.
    ASSERT_EQ(model.scenes.size(), 1u);
    EXPECT_EQ(model.defaultScene, 0);
    EXPECT_EQ(model.scenes[0].name, "torus scene");
    EXPECT_EQ(model.scenes[0].nodes, std::vector<int>{1});
    ASSERT_EQ(model.nodes.size(), 2u);
    EXPECT_EQ(model.nodes[0].name, "torus");
    EXPECT_EQ(model.nodes[0].mesh, 0);
    EXPECT_EQ(model.nodes[1].name, "z-up");
    EXPECT_EQ(model.nodes[1].mesh, -1);
    EXPECT_EQ(model.nodes[1].children, std::vector<int>{0});
    EXPECT_EQ(model.meshes[0].name, "torus");

    // Asset.
    EXPECT_EQ(model.asset.version, "2.0");
    EXPECT_EQ(model.asset.generator.rfind("imp ", 0), 0u);
    const tinygltf::Value& extras = model.asset.extras;
    EXPECT_EQ(extras.Get("curvature").Get<std::string>(), "mean");
    EXPECT_EQ(extras.Get("colormap").Get<std::string>(), "viridis");
    ASSERT_EQ(extras.Get("range").ArrayLen(), 2u);
    EXPECT_EQ(extras.Get("range").Get(0).GetNumberAsDouble(), part.legend->range.lo);
    EXPECT_EQ(extras.Get("range").Get(1).GetNumberAsDouble(), part.legend->range.hi);
    EXPECT_EQ(extras.Get("undefined_vertices").GetNumberAsInt(), 1);
    EXPECT_EQ(model.meshes[0].extras.Get("quantity").Get<std::string>(), "mean");

    // Attributes.
    const tinygltf::Primitive& p = model.meshes[0].primitives.at(0);
    EXPECT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);
    EXPECT_EQ(p.attributes.size(), 4u);
    const auto positions = read_vec3(model, p.attributes.at("POSITION"));
    ASSERT_EQ(positions.size(), original.positions.size());
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (std::size_t i = 0; i < positions.size(); ++i) {
        EXPECT_EQ(positions[i], original.positions[i]);
        lo = glm::min(lo, positions[i]);
        hi = glm::max(hi, positions[i]);
    }
    const tinygltf::Accessor& pa = model.accessors.at(static_cast<std::size_t>(p.attributes.at("POSITION")));
    EXPECT_EQ(pa.minValues, (std::vector<double>{lo.x, lo.y, lo.z}));
    EXPECT_EQ(pa.maxValues, (std::vector<double>{hi.x, hi.y, hi.z}));

    const auto normals = read_vec3(model, p.attributes.at("NORMAL"));
    ASSERT_EQ(normals.size(), original.normals.size());
    for (std::size_t i = 0; i < normals.size(); ++i) {
        EXPECT_NEAR(glm::length(normals[i]), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::distance(normals[i], original.normals[i]), 0.0f, 1e-6f);
    }

    const auto colors = read_vec3(model, p.attributes.at("COLOR_0"));
    const std::vector<glm::vec3> srgb = colors_for(mean, Colormap::viridis, part.legend->range);
    ASSERT_EQ(colors.size(), srgb.size());
    for (std::size_t i = 0; i < colors.size(); ++i) {
        EXPECT_EQ(colors[i], linear_light(srgb[i])) << i;
    }
    EXPECT_NEAR(colors[5].r, srgb_to_linear(0.4), 1e-6);   // the undefined vertex is grey

    const auto k = read_floats(model, p.attributes.at("_CURVATURE"));
    ASSERT_EQ(k.size(), mean.size());
    EXPECT_EQ(k[5], 0.0f);
    for (std::size_t i = 0; i < k.size(); ++i) {
        if (i != 5) {
            EXPECT_EQ(k[i], static_cast<float>(mean[i])) << i;
        }
    }

    EXPECT_EQ(read_indices(model, p.indices), test::plain(original.indices));
    EXPECT_EQ(model.accessors.at(static_cast<std::size_t>(p.indices)).componentType,
              TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);

    // Material.
    ASSERT_EQ(model.materials.size(), 1u);
    const tinygltf::Material& m = model.materials.at(static_cast<std::size_t>(p.material));
    EXPECT_EQ(m.name, "torus material");
    EXPECT_EQ(m.pbrMetallicRoughness.metallicFactor, 0.0);
    EXPECT_EQ(m.pbrMetallicRoughness.roughnessFactor, 0.8);
    EXPECT_EQ(m.pbrMetallicRoughness.baseColorFactor, (std::vector<double>{1.0, 1.0, 1.0, 1.0}));
    EXPECT_FALSE(m.doubleSided);
    EXPECT_TRUE(m.extensions.empty());
    EXPECT_TRUE(model.extensionsUsed.empty());
}

TEST(Gltf, UnlitAddsTheExtensionAndDeclaresIt) {
    ExportScene scene = sphere_scene(1.0f, 1);
    scene.unlit = true;
    const std::string bytes = encode_glb(scene);
    EXPECT_NE(glb_json(bytes).find("\"KHR_materials_unlit\":{}"), std::string::npos);
    const tinygltf::Model model = load_glb(bytes);
    EXPECT_EQ(model.extensionsUsed, std::vector<std::string>{"KHR_materials_unlit"});
    EXPECT_TRUE(model.extensionsRequired.empty());
    ASSERT_EQ(model.materials.size(), 1u);
    EXPECT_EQ(model.materials[0].extensions.count("KHR_materials_unlit"), 1u);
}

TEST(Gltf, ColorNoneIsPlainGrey) {
    const ExportScene scene = sphere_scene(1.0f, 1, {ColorBy::none, Colormap::coolwarm, RangeSpec::automatic()});
    const tinygltf::Model model = load_glb(encode_glb(scene));
    const tinygltf::Primitive& p = model.meshes[0].primitives.at(0);
    EXPECT_EQ(p.attributes.count("COLOR_0"), 0u);
    EXPECT_EQ(p.attributes.count("_CURVATURE"), 0u);
    const double g = srgb_to_linear(0.7f);
    EXPECT_EQ(model.materials[0].pbrMetallicRoughness.baseColorFactor, (std::vector<double>{g, g, g, 1.0}));
    EXPECT_EQ(model.asset.extras.Get("curvature").Get<std::string>(), "none");
    EXPECT_FALSE(model.asset.extras.Has("colormap"));
}

TEST(Gltf, EmbeddedGltfRoundTrips) {
    const ExportScene scene = sphere_scene(3.0f, 2);
    const std::string text = encode_gltf(scene);
    EXPECT_NE(text.find("\"uri\": \"data:application/octet-stream;base64,"), std::string::npos);
    EXPECT_EQ(text.find("null"), std::string::npos);
    const tinygltf::Model model = load_gltf(text);
    const tinygltf::Primitive& p = model.meshes.at(0).primitives.at(0);
    EXPECT_EQ(read_vec3(model, p.attributes.at("POSITION")), test::plain(scene.surfaces[0].mesh.positions));
    EXPECT_EQ(read_indices(model, p.indices), test::plain(scene.surfaces[0].mesh.indices));
    for (float v : read_floats(model, p.attributes.at("_CURVATURE"))) EXPECT_EQ(v, 1.0f / 3.0f);
    EXPECT_EQ(model.nodes.at(0).name, "sphere");
}

TEST(Gltf, LargeMeshesUseThirtyTwoBitIndices) {
    const ExportScene scene = sphere_scene(1.0f, 7);   // 163842 vertices
    ASSERT_GT(scene.surfaces[0].mesh.positions.size(), 65535u);
    const tinygltf::Model model = load_glb(encode_glb(scene));
    const tinygltf::Primitive& p = model.meshes.at(0).primitives.at(0);
    EXPECT_EQ(model.accessors.at(static_cast<std::size_t>(p.indices)).componentType,
              TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    EXPECT_EQ(read_indices(model, p.indices), test::plain(scene.surfaces[0].mesh.indices));
}

// Over many blocks of the stream: every vertex's normal, colour and curvature as the
// whole arrays the writer once made would have held them.
void expect_streamed_attributes(const tinygltf::Model& model, const TrianglePart& part) {
    const tinygltf::Primitive& p = model.meshes.at(0).primitives.at(0);
    const auto normals = read_vec3(model, p.attributes.at("NORMAL"));
    const auto colors = read_vec3(model, p.attributes.at("COLOR_0"));
    const auto k = read_floats(model, p.attributes.at("_CURVATURE"));
    const std::vector<glm::vec3> srgb = colors_for(part.curvature, part.legend->colormap, part.legend->range);
    const std::size_t n = part.mesh.positions.size();
    ASSERT_EQ(normals.size(), n);
    ASSERT_EQ(colors.size(), n);
    ASSERT_EQ(k.size(), n);
    float lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < n; ++i) {
        // The mesh's own normal where it is unit already, made unit where not.
        const glm::vec3 own = part.mesh.normals[i];
        ASSERT_EQ(normals[i], unit_as_stored(own) ? own : *unit_in_float(glm::dvec3(own))) << i;
        ASSERT_NEAR(glm::dot(glm::dvec3(normals[i]), glm::dvec3(normals[i])), 1.0, 0x1p-21) << i;
        ASSERT_EQ(colors[i], linear_light(srgb[i])) << i;
        const float want = std::isfinite(part.curvature[i]) ? static_cast<float>(part.curvature[i]) : 0.0f;
        ASSERT_EQ(k[i], want) << i;
        lo = std::min(lo, want);
        hi = std::max(hi, want);
    }
    const tinygltf::Accessor& a = model.accessors.at(static_cast<std::size_t>(p.attributes.at("_CURVATURE")));
    EXPECT_EQ(a.minValues, std::vector<double>{lo});
    EXPECT_EQ(a.maxValues, std::vector<double>{hi});
}

// `normal_scale` 1 leaves the icosphere's unit normals, which files hold as they are;
// another scale makes them all be made unit, block by block.
ExportScene big_coloured_sphere(float normal_scale = 1.0f) {
    Mesh mesh = test::icosphere(1.5f, 7);   // 163842 vertices: ten blocks of the stream
    for (glm::vec3& n : mesh.normals) n *= normal_scale;
    HugePageVector<double> k(mesh.positions.size());
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = mesh.positions[i].z * mesh.positions[i].x + 1e-3 * (i % 101);
    for (std::size_t i = 5; i < k.size(); i += 1001) k[i] = kNaN;
    ExportScene scene;
    scene.surfaces.push_back(colored_surface(std::move(mesh), std::move(k), {ColorBy::mean, Colormap::coolwarm,
                                                                             RangeSpec::automatic()}, "sphere"));
    return scene;
}

TEST(Gltf, ColoursNormalsAndCurvatureOfALargeMeshRoundTrip) {
    for (const float normal_scale : {1.0f, 3.0f}) {
        const ExportScene scene = big_coloured_sphere(normal_scale);
        expect_streamed_attributes(load_glb(encode_glb(scene)), scene.surfaces[0]);
        expect_streamed_attributes(load_gltf(encode_gltf(scene)), scene.surfaces[0]);
    }
}

TEST(Gltf, StreamedAndInMemoryGlbAreTheSameBytes) {
    const ExportScene scene = big_coloured_sphere();
    std::string streamed;
    std::size_t pieces = 0;
    encode_glb(scene, [&](std::string_view piece) {
        streamed += piece;
        ++pieces;
    });
    EXPECT_EQ(streamed, encode_glb(scene));
    EXPECT_GT(pieces, 10u);   // in blocks, not one whole array at a time
}

TEST(Gltf, TheContainerIsAHeaderTheJsonChunkAndTheBinChunk) {
    const std::string bytes = encode_glb(sphere_scene(1.0f, 2));
    const auto u32_at = [&bytes](std::size_t at) {
        std::uint32_t v = 0;
        for (std::size_t k = 4; k-- > 0;) v = v << 8 | static_cast<unsigned char>(bytes.at(at + k));
        return v;
    };
    EXPECT_EQ(bytes.substr(0, 4), "glTF");
    EXPECT_EQ(u32_at(4), 2u);
    EXPECT_EQ(u32_at(8), bytes.size());
    const std::uint32_t json_size = u32_at(12);
    EXPECT_EQ(json_size % 4, 0u);
    EXPECT_EQ(bytes.substr(16, 4), "JSON");
    const std::string json = bytes.substr(20, json_size);
    EXPECT_EQ(json.front(), '{');
    // The one buffer, the BIN chunk, is the JSON's last member; spaces pad it.
    const std::size_t bin_at = 20 + json_size;
    const std::uint32_t bin_size = u32_at(bin_at);
    EXPECT_EQ(bin_at + 8 + bin_size, bytes.size());
    EXPECT_EQ(bytes.substr(bin_at + 4, 4), std::string("BIN\0", 4));
    const std::string last = ",\"buffers\":[{\"byteLength\":" + std::to_string(bin_size) + "}]}";
    const std::size_t end = json.find_last_not_of(' ') + 1;
    ASSERT_GE(end, last.size());
    EXPECT_EQ(json.substr(end - last.size(), last.size()), last);
    EXPECT_LT(json_size - end, 4u);
    EXPECT_EQ(json.find("\"buffers\""), end - last.size() + 1);   // no other buffers member
}

TEST(Gltf, LinePartsBecomeLinesPrimitivesBesideTheSurface) {
    ExportScene scene = sphere_scene(1.0f, 1);
    LinePart lines;
    lines.name = "gradients";
    lines.positions = {{0, 0, 1}, {0, 0, 1.2f}, {1, 0, 0}, {1.2f, 0, 0}};
    lines.colors = {{1, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 0, 1}};
    scene.lines.push_back(lines);
    const tinygltf::Model model = load_glb(encode_glb(scene));
    ASSERT_EQ(model.nodes.size(), 3u);
    EXPECT_EQ(model.scenes.at(0).nodes, std::vector<int>{2});
    EXPECT_EQ(model.nodes[2].children, (std::vector<int>{0, 1}));
    EXPECT_EQ(model.nodes[1].name, "gradients");
    const tinygltf::Primitive& p = model.meshes.at(static_cast<std::size_t>(model.nodes[1].mesh)).primitives.at(0);
    EXPECT_EQ(p.mode, TINYGLTF_MODE_LINE);
    EXPECT_EQ(p.indices, -1);
    EXPECT_EQ(read_vec3(model, p.attributes.at("POSITION")), lines.positions);
    const auto colors = read_vec3(model, p.attributes.at("COLOR_0"));
    EXPECT_EQ(colors[0], glm::vec3(1, 0, 0));   // pure colours are the same in linear
    EXPECT_EQ(colors[3], glm::vec3(0, 0, 1));
    EXPECT_EQ(model.materials.size(), 2u);
}

TEST(Gltf, NormalsAreRenormalisedAndRepaired) {
    ExportScene scene = sphere_scene(1.0f, 1);
    Mesh& mesh = scene.surfaces[0].mesh;
    mesh.normals[0] *= 3.0f;                       // not unit
    mesh.normals[1] = glm::vec3(0.0f);             // degenerate: rebuilt from faces
    mesh.normals[2] = glm::vec3(std::nanf(""));   // not finite: rebuilt from faces
    const tinygltf::Model model = load_glb(encode_glb(scene));
    const auto normals = read_vec3(model, model.meshes[0].primitives[0].attributes.at("NORMAL"));
    for (std::size_t i : {0u, 1u, 2u}) {
        EXPECT_NEAR(glm::length(normals[i]), 1.0f, 1e-6f);
        // Outward on a sphere, to within the facets' tilt.
        EXPECT_GT(glm::dot(normals[i], glm::normalize(mesh.positions[i])), 0.95f) << i;
    }
}

// A node's own transform as glTF defines it: its matrix (column-major), or T * R * S.
glm::dmat4 local_transform(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());
    glm::dmat4 m(1.0);
    if (node.translation.size() == 3) {
        m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (node.rotation.size() == 4) {   // glTF stores x, y, z, w
        m *= glm::mat4_cast(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
    }
    if (node.scale.size() == 3) m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    return m;
}

// The world transform of every node with a mesh, composed from the default scene's roots
// down; each mesh node must be reached once.
std::map<int, glm::dmat4> mesh_world_transforms(const tinygltf::Model& model) {
    std::map<int, glm::dmat4> out;
    std::vector<std::pair<int, glm::dmat4>> stack;
    const tinygltf::Scene& scene = model.scenes.at(static_cast<std::size_t>(model.defaultScene));
    for (int root : scene.nodes) stack.emplace_back(root, glm::dmat4(1.0));
    while (!stack.empty()) {
        const auto [index, parent] = stack.back();
        stack.pop_back();
        const tinygltf::Node& node = model.nodes.at(static_cast<std::size_t>(index));
        const glm::dmat4 world = parent * local_transform(node);
        if (node.mesh >= 0) {
            EXPECT_TRUE(out.emplace(index, world).second) << "node " << index << " reached twice";
        }
        for (int child : node.children) stack.emplace_back(child, world);
    }
    return out;
}

struct WorldBox {
    glm::dvec3 lo{INFINITY};
    glm::dvec3 hi{-INFINITY};
};

// A script's shape tall along z and above z = 0, with a gradient line from its top
// straight up: glTF viewers are y-up, so the file must show it tall along +y, above
// y = 0, with its normals and lines turned alike, and the parts' own coordinates still
// the script's.
void expect_standing_upright(const tinygltf::Model& model, const ExportScene& scene) {
    const std::map<int, glm::dmat4> world = mesh_world_transforms(model);
    ASSERT_EQ(world.size(), 2u);
    WorldBox box;
    glm::dvec3 top_normal(0.0), line_direction(0.0);
    for (const auto& [index, m] : world) {
        EXPECT_NEAR(glm::determinant(m), 1.0, 1e-12) << "a rotation keeps the triangles' winding";
        const tinygltf::Node& node = model.nodes.at(static_cast<std::size_t>(index));
        const tinygltf::Primitive& p = model.meshes.at(static_cast<std::size_t>(node.mesh)).primitives.at(0);
        const auto positions = read_vec3(model, p.attributes.at("POSITION"));
        std::vector<glm::dvec3> placed;
        for (const glm::vec3& v : positions) placed.push_back(glm::dvec3(m * glm::dvec4(glm::dvec3(v), 1.0)));
        if (p.mode == TINYGLTF_MODE_LINE) {
            EXPECT_EQ(positions, scene.lines.at(0).positions);
            line_direction = glm::normalize(placed.at(1) - placed.at(0));
            continue;
        }
        EXPECT_EQ(positions, test::plain(scene.surfaces.at(0).mesh.positions));
        for (const glm::dvec3& w : placed) {
            box.lo = glm::min(box.lo, w);
            box.hi = glm::max(box.hi, w);
        }
        const auto normals = read_vec3(model, p.attributes.at("NORMAL"));
        const auto top = std::max_element(placed.begin(), placed.end(),
                                          [](const glm::dvec3& a, const glm::dvec3& b) { return a.y < b.y; });
        top_normal = glm::dmat3(m) * glm::dvec3(normals.at(static_cast<std::size_t>(top - placed.begin())));
    }
    constexpr double eps = 1e-6;
    EXPECT_NEAR(box.lo.x, -0.5, eps);
    EXPECT_NEAR(box.hi.x, 0.5, eps);
    EXPECT_NEAR(box.lo.y, 1.0, eps);   // the script's z = 1 ... 5
    EXPECT_NEAR(box.hi.y, 5.0, eps);
    EXPECT_NEAR(box.lo.z, -0.5, eps);  // the script's y, turned to -z
    EXPECT_NEAR(box.hi.z, 0.5, eps);
    EXPECT_NEAR(glm::distance(top_normal, glm::dvec3(0, 1, 0)), 0.0, eps);
    EXPECT_NEAR(glm::distance(line_direction, glm::dvec3(0, 1, 0)), 0.0, eps);
}

ExportScene tall_scene() {
    // The unit sphere stretched to an ellipsoid of semi-axes 0.5, 0.5, 2 centred at z = 3.
    const glm::vec3 axes(0.5f, 0.5f, 2.0f);
    Mesh mesh = test::icosphere(1.0f, 3);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3 p = mesh.positions[i] * axes;
        mesh.normals[i] = glm::normalize(p / (axes * axes));
        mesh.positions[i] = p + glm::vec3(0, 0, 3);
    }
    HugePageVector<double> h(mesh.positions.size(), 1.0);
    ExportScene scene;
    scene.surfaces.push_back(colored_surface(std::move(mesh), std::move(h), {}, "ellipsoid"));
    LinePart up;
    up.name = "gradients";
    up.positions = {{0, 0, 5}, {0, 0, 5.5f}};
    scene.lines.push_back(up);
    return scene;
}

TEST(Gltf, AShapeTallAlongZStandsTallAlongYInTheFile) {
    const ExportScene scene = tall_scene();
    expect_standing_upright(load_glb(encode_glb(scene)), scene);
    expect_standing_upright(load_gltf(encode_gltf(scene)), scene);
}

std::string encode_error(const ExportScene& scene) {
    try {
        encode_glb(scene);
    } catch (const UserError& e) {
        return e.what();
    }
    return "no error";
}

TEST(Gltf, BadInputIsRefusedWithAClearMessage) {
    EXPECT_EQ(encode_error(ExportScene{}), "nothing to export: the scene has no parts");
    ExportScene empty;
    empty.surfaces.emplace_back();
    EXPECT_EQ(encode_error(empty), "surface 'surface': the mesh has no triangles (the shape's surface is empty)");

    ExportScene bad_index = sphere_scene(1.0f, 0);
    bad_index.surfaces[0].mesh.indices[4] = 12;
    EXPECT_EQ(encode_error(bad_index), "surface 'sphere': triangle 1 refers to vertex 12, but there are 12 vertices");

    ExportScene nan_position = sphere_scene(1.0f, 0);
    nan_position.surfaces[0].mesh.positions[3].y = std::nanf("");
    EXPECT_EQ(encode_error(nan_position), "surface 'sphere': vertex 3 has a non-finite position");

    ExportScene short_curvature = sphere_scene(1.0f, 0);
    short_curvature.surfaces[0].curvature.pop_back();
    EXPECT_EQ(encode_error(short_curvature), "surface 'sphere': 11 curvature values for 12 vertices");

    ExportScene no_legend = sphere_scene(1.0f, 0);
    no_legend.surfaces[0].legend.reset();
    EXPECT_EQ(encode_error(no_legend), "surface 'sphere': colours from curvature need a legend (its colormap and range)");

    ExportScene both = sphere_scene(1.0f, 0);
    both.surfaces[0].colors.assign(12, glm::vec3(1.0f));
    EXPECT_EQ(encode_error(both), "surface 'sphere': has stored colours as well as colours from curvature");

    ExportScene no_values = sphere_scene(1.0f, 0);
    no_values.surfaces[0].curvature.clear();
    EXPECT_EQ(encode_error(no_values), "surface 'sphere': 0 curvature values for 12 vertices");

    ExportScene odd_lines;
    odd_lines.lines.push_back(LinePart{"gradients", {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, {}, {}, glm::vec3(1.0f)});
    EXPECT_EQ(encode_error(odd_lines), "lines 'gradients': 3 positions do not make whole segments (2 each)");
}

// The checks run on all cores over blocks of a large mesh; the message still names the
// first bad vertex and triangle, wherever the others lie.
TEST(Gltf, BadInputInALargeMeshNamesTheFirstFault) {
    ExportScene bad_index = big_coloured_sphere();
    auto& indices = bad_index.surfaces[0].mesh.indices;
    const std::size_t n = bad_index.surfaces[0].mesh.positions.size();
    indices[indices.size() - 2] = static_cast<std::uint32_t>(n);
    indices[300001] = static_cast<std::uint32_t>(n + 7);
    indices[70000] = static_cast<std::uint32_t>(n + 5);
    EXPECT_EQ(encode_error(bad_index), "surface 'sphere': triangle 23333 refers to vertex " + std::to_string(n + 5) +
                                           ", but there are " + std::to_string(n) + " vertices");

    ExportScene nan_position = big_coloured_sphere();
    nan_position.surfaces[0].mesh.positions[150000].x = INFINITY;
    nan_position.surfaces[0].mesh.positions[40000].z = std::nanf("");
    nan_position.surfaces[0].mesh.positions[90000].y = std::nanf("");
    EXPECT_EQ(encode_error(nan_position), "surface 'sphere': vertex 40000 has a non-finite position");
}

TEST(Gltf, ColoringRefusesAMismatchedCurvatureArray) {
    try {
        colored_surface(test::icosphere(1.0f, 0), HugePageVector<double>(3, 1.0), SurfaceColoring{}, "ball");
        FAIL() << "expected an error";
    } catch (const UserError& e) {
        EXPECT_STREQ(e.what(), "cannot colour 'ball': 3 curvature values for 12 vertices");
    }
}

}  // namespace
}  // namespace imp
