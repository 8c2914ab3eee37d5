#include "mesh/marching_cubes.hpp"

#include <algorithm>
#include <cmath>

#include "base/stopwatch.hpp"
#include "mesh/case_table.hpp"

namespace imp {

namespace {

// Local grid-point numbering inside a brick (x fastest).
struct LocalPoints {
    std::int64_t nx, ny, nz;   // points along each axis
    std::size_t index(std::int64_t i, std::int64_t j, std::int64_t k) const {
        return static_cast<std::size_t>(i + nx * (j + ny * k));
    }
    std::size_t count() const { return static_cast<std::size_t>(nx * ny * nz); }
};

// The case table's edge facts, as tables: they are asked for every polygon vertex.
struct EdgeTables {
    std::array<std::uint8_t, 12> low_corner;               // edge_corners(e)[0]
    std::array<std::array<bool, 12>, 12> share_face;       // edges_share_face(a, b)
};

const EdgeTables& edge_tables() {
    static const EdgeTables tables = [] {
        EdgeTables t;
        for (int a = 0; a < 12; ++a) {
            t.low_corner[a] = static_cast<std::uint8_t>(edge_corners(a)[0]);
            for (int b = 0; b < 12; ++b) t.share_face[a][b] = a != b && edges_share_face(a, b);
        }
        return t;
    }();
    return tables;
}

glm::vec3 unit_or_zero(glm::dvec3 g) {
    const double len = glm::length(g);
    return std::isfinite(len) && len > 0.0 ? glm::vec3(g / len) : glm::vec3(0.0f);
}

class BrickMesher {
public:
    BrickMesher(const Grid& grid, const BrickRange& range, std::span<const float> values, MeshField& field,
                const VertexPlacement& placement, MarchingCubesScratch& scratch)
        : range_(range), values_(values), field_(field), placement_(placement), scratch_(scratch),
          points_{range.cells[0] + 1, range.cells[1] + 1, range.cells[2] + 1},
          tables_(edge_tables()), piece_(&scratch.pieces) {
        // The grid planes through the brick, once per axis.
        for (int a = 0; a < 3; ++a) {
            auto& c = scratch_.coordinates[a];
            c.resize(static_cast<std::size_t>(range.cells[a] + 1));
            for (std::size_t i = 0; i < c.size(); ++i)
                c[i] = grid.coordinate(a, range.first[a] + static_cast<std::int64_t>(i));
        }
    }

    BrickPiece run() {
        scratch_.edges.clear();
        scratch_.polygon_sizes.clear();
        scratch_.polygon_vertices.clear();
        scratch_.polygon_edges.clear();
        scratch_.triangles.clear();
        scratch_.shared.clear();
        if (!has_sign_change()) return std::move(piece_);
        Stopwatch watch;
        extract();
        piece_.seconds_extract = watch.lap();
        place_vertices();
        piece_.seconds_refine = watch.lap();
        triangulate();
        // Built in the thread's reused buffers; handed over at their exact sizes.
        if (piece_.vertices.size() <= 65536)
            piece_.small_triangles.assign(scratch_.triangles.begin(), scratch_.triangles.end());
        else
            piece_.triangles.assign(scratch_.triangles.begin(), scratch_.triangles.end());
        piece_.shared.assign(scratch_.shared.begin(), scratch_.shared.end());
        piece_.seconds_extract += watch.seconds();
        return std::move(piece_);
    }

private:
    bool has_sign_change() const {
        const auto& v = values_;
        const bool first = v[0] < 0.0f;
        for (float x : v)
            if ((x < 0.0f) != first) return true;
        return false;
    }

