#include "mesh/dual_seams.hpp"

#include <algorithm>
#include <atomic>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include <tbb/parallel_for.h>

#include "base/huge_pages.hpp"
#include "mesh/dual_faces.hpp"
#include "mesh/key_table.hpp"

namespace imp {

namespace {

CellIndex point_of_key(std::uint64_t key) {
    constexpr std::uint64_t mask = (std::uint64_t{1} << 20) - 1;
    return {static_cast<std::int64_t>(key >> 42 & mask), static_cast<std::int64_t>(key >> 22 & mask),
            static_cast<std::int64_t>(key >> 2 & mask)};
}

// A piece's shared crossings by grid key, sorted on first use: only the segments
// that do not flip ask, and the crossings they ask for are on the piece's faces.
class PieceCrossings {
public:
    PieceCrossings(const BrickPiece& piece, const std::uint32_t* ids) : piece_(piece), ids_(ids) {}
    std::optional<std::uint32_t> find(std::uint64_t key) {
        if (sorted_.empty()) {
            sorted_.reserve(piece_.shared.size());
            for (const SharedVertex& s : piece_.shared) sorted_.push_back({s.key, ids_[s.index]});
            std::sort(sorted_.begin(), sorted_.end());
        }
        const auto at = std::lower_bound(sorted_.begin(), sorted_.end(), std::pair{key, std::uint32_t{0}});
        if (at == sorted_.end() || at->first != key) return std::nullopt;
        return at->second;
    }

private:
    const BrickPiece& piece_;
    const std::uint32_t* ids_;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> sorted_;
};

// All pieces' outer cells by grid key, and one piece's crossings, for dual_faces.hpp.
struct SeamCells {
    const KeyTable<DualCell>& cells;
    PieceCrossings& crossings;
    const Mesh& mesh;
    const Grid& grid;

    const DualCell* cell(const CellIndex& c) const {
        for (int a = 0; a < 3; ++a)
            if (c[a] < 0 || c[a] >= grid.cells[a]) return nullptr;
        return cells.get(cell_key(c[0], c[1], c[2]));
    }
    std::uint32_t crossing(const CellIndex& c, int edge) const {
        const std::optional<std::uint32_t> id = crossings.find(cell_edge_key(c, edge));
        // Every crossing on a brick's face is a shared vertex of the brick.
        if (!id) throw std::logic_error("mesh: a crossing on a brick's face is missing");
        return *id;
    }
    glm::dvec3 position(std::uint32_t v) const { return glm::dvec3(mesh.positions[v]); }
    glm::dvec3 normal(std::uint32_t v) const { return glm::dvec3(mesh.normals[v]); }
};

struct TriangleList {
    std::vector<std::uint32_t>& out;
    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) { out.insert(out.end(), {a, b, c}); }
};

}  // namespace

std::vector<std::uint32_t> add_seam_triangles(std::span<const BrickPiece* const> pieces, const WeldResult& welded,
                                              const BrickGrid& bricks, Mesh& mesh) {
    std::size_t outer = 0;
    for (const BrickPiece* p : pieces) outer += p->seam_cells.size();
    HugePageArena memory;
    KeyTable<DualCell> cells(outer, memory);
    const std::uint32_t* ids = welded.vertex_ids.data();
    tbb::parallel_for(std::size_t{0}, pieces.size(), [&](std::size_t p) {
        const std::uint32_t* id = ids + welded.vertex_start[p];
        for (const SeamCell& c : pieces[p]->seam_cells) cells.add(c.key, DualCell{c.case_id, id[c.first]});
    });

    std::vector<std::vector<std::uint32_t>> made(pieces.size());
    tbb::parallel_for(std::size_t{0}, pieces.size(), [&](std::size_t p) {
        const BrickPiece& piece = *pieces[p];
        const std::uint32_t* id = ids + welded.vertex_start[p];
        const std::uint32_t own_begin = welded.first_new[p];
        const std::uint32_t own_end = p + 1 < pieces.size() ? welded.first_new[p + 1] : ~std::uint32_t{0};
        const std::uint64_t order = piece.order;
        const std::array<std::int64_t, 3> b{
            static_cast<std::int64_t>(order % static_cast<std::uint64_t>(bricks.bricks[0])),
            static_cast<std::int64_t>(order / static_cast<std::uint64_t>(bricks.bricks[0]) %
                                      static_cast<std::uint64_t>(bricks.bricks[1])),
            static_cast<std::int64_t>(order / static_cast<std::uint64_t>(bricks.bricks[0] * bricks.bricks[1]))};
        const BrickRange range = bricks.range_of(b);
        PieceCrossings crossings(piece, id);
        const SeamCells seams{cells, crossings, mesh, bricks.grid};
        TriangleList out{made[p]};
        for (const SharedVertex& s : piece.shared) {
            const std::uint32_t v = id[s.index];
            if (v < own_begin || v >= own_end) continue;   // another piece's to make
            emit_ring(seams, point_of_key(s.key), static_cast<int>(s.key & 3), v, out);
        }
        for (const SeamCell& c : piece.seam_cells) {
            const CellIndex at = point_of_key(c.key);
            auto across_bricks = [&](int face) {
                const int a = face / 2;
                const std::int64_t across = at[a] + (face % 2 ? 1 : -1);
                return across < range.first[a] || across >= range.first[a] + range.cells[a];
            };
            auto inside_grid = [&](int face) {
                const int a = face / 2;
                const std::int64_t across = at[a] + (face % 2 ? 1 : -1);
                return across >= 0 && across < bricks.grid.cells[a];
            };
            emit_segments(seams, at, *cells.get(c.key), across_bricks, inside_grid, out);
        }
    });
    std::size_t added = 0;
    for (const auto& m : made) added += m.size();
    const std::size_t start = mesh.indices.size();
    mesh.indices.resize(start + added);
    std::size_t at = start;
    std::vector<std::uint32_t> counts;
    counts.reserve(made.size());
    for (const auto& m : made) {
        std::copy(m.begin(), m.end(), mesh.indices.begin() + static_cast<std::ptrdiff_t>(at));
        at += m.size();
        counts.push_back(static_cast<std::uint32_t>(m.size() / 3));
    }
    return counts;
}

void drop_unused_vertices(Mesh& mesh, std::span<std::uint32_t> first) {
    const std::size_t n = mesh.positions.size();
    std::vector<std::uint32_t> renumber(n, 0);
    tbb::parallel_for(std::size_t{0}, mesh.indices.size(), [&](std::size_t i) {
        std::atomic_ref<std::uint32_t>(renumber[mesh.indices[i]]).store(1, std::memory_order_relaxed);
    });
    // In place, in order: fresh arrays would cost more to fault in than the move.
    std::uint32_t kept = 0;
    for (std::size_t v = 0; v < n; ++v) {
        if (!renumber[v]) {
            renumber[v] = kept;   // an unused vertex's place: the next kept one's
            continue;
        }
        mesh.positions[kept] = mesh.positions[v];
        mesh.normals[kept] = mesh.normals[v];
        renumber[v] = kept++;
    }
    for (std::uint32_t& f : first) f = f < n ? renumber[f] : kept;
    mesh.positions.resize(kept);
    mesh.normals.resize(kept);
    tbb::parallel_for(std::size_t{0}, mesh.indices.size(), [&](std::size_t i) { mesh.indices[i] = renumber[mesh.indices[i]]; });
}

}  // namespace imp
