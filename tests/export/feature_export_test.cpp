// Vertices on creases and singular ones in the files: colored_surface_with_features
// leaves them out of the automatic range, and glTF marks them per vertex (_FEATURE)
// and counts them beside the legend (feature_vertices); a surface with none writes
// what it always did.

#include <cstring>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "base/user_error.hpp"
#include "export/encoders.hpp"
#include "export/surface_colors.hpp"
#include "glb_chunks.hpp"
#include "sample_meshes.hpp"

namespace imp {
namespace {

// A sphere of radius 2 (H = 0.5) with every tenth vertex on an edge storing -3 and one
// singular vertex storing 400, the bound of a fine mesh.
VertexCurvatures marked_sphere(const Mesh& mesh) {
    VertexCurvatures v;
    v.values.assign(mesh.positions.size(), 0.5);
    v.features.assign(mesh.positions.size(), SurfaceFeature::smooth);
    for (std::size_t i = 0; i < mesh.positions.size(); i += 10) {
        v.values[i] = -3.0;
        v.features[i] = SurfaceFeature::edge;
    }
    v.values[7] = 400.0;
    v.features[7] = SurfaceFeature::singular;
    v.features[13] = SurfaceFeature::corner;
    return v;
}

using test::Glb;

std::vector<float> floats_of(const Glb& glb, const nlohmann::json& primitive, const char* attribute) {
    const nlohmann::json& accessor = glb.json["accessors"][primitive["attributes"][attribute].get<int>()];
    EXPECT_EQ(accessor["componentType"], 5126);   // FLOAT
    EXPECT_EQ(accessor["type"], "SCALAR");
    const nlohmann::json& view = glb.json["bufferViews"][accessor["bufferView"].get<int>()];
    std::vector<float> out(accessor["count"].get<std::size_t>());
    std::memcpy(out.data(), glb.bin.data() + view.value("byteOffset", 0), out.size() * sizeof(float));
    return out;
}

TEST(FeatureExport, TheAutomaticRangeIsTheSmoothVertices) {
    const Mesh mesh = test::icosphere(2.0f, 3);
    const VertexCurvatures marked = marked_sphere(mesh);
    const TrianglePart part = colored_surface_with_features(mesh, marked, {});
    ASSERT_TRUE(part.legend);
    // All smooth vertices store 0.5: coolwarm's one-value range.
    EXPECT_EQ(part.legend->range, (ColorRange{-0.5, 0.5}));
    EXPECT_TRUE(part.features == marked.features);
    EXPECT_EQ(part.curvature[7], 400.0);
    // The same values without their features: the edges' -3 widen the range.
    const TrianglePart unmarked = colored_surface(mesh, marked.values, {});
    EXPECT_EQ(unmarked.legend->range, (ColorRange{-3, 3}));
    EXPECT_TRUE(unmarked.features.empty());
}

TEST(FeatureExport, GlbMarksEachVertexAndTheLegend) {
    const Mesh mesh = test::icosphere(2.0f, 3);
    const VertexCurvatures marked = marked_sphere(mesh);
    ExportScene scene;
    scene.surfaces.push_back(colored_surface_with_features(mesh, marked, {}, "sphere"));
    const Glb glb = test::split_glb(encode_glb(scene));
    const nlohmann::json& primitive = glb.json["meshes"][0]["primitives"][0];
    const std::vector<float> features = floats_of(glb, primitive, "_FEATURE");
    ASSERT_EQ(features.size(), mesh.positions.size());
    for (std::size_t v = 0; v < features.size(); ++v)
        EXPECT_EQ(features[v], static_cast<float>(marked.features[v])) << v;
    const nlohmann::json& accessor = glb.json["accessors"][primitive["attributes"]["_FEATURE"].get<int>()];
    EXPECT_EQ(accessor["min"], nlohmann::json::array({0}));
    EXPECT_EQ(accessor["max"], nlohmann::json::array({3}));
    const nlohmann::json counts = {{"edge", (mesh.positions.size() + 9) / 10}, {"corner", 1}, {"singular", 1}};
    EXPECT_EQ(glb.json["asset"]["extras"]["feature_vertices"], counts);
    EXPECT_EQ(glb.json["meshes"][0]["extras"]["feature_vertices"], counts);
    EXPECT_EQ(floats_of(glb, primitive, "_CURVATURE")[7], 400.0f);
}

TEST(FeatureExport, ASurfaceWithNoneWritesTheSameBytesAsBefore) {
    const Mesh mesh = test::icosphere(2.0f, 2);
    VertexCurvatures smooth;
    smooth.values.assign(mesh.positions.size(), 0.5);
    smooth.features.assign(mesh.positions.size(), SurfaceFeature::smooth);
    ExportScene with, without;
    with.surfaces.push_back(colored_surface_with_features(mesh, smooth, {}, "sphere"));
    without.surfaces.push_back(colored_surface(mesh, smooth.values, {}, "sphere"));
    const std::string bytes = encode_glb(with);
    EXPECT_EQ(bytes, encode_glb(without));
    EXPECT_EQ(bytes.find("_FEATURE"), std::string::npos);
    EXPECT_EQ(bytes.find("feature_vertices"), std::string::npos);
}

TEST(FeatureExport, CountsMustMatchTheVertices) {
    const Mesh mesh = test::icosphere(1.0f, 1);
    VertexCurvatures short_features = marked_sphere(mesh);
    short_features.features.pop_back();
    EXPECT_THROW(colored_surface_with_features(mesh, short_features, {}), UserError);
    ExportScene scene;
    scene.surfaces.push_back(colored_surface_with_features(mesh, marked_sphere(mesh), {}));
    scene.surfaces[0].features.pop_back();
    EXPECT_THROW(encode_glb(scene), UserError);
}

}  // namespace
}  // namespace imp