    void extract() {
        // Every entry is -1 between bricks: each brick resets the ones it used.
        if (scratch_.edge_vertex.size() < points_.count() * 3) scratch_.edge_vertex.resize(points_.count() * 3, -1);
        scratch_.inside.resize(points_.count());
        for (std::size_t p = 0; p < points_.count(); ++p)
            scratch_.inside[p] = values_[p] < 0.0f ? 1 : 0;
        const auto& cases = cube_cases();
        const std::uint8_t* in = scratch_.inside.data();
        for (std::int64_t k = 0; k < range_.cells[2]; ++k)
            for (std::int64_t j = 0; j < range_.cells[1]; ++j) {
                // The four rows of grid points around this row of cells; corner c of a
                // cell is offset (c & 1, c >> 1 & 1, c >> 2 & 1).
                const std::uint8_t* r00 = in + points_.index(0, j, k);
                const std::uint8_t* r10 = in + points_.index(0, j + 1, k);
                const std::uint8_t* r01 = in + points_.index(0, j, k + 1);
                const std::uint8_t* r11 = in + points_.index(0, j + 1, k + 1);
                // The row's case numbers in a loop that vectorises, then the few cells
                // the surface crosses.
                std::uint8_t bits[kMaxBrickPoints];
                const std::int64_t cells = range_.cells[0];
                for (std::int64_t i = 0; i < cells; ++i)
                    bits[i] = static_cast<std::uint8_t>(r00[i] | r00[i + 1] << 1 | r10[i] << 2 | r10[i + 1] << 3 |
                                                        r01[i] << 4 | r01[i + 1] << 5 | r11[i] << 6 | r11[i + 1] << 7);
                for (std::int64_t i = 0; i < cells; ++i) {
                    if (bits[i] == 0 || bits[i] == 255) continue;
                    for (const auto& polygon : cases[bits[i]].polygons) emit_polygon(i, j, k, polygon);
                }
            }
        for (std::uint32_t slot : scratch_.edges) scratch_.edge_vertex[slot] = -1;
    }

    void emit_polygon(std::int64_t i, std::int64_t j, std::int64_t k,
                      const std::vector<std::uint8_t>& polygon) {
        scratch_.polygon_sizes.push_back(static_cast<std::uint8_t>(polygon.size()));
        for (std::uint8_t edge : polygon) {
            scratch_.polygon_vertices.push_back(edge_vertex(i, j, k, edge));
            scratch_.polygon_edges.push_back(edge);
        }
    }

    // Each polygon is triangulated once its vertices are placed. The triangulation's
    // diagonals are private to the cell, with one exception to avoid: a diagonal
    // between two vertices on the same cell face lies in that face, and the neighbour
    // across it could draw the same one, which would put that edge in four
    // triangles. Among the triangulations without such diagonals, the one whose worst
    // triangle is the least thin wins (the first found, so the choice is
    // deterministic).
    void triangulate() {
        const std::uint32_t* ids = scratch_.polygon_vertices.data();
        const std::uint8_t* edges = scratch_.polygon_edges.data();
        for (std::uint8_t size : scratch_.polygon_sizes) {
            if (size == 3) {
                scratch_.triangles.insert(scratch_.triangles.end(), {ids[0], ids[1], ids[2]});
            } else if (size == 4) {
                triangulate_quad(ids, edges);
            } else {
                triangulate_polygon(ids, edges, size);
            }
            ids += size;
            edges += size;
        }
    }

    // What triangulate_polygon does for four vertices, without the tables: of the two
    // diagonals, the allowed one whose worse triangle is the better (1-3 on a tie),
    // emitted in the same order.
    void triangulate_quad(const std::uint32_t* ids, const std::uint8_t* edges) {
        const bool use13 = !tables_.share_face[edges[1]][edges[3]];
        const bool use02 = !tables_.share_face[edges[0]][edges[2]];
        const double q13 = use13 ? std::min(quality(ids[0], ids[1], ids[3]), quality(ids[1], ids[2], ids[3])) : -1.0;
        const double q02 = use02 ? std::min(quality(ids[0], ids[2], ids[3]), quality(ids[0], ids[1], ids[2])) : -1.0;
        if (use13 && !(use02 && q02 > q13)) {
            scratch_.triangles.insert(scratch_.triangles.end(), {ids[0], ids[1], ids[3], ids[1], ids[2], ids[3]});
        } else if (use02) {
            scratch_.triangles.insert(scratch_.triangles.end(), {ids[0], ids[2], ids[3], ids[0], ids[1], ids[2]});
        } else {
            triangulate_polygon(ids, edges, 4);   // neither: its fallback
        }
    }

