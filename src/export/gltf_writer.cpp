// glTF 2.0 (.glb and .gltf) through tinygltf. Every part becomes a named node with a
// named mesh of one primitive and its own material; all data lives in one buffer,
// one tightly packed bufferView per accessor, each starting 4-byte aligned.
//
// glTF is y-up and imp's scripts are z-up. The parts hang under one root node that
// turns them a quarter turn about x (the script's +z to glTF's +y, +y to -z), so every
// position, normal and line keeps the script's coordinates, bit for bit: a viewer that
// maps a picked point into its part's frame reads the script's point.
//
// The buffer is never assembled for .glb: tinygltf writes the JSON, and the BIN chunk
// goes to the sink straight from the scene's arrays, or, for what the file holds in
// another form than the scene (normals not unit already, linear colours, float
// curvature and features, 16-bit indices), made block by block as it is written (value_stream.hpp). A mesh of millions
// of triangles is then written without a copy in memory: fresh memory has to be
// cleared and mapped, for bytes that are written once.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <span>
#include <sstream>
#include <utility>

#include <meshoptimizer.h>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "export/atomic_file.hpp"
#include "export/encoders.hpp"
#include "base/user_error.hpp"
#include "color/linear_light.hpp"
#include "export/little_endian.hpp"
#include "export/meshopt_views.hpp"
#include "export/prepared.hpp"
#include "export/value_stream.hpp"

namespace imp {

namespace {

constexpr int kArrayBuffer = TINYGLTF_TARGET_ARRAY_BUFFER;
constexpr int kElementArrayBuffer = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
constexpr const char* kUnlit = "KHR_materials_unlit";

// The legend, and the counts of the vertices marked on creases or singular where any are.
tinygltf::Value legend_value(const ColorLegend& legend, const std::string& quantity_key,
                             const FeatureCounts& features = {}) {
    tinygltf::Value::Object o;
    o[quantity_key] = tinygltf::Value(legend.quantity);
    o["colormap"] = tinygltf::Value(std::string(colormap_name(legend.colormap)));
    o["range"] = tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(legend.range.lo),
                                                        tinygltf::Value(legend.range.hi)});
    o["undefined_vertices"] = tinygltf::Value(static_cast<int>(legend.undefined_count));
    if (features.total() > 0) {
        o["feature_vertices"] = tinygltf::Value(tinygltf::Value::Object{
            {"edge", tinygltf::Value(static_cast<int>(features.edge))},
            {"corner", tinygltf::Value(static_cast<int>(features.corner))},
            {"singular", tinygltf::Value(static_cast<int>(features.singular))}});
    }
    return tinygltf::Value(std::move(o));
}

// A surface as a compressed file holds it: the vertices renumbered in the order the
// triangles reach them (meshoptimizer's vertex cache and fetch orders, which its codecs
// compress best), and positions as 16-bit steps from the part's low corner, one step
// size on every axis so that the part's node dequantizes them without bending normals.
struct CompactSurface {
    std::vector<std::uint32_t> indices;      // in the new numbering
    std::vector<std::uint32_t> old_vertex;   // old_vertex[new] = old
    glm::dvec3 origin{0.0};
    double step = 1.0;
    std::vector<std::array<std::uint16_t, 4>> positions;   // x, y, z and a zero pad
};

CompactSurface compact_surface(const Mesh& mesh) {
    const std::size_t n = mesh.positions.size();
    CompactSurface c;
    c.indices.resize(mesh.indices.size());
    meshopt_optimizeVertexCache(c.indices.data(), mesh.indices.data(), mesh.indices.size(), n);
    std::vector<unsigned int> new_vertex(n);
    const std::size_t used = meshopt_optimizeVertexFetchRemap(new_vertex.data(), c.indices.data(), c.indices.size(), n);
    c.old_vertex.assign(used, 0);
    for (std::size_t v = 0; v < n; ++v)
        if (new_vertex[v] != ~0u) c.old_vertex[new_vertex[v]] = static_cast<std::uint32_t>(v);
    for (std::uint32_t& i : c.indices) i = new_vertex[i];

    const auto [lo, hi] = bounds_of<glm::vec3>(n, [&mesh](std::size_t v) { return mesh.positions[v]; });
    const glm::dvec3 extent = glm::dvec3(hi) - glm::dvec3(lo);
    const double largest = std::max({extent.x, extent.y, extent.z});
    c.origin = glm::dvec3(lo);
    c.step = largest > 0.0 ? largest / 65535.0 : 1.0;
    c.positions.resize(used);
    for (std::size_t v = 0; v < used; ++v) {
        const glm::dvec3 q = glm::round((glm::dvec3(mesh.positions[c.old_vertex[v]]) - c.origin) / c.step);
        const glm::dvec3 clamped = glm::clamp(q, glm::dvec3(0.0), glm::dvec3(65535.0));
        c.positions[v] = {static_cast<std::uint16_t>(clamped.x), static_cast<std::uint16_t>(clamped.y),
                          static_cast<std::uint16_t>(clamped.z), 0};
    }
    return c;
}

