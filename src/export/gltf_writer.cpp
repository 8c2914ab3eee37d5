// glTF 2.0 (.glb and .gltf) through tinygltf. Every part becomes a named node with a
// named mesh of one primitive and its own material; all data lives in one buffer,
// one tightly packed bufferView per accessor, each starting 4-byte aligned.

#include <cstring>
#include <limits>
#include <span>
#include <sstream>

#include <tiny_gltf.h>

#include "export/encoders.hpp"
#include "export/export_error.hpp"
#include "export/prepared.hpp"

namespace imp {

namespace {

constexpr int kArrayBuffer = TINYGLTF_TARGET_ARRAY_BUFFER;
constexpr int kElementArrayBuffer = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
constexpr const char* kUnlit = "KHR_materials_unlit";

tinygltf::Value legend_value(const ColorLegend& legend, const std::string& quantity_key) {
    tinygltf::Value::Object o;
    o[quantity_key] = tinygltf::Value(legend.quantity);
    o["colormap"] = tinygltf::Value(std::string(colormap_name(legend.colormap)));
    o["range"] = tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(legend.range.lo),
                                                        tinygltf::Value(legend.range.hi)});
    o["undefined_vertices"] = tinygltf::Value(static_cast<int>(legend.undefined_count));
    return tinygltf::Value(std::move(o));
}

std::vector<glm::vec3> to_linear(std::span<const glm::vec3> srgb) {
    std::vector<glm::vec3> out;
    out.reserve(srgb.size());
    for (glm::vec3 c : srgb) out.emplace_back(srgb_to_linear(glm::dvec3(c)));
    return out;
}

class GltfBuilder {
public:
    explicit GltfBuilder(bool unlit) : unlit_(unlit) {
        model_.buffers.emplace_back();
        model_.asset.version = "2.0";
        model_.asset.generator = generator_name();
        if (unlit_) model_.extensionsUsed.push_back(kUnlit);
    }

    void add_surface(const PreparedSurface& prepared) {
        const TrianglePart& part = *prepared.part;
        tinygltf::Primitive primitive;
        primitive.mode = TINYGLTF_MODE_TRIANGLES;
        primitive.attributes["POSITION"] = add_vec3(part.mesh.positions, true);
        primitive.attributes["NORMAL"] = add_vec3(prepared.normals, false);
        if (!part.colors.empty()) primitive.attributes["COLOR_0"] = add_vec3(to_linear(part.colors), false);
        if (!prepared.curvature.empty()) primitive.attributes["_CURVATURE"] = add_scalars(prepared.curvature);
        primitive.indices = add_indices(part.mesh.indices, part.mesh.positions.size());
        primitive.material = add_material(part.name, part.base_color, part.double_sided);
        add_node(part.name, std::move(primitive), part.legend);
    }

    void add_lines(const LinePart& part) {
        tinygltf::Primitive primitive;
        primitive.mode = TINYGLTF_MODE_LINE;
        primitive.attributes["POSITION"] = add_vec3(part.positions, true);
        if (!part.colors.empty()) primitive.attributes["COLOR_0"] = add_vec3(to_linear(part.colors), false);
        primitive.material = add_material(part.name, part.base_color, false);
        add_node(part.name, std::move(primitive), part.legend);
    }

    // The asset's extras carry the main surface's legend (or "curvature": "none").
    tinygltf::Model finish(const ExportScene& scene) {
        const ColorLegend* legend = nullptr;
        if (!scene.surfaces.empty() && scene.surfaces.front().legend) legend = &*scene.surfaces.front().legend;
        if (legend) {
            model_.asset.extras = legend_value(*legend, "curvature");
        } else {
            model_.asset.extras = tinygltf::Value(tinygltf::Value::Object{{"curvature", tinygltf::Value(std::string("none"))}});
        }
        tinygltf::Scene gltf_scene;
        gltf_scene.name = scene.name.empty() ? "imp" : scene.name;   // never an empty object
        for (std::size_t i = 0; i < model_.nodes.size(); ++i) gltf_scene.nodes.push_back(static_cast<int>(i));
        model_.scenes.push_back(std::move(gltf_scene));
        model_.defaultScene = 0;
        return std::move(model_);
    }

private:
    int add_view(const void* bytes, std::size_t size, int target) {
        std::vector<unsigned char>& data = model_.buffers[0].data;
        data.resize((data.size() + 3) / 4 * 4, 0);   // each view 4-byte aligned
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = data.size();
        view.byteLength = size;
        view.target = target;
        const auto* p = static_cast<const unsigned char*>(bytes);
        data.insert(data.end(), p, p + size);
        model_.bufferViews.push_back(std::move(view));
        return static_cast<int>(model_.bufferViews.size() - 1);
    }