    // Dynamic programming over the sub-polygons i..j (at most 12 vertices):
    // best[i][j] is the best worst-quality of triangulating vertices i..j with the
    // chord (i, j) closing them, -1 where no allowed triangulation exists.
    void triangulate_polygon(const std::uint32_t* ids, const std::uint8_t* edges, int size) {
        double best[12][12];
        int apex[12][12];
        std::fill(&apex[0][0], &apex[0][0] + 12 * 12, -1);
        auto chord_allowed = [&](int i, int j) {
            const bool side = j == i + 1 || (i == 0 && j == size - 1);
            return side || !tables_.share_face[edges[i]][edges[j]];
        };
        for (int i = 0; i + 1 < size; ++i) best[i][i + 1] = 2.0;   // no triangle yet
        for (int span = 2; span < size; ++span)
            for (int i = 0; i + span < size; ++i) {
                const int j = i + span;
                best[i][j] = -1.0;
                if (!chord_allowed(i, j)) continue;
                for (int m = i + 1; m < j; ++m) {
                    if (best[i][m] < 0.0 || best[m][j] < 0.0) continue;
                    const double q = std::min({best[i][m], best[m][j], quality(ids[i], ids[m], ids[j])});
                    if (q > best[i][j]) {
                        best[i][j] = q;
                        apex[i][j] = m;
                    }
                }
            }
        if (apex[0][size - 1] < 0) {
            // Not expected from marching-cubes polygons; a plain fan keeps the piece whole.
            for (int n = 1; n + 1 < size; ++n)
                scratch_.triangles.insert(scratch_.triangles.end(), {ids[0], ids[n], ids[n + 1]});
            ++piece_.fallback_triangulations;
            return;
        }
        // Emit (i, m, j) in increasing order, which keeps the polygon's winding.
        int stack[2 * 12][2];
        int top = 0;
        stack[top][0] = 0;
        stack[top][1] = size - 1;
        ++top;
        while (top > 0) {
            --top;
            const int i = stack[top][0], j = stack[top][1];
            if (j - i < 2) continue;
            const int m = apex[i][j];
            scratch_.triangles.insert(scratch_.triangles.end(), {ids[i], ids[m], ids[j]});
            stack[top][0] = i;
            stack[top][1] = m;
            ++top;
            stack[top][0] = m;
            stack[top][1] = j;
            ++top;
        }
    }

    // 1 for an equilateral triangle, towards 0 as it thins.
    double quality(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
        const glm::dvec3 pa = piece_.vertices[a].position;
        const glm::dvec3 ab = glm::dvec3(piece_.vertices[b].position) - pa;
        const glm::dvec3 ac = glm::dvec3(piece_.vertices[c].position) - pa;
        const glm::dvec3 bc = ac - ab;
        const double squares = glm::dot(ab, ab) + glm::dot(ac, ac) + glm::dot(bc, bc);
        return squares > 0.0 ? 2.0 * std::sqrt(3.0) * glm::length(glm::cross(ab, ac)) / squares : 0.0;
    }

    // The vertex on edge `edge` of cell (i, j, k): numbered on first use, placed later.
    std::uint32_t edge_vertex(std::int64_t i, std::int64_t j, std::int64_t k, int edge) {
        const int c = tables_.low_corner[edge];
        const std::int64_t a[3] = {i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1)};
        const int axis = edge / 4;
        const std::size_t slot = points_.index(a[0], a[1], a[2]) * 3 + axis;
        std::int32_t& cached = scratch_.edge_vertex[slot];
        if (cached < 0) {
            cached = static_cast<std::int32_t>(scratch_.edges.size());
            scratch_.edges.push_back(static_cast<std::uint32_t>(slot));
        }
        return static_cast<std::uint32_t>(cached);
    }

