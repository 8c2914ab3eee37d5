// glTF 2.0 (.glb and .gltf) through tinygltf. Every part becomes a named node with a
// named mesh of one primitive and its own material; all data lives in one buffer,
// one tightly packed bufferView per accessor, each starting 4-byte aligned.
//
// The buffer is never assembled for .glb: tinygltf writes the JSON, and the BIN chunk
// goes to the sink straight from the scene's arrays. A mesh of millions of triangles
// is then written without a copy in memory (each copy of fresh memory costs about as
// much as meshing did).

#include <cstring>
#include <deque>
#include <limits>
#include <span>
#include <sstream>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tiny_gltf.h>

#include "export/atomic_file.hpp"
#include "export/encoders.hpp"
#include "export/export_error.hpp"
#include "export/linear_light.hpp"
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

// On all cores: three pow per vertex add up over millions of vertices.
std::vector<glm::vec3> to_linear(std::span<const glm::vec3> srgb) {
    std::vector<glm::vec3> out(srgb.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, srgb.size(), 16384),
                      [&](const tbb::blocked_range<std::size_t>& block) {
                          for (std::size_t i = block.begin(); i != block.end(); ++i)
                              out[i] = linear_light(srgb[i]);
                      });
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
        if (!part.colors.empty()) primitive.attributes["COLOR_0"] = add_vec3(keep(to_linear(part.colors)), false);
        if (!prepared.curvature.empty()) primitive.attributes["_CURVATURE"] = add_scalars(prepared.curvature);
        primitive.indices = add_indices(part.mesh.indices, part.mesh.positions.size());
        primitive.material = add_material(part.name, part.base_color, part.double_sided);
        add_node(part.name, std::move(primitive), part.legend);
    }

    void add_lines(const LinePart& part) {
        tinygltf::Primitive primitive;
        primitive.mode = TINYGLTF_MODE_LINE;
        primitive.attributes["POSITION"] = add_vec3(part.positions, true);
        if (!part.colors.empty()) primitive.attributes["COLOR_0"] = add_vec3(keep(to_linear(part.colors)), false);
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

    // The buffer's bytes: each view's data at its offset, zeros between.
    std::size_t buffer_size() const { return buffer_size_; }
    void write_buffer(const ByteSink& sink) const {
        static constexpr char kZeros[4] = {0, 0, 0, 0};
        std::size_t at = 0;
        for (const ViewBytes& v : views_) {
            if (v.offset > at) sink(std::string_view(kZeros, v.offset - at));
            sink(std::string_view(reinterpret_cast<const char*>(v.bytes), v.size));
            at = v.offset + v.size;
        }
        if (buffer_size_ > at) sink(std::string_view(kZeros, buffer_size_ - at));
    }

private:
    // Records a view of `bytes`, which must stay alive until the buffer is written.
    int add_view(const void* bytes, std::size_t size, int target) {
        const std::size_t offset = (buffer_size_ + 3) / 4 * 4;   // each view 4-byte aligned
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = offset;
        view.byteLength = size;
        view.target = target;
        views_.push_back({static_cast<const unsigned char*>(bytes), size, offset});
        buffer_size_ = (offset + size + 3) / 4 * 4;
        model_.bufferViews.push_back(std::move(view));
        return static_cast<int>(model_.bufferViews.size() - 1);
    }

    // Arrays made here (linear colours, 16-bit indices), kept for the views into them.
    // Deques: adding one keeps the others in place.
    std::span<const glm::vec3> keep(std::vector<glm::vec3> values) { return kept_vec3_.emplace_back(std::move(values)); }
    std::span<const std::uint16_t> keep(std::vector<std::uint16_t> values) {
        return kept_shorts_.emplace_back(std::move(values));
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
            const auto shorts = keep(std::vector<std::uint16_t>(indices.begin(), indices.end()));
            view = add_view(shorts.data(), shorts.size_bytes(), kElementArrayBuffer);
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

    struct ViewBytes {
        const unsigned char* bytes;
        std::size_t size;
        std::size_t offset;   // in the buffer
    };

    tinygltf::Model model_;
    bool unlit_;
    std::vector<ViewBytes> views_;
    std::size_t buffer_size_ = 0;
    std::deque<std::vector<glm::vec3>> kept_vec3_;
    std::deque<std::vector<std::uint16_t>> kept_shorts_;
};

// The model's JSON without its buffer, which the caller describes.
std::string json_without_buffers(tinygltf::Model model) {
    model.buffers.clear();
    std::ostringstream out;
    tinygltf::TinyGLTF gltf;
    if (!gltf.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/false, /*writeBinary=*/false) || !out) {
        throw ExportError("the glTF encoder failed");
    }
    return std::move(out).str();
}

