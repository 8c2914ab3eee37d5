#include "mesh/dual_seams.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include <tbb/parallel_for.h>

#include "base/huge_pages.hpp"
#include "mesh/dual_cases.hpp"
#include "mesh/dual_contouring.hpp"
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

// The vertices of fitted cells by the cell their position lies in.
class FittedByCell {
public:
    FittedByCell(std::span<const BrickPiece* const> pieces, const WeldResult& welded, const Grid& grid,
                 const Mesh& mesh)
        : grid_(grid) {
        for (std::size_t p = 0; p < pieces.size(); ++p)
            for (const FittedVertex& f : pieces[p]->fitted) {
                const std::uint32_t v = welded.vertex_ids[welded.vertex_start[p] + f.vertex];
                sorted_.push_back({key_at(glm::dvec3(mesh.positions[v])), v});
            }
        std::sort(sorted_.begin(), sorted_.end());
    }
    template <typename Visit>
    void in_cell(std::uint64_t key, Visit visit) const {
        for (auto at = std::lower_bound(sorted_.begin(), sorted_.end(), std::pair{key, std::uint32_t{0}});
             at != sorted_.end() && at->first == key; ++at)
            visit(at->second);
    }

private:
    std::uint64_t key_at(glm::dvec3 x) const {
        std::int64_t c[3];
        for (int a = 0; a < 3; ++a)
            c[a] = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((x[a] - grid_.origin[a]) / grid_.cell)),
                                            0, grid_.cells[a] - 1);
        return cell_key(c[0], c[1], c[2]);
    }

    const Grid& grid_;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> sorted_;
};

// Whether a cell is on a brick's outer layer, where its vertices are seam cells'.
bool on_outer_layer(const BrickGrid& bricks, const CellIndex& c) {
    for (int a = 0; a < 3; ++a) {
        const std::int64_t in = c[a] % bricks.side;
        if (in == 0 || in == bricks.side - 1 || c[a] == bricks.grid.cells[a] - 1) return true;
    }
    return false;
}

double distance_to_cell(const Grid& grid, const CellIndex& c, glm::dvec3 p) {
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) {
        const double lo = grid.coordinate(a, c[a]), hi = grid.coordinate(a, c[a] + 1);
        const double out = std::max({lo - p[a], 0.0, p[a] - hi});
        d2 += out * out;
    }
    return std::sqrt(d2);
}

// A brick split its quads before its seam borrowers moved: where one moved onto the
// edge beside two vertices on it, their triangle is a sliver, of no area. Its longest
// side flips, where the other split has no sliver and folds nowhere, and no triangle
// of the brick joins those two corners already. `first` and `count` are the brick's
// own triangles' indices; `moved` sorted.
void flip_slivers_around(std::uint32_t* first, std::size_t count, std::span<const std::uint32_t> moved, Mesh& mesh) {
    auto position = [&](std::uint32_t v) { return glm::dvec3(mesh.positions[v]); };
    auto sliver = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        return triangle_quality(position(a), position(b), position(c)) < kSliverQuality;
    };
    auto folds = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        return faces_against_normals(mesh.positions[a], mesh.positions[b], mesh.positions[c], mesh.normals[a],
                                     mesh.normals[b], mesh.normals[c]);
    };
    for (std::size_t t = 0; t < count; t += 3) {
        std::uint32_t* s = first + t;
        if (!std::any_of(s, s + 3, [&](std::uint32_t v) { return std::binary_search(moved.begin(), moved.end(), v); }))
            continue;
        if (!sliver(s[0], s[1], s[2])) continue;
        int k = 0;
        for (int i = 1; i < 3; ++i)
            if (glm::distance(position(s[i]), position(s[(i + 1) % 3])) >
                glm::distance(position(s[k]), position(s[(k + 1) % 3])))
                k = i;
        const std::uint32_t from = s[k], to = s[(k + 1) % 3], apex = s[(k + 2) % 3];
        for (std::size_t u = 0; u < count; u += 3) {
            std::uint32_t* o = first + u;
            int i = 0;
            while (i < 3 && !(o[i] == to && o[(i + 1) % 3] == from)) ++i;
            if (u == t || i == 3) continue;
            const std::uint32_t other = o[(i + 2) % 3];
            if (sliver(from, other, apex) || sliver(other, to, apex) || folds(from, other, apex) ||
                folds(other, to, apex) || any_triangle_joins({first, count}, other, apex))
                break;
            s[0] = from, s[1] = other, s[2] = apex;
            o[0] = other, o[1] = to, o[2] = apex;
            break;
        }
    }
}

// Seam borrowers (SeamBorrow) go to their fit across the seam, in piece order, or to
// their second place where the fit comes within kBorrowApart of a cell of the
// vertices around it there, and stay where both do: those of the
// outer cells around (the seam cells', with the borrowers moved already), the fitted
// ones (which may have left their cells), and, for a cell inside a brick, any point of
// it. Those moved are fitted, so the untangling checks their triangles; then
// flip_slivers_around mends their brick's quads.
void borrow_across_seams(std::span<const BrickPiece* const> pieces, const WeldResult& welded,
                         const BrickGrid& bricks, const KeyTable<DualCell>& cells, Mesh& mesh) {
    const bool any = std::any_of(pieces.begin(), pieces.end(), [](const BrickPiece* p) { return !p->seam_borrows.empty(); });
    if (!any) return;
    const Grid& grid = bricks.grid;
    const FittedByCell fitted(pieces, welded, grid, mesh);
    const double apart = kBorrowApart * grid.cell;
    std::size_t own = 0;
    std::vector<std::uint32_t> moved;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
        const std::size_t own_count = pieces[p]->index_count();
        moved.clear();
        for (const SeamBorrow& b : pieces[p]->seam_borrows) {
            const std::uint32_t v = welded.vertex_ids[welded.vertex_start[p] + b.vertex];
            auto near = [&](std::uint64_t cell, glm::dvec3 position) {
                auto too_near = [&](std::uint32_t u) {
                    return u != v && glm::distance(glm::dvec3(mesh.positions[u]), position) < apart;
                };
                return any_cell_around(point_of_key(cell), grid.cells, [&](const CellIndex& c) {
                    const std::uint64_t key = cell_key(c[0], c[1], c[2]);
                    bool found = false;
                    if (const DualCell* d = cells.get(key))
                        for (std::uint32_t k = 0; k < dual_cases()[d->case_id].polygon_count && !found; ++k)
                            found = too_near(d->first + k);
                    fitted.in_cell(key, [&](std::uint32_t u) { found = found || too_near(u); });
                    return found || (!on_outer_layer(bricks, c) && distance_to_cell(grid, c, position) < apart);
                });
            };
            glm::dvec3 to = b.position;
            if (near(b.cell, b.position)) {
                // The edge's point nearest the vertex's held place, where it has one.
                if (!b.has_second || near(b.second_cell, b.second_position)) continue;
                to = b.second_position;
            }
            mesh.positions[v] = glm::vec3(to);
            mesh.normals[v] = b.normal;
            moved.push_back(v);
        }
        std::sort(moved.begin(), moved.end());
        if (!moved.empty()) flip_slivers_around(mesh.indices.data() + own, own_count, moved, mesh);
        own += own_count;
    }
}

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
    borrow_across_seams(pieces, welded, bricks, cells, mesh);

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