// A component in [-1, 1] as a normalized signed byte, or in [0, 1] as a normalized
// unsigned short (glTF's rules for normalized integers).
std::int8_t snorm8(float v) { return static_cast<std::int8_t>(std::lround(std::clamp(v, -1.0f, 1.0f) * 127.0f)); }
std::uint16_t unorm16(float v) { return static_cast<std::uint16_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 65535.0f)); }

class GltfBuilder {
public:
    GltfBuilder(bool unlit, bool compress) : unlit_(unlit), compress_(compress) {
        model_.asset.version = "2.0";
        model_.asset.generator = generator_name();
        if (unlit_) model_.extensionsUsed.push_back(kUnlit);
        if (compress_) {
            for (const char* e : {kQuantizationExtension, kMeshoptExtension}) {
                model_.extensionsUsed.push_back(e);
                model_.extensionsRequired.push_back(e);
            }
        }
    }

    // `prepared` must stay alive until the buffer is written.
    void add_surface(const PreparedSurface& prepared) {
        if (!main_features_) main_features_ = prepared.features;
        if (compress_) return add_compact_surface(prepared);
        const TrianglePart& part = *prepared.part;
        const std::size_t n = part.mesh.positions.size();
        tinygltf::Primitive primitive;
        primitive.mode = TINYGLTF_MODE_TRIANGLES;
        primitive.attributes["POSITION"] = add_positions(part.mesh.positions);
        if (const auto stored = prepared.normals.as_stored()) {
            primitive.attributes["NORMAL"] = add_vec3_array(*stored);
        } else {
            primitive.attributes["NORMAL"] = add_vec3(n, [&prepared](std::size_t v) { return prepared.normals[v]; });
        }
        if (!prepared.colors.empty()) {
            const auto linear = [&prepared](std::size_t first, std::size_t count, glm::vec3* out) {
                prepared.colors.linear(first, count, out);
            };
            const int view = add_view(n, sizeof(glm::vec3), kArrayBuffer, [n, linear](const ByteSink& sink) {
                stream_runs<glm::vec3>(n, linear, sink);
            });
            primitive.attributes["COLOR_0"] = add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, n, TINYGLTF_TYPE_VEC3);
        }
        if (prepared.has_curvature()) primitive.attributes["_CURVATURE"] = add_curvature(prepared);
        if (prepared.has_features()) {
            primitive.attributes["_FEATURE"] = add_features(n, [&prepared](std::size_t v) { return prepared.feature(v); });
        }
        primitive.indices = add_indices(part.mesh.indices, part.mesh.positions.size());
        primitive.material = add_material(part.name, part.base_color, part.double_sided);
        add_node(part.name, std::move(primitive), part.legend, prepared.features);
    }

    // The compressed form: quantized attributes (KHR_mesh_quantization), with curvature
    // kept in float, exact.
    void add_compact_surface(const PreparedSurface& prepared) {
        const TrianglePart& part = *prepared.part;
        const CompactSurface& c = compact_.emplace_back(compact_surface(part.mesh));
        const std::size_t n = c.old_vertex.size();
        tinygltf::Primitive primitive;
        primitive.mode = TINYGLTF_MODE_TRIANGLES;
        primitive.attributes["POSITION"] = add_compact_positions(c);
        const auto normal = [&prepared, &c](std::size_t v) {
            const glm::vec3 u = prepared.normals[c.old_vertex[v]];
            return std::array<std::int8_t, 4>{snorm8(u.x), snorm8(u.y), snorm8(u.z), 0};
        };
        primitive.attributes["NORMAL"] = add_accessor(add_made_view<std::array<std::int8_t, 4>>(n, normal, kArrayBuffer),
                                                      TINYGLTF_COMPONENT_TYPE_BYTE, n, TINYGLTF_TYPE_VEC3, {}, {}, true);
        if (!prepared.colors.empty()) {
            const auto color = [&prepared, &c](std::size_t v) {
                glm::vec3 linear;
                prepared.colors.linear(c.old_vertex[v], 1, &linear);
                return std::array<std::uint16_t, 4>{unorm16(linear.r), unorm16(linear.g), unorm16(linear.b), 0};
            };
            primitive.attributes["COLOR_0"] = add_accessor(add_made_view<std::array<std::uint16_t, 4>>(n, color, kArrayBuffer),
                                                           TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, n, TINYGLTF_TYPE_VEC3, {}, {}, true);
        }
        if (prepared.has_curvature()) {
            const auto [lo, hi] = prepared.curvature_bounds();
            const auto k = [&prepared, &c](std::size_t v) { return prepared.curvature(c.old_vertex[v]); };
            primitive.attributes["_CURVATURE"] = add_accessor(add_made_view<float>(n, k, kArrayBuffer),
                                                              TINYGLTF_COMPONENT_TYPE_FLOAT, n, TINYGLTF_TYPE_SCALAR, {lo}, {hi});
        }
        if (prepared.has_features()) {
            primitive.attributes["_FEATURE"] =
                add_features(n, [&prepared, &c](std::size_t v) { return prepared.feature(c.old_vertex[v]); });
        }
        primitive.indices = add_indices(c.indices, n);
        primitive.material = add_material(part.name, part.base_color, part.double_sided);
        add_node(part.name, std::move(primitive), part.legend, prepared.features);
        tinygltf::Node& node = model_.nodes.back();
        node.translation = {c.origin.x, c.origin.y, c.origin.z};
        node.scale = {c.step, c.step, c.step};
    }

    // `part` must stay alive until the buffer is written.
    void add_lines(const LinePart& part) {
        tinygltf::Primitive primitive;
        primitive.mode = TINYGLTF_MODE_LINE;
        primitive.attributes["POSITION"] = add_positions(part.positions);
        if (!part.colors.empty()) {
            primitive.attributes["COLOR_0"] = add_vec3(part.colors.size(), [&part](std::size_t v) {
                return linear_light(part.colors[v]);
            });
        }
        primitive.material = add_material(part.name, part.base_color, false);
        add_node(part.name, std::move(primitive), part.legend);
    }

    // The asset's extras carry the main surface's legend (or "curvature": "none"); the
    // scene holds the root node, which holds the parts.
    tinygltf::Model finish(const ExportScene& scene) {
        const ColorLegend* legend = nullptr;
        if (!scene.surfaces.empty() && scene.surfaces.front().legend) legend = &*scene.surfaces.front().legend;
        if (legend) {
            model_.asset.extras = legend_value(*legend, "curvature", main_features_.value_or(FeatureCounts{}));
        } else {
            model_.asset.extras = tinygltf::Value(tinygltf::Value::Object{{"curvature", tinygltf::Value(std::string("none"))}});
        }
        tinygltf::Node root;
        root.name = "z-up";
        root.rotation = {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)};   // -90 degrees about x
        for (std::size_t i = 0; i < model_.nodes.size(); ++i) root.children.push_back(static_cast<int>(i));
        model_.nodes.push_back(std::move(root));
        tinygltf::Scene gltf_scene;
        gltf_scene.name = scene.name.empty() ? "imp" : scene.name;   // never an empty object
        gltf_scene.nodes.push_back(static_cast<int>(model_.nodes.size() - 1));
        model_.scenes.push_back(std::move(gltf_scene));
        model_.defaultScene = 0;
        if (compress_) {
            compress_views();
            model_.bufferViews.clear();   // buffers_json() writes them
        }
        return std::move(model_);
    }

    // The bytes of the buffer the file holds.
    std::size_t buffer_size() const { return compress_ ? compressed_size_ : buffer_size_; }

    // The JSON members that the finished model leaves out: the buffers, and, when
    // compressing, the buffer views, whose EXT_meshopt_compression objects tinygltf
    // would not write. Each compressed view points at its stream in buffer 0 and keeps
    // its place in the fallback buffer 1, which holds no bytes.
    std::string buffers_json() const {
        nlohmann::json buffers = nlohmann::json::array({{{"byteLength", buffer_size()}}});
        if (!compress_) return "\"buffers\":" + buffers.dump();
        buffers.push_back({{"byteLength", buffer_size_}, {"extensions", {{kMeshoptExtension, {{"fallback", true}}}}}});
        nlohmann::json views = nlohmann::json::array();
        std::size_t at = 0;
        for (std::size_t i = 0; i < views_.size(); ++i) {
            const View& v = views_[i];
            const bool attributes = v.target == kArrayBuffer;
            at = (at + 3) / 4 * 4;
            nlohmann::json view = {{"buffer", 1}, {"byteOffset", v.offset}, {"byteLength", v.size}, {"target", v.target}};
            if (attributes) view["byteStride"] = v.stride;
            view["extensions"][kMeshoptExtension] = {
                {"buffer", 0}, {"byteOffset", at}, {"byteLength", compressed_[i].size()}, {"byteStride", v.stride},
                {"count", v.count}, {"mode", attributes ? "ATTRIBUTES" : "TRIANGLES"}};
            views.push_back(std::move(view));
            at += compressed_[i].size();
        }
        return "\"bufferViews\":" + views.dump() + ",\"buffers\":" + buffers.dump();
    }

    // The buffer's bytes: each view's data at its offset, zeros between.
    void write_buffer(const ByteSink& sink) const {
        static constexpr char kZeros[4] = {0, 0, 0, 0};
        if (compress_) {
            std::size_t at = 0;
            for (const std::string& stream : compressed_) {
                const std::size_t offset = (at + 3) / 4 * 4;
                if (offset > at) sink(std::string_view(kZeros, offset - at));
                sink(stream);
                at = offset + stream.size();
            }
            if (compressed_size_ > at) sink(std::string_view(kZeros, compressed_size_ - at));
            return;
        }
        std::size_t at = 0;
        for (const View& v : views_) {
            if (v.offset > at) sink(std::string_view(kZeros, v.offset - at));
            v.write(sink);
            at = v.offset + v.size;
        }
        if (buffer_size_ > at) sink(std::string_view(kZeros, buffer_size_ - at));
    }