    int add_accessor(int view, int component_type, std::size_t count, int type,
                     std::vector<double> min = {}, std::vector<double> max = {}) {
        tinygltf::Accessor accessor;
        accessor.bufferView = view;
        accessor.componentType = component_type;
        accessor.count = count;
        accessor.type = type;
        accessor.minValues = std::move(min);
        accessor.maxValues = std::move(max);
        model_.accessors.push_back(std::move(accessor));
        return static_cast<int>(model_.accessors.size() - 1);
    }

    // with_bounds: min and max exactly as the stored floats (glTF requires them for
    // POSITION and the validator checks them to the bit).
    int add_vec3(std::span<const glm::vec3> values, bool with_bounds) {
        const int view = add_view(values.data(), values.size_bytes(), kArrayBuffer);
        std::vector<double> min, max;
        if (with_bounds) {
            glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
            for (glm::vec3 v : values) {
                lo = glm::min(lo, v);
                hi = glm::max(hi, v);
            }
            min = {lo.x, lo.y, lo.z};
            max = {hi.x, hi.y, hi.z};
        }
        return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, values.size(), TINYGLTF_TYPE_VEC3,
                            std::move(min), std::move(max));
    }

    int add_scalars(std::span<const float> values) {
        const int view = add_view(values.data(), values.size_bytes(), kArrayBuffer);
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
        for (float v : values) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, values.size(), TINYGLTF_TYPE_SCALAR,
                            {lo}, {hi});
    }

    // UNSIGNED_SHORT while every index fits below 65535 (the primitive-restart value).
    int add_indices(std::span<const std::uint32_t> indices, std::size_t vertex_count) {
        int view = -1;
        int component = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        if (vertex_count <= 65535) {
            std::vector<std::uint16_t> shorts(indices.begin(), indices.end());
            view = add_view(shorts.data(), shorts.size() * sizeof(std::uint16_t), kElementArrayBuffer);
            component = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
        } else {
            view = add_view(indices.data(), indices.size_bytes(), kElementArrayBuffer);
        }
        return add_accessor(view, component, indices.size(), TINYGLTF_TYPE_SCALAR);
    }

    int add_material(const std::string& part_name, glm::vec3 base_srgb, bool double_sided) {
        tinygltf::Material material;
        material.name = (part_name.empty() ? "part" : part_name) + " material";
        const glm::dvec3 base = srgb_to_linear(glm::dvec3(base_srgb));
        material.pbrMetallicRoughness.baseColorFactor = {base.r, base.g, base.b, 1.0};
        material.pbrMetallicRoughness.metallicFactor = 0.0;
        material.pbrMetallicRoughness.roughnessFactor = 0.8;
        material.doubleSided = double_sided;
        if (unlit_) material.extensions[kUnlit] = tinygltf::Value(tinygltf::Value::Object{});
        model_.materials.push_back(std::move(material));
        return static_cast<int>(model_.materials.size() - 1);
    }

    void add_node(const std::string& name, tinygltf::Primitive primitive,
                  const std::optional<ColorLegend>& legend) {
        tinygltf::Mesh mesh;
        mesh.name = name.empty() ? "part" : name;
        mesh.primitives.push_back(std::move(primitive));
        if (legend) mesh.extras = legend_value(*legend, "quantity");
        model_.meshes.push_back(std::move(mesh));
        tinygltf::Node node;
        node.name = name.empty() ? "part" : name;   // tinygltf writes an empty node as null
        node.mesh = static_cast<int>(model_.meshes.size() - 1);
        model_.nodes.push_back(std::move(node));
    }

    tinygltf::Model model_;
    bool unlit_;
};

std::string encode(const ExportScene& scene, bool binary) {
    const std::vector<PreparedSurface> surfaces = prepare_surfaces(scene);
    check_lines(scene);
    GltfBuilder builder(scene.unlit);
    for (const PreparedSurface& s : surfaces) builder.add_surface(s);
    for (const LinePart& l : scene.lines) builder.add_lines(l);
    tinygltf::Model model = builder.finish(scene);

    std::ostringstream out(std::ios::binary);
    tinygltf::TinyGLTF gltf;
    if (!gltf.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/!binary, /*writeBinary=*/binary) || !out) {
        throw ExportError("the glTF encoder failed");
    }
    return std::move(out).str();
}

}  // namespace

std::string encode_glb(const ExportScene& scene) { return encode(scene, true); }
std::string encode_gltf(const ExportScene& scene) { return encode(scene, false); }

}  // namespace imp
