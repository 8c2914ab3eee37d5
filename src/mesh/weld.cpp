#include "mesh/weld.hpp"

#include <atomic>
#include <cmath>
#include <memory_resource>
#include <optional>
#include <utility>

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include "mesh/area_normals.hpp"
#include "mesh/key_table.hpp"
#include "base/huge_pages.hpp"

namespace imp {

namespace {

// Where each piece's vertices go: ids[vertex_start[p] + v] for vertex v of piece p,
// and the ids at or past first_new[p] are the piece's own. The ids are 4 bytes per
// piece vertex, a few hundred KB for a small mesh: in huge pages (the blocks of values
// were just given back, so those come warm) rather than faulted in 4 KiB at a time.
// The table of shared edges comes from the same memory.
struct Numbering {
    HugePageArena memory;
    std::pmr::vector<std::uint32_t> ids{&memory};
    std::vector<std::uint32_t> first_new;
    std::uint32_t count = 0;
};

// In merge order, one piece after another: a shared vertex takes its id in the first
// piece that has it.
void number_serially(std::span<const BrickPiece* const> pieces, std::span<const std::size_t> vertex_start,
                     std::size_t shared_count, Numbering& out) {
    KeyTable<std::uint32_t> shared(shared_count, out.memory);
    std::uint32_t next = 0;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
        const BrickPiece& piece = *pieces[p];
        std::uint32_t* id = out.ids.data() + vertex_start[p];
        const std::size_t n = piece.vertices.size();
        out.first_new[p] = next;
        std::size_t v = 0;
        for (const SharedVertex& s : piece.shared) {
            while (v < s.index) id[v++] = next++;
            id[v++] = shared.add(s.key, next) ? next++ : *shared.find(s.key);
        }
        while (v < n) id[v++] = next++;
    }
    out.count = next;
}


// The same numbering as number_serially, on all cores: a piece's own vertices (its
// unshared ones and the shared ones it owns) take consecutive ids in order, and the
// others look up their owner's. False, with `out` unusable, when some shared vertex is
// missing from the piece that should own it (a neighbour sampled a sign the owner
// did not see) or comes later in merge order, which only the serial numbering handles.
bool number_by_owners(std::span<const BrickPiece* const> pieces, std::span<const std::size_t> vertex_start,
                      Numbering& out) {
    std::vector<std::uint32_t> own(pieces.size(), 0);
    std::atomic<std::size_t> owned_shared{0};
    tbb::parallel_for(std::size_t{0}, pieces.size(), [&](std::size_t p) {
        const BrickPiece& piece = *pieces[p];
        std::size_t foreign = 0;
        for (const SharedVertex& s : piece.shared) foreign += s.owned ? 0 : 1;
        own[p] = static_cast<std::uint32_t>(piece.vertices.size() - foreign);
        owned_shared += piece.shared.size() - foreign;
    });
    std::uint32_t next = 0;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
        out.first_new[p] = next;
        next += own[p];
    }
    out.count = next;

    KeyTable<std::uint32_t> shared(owned_shared, out.memory);
    std::atomic<bool> sound{true};
    tbb::parallel_for(std::size_t{0}, pieces.size(), [&](std::size_t p) {
        const BrickPiece& piece = *pieces[p];
        std::uint32_t* id = out.ids.data() + vertex_start[p];
        std::uint32_t mine = out.first_new[p];
        std::size_t v = 0;
        for (const SharedVertex& s : piece.shared) {
            while (v < s.index) id[v++] = mine++;
            if (s.owned) {
                id[v] = mine++;
                if (!shared.add(s.key, id[v])) sound = false;   // two owners
            }
            ++v;
        }
        while (v < piece.vertices.size()) id[v++] = mine++;
    });
    tbb::parallel_for(std::size_t{0}, pieces.size(), [&](std::size_t p) {
        const BrickPiece& piece = *pieces[p];
        std::uint32_t* id = out.ids.data() + vertex_start[p];
        for (const SharedVertex& s : piece.shared) {
            if (s.owned) continue;
            // The owner comes earlier in merge order, so its ids are below this piece's.
            const std::optional<std::uint32_t> found = shared.find(s.key);
            if (!found || *found >= out.first_new[p]) {
                sound = false;
                return;
            }
            id[s.index] = *found;
        }
    });
    return sound;
}

}  // namespace