private:
    // Encodes each view into its stream in buffer 0; the views' own places move to the
    // fallback buffer, 1.
    void compress_views() {
        for (const View& v : views_) {
            std::string bytes;
            bytes.reserve(v.size);
            v.write([&bytes](std::string_view piece) { bytes += piece; });
            const MeshoptMode mode = v.target == kArrayBuffer ? MeshoptMode::attributes : MeshoptMode::triangles;
            compressed_.push_back(meshopt_encode(bytes, v.count, v.stride, mode));
            compressed_size_ = (compressed_size_ + 3) / 4 * 4 + compressed_.back().size();
        }
        compressed_size_ = (compressed_size_ + 3) / 4 * 4;
    }

    // Records a view of `count` elements of `stride` bytes, which `write` sends to a sink
    // when the buffer is written. Compressed, the view's place is in the fallback buffer
    // and its bytes are encoded when the model is finished.
    int add_view(std::size_t count, std::size_t stride, int target, std::function<void(const ByteSink&)> write) {
        const std::size_t size = count * stride;
        const std::size_t offset = (buffer_size_ + 3) / 4 * 4;   // each view 4-byte aligned
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = offset;
        view.byteLength = size;
        view.target = target;
        if (compress_ && target == kArrayBuffer) view.byteStride = stride;
        views_.push_back({size, offset, std::move(write), count, stride, target});
        buffer_size_ = (offset + size + 3) / 4 * 4;
        model_.bufferViews.push_back(std::move(view));
        return static_cast<int>(model_.bufferViews.size() - 1);
    }

    // A view of an array of the scene's, which must stay alive until the buffer is written.
    template <typename T>
    int add_array_view(std::span<const T> values, int target) {
        const std::string_view bytes(reinterpret_cast<const char*>(values.data()), values.size_bytes());
        return add_view(values.size(), sizeof(T), target, [bytes](const ByteSink& sink) { sink(bytes); });
    }

    // A view of value(0), ..., value(count - 1), made as the buffer is written.
    template <typename T, typename Value>
    int add_made_view(std::size_t count, Value value, int target) {
        return add_view(count, sizeof(T), target,
                        [count, value](const ByteSink& sink) { stream_values<T>(count, value, sink); });
    }

    int add_accessor(int view, int component_type, std::size_t count, int type,
                     std::vector<double> min = {}, std::vector<double> max = {}, bool normalized = false) {
        tinygltf::Accessor accessor;
        accessor.bufferView = view;
        accessor.componentType = component_type;
        accessor.count = count;
        accessor.type = type;
        accessor.normalized = normalized;
        accessor.minValues = std::move(min);
        accessor.maxValues = std::move(max);
        model_.accessors.push_back(std::move(accessor));
        return static_cast<int>(model_.accessors.size() - 1);
    }

    // With min and max exactly as the stored floats (glTF requires them for POSITION
    // and the validator checks them to the bit).
    int add_positions(std::span<const glm::vec3> positions) {
        const int view = add_array_view(positions, kArrayBuffer);
        const auto [lo, hi] = bounds_of<glm::vec3>(positions.size(), [positions](std::size_t i) { return positions[i]; });
        return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, positions.size(), TINYGLTF_TYPE_VEC3,
                            {lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z});
    }

    // Unsigned 16-bit steps, with their exact bounds; the node scales them back.
    int add_compact_positions(const CompactSurface& c) {
        const std::span<const std::array<std::uint16_t, 4>> steps(c.positions);
        const int view = add_array_view(steps, kArrayBuffer);
        std::array<double, 3> lo{65535.0, 65535.0, 65535.0}, hi{0.0, 0.0, 0.0};
        for (const auto& p : c.positions) {
            for (int axis = 0; axis < 3; ++axis) {
                lo[axis] = std::min(lo[axis], double(p[axis]));
                hi[axis] = std::max(hi[axis], double(p[axis]));
            }
        }
        return add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, c.positions.size(), TINYGLTF_TYPE_VEC3,
                            {lo.begin(), lo.end()}, {hi.begin(), hi.end()});
    }

    int add_vec3_array(std::span<const glm::vec3> values) {
        const int view = add_array_view(values, kArrayBuffer);
        return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, values.size(), TINYGLTF_TYPE_VEC3);
    }

    template <typename Value>
    int add_vec3(std::size_t count, Value value) {
        const int view = add_made_view<glm::vec3>(count, std::move(value), kArrayBuffer);
        return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, count, TINYGLTF_TYPE_VEC3);
    }

    // The float values as written, with their exact min and max.
    int add_curvature(const PreparedSurface& prepared) {
        const std::size_t n = prepared.part->curvature.size();
        const auto [lo, hi] = prepared.curvature_bounds();
        const auto floats = [&prepared](std::size_t first, std::size_t count, float* out) {
            const double* k = prepared.part->curvature.data() + first;
            for (std::size_t i = 0; i < count; ++i) out[i] = curvature_to_float(k[i]);
        };
        const int view = add_view(n, sizeof(float), kArrayBuffer, [n, floats](const ByteSink& sink) {
            stream_runs<float>(n, floats, sink);
        });
        return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, n, TINYGLTF_TYPE_SCALAR, {lo}, {hi});
    }

    // Each vertex's SurfaceFeature number as a float (as _CURVATURE, which every glTF
    // reader and meshopt's codec take), with its exact min and max.
    template <typename Value>
    int add_features(std::size_t n, Value feature) {
        const auto [lo, hi] = bounds_of<float>(n, feature);
        return add_accessor(add_made_view<float>(n, feature, kArrayBuffer), TINYGLTF_COMPONENT_TYPE_FLOAT, n,
                            TINYGLTF_TYPE_SCALAR, {lo}, {hi});
    }

    // UNSIGNED_SHORT while every index fits below 65535 (the primitive-restart value).
    int add_indices(std::span<const std::uint32_t> indices, std::size_t vertex_count) {
        if (vertex_count <= 65535) {
            const auto to_short = [indices](std::size_t i) { return static_cast<std::uint16_t>(indices[i]); };
            const int view = add_made_view<std::uint16_t>(indices.size(), to_short, kElementArrayBuffer);
            return add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, indices.size(), TINYGLTF_TYPE_SCALAR);
        }
        const int view = add_array_view(indices, kElementArrayBuffer);
        return add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, indices.size(), TINYGLTF_TYPE_SCALAR);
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
                  const std::optional<ColorLegend>& legend, const FeatureCounts& features = {}) {
        tinygltf::Mesh mesh;
        mesh.name = name.empty() ? "part" : name;
        mesh.primitives.push_back(std::move(primitive));
        if (legend) mesh.extras = legend_value(*legend, "quantity", features);
        model_.meshes.push_back(std::move(mesh));
        tinygltf::Node node;
        node.name = name.empty() ? "part" : name;   // tinygltf writes an empty node as null
        node.mesh = static_cast<int>(model_.meshes.size() - 1);
        model_.nodes.push_back(std::move(node));
    }

    struct View {
        std::size_t size;
        std::size_t offset;   // in the buffer (compressed: in the fallback buffer)
        std::function<void(const ByteSink&)> write;
        std::size_t count, stride;
        int target;
    };

    tinygltf::Model model_;
    bool unlit_;
    bool compress_;
    std::vector<View> views_;
    std::size_t buffer_size_ = 0;
    std::vector<std::string> compressed_;        // each view's stream, when compressing
    std::size_t compressed_size_ = 0;
    std::deque<CompactSurface> compact_;         // what compressed surfaces' views read
    std::optional<FeatureCounts> main_features_;  // the first surface's
};

