#pragma once
// The dual mesh's triangles around crossings and along segments, for any way of
// finding cells: a brick's own (dual_contouring.cpp) or those across bricks
// (dual_seams.cpp).
//
// The mesh is what the marching-cubes polygons become when each polygon is fanned
// around its dual vertex and then every segment between two polygons is flipped into
// an edge between their dual vertices; a crossing left with four such edges, one to
// each cell around it, is dropped, and its quad remains. Flips and that removal keep a
// closed manifold a closed manifold, but for one case, which is avoided: two polygons
// that share both segments of a face (an ambiguous face whose two inside corners both
// cells join) would be joined twice. There neither segment flips: each keeps its two
// fan triangles, and its crossings stay.
//
// Cells provide, by global cell index:
//   const DualCell* cell(const CellIndex&) const;            null where it has no polygon
//   std::uint32_t crossing(const CellIndex&, int edge) const;   the vertex on a cell's edge
//   glm::dvec3 position(std::uint32_t vertex) const;
//   glm::dvec3 normal(std::uint32_t vertex) const;
// and Out: void triangle(std::uint32_t, std::uint32_t, std::uint32_t), counter-clockwise
// seen from outside.

#include <array>
#include <cstdint>
#include <span>
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/glm.hpp>

#include "mesh/case_table.hpp"
#include "mesh/dual_cases.hpp"
#include "mesh/grid.hpp"
#include "mesh/mesh.hpp"