std::size_t fill_missing_normals(Mesh& mesh) {
    const glm::vec3 none(0.0f);
    std::size_t filled = 0;
    std::vector<glm::dvec3> faces;
    for (std::size_t v = 0; v < mesh.normals.size(); ++v) {
        if (mesh.normals[v] != none) continue;
        if (faces.empty()) faces = area_normal_sums(mesh);
        // A vertex whose triangles have no area has no direction at all; any unit
        // vector keeps the normals valid.
        const double length = glm::length(faces[v]);
        mesh.normals[v] = length > 0.0 && std::isfinite(length) ? glm::vec3(faces[v] / length)
                                                                : glm::vec3(0.0f, 0.0f, 1.0f);
        ++filled;
    }
    return filled;
}

WeldResult weld_pieces(std::span<const BrickPiece* const> pieces, WeldNumbering how, WeldFinish finish) {
    std::vector<std::size_t> vertex_start(pieces.size() + 1, 0);
    std::vector<std::size_t> triangle_start(pieces.size() + 1, 0);
    std::size_t shared_count = 0, seam_cell_count = 0;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
        vertex_start[p + 1] = vertex_start[p] + pieces[p]->vertices.size();
        triangle_start[p + 1] = triangle_start[p] + pieces[p]->index_count();
        shared_count += pieces[p]->shared.size();
        seam_cell_count += pieces[p]->seam_cells.size();
    }
    // Where the seams' triangles follow, the indices have room for as many as they can
    // make (4 around each shared crossing, 12 in each seam cell): growing the array
    // later would fault in a second copy of it. Room not filled is never touched.
    const std::size_t room = finish == WeldFinish::more_triangles_follow
                                 ? triangle_start.back() + 3 * (4 * shared_count + 12 * seam_cell_count)
                                 : triangle_start.back();

    // Pass 1: number the vertices. Meanwhile other threads size the mesh's arrays:
    // their memory is fresh, and touching it first costs as much as the numbering.
    // The vertex arrays are sized for every piece's vertices, welded or not, and
    // trimmed after.
    Numbering numbering;
    numbering.ids.resize(vertex_start.back());   // per piece vertex, concatenated
    numbering.first_new.resize(pieces.size(), 0);
    WeldResult result;
    Mesh& mesh = result.mesh;
    tbb::parallel_invoke(
        [&] {
            result.numbered_serially =
                how == WeldNumbering::serial || !number_by_owners(pieces, vertex_start, numbering);
            if (result.numbered_serially) number_serially(pieces, vertex_start, shared_count, numbering);
        },
        [&] { mesh.positions.resize(vertex_start.back()); },
        [&] { mesh.normals.resize(vertex_start.back()); },
        [&] {
            mesh.indices.reserve(room);
            mesh.indices.resize(triangle_start.back());
        });
    mesh.positions.resize(numbering.count);
    mesh.normals.resize(numbering.count);
    const std::pmr::vector<std::uint32_t>& ids = numbering.ids;
    const std::vector<std::uint32_t>& first_new = numbering.first_new;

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
        for (std::uint16_t local : piece.small_triangles) *out++ = id[local];
        for (std::uint32_t local : piece.triangles) *out++ = id[local];
        if (zero_normals > 0) missing += zero_normals;
    });

    // Pass 3: where the exact gradient vanished (a zero normal), fall back to the
    // faces around.
    const bool complete = finish == WeldFinish::complete;
    if (missing > 0 && complete) fill_missing_normals(mesh);
    result.normal_fallbacks = missing;
    result.first_new = std::move(numbering.first_new);
    if (!complete) {
        result.vertex_ids.assign(ids.begin(), ids.end());
        result.vertex_start = std::move(vertex_start);
    }
    return result;
}

}  // namespace imp