void put_u32_le(char* at, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) at[k] = static_cast<char>((v >> (8 * k)) & 0xffu);
}

// A .glb: the 12-byte header, the JSON chunk (padded with spaces), the BIN chunk.
void write_glb(const ExportScene& scene, const ByteSink& sink) {
    const std::vector<PreparedSurface> surfaces = prepare_surfaces(scene);
    check_lines(scene);
    GltfBuilder builder(scene.unlit);
    for (const PreparedSurface& s : surfaces) builder.add_surface(s);
    for (const LinePart& l : scene.lines) builder.add_lines(l);
    const std::size_t bin_size = builder.buffer_size();

    // The JSON is one object: its buffer goes in as the last member.
    std::string text = json_without_buffers(builder.finish(scene));
    const std::size_t close = text.find_last_of('}');
    if (close == std::string::npos) throw ExportError("the glTF encoder failed");
    text.replace(close, std::string::npos, ",\"buffers\":[{\"byteLength\":" + std::to_string(bin_size) + "}]}");
    text.resize((text.size() + 3) / 4 * 4, ' ');
    if (text.size() + bin_size + 28 > std::numeric_limits<std::uint32_t>::max()) {
        throw ExportError("the mesh is too large for a .glb file (4 GiB at most)");
    }

    const std::size_t total = 12 + 8 + text.size() + (bin_size > 0 ? 8 + bin_size : 0);
    std::string head(20, '\0');
    put_u32_le(&head[0], 0x46546C67u);   // "glTF"
    put_u32_le(&head[4], 2u);
    put_u32_le(&head[8], static_cast<std::uint32_t>(total));
    put_u32_le(&head[12], static_cast<std::uint32_t>(text.size()));
    put_u32_le(&head[16], 0x4E4F534Au);   // "JSON"
    head += text;
    if (bin_size > 0) {
        char bin[8];
        put_u32_le(bin, static_cast<std::uint32_t>(bin_size));
        put_u32_le(bin + 4, 0x004E4942u);   // "BIN"
        head.append(bin, 8);
    }
    sink(head);
    builder.write_buffer(sink);
}

// A .gltf: JSON with the buffer embedded as a base64 data URI.
std::string encode_text(const ExportScene& scene) {
    const std::vector<PreparedSurface> surfaces = prepare_surfaces(scene);
    check_lines(scene);
    GltfBuilder builder(scene.unlit);
    for (const PreparedSurface& s : surfaces) builder.add_surface(s);
    for (const LinePart& l : scene.lines) builder.add_lines(l);
    std::vector<unsigned char> data;
    data.reserve(builder.buffer_size());
    builder.write_buffer([&data](std::string_view bytes) { data.insert(data.end(), bytes.begin(), bytes.end()); });
    tinygltf::Model model = builder.finish(scene);
    model.buffers[0].data = std::move(data);

    std::ostringstream out;
    tinygltf::TinyGLTF gltf;
    if (!gltf.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/true, /*writeBinary=*/false) || !out) {
        throw ExportError("the glTF encoder failed");
    }
    return std::move(out).str();
}

}  // namespace

void encode_glb(const ExportScene& scene, const ByteSink& sink) { write_glb(scene, sink); }

std::string encode_glb(const ExportScene& scene) {
    std::string bytes;
    write_glb(scene, [&bytes](std::string_view piece) { bytes += piece; });
    return bytes;
}

std::string encode_gltf(const ExportScene& scene) { return encode_text(scene); }

}  // namespace imp