// The model's JSON, with the buffers (the BIN chunk's, and a compressed model's
// fallback) described last: tinygltf would put them in their sorted place among the
// members and want their bytes in memory, so it writes the rest, one object on one line.
std::string glb_json(const tinygltf::Model& model, const std::string& buffers) {
    std::ostringstream out;
    tinygltf::TinyGLTF gltf;
    if (!gltf.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/false, /*writeBinary=*/false) || !out) {
        throw UserError("the glTF encoder failed");
    }
    std::string text = std::move(out).str();
    if (text.ends_with('\n')) text.pop_back();
    if (!text.starts_with('{') || !text.ends_with('}')) throw UserError("the glTF encoder failed");
    text.back() = ',';
    return text + buffers + "}";
}

// A .glb up to the BIN chunk's bytes: the 12-byte header, the JSON chunk (padded with
// spaces to 4 bytes) and, when the BIN chunk has any bytes, its 8-byte header.
std::string glb_head(std::string json, std::size_t bin_size) {
    json.resize((json.size() + 3) / 4 * 4, ' ');
    if (json.size() + bin_size + 28 > std::numeric_limits<std::uint32_t>::max()) {
        throw UserError("the mesh is too large for a .glb file (4 GiB at most)");
    }
    const std::size_t total = 12 + 8 + json.size() + (bin_size > 0 ? 8 + bin_size : 0);
    std::string head;
    head.reserve(28 + json.size());
    put_u32(head, 0x46546C67u);   // "glTF"
    put_u32(head, 2u);            // the container's version
    put_u32(head, static_cast<std::uint32_t>(total));
    put_u32(head, static_cast<std::uint32_t>(json.size()));
    put_u32(head, 0x4E4F534Au);   // "JSON"
    head += json;
    if (bin_size > 0) {
        put_u32(head, static_cast<std::uint32_t>(bin_size));
        put_u32(head, 0x004E4942u);   // "BIN"
    }
    return head;
}