namespace imp {

struct DualCell {
    std::uint16_t case_id = 0;   // the cell's case (case_table.hpp); 0 for none
    std::uint32_t first = 0;   // the dual vertex of its first polygon; the others follow
};

using CellIndex = std::array<std::int64_t, 3>;

// Whether any cell of the 3 x 3 x 3 block around c that lies in [0, cells) on every
// axis makes `ask` true; the cells are asked in order until one does.
template <typename Ask>
bool any_cell_around(const CellIndex& c, const std::array<std::int64_t, 3>& cells, Ask ask) {
    for (int n = 0; n < 27; ++n) {
        const CellIndex at{c[0] + n % 3 - 1, c[1] + n / 3 % 3 - 1, c[2] + n / 9 - 1};
        bool inside = true;
        for (int a = 0; a < 3; ++a) inside = inside && at[a] >= 0 && at[a] < cells[a];
        if (inside && ask(at)) return true;
    }
    return false;
}

inline std::uint64_t cell_edge_key(const CellIndex& cell, int edge) {
    const int c = cube_faces().low_corner[edge];
    return edge_key(cell[0] + (c & 1), cell[1] + (c >> 1 & 1), cell[2] + (c >> 2 & 1), edge / 4);
}

// Whether the segment on face `face` of cell a that holds the crossing on `edge` flips
// into an edge between the dual vertices of a and of b, the cell across that face.
inline bool segment_flips(const DualCell& a, const DualCell& b, int face, int edge) {
    const CubeFaces& faces = cube_faces();
    const DualCase& da = dual_cases()[a.case_id];
    // Only a face with four crossings has two segments to join twice.
    if (!(da.ambiguous_faces >> face & 1)) return dual_cases()[b.case_id].polygon_of[faces.across[face / 2][edge]] >= 0;
    const DualCase& db = dual_cases()[b.case_id];
    const int pa = da.polygon_of[edge];
    const int pb = db.polygon_of[faces.across[face / 2][edge]];
    if (pa < 0 || pb < 0) return false;   // the cells disagree on the face's signs
    // Joined through both segments, the two vertices keep their fans on the face: an
    // edge between them for one segment would pass through the fin the other's fan
    // triangles make.
    const std::uint16_t fa = faces.edges[face], fb = faces.edges[face ^ 1];
    return (da.edges[pa] & fa) != fa || (db.edges[pb] & fb) != fb;
}

// The distance from p to the triangle abc.
inline double distance_to_triangle(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0 && d2 <= 0.0) return glm::length(ap);
    const glm::dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0 && d4 <= d3) return glm::length(bp);
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return glm::length(ap - ab * (d1 / (d1 - d3)));
    const glm::dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0 && d5 <= d6) return glm::length(cp);
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return glm::length(ap - ac * (d2 / (d2 - d6)));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
        return glm::length(bp - (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
    const double denominator = 1.0 / (va + vb + vc);
    return glm::length(ap - ab * (vb * denominator) - ac * (vc * denominator));
}

// Whether a triangle of the list (three corners each) has both a and b as corners:
// an edge flip must not make an edge the mesh has already.
inline bool any_triangle_joins(std::span<const std::uint32_t> triangles, std::uint32_t a, std::uint32_t b) {
    for (std::size_t i = 0; i + 2 < triangles.size(); i += 3) {
        const std::uint32_t* c = &triangles[i];
        if ((c[0] == a || c[1] == a || c[2] == a) && (c[0] == b || c[1] == b || c[2] == b)) return true;
    }
    return false;
}

inline constexpr double kSmoothQuad = 0.99;
// Below this triangle_quality, a triangle is a sliver (about 50 to 1), whose facing
// says nothing.
inline constexpr double kSliverQuality = 0.05;

// Which diagonal splits the quad a, b, c, d (counter-clockwise) around the crossing
// v: true for a-c. The surface passes through v, so the split whose triangles pass
// nearer it fits better; along a sharp edge that is the diagonal on the edge. Where
// both pass as near (a flat quad), each triangle should face the way the surface does
// at its third corner, the one off the diagonal.
template <class Cells>
bool split_on_first_diagonal(const Cells& cells, const std::array<std::uint32_t, 4>& q, std::uint32_t v) {
    const glm::dvec3 p[4] = {cells.position(q[0]), cells.position(q[1]), cells.position(q[2]), cells.position(q[3])};
    // A smooth quad (its normals within 8 degrees of each other) splits along its
    // shorter diagonal, for the rounder triangles.
    const glm::dvec3 n[4] = {cells.normal(q[0]), cells.normal(q[1]), cells.normal(q[2]), cells.normal(q[3])};
    bool smooth = true;
    for (int i = 0; i < 4 && smooth; ++i)
        for (int j = i + 1; j < 4 && smooth; ++j) smooth = glm::dot(n[i], n[j]) > kSmoothQuad;
    if (smooth) return glm::distance(p[0], p[2]) <= glm::distance(p[1], p[3]);
    // Where a sharp edge runs through three of the four cells, three corners lie on it:
    // the split that makes them a triangle leaves a sliver, of no area where they lie
    // on the edge exactly, and one that may fold back, where the other split has none
    // and folds nowhere.
    auto folds = [&](int a, int b, int c) {
        return faces_against_normals(glm::vec3(p[a]), glm::vec3(p[b]), glm::vec3(p[c]), glm::vec3(n[a]), glm::vec3(n[b]),
                                     glm::vec3(n[c]));
    };
    auto sliver = [&](int a, int b, int c) { return triangle_quality(p[a], p[b], p[c]) < kSliverQuality; };
    const bool ac_sliver = sliver(0, 1, 2) || sliver(0, 2, 3);
    const bool bd_sliver = sliver(0, 1, 3) || sliver(1, 2, 3);
    if (ac_sliver || bd_sliver) {
        const bool ac_folds = folds(0, 1, 2) || folds(0, 2, 3);
        const bool bd_folds = folds(0, 1, 3) || folds(1, 2, 3);
        if (ac_sliver != bd_sliver && !(ac_sliver ? bd_folds : ac_folds)) return bd_sliver;
        // Two vertices close together on the edge with a third: both splits have a
        // sliver, and the one of three points on the edge folds.
        if (ac_sliver && bd_sliver && ac_folds != bd_folds) return bd_folds;
    }
    const glm::dvec3 at = cells.position(v);
    const double ac = std::min(distance_to_triangle(at, p[0], p[1], p[2]), distance_to_triangle(at, p[0], p[2], p[3]));
    const double bd = std::min(distance_to_triangle(at, p[0], p[1], p[3]), distance_to_triangle(at, p[1], p[2], p[3]));
    // The corners are floats: nearer by less than their rounding (a flat quad, where a
    // corner off the diagonal may lie beyond it) says nothing.
    double largest = 0.0;
    for (const glm::dvec3& corner : p)
        largest = std::max({largest, std::fabs(corner.x), std::fabs(corner.y), std::fabs(corner.z)});
    if (std::fabs(ac - bd) > 8.0 * std::numeric_limits<float>::epsilon() * largest) return ac < bd;
    auto facing = [&](int a, int apex, int b, bool apex_second) {
        const glm::dvec3 m = apex_second ? glm::cross(p[apex] - p[a], p[b] - p[a]) : glm::cross(p[a] - p[apex], p[b] - p[apex]);
        const double length = glm::length(m);
        return length > 0.0 ? glm::dot(m / length, n[apex]) : -2.0;
    };
    // a-c: (a, b, c) and (a, c, d); b-d: (a, b, d) and (b, c, d).
    const double face_ac = facing(0, 1, 2, true) + facing(0, 3, 2, false);
    const double face_bd = facing(1, 0, 3, false) + facing(1, 2, 3, true);
    return face_ac >= face_bd;
}

// The triangles around the crossing on the grid edge along `axis` from grid point
// `point`: its quad, or the spokes to the cells whose segments flipped.
template <class Cells, class Out>
void emit_ring(const Cells& cells, const CellIndex& point, int axis, std::uint32_t crossing, Out& out) {
    const EdgeRing& ring = edge_rings()[axis];
    const CubeFaces& faces = cube_faces();
    std::array<const DualCell*, 4> cell{};
    std::array<CellIndex, 4> at{};
    std::array<std::uint32_t, 4> dual{};
    bool inside_low = false;
    bool known = false;
    for (int r = 0; r < 4; ++r) {
        for (int a = 0; a < 3; ++a) at[r][a] = point[a] + ring.offset[r][a];
        cell[r] = cells.cell(at[r]);
        if (!cell[r]) continue;
        const int q = dual_cases()[cell[r]->case_id].polygon_of[ring.edge[r]];
        if (q < 0) {
            cell[r] = nullptr;
            continue;
        }
        dual[r] = cell[r]->first + static_cast<std::uint32_t>(q);
        if (!known) inside_low = (cube_case_signs(cell[r]->case_id) >> faces.low_corner[ring.edge[r]] & 1) != 0;
        known = true;
    }
    std::array<bool, 4> flips{};
    bool all = true;
    for (int r = 0; r < 4; ++r) {
        const int n = (r + 1) % 4;
        if (cell[r] && cell[n]) {
            const int edge = ring.edge[r];
            flips[r] = segment_flips(*cell[r], *cell[n], ring.face_to_next[r], edge);
        }
        all = all && flips[r];
    }
    // Counter-clockwise seen from outside: the edge's outside end.
    auto ordered = [&](int r) { return dual[inside_low ? r : 3 - r]; };
    if (all) {
        const std::array<std::uint32_t, 4> q{ordered(0), ordered(1), ordered(2), ordered(3)};
        if (split_on_first_diagonal(cells, q, crossing)) {
            out.triangle(q[0], q[1], q[2]);
            out.triangle(q[0], q[2], q[3]);
        } else {
            out.triangle(q[0], q[1], q[3]);
            out.triangle(q[1], q[2], q[3]);
        }
        return;
    }
    for (int r = 0; r < 4; ++r) {
        if (!flips[r]) continue;
        const int n = (r + 1) % 4;
        if (inside_low)
            out.triangle(crossing, dual[r], dual[n]);
        else
            out.triangle(crossing, dual[n], dual[r]);
    }
}

// The fan triangles of a cell's segments that do not flip, on the faces `consider`
// accepts (a face number, 0..5). A segment flips unless its face has four crossings
// or no cell lies across it: where `present` says a cell surely lies across a face
// (inside the grid, a cell across a segment shares its crossings, so it is meshed),
// only faces with four crossings are looked at.
template <class Cells, class Consider, class Present, class Out>
void emit_segments(const Cells& cells, const CellIndex& at, const DualCell& cell, Consider consider,
                   Present present, Out& out) {
    const CubeFaces& faces = cube_faces();
    const std::uint8_t ambiguous = dual_cases()[cell.case_id].ambiguous_faces;
    const auto& polygons = cube_cases()[cell.case_id].polygons;
    for (std::size_t q = 0; q < polygons.size(); ++q) {
        const auto& cycle = polygons[q];
        for (std::size_t i = 0; i < cycle.size(); ++i) {
            const int from = cycle[i], to = cycle[(i + 1) % cycle.size()];
            const int face = faces.between[from][to];
            if (!consider(face)) continue;
            if (!(ambiguous >> face & 1) && present(face)) continue;
            CellIndex across = at;
            across[face / 2] += face % 2 ? 1 : -1;
            const DualCell* other = cells.cell(across);
            if (other && segment_flips(cell, *other, face, from)) continue;
            out.triangle(cell.first + static_cast<std::uint32_t>(q), cells.crossing(at, from), cells.crossing(at, to));
        }
    }
}

}  // namespace imp
