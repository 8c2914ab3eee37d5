// Whether a cell's fit stands as an edge or corner, and where a corner fit outside
// the cell leaves its vertex: on one of the corner's edges through the cell.

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "mesh/dual_brick.hpp"

namespace imp {

namespace {

// Crossings whose normals are this close (the cosine of 20 degrees) lie on one face.
constexpr double kSameFace = 0.94;
// See off_smooth: the cosines of 30 and 11.5 degrees, and a distance in cells.
constexpr float kWideCos = 0.8660254f;
constexpr float kShallowCos = 0.98f;
constexpr double kFarFromMean = 0.3;
// How far (in cells) beyond the cell a corner may lie and still be the cell's own.
constexpr double kCornerOnSide = 1e-3;
// A held fit's edge point inside the vertex box is taken where the cell's crossings
// all lie this near it (in cells): an edge that cuts a corner off the cell, a quarter
// of a cell deep at most. One that runs along a face has crossings far along it, and
// the cell across holds the same stretch.
constexpr double kCornerCutReach = 0.25;

}  // namespace

// A corner outside the cell whose faces the cell sees: the vertex belongs on one of
// the corner's edges that passes through the cell. The crossings are grouped by
// their faces (normals within kSameFace of each other); each pair of faces meets
// along an edge, and of those edges' points in the cell the one the whole fit likes
// best wins: the pair's fit, or, where that lies beyond the cell, the middle of a
// straight edge's part in it. None in the cell: the best point in the cell stays.
Qef::Solution BrickDual::edge_through_cell(std::size_t q, const Qef& qef, const Qef::Solution& held,
                                           const std::uint32_t* ids, std::uint8_t size, glm::dvec3 lo, glm::dvec3 hi) {
    std::array<glm::dvec3, 12> face_normal{};
    std::array<std::uint8_t, 12> face_of{};
    int faces = 0;
    for (std::uint8_t v = 0; v < size; ++v) {
        const glm::dvec3 n(piece_.vertices[ids[v]].normal);
        int f = 0;
        while (f < faces && glm::dot(face_normal[f], n) < kSameFace) ++f;
        if (f == faces) face_normal[faces++] = n;
        face_of[v] = static_cast<std::uint8_t>(f);
    }
    // A corner on the cell's side, out of it by rounding or by a hair (a grid plane
    // through a corner of the shape), is the cell's own where no cell across it holds
    // surface. (Where the cells around all do, as around a cone's apex on a grid
    // point, each would take it, and their vertices would crowd it.)
    const Qef::Solution corner = qef.nearest(qef.mean(), kQefRankTolerance);
    const double side = kCornerOnSide * (hi.x - lo.x);
    if (corner.rank == 3 && !shared_with_cell_beside(q, corner.position, side)) {
        const glm::dvec3 in_cell = glm::clamp(corner.position, lo, hi);
        if (glm::distance(in_cell, corner.position) <= side) return {in_cell, 3, qef.error_at(in_cell), false};
    }
    Qef::Solution best = held;
    bool found = false;
    for (int a = 0; a < faces; ++a)
        for (int b = a + 1; b < faces; ++b) {
            Qef pair;
            for (std::uint8_t v = 0; v < size; ++v)
                if (face_of[v] == a || face_of[v] == b)
                    pair.add(scratch_.polygons.positions[ids[v]], glm::dvec3(piece_.vertices[ids[v]].normal));
            Qef::Solution on_edge = pair.solve(lo, hi, kQefRankTolerance);
            if (on_edge.rank != 2) continue;
            // Held, it is the edge's point where it leaves the cell. Where the edge
            // is straight (its two faces' planes exact) and passes through the
            // cell, the middle of its part in the cell is taken.
            if (on_edge.held) {
                const Qef::Solution free = pair.nearest(pair.mean(), kQefRankTolerance);
                const double exact = kExactFit * (hi.x - lo.x);
                if (!(on_edge.error <= double(pair.count()) * exact * exact)) continue;
                const std::optional<glm::dvec3> middle =
                    middle_of_line_in_box(free.position, pair.free_direction(kQefRankTolerance), lo, hi);
                if (!middle || !on_surface(*middle)) continue;
                on_edge.position = *middle;
            }
            const double error = qef.error_at(on_edge.position);
            if (!found || error < best.error) best = {on_edge.position, 2, error, false};
            found = true;
        }
    return best;
}

// A held fit's edge that cuts a corner off the cell (of side `cell`) may still pass
// through the vertex box [lo, hi], short of where it leaves the cell: its point there,
// where that is exact (every plane within kExactFit) and the crossings lie close by.
std::optional<glm::dvec3> BrickDual::edge_cutting_corner(const Qef& qef, const std::uint32_t* ids, std::uint8_t size,
                                                         glm::dvec3 lo, glm::dvec3 hi, double cell) const {
    const Qef::Solution in_box = qef.solve(lo, hi, kQefRankTolerance);
    const double exact = kExactFit * cell;
    if (in_box.rank < 2 || !(in_box.error <= double(size) * exact * exact)) return std::nullopt;
    for (std::uint8_t v = 0; v < size; ++v)
        if (glm::distance(in_box.position, scratch_.polygons.positions[ids[v]]) > kCornerCutReach * cell)
            return std::nullopt;
    return in_box.position;
}

// Whether a cell beside polygon q's whose box comes within `slack` of p holds a
// polygon, or lies in the next brick, which this one cannot tell.
bool BrickDual::shared_with_cell_beside(std::size_t q, glm::dvec3 p, double slack) const {
    const CellIndex own = local_cell(scratch_.polygons.polygon_cells[q]);
    const auto [lo, hi] = cell_box(q);
    const auto& cells = scratch_.polygons.polygon_cells;   // in order of their cells
    for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int d[3] = {dx, dy, dz};
                if (dx == 0 && dy == 0 && dz == 0) continue;
                CellIndex n = own;
                bool reaches = true, in_grid = true, in_brick = true;
                for (int a = 0; a < 3; ++a) {
                    if (d[a] < 0) reaches = reaches && p[a] <= lo[a] + slack;
                    if (d[a] > 0) reaches = reaches && p[a] >= hi[a] - slack;
                    n[a] += d[a];
                    const std::int64_t global = range_.first[a] + n[a];
                    in_grid = in_grid && global >= 0 && global < grid_.cells[a];
                    in_brick = in_brick && n[a] >= 0 && n[a] < range_.cells[a];
                }
                if (!reaches || !in_grid) continue;
                if (!in_brick) return true;
                const auto index = static_cast<std::uint32_t>(n[0] + range_.cells[0] * (n[1] + range_.cells[1] * n[2]));
                if (std::binary_search(cells.begin(), cells.end(), index)) return true;
            }
    return false;
}