void write_glb(const ExportScene& scene, const ByteSink& sink) {
    const std::vector<PreparedSurface> surfaces = prepare_surfaces(scene);
    check_lines(scene);
    GltfBuilder builder(scene.unlit, scene.compress);
    for (const PreparedSurface& s : surfaces) builder.add_surface(s);
    for (const LinePart& l : scene.lines) builder.add_lines(l);
    const tinygltf::Model model = builder.finish(scene);
    const std::size_t bin_size = builder.buffer_size();
    sink(glb_head(glb_json(model, builder.buffers_json()), bin_size));
    builder.write_buffer(sink);
}

// A .gltf: JSON with the buffer embedded as a base64 data URI.
std::string encode_text(const ExportScene& scene) {
    if (scene.compress) throw UserError("compressed glTF is written as .glb only");
    const std::vector<PreparedSurface> surfaces = prepare_surfaces(scene);
    check_lines(scene);
    GltfBuilder builder(scene.unlit, false);
    for (const PreparedSurface& s : surfaces) builder.add_surface(s);
    for (const LinePart& l : scene.lines) builder.add_lines(l);
    std::vector<unsigned char> data;
    data.reserve(builder.buffer_size());
    builder.write_buffer([&data](std::string_view bytes) { data.insert(data.end(), bytes.begin(), bytes.end()); });
    tinygltf::Model model = builder.finish(scene);
    tinygltf::Buffer buffer;
    buffer.data = std::move(data);
    model.buffers.push_back(std::move(buffer));

    std::ostringstream out;
    tinygltf::TinyGLTF gltf;
    if (!gltf.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/true, /*writeBinary=*/false) || !out) {
        throw UserError("the glTF encoder failed");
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
