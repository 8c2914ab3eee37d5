#include "mesh/marching_cubes.hpp"

#include <algorithm>
#include <cmath>

#include "base/stopwatch.hpp"
#include "mesh/case_table.hpp"
#include "mesh/mesh.hpp"

namespace imp {

namespace {

// edges_share_face(a, b) as a table: it is asked for every polygon diagonal.
const std::array<std::array<bool, 12>, 12>& face_sharing() {
    static const std::array<std::array<bool, 12>, 12> table = [] {
        std::array<std::array<bool, 12>, 12> t{};
        for (int a = 0; a < 12; ++a)
            for (int b = 0; b < 12; ++b) t[a][b] = a != b && edges_share_face(a, b);
        return t;
    }();
    return table;
}

class BrickMesher {
public:
    BrickMesher(const Grid& grid, const BrickRange& range, std::span<const float> values, MeshField& field,
                const VertexPlacement& placement, MarchingCubesScratch& scratch)
        : scratch_(scratch), piece_(&scratch.polygons.pieces),
          polygons_(grid, range, values, field, placement, scratch.polygons, piece_),
          share_face_(face_sharing()) {}

    BrickPiece run() {
        scratch_.triangles.clear();
        if (!polygons_.has_sign_change()) return std::move(piece_);
        Stopwatch watch;
        polygons_.extract();
        polygons_.forget_edges();
        piece_.seconds_extract = watch.lap();
        polygons_.place_vertices();
        piece_.seconds_refine = watch.lap();
        triangulate();
        // Built in the thread's reused buffers; handed over at their exact sizes.
        if (piece_.vertices.size() <= 65536)
            piece_.small_triangles.assign(scratch_.triangles.begin(), scratch_.triangles.end());
        else
            piece_.triangles.assign(scratch_.triangles.begin(), scratch_.triangles.end());
        piece_.shared.assign(scratch_.polygons.shared.begin(), scratch_.polygons.shared.end());
        piece_.seconds_extract += watch.seconds();
        return std::move(piece_);
    }

private:
    // Each polygon is triangulated once its vertices are placed. The triangulation's
    // diagonals are private to the cell, with one exception to avoid: a diagonal
    // between two vertices on the same cell face lies in that face, and the neighbour
    // across it could draw the same one, which would put that edge in four
    // triangles. Among the triangulations without such diagonals, the one whose worst
    // triangle is the least thin wins (the first found, so the choice is
    // deterministic).
    void triangulate() {
        const std::uint32_t* ids = scratch_.polygons.polygon_vertices.data();
        const std::uint8_t* edges = scratch_.polygons.polygon_edges.data();
        for (std::uint8_t size : scratch_.polygons.polygon_sizes) {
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
        const bool use13 = !share_face_[edges[1]][edges[3]];
        const bool use02 = !share_face_[edges[0]][edges[2]];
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
            return side || !share_face_[edges[i]][edges[j]];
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
        return triangle_quality(piece_.vertices[a].position, piece_.vertices[b].position, piece_.vertices[c].position);
    }

    MarchingCubesScratch& scratch_;
    BrickPiece piece_;
    BrickPolygons polygons_;
    const std::array<std::array<bool, 12>, 12>& share_face_;
};

}  // namespace

MarchingCubes::MarchingCubes(const Grid& grid, const VertexPlacement& placement)
    : grid_(grid), placement_(placement) {}

BrickPiece MarchingCubes::extract(const BrickRange& range, std::span<const float> values, MeshField& field) {
    return BrickMesher(grid_, range, values, field, placement_, scratch_.local()).run();
}

}  // namespace imp