// The middle of the part of the line p + t d inside the box, if it meets the box.
std::optional<glm::dvec3> BrickDual::middle_of_line_in_box(glm::dvec3 p, glm::dvec3 d, glm::dvec3 lo, glm::dvec3 hi) {
    double first = -INFINITY, last = INFINITY;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (p[a] < lo[a] || p[a] > hi[a]) return std::nullopt;
            continue;
        }
        const double t0 = (lo[a] - p[a]) / d[a], t1 = (hi[a] - p[a]) / d[a];
        first = std::max(first, std::min(t0, t1));
        last = std::min(last, std::max(t0, t1));
    }
    if (!(first <= last)) return std::nullopt;
    return glm::clamp(p + d * (0.5 * (first + last)), lo, hi);
}

bool BrickDual::on_surface(glm::dvec3 x) {
    const Gradient at = field_.gradient(x);
    ++piece_.refine_evaluations;
    return std::fabs(at.value) <= surface_reach(x) * glm::length(at.grad);
}

// Whether a feature's fit lies where the smooth placement would not: on crossings
// whose normals part by more than 30 degrees, or by more than 11.5 and moved more
// than kFarFromMean cells from their mean (two planes meeting at a shallow angle
// meet far off). Only those are checked for crossing triangles (dual_untangle.hpp):
// a fit on normals closer together lies about where their mean settles.
bool BrickDual::off_smooth(const std::uint32_t* ids, std::uint8_t size, double moved_cells) const {
    float closest = 1.0f;
    for (std::uint8_t i = 0; i < size; ++i)
        for (std::uint8_t j = i + 1; j < size; ++j)
            closest = std::min(closest, glm::dot(piece_.vertices[ids[i]].normal, piece_.vertices[ids[j]].normal));
    return closest < kWideCos || (closest < kShallowCos && moved_cells > kFarFromMean);
}

// The mean of the polygon's crossings in the cell faces that x lies on (or x itself,
// with fewer than two).
glm::dvec3 BrickDual::crossings_in_face_of(glm::dvec3 x, std::size_t q, const std::uint32_t* ids, std::uint8_t size) const {
    const auto [lo, hi] = cell_box(q);
    const double near = 2.0 * kDualVertexInset * (hi.x - lo.x);
    glm::dvec3 sum(0.0);
    int count = 0;
    for (std::uint8_t v = 0; v < size; ++v) {
        const glm::dvec3 p = scratch_.polygons.positions[ids[v]];
        bool shared = false;
        for (int a = 0; a < 3; ++a)
            for (const double plane : {lo[a], hi[a]})
                shared = shared || (std::fabs(x[a] - plane) <= near && std::fabs(p[a] - plane) <= near);
        if (!shared) continue;
        sum += p;
        ++count;
    }
    return count >= 2 ? sum / double(count) : x;
}

// Whether the fan of the polygon around x faces the way its crossings' normals do.
// Where the fit was held on a cell face (an edge that lies in the face), a fan
// triangle whose corners all lie in the face of its segment has no direction of its
// own, and is not asked; nor is one with a crossing at a corner of the cell: where a
// face of the shape lies on a grid plane its grid points are on the surface, and
// the edges in that plane cross it at their ends, anywhere along the face.
bool BrickDual::fan_faces_out(glm::dvec3 x, std::size_t q, const std::uint32_t* ids, const std::uint8_t* edges,
                              std::uint8_t size, bool held) const {
    const std::pair<glm::dvec3, glm::dvec3> box = cell_box(q);
    const glm::dvec3 lo = box.first, hi = box.second;
    const double in_face = 2.0 * kDualVertexInset * (hi.x - lo.x);
    auto at_corner = [&](glm::dvec3 p) {
        for (int k = 0; k < 3; ++k)
            if (std::fabs(p[k] - lo[k]) > in_face && std::fabs(p[k] - hi[k]) > in_face) return false;
        return true;
    };
    for (std::uint8_t i = 0; i < size; ++i) {
        const std::uint32_t a = ids[i], b = ids[(i + 1) % size];
        const int face = cube_faces().between[edges[i]][edges[(i + 1) % size]];
        const double plane = face % 2 ? hi[face / 2] : lo[face / 2];
        if (held && std::fabs(x[face / 2] - plane) <= in_face) continue;
        const glm::dvec3 pa = scratch_.polygons.positions[a], pb = scratch_.polygons.positions[b];
        if (at_corner(pa) || at_corner(pb)) continue;
        const glm::dvec3 facing = glm::dvec3(piece_.vertices[a].normal) + glm::dvec3(piece_.vertices[b].normal);
        if (glm::dot(glm::cross(pa - x, pb - x), facing) <= 0.0) return false;
    }
    return true;
}

}  // namespace imp
