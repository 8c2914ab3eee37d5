#include "mesh/weld.hpp"

#include <atomic>
#include <cmath>
#include <utility>

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

namespace imp {

namespace {

// Grid edge id -> vertex id, by open addressing: one allocation for all of them,
// where a node-based map would allocate per vertex.
class EdgeIdMap {
public:
    explicit EdgeIdMap(std::size_t expected) {
        std::size_t capacity = 16;
        while (capacity < 2 * expected) capacity *= 2;
        slots_.assign(capacity, {kEmpty, 0});
        mask_ = capacity - 1;
    }

    // The id stored for key, or `id` after storing it there; `added` says which.
    std::uint32_t find_or_add(std::uint64_t key, std::uint32_t id, bool& added) {
        std::size_t at = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 20) & mask_;
        while (slots_[at].first != kEmpty && slots_[at].first != key) at = (at + 1) & mask_;
        added = slots_[at].first == kEmpty;
        if (added) slots_[at] = {key, id};
        return slots_[at].second;
    }

private:
    static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};   // no edge id is all ones
    std::vector<std::pair<std::uint64_t, std::uint32_t>> slots_;
    std::size_t mask_ = 0;
};

}  // namespace

std::vector<glm::vec3> face_normals_at_vertices(const Mesh& mesh) {
    std::vector<glm::dvec3> sum(mesh.positions.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::dvec3 a = mesh.positions[mesh.indices[t]];
        const glm::dvec3 b = mesh.positions[mesh.indices[t + 1]];
        const glm::dvec3 c = mesh.positions[mesh.indices[t + 2]];
        const glm::dvec3 area_normal = glm::cross(b - a, c - a);   // twice the area, outward
        for (int k = 0; k < 3; ++k) sum[mesh.indices[t + k]] += area_normal;
    }
    std::vector<glm::vec3> normals(sum.size(), glm::vec3(0.0f));
    for (std::size_t v = 0; v < sum.size(); ++v) {
        const double len = glm::length(sum[v]);
        if (len > 0.0 && std::isfinite(len)) normals[v] = glm::vec3(sum[v] / len);
    }
    return normals;
}

WeldResult weld_pieces(std::span<const BrickPiece* const> pieces) {
    std::vector<std::size_t> vertex_start(pieces.size() + 1, 0);
    std::vector<std::size_t> triangle_start(pieces.size() + 1, 0);
    std::size_t shared_count = 0;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
        vertex_start[p + 1] = vertex_start[p] + pieces[p]->vertices.size();
        triangle_start[p + 1] = triangle_start[p] + pieces[p]->triangles.size();
        shared_count += pieces[p]->shared.size();
    }

    // Pass 1, in merge order: number the vertices. Only those on brick faces can occur
    // in more than one piece, so only they go through the map. Meanwhile other
    // threads size the mesh's arrays: their memory is fresh, and touching it first
    // costs as much as the numbering. The vertex arrays are sized for every piece's
    // vertices, welded or not, and trimmed after.
    std::vector<std::uint32_t> ids(vertex_start.back());   // per piece vertex, concatenated
    std::vector<std::uint32_t> first_new(pieces.size(), 0);   // ids at or past it are the piece's own
    std::uint32_t next = 0;
    WeldResult result;
    Mesh& mesh = result.mesh;
    tbb::parallel_invoke(
        [&] {
            EdgeIdMap shared(shared_count);
            for (std::size_t p = 0; p < pieces.size(); ++p) {
                const BrickPiece& piece = *pieces[p];
                std::uint32_t* id = ids.data() + vertex_start[p];
                const std::size_t n = piece.vertices.size();
                first_new[p] = next;
                std::size_t v = 0;
                for (const SharedVertex& s : piece.shared) {
                    while (v < s.index) id[v++] = next++;
                    bool added = false;
                    id[v++] = shared.find_or_add(s.key, next, added);
                    if (added) ++next;
                }
                while (v < n) id[v++] = next++;
            }
        },
        [&] { mesh.positions.resize(vertex_start.back()); },
        [&] { mesh.normals.resize(vertex_start.back()); },
        [&] { mesh.indices.resize(triangle_start.back()); });
    mesh.positions.resize(next);
    mesh.normals.resize(next);

    // Pass 2, in parallel: each vertex is written by the piece that numbered it
    // (where the neighbour's copy is identical anyway), each triangle by its piece.
    std::atomic<std::size_t> missing{0};   // normals where the exact gradient vanished
    tbb::parallel_for(std::size_t{0}, pieces.size(), [&](std::size_t p) {
        const BrickPiece& piece = *pieces[p];
        const std::uint32_t* id = ids.data() + vertex_start[p];
        std::size_t zero_normals = 0;
        for (std::size_t v = 0; v < piece.vertices.size(); ++v) {
            if (id[v] < first_new[p]) continue;   // an earlier piece's vertex
            mesh.positions[id[v]] = piece.vertices[v].position;
            mesh.normals[id[v]] = piece.vertices[v].normal;
            zero_normals += piece.vertices[v].normal == glm::vec3(0.0f) ? 1 : 0;
        }
        std::uint32_t* out = mesh.indices.data() + triangle_start[p];
        for (std::uint32_t local : piece.triangles) *out++ = id[local];
        if (zero_normals > 0) missing += zero_normals;
    });

    // Pass 3: where the exact gradient vanished (a zero normal), fall back to the
    // faces around.
    if (missing > 0) {
        const glm::vec3 none(0.0f);
        const std::vector<glm::vec3> faces = face_normals_at_vertices(mesh);
        for (std::size_t v = 0; v < mesh.normals.size(); ++v) {
            if (mesh.normals[v] != none) continue;
            // A vertex whose triangles have no area has no direction at all; any unit
            // vector keeps the normals valid.
            mesh.normals[v] = glm::length(faces[v]) > 0.0f ? faces[v] : glm::vec3(0.0f, 0.0f, 1.0f);
        }
    }
    result.normal_fallbacks = missing;
    return result;
}

}  // namespace imp