    // All the brick's vertices are refined together, in float batches.
    void place_vertices() {
        const std::size_t n = scratch_.edges.size();
        scratch_.crossings.resize(n);
        scratch_.roots.resize(n);
        for (std::size_t v = 0; v < n; ++v) {
            const Edge e = edge_of(scratch_.edges[v]);
            const float va = values_[points_.index(e.a[0], e.a[1], e.a[2])];
            const float vb = values_[points_.index(e.b[0], e.b[1], e.b[2])];
            const glm::dvec3 pa = global_point(e.a[0], e.a[1], e.a[2]);
            const glm::dvec3 pb = global_point(e.b[0], e.b[1], e.b[2]);
            scratch_.crossings[v] = va < 0.0f ? EdgeCrossing{pa, pb, va, vb} : EdgeCrossing{pb, pa, vb, va};
        }
        refine_edge_roots(field_, scratch_.crossings, scratch_.roots, placement_.tolerance,
                          scratch_.refine);
        piece_.vertices.reserve(n);
        for (std::size_t v = 0; v < n; ++v) piece_.vertices.push_back(finish_vertex(v));
    }

    // A cell edge of the brick: its lower grid point a, its upper one b, its axis.
    struct Edge {
        std::int64_t a[3], b[3];
        int axis;
    };

    Edge edge_of(std::uint32_t slot) const {
        const std::int64_t point = slot / 3;
        Edge e;
        e.axis = static_cast<int>(slot % 3);
        e.a[0] = point % points_.nx;
        e.a[1] = point / points_.nx % points_.ny;
        e.a[2] = point / (points_.nx * points_.ny);
        for (int k = 0; k < 3; ++k) e.b[k] = e.a[k] + (k == e.axis ? 1 : 0);
        return e;
    }

    BrickVertex finish_vertex(std::size_t v) {
        const Edge e = edge_of(scratch_.edges[v]);
        const EdgeRoot& root = scratch_.roots[v];
        const glm::dvec3 pa = global_point(e.a[0], e.a[1], e.a[2]);
        const glm::dvec3 pb = global_point(e.b[0], e.b[1], e.b[2]);
        const bool a_inside = values_[points_.index(e.a[0], e.a[1], e.a[2])] < 0.0f;
        const double s = a_inside ? root.s : 1.0 - root.s;   // from a towards b
        piece_.refine_evaluations += root.evaluations;
        piece_.refined_in_double += root.in_double ? 1 : 0;

        // A root at (or within rounding of) a grid point stays a hair inside its edge, so
        // that vertices meeting there stay distinct: snapping (snap.hpp) merges them
        // later only where that keeps the mesh a manifold.
        const double keep = std::min(0.25, placement_.margin / glm::length(pb - pa));
        const double t = std::clamp(s, keep, 1.0 - keep);
        bool on_face = false;
        bool owned = true;   // unless the brick below along another axis has the edge too
        for (int other = 0; other < 3; ++other) {
            if (other == e.axis) continue;
            if (e.a[other] == 0 || e.a[other] == range_.cells[other]) on_face = true;
            if (e.a[other] == 0 && range_.first[other] > 0) owned = false;
        }
        if (on_face) {
            scratch_.shared.push_back({static_cast<std::uint32_t>(v), owned,
                                       edge_key(range_.first[0] + e.a[0], range_.first[1] + e.a[1],
                                                range_.first[2] + e.a[2], e.axis)});
        }
        const glm::dvec3 position = pa + t * (pb - pa);
        Gradient at = root.field;
        if (t != s) {
            at = field_.gradient(position);
            ++piece_.refine_evaluations;
        }
        return {glm::vec3(position), unit_or_zero(at.grad)};
    }

    glm::dvec3 global_point(std::int64_t i, std::int64_t j, std::int64_t k) const {
        const auto& c = scratch_.coordinates;
        return {c[0][i], c[1][j], c[2][k]};
    }

    const BrickRange& range_;
    std::span<const float> values_;
    MeshField& field_;
    const VertexPlacement& placement_;
    MarchingCubesScratch& scratch_;
    LocalPoints points_;
    const EdgeTables& tables_;
    BrickPiece piece_;
};

}  // namespace

MarchingCubes::MarchingCubes(const Grid& grid, const VertexPlacement& placement)
    : grid_(grid), placement_(placement) {}

BrickPiece MarchingCubes::extract(const BrickRange& range, std::span<const float> values, MeshField& field) {
    return BrickMesher(grid_, range, values, field, placement_, scratch_.local()).run();
}

}  // namespace imp
