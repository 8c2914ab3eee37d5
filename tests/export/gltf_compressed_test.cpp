// The compressed .glb (KHR_mesh_quantization, EXT_meshopt_compression) decoded with
// meshoptimizer's own decoders: the same triangles as the plain file, wound the same
// way; positions within half a quantization step; curvature bit for bit; normals and
// colours within one step of their integer types.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include "base/user_error.hpp"
#include "export/encoders.hpp"
#include "export/surface_colors.hpp"
#include "glb_chunks.hpp"
#include "sample_meshes.hpp"

namespace imp {
namespace {

using test::Glb;

// The bytes of a compressed view, decoded.
std::vector<unsigned char> decode_view(const Glb& glb, int view_index) {
    const nlohmann::json& view = glb.json["bufferViews"][view_index];
    EXPECT_EQ(view["buffer"], 1);   // its place is in the fallback buffer
    const nlohmann::json& e = view["extensions"]["EXT_meshopt_compression"];
    const std::size_t count = e["count"], stride = e["byteStride"], offset = e["byteOffset"], length = e["byteLength"];
    EXPECT_EQ(e["buffer"], 0);
    std::vector<unsigned char> out(count * stride);
    const auto* source = reinterpret_cast<const unsigned char*>(glb.bin.data()) + offset;
    const int status = e["mode"] == "TRIANGLES"
                           ? (stride == 2 ? meshopt_decodeIndexBuffer(reinterpret_cast<unsigned short*>(out.data()), count, source, length)
                                          : meshopt_decodeIndexBuffer(reinterpret_cast<unsigned int*>(out.data()), count, source, length))
                           : meshopt_decodeVertexBuffer(out.data(), count, stride, source, length);
    EXPECT_EQ(status, 0);
    return out;
}

template <typename T>
T element(const std::vector<unsigned char>& bytes, std::size_t stride, std::size_t i, int component) {
    T v;
    std::memcpy(&v, bytes.data() + i * stride + component * sizeof(T), sizeof(T));
    return v;
}

using Triangle = std::array<std::uint32_t, 3>;

// A triangle as its rotation that starts at its lowest index (the winding kept).
Triangle canonical(Triangle t) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    return t;
}

void expect_decodes_to(const TrianglePart& part, const std::string& bytes) {
    const Glb glb = test::split_glb(bytes);
    ASSERT_TRUE(glb.json.contains("extensionsRequired"));
    const nlohmann::json& primitive = glb.json["meshes"][0]["primitives"][0];
    const nlohmann::json& node = glb.json["nodes"][0];
    const double step = node["scale"][0];
    const glm::dvec3 origin(node["translation"][0], node["translation"][1], node["translation"][2]);
    auto view_of = [&](const char* attribute) { return glb.json["accessors"][primitive["attributes"][attribute].get<int>()]; };

    const nlohmann::json position = view_of("POSITION");
    EXPECT_EQ(position["componentType"], 5123);   // UNSIGNED_SHORT
    const auto positions = decode_view(glb, position["bufferView"]);
    const auto normals = decode_view(glb, view_of("NORMAL")["bufferView"]);
    const auto curvature = decode_view(glb, view_of("_CURVATURE")["bufferView"]);
    const nlohmann::json indices_accessor = glb.json["accessors"][primitive["indices"].get<int>()];
    const auto index_bytes = decode_view(glb, indices_accessor["bufferView"]);
    const std::size_t n = position["count"];
    ASSERT_EQ(n, part.mesh.positions.size());

    // Each decoded vertex is the plain vertex whose position quantizes to its steps.
    std::map<std::array<long, 3>, std::vector<std::uint32_t>> by_step;
    for (std::uint32_t v = 0; v < n; ++v) {
        const glm::dvec3 q = glm::round((glm::dvec3(part.mesh.positions[v]) - origin) / step);
        by_step[{long(q.x), long(q.y), long(q.z)}].push_back(v);
    }
    std::vector<std::uint32_t> plain_of(n);
    for (std::size_t v = 0; v < n; ++v) {
        const std::array<long, 3> key{element<std::uint16_t>(positions, 8, v, 0), element<std::uint16_t>(positions, 8, v, 1),
                                      element<std::uint16_t>(positions, 8, v, 2)};
        const float k = element<float>(curvature, 4, v, 0);
        const auto& candidates = by_step[key];
        const auto match = std::find_if(candidates.begin(), candidates.end(), [&](std::uint32_t u) {
            return static_cast<float>(part.curvature[u]) == k;   // finite on a torus
        });
        ASSERT_NE(match, candidates.end()) << "vertex " << v;
        plain_of[v] = *match;
        const glm::dvec3 decoded = origin + step * glm::dvec3(key[0], key[1], key[2]);
        EXPECT_LE(glm::length(decoded - glm::dvec3(part.mesh.positions[*match])), step * std::sqrt(3.0) / 2 * 1.0001);
        const glm::dvec3 normal(element<std::int8_t>(normals, 4, v, 0) / 127.0, element<std::int8_t>(normals, 4, v, 1) / 127.0,
                                element<std::int8_t>(normals, 4, v, 2) / 127.0);
        EXPECT_LE(glm::length(normal - glm::dvec3(glm::normalize(part.mesh.normals[*match]))), std::sqrt(3.0) / 127);
    }

    const std::size_t stride = indices_accessor["componentType"] == 5123 ? 2 : 4;
    std::multiset<Triangle> decoded, plain;
    for (std::size_t t = 0; t < part.mesh.indices.size(); t += 3) {
        Triangle d{}, p{};
        for (int c = 0; c < 3; ++c) {
            const std::size_t i = t + c;
            d[c] = plain_of[stride == 2 ? element<std::uint16_t>(index_bytes, 2, i, 0) : element<std::uint32_t>(index_bytes, 4, i, 0)];
            p[c] = part.mesh.indices[i];
        }
        decoded.insert(canonical(d));
        plain.insert(canonical(p));
    }
    EXPECT_TRUE(decoded == plain);
}

ExportScene torus_scene(int major, int minor) {
    test::TorusSample torus = test::torus(2.0, 0.7, major, minor);
    ExportScene scene;
    scene.compress = true;
    scene.surfaces.push_back(colored_surface(torus.mesh, torus.mean, {ColorBy::mean, Colormap::coolwarm, RangeSpec::automatic()}, "torus"));
    return scene;
}

TEST(GltfCompressed, DecodesToThePlainMeshWith16BitIndices) {
    const ExportScene scene = torus_scene(48, 24);
    expect_decodes_to(scene.surfaces[0], encode_glb(scene));
}

TEST(GltfCompressed, DecodesToThePlainMeshWith32BitIndices) {
    const ExportScene scene = torus_scene(400, 200);   // 80,000 vertices
    expect_decodes_to(scene.surfaces[0], encode_glb(scene));
}

TEST(GltfCompressed, IsSmallerThanThePlainFile) {
    ExportScene scene = torus_scene(400, 200);
    const std::size_t compressed = encode_glb(scene).size();
    scene.compress = false;
    const std::size_t plain = encode_glb(scene).size();
    EXPECT_LT(compressed * 3, plain) << compressed << " against " << plain;
}

TEST(GltfCompressed, FeaturesFollowTheirVertices) {
    // Each vertex's curvature is its own index, so the decoded curvature names the plain
    // vertex a decoded one came from.
    test::TorusSample torus = test::torus(2.0, 0.7, 24, 12);
    VertexCurvatures marked;
    for (std::size_t v = 0; v < torus.mesh.positions.size(); ++v) {
        marked.values.push_back(static_cast<double>(v));
        marked.features.push_back(static_cast<SurfaceFeature>(v % 4));
    }
    ExportScene scene;
    scene.compress = true;
    scene.surfaces.push_back(colored_surface_with_features(torus.mesh, marked, {}, "torus"));
    const Glb glb = test::split_glb(encode_glb(scene));
    const nlohmann::json& primitive = glb.json["meshes"][0]["primitives"][0];
    auto view_of = [&](const char* attribute) { return glb.json["accessors"][primitive["attributes"][attribute].get<int>()]; };
    const auto curvature = decode_view(glb, view_of("_CURVATURE")["bufferView"]);
    const auto features = decode_view(glb, view_of("_FEATURE")["bufferView"]);
    const std::size_t n = view_of("_FEATURE")["count"];
    ASSERT_EQ(n, torus.mesh.positions.size());
    for (std::size_t v = 0; v < n; ++v) {
        const auto plain = static_cast<std::size_t>(element<float>(curvature, 4, v, 0));
        EXPECT_EQ(element<float>(features, 4, v, 0), static_cast<float>(plain % 4)) << v;
    }
}

TEST(GltfCompressed, IsWrittenAsGlbOnly) {
    const ExportScene scene = torus_scene(12, 6);
    EXPECT_THROW(encode_gltf(scene), UserError);
}

}  // namespace
}  // namespace imp
