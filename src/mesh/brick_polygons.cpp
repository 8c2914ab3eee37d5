#include "mesh/brick_polygons.hpp"

#include <algorithm>
#include <cmath>

#include "mesh/case_table.hpp"

namespace imp {

namespace {

// edge_corners(e)[0], asked for every polygon vertex.
const std::array<std::uint8_t, 12>& low_corners() {
    static const std::array<std::uint8_t, 12> table = [] {
        std::array<std::uint8_t, 12> t{};
        for (int e = 0; e < 12; ++e) t[e] = static_cast<std::uint8_t>(edge_corners(e)[0]);
        return t;
    }();
    return table;
}

bool has_direction(glm::dvec3 g) {
    const double len = glm::length(g);
    return std::isfinite(len) && len > 0.0;
}

glm::vec3 unit_or_zero(glm::dvec3 g) { return has_direction(g) ? glm::vec3(g / glm::length(g)) : glm::vec3(0.0f); }

// Where a crossing's gradient vanishes, how far along its edge (as a share of it) the
// gradient is looked for instead: off the exact zero of a distance whose guard has no
// derivative there (a polygon's, on its edges), well inside the cell.
constexpr double kNormalProbe = 1e-6;

}  // namespace

BrickPolygons::BrickPolygons(const Grid& grid, const BrickRange& range, std::span<const float> values,
                             MeshField& field, const VertexPlacement& placement, BrickPolygonScratch& scratch,
                             BrickPiece& piece)
    : range_(range), values_(values), field_(field), placement_(placement), scratch_(scratch), piece_(piece),
      points_{range.cells[0] + 1, range.cells[1] + 1, range.cells[2] + 1} {
    // The grid planes through the brick, once per axis.
    for (int a = 0; a < 3; ++a) {
        auto& c = scratch_.coordinates[a];
        c.resize(static_cast<std::size_t>(range.cells[a] + 1));
        for (std::size_t i = 0; i < c.size(); ++i)
            c[i] = grid.coordinate(a, range.first[a] + static_cast<std::int64_t>(i));
    }
    scratch_.edges.clear();
    scratch_.polygon_sizes.clear();
    scratch_.polygon_vertices.clear();
    scratch_.polygon_edges.clear();
    scratch_.polygon_cells.clear();
    scratch_.polygon_cases.clear();
    scratch_.shared.clear();
}

bool BrickPolygons::has_sign_change() const {
    const auto& v = values_;
    const bool first = v[0] < 0.0f;
    for (float x : v)
        if ((x < 0.0f) != first) return true;
    return false;
}

void BrickPolygons::extract() {
    const std::size_t count = static_cast<std::size_t>(points_[0] * points_[1] * points_[2]);
    // Every entry is -1 between bricks: each brick resets the ones it used.
    if (scratch_.edge_vertex.size() < count * 3) scratch_.edge_vertex.resize(count * 3, -1);
    scratch_.inside.resize(count);
    for (std::size_t p = 0; p < count; ++p) scratch_.inside[p] = values_[p] < 0.0f ? 1 : 0;
    const auto& cases = cube_cases();
    const std::uint8_t* in = scratch_.inside.data();
    for (std::int64_t k = 0; k < range_.cells[2]; ++k)
        for (std::int64_t j = 0; j < range_.cells[1]; ++j) {
            // The four rows of grid points around this row of cells; corner c of a
            // cell is offset (c & 1, c >> 1 & 1, c >> 2 & 1).
            const std::uint8_t* r00 = in + point_index(0, j, k);
            const std::uint8_t* r10 = in + point_index(0, j + 1, k);
            const std::uint8_t* r01 = in + point_index(0, j, k + 1);
            const std::uint8_t* r11 = in + point_index(0, j + 1, k + 1);
            // The row's case numbers in a loop that vectorises, then the few cells
            // the surface crosses.
            std::uint8_t bits[kMaxBrickPoints];
            const std::int64_t cells = range_.cells[0];
            for (std::int64_t i = 0; i < cells; ++i)
                bits[i] = static_cast<std::uint8_t>(r00[i] | r00[i + 1] << 1 | r10[i] << 2 | r10[i + 1] << 3 |
                                                    r01[i] << 4 | r01[i + 1] << 5 | r11[i] << 6 | r11[i + 1] << 7);
            for (std::int64_t i = 0; i < cells; ++i) {
                if (bits[i] == 0 || bits[i] == 255) continue;
                const std::uint16_t id = decided_case(i, j, k, bits[i]);
                for (const auto& polygon : cases[id].polygons) emit_polygon(i, j, k, id, polygon);
            }
        }
}

std::uint16_t BrickPolygons::decided_case(std::int64_t i, std::int64_t j, std::int64_t k, std::uint8_t bits) const {
    const std::uint8_t faces = placement_.decide_faces ? ambiguous_faces(bits) : 0;
    if (faces == 0) return bits;
    const auto& c = scratch_.coordinates;
    const std::int64_t at[3] = {i, j, k};
    std::uint8_t joined = 0;
    for (int f = 0; f < 6; ++f) {
        if (!(faces >> f & 1)) continue;
        // The field at the face's centre, from the face's own coordinates: both cells
        // that share the face ask the same point.
        glm::dvec3 centre;
        for (int a = 0; a < 3; ++a) {
            const auto n = static_cast<std::size_t>(at[a]);
            centre[a] = a == f / 2 ? c[a][n + static_cast<std::size_t>(f % 2)] : 0.5 * (c[a][n] + c[a][n + 1]);
        }
        if (field_.value(centre) < 0.0) joined = static_cast<std::uint8_t>(joined | 1u << f);
    }
    return cube_case_id(bits, joined);
}

void BrickPolygons::forget_edges() {
    for (std::uint32_t slot : scratch_.edges) scratch_.edge_vertex[slot] = -1;
}

void BrickPolygons::emit_polygon(std::int64_t i, std::int64_t j, std::int64_t k, std::uint16_t case_id,
                                 const std::vector<std::uint8_t>& polygon) {
    scratch_.polygon_sizes.push_back(static_cast<std::uint8_t>(polygon.size()));
    scratch_.polygon_cells.push_back(static_cast<std::uint32_t>(i + range_.cells[0] * (j + range_.cells[1] * k)));
    scratch_.polygon_cases.push_back(case_id);
    for (std::uint8_t edge : polygon) {
        scratch_.polygon_vertices.push_back(edge_vertex(i, j, k, edge));
        scratch_.polygon_edges.push_back(edge);
    }
}

// The vertex on edge `edge` of cell (i, j, k): numbered on first use, placed later.
std::uint32_t BrickPolygons::edge_vertex(std::int64_t i, std::int64_t j, std::int64_t k, int edge) {
    const int c = low_corners()[edge];
    const std::int64_t a[3] = {i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1)};
    const int axis = edge / 4;
    const std::size_t slot = point_index(a[0], a[1], a[2]) * 3 + axis;
    std::int32_t& cached = scratch_.edge_vertex[slot];
    if (cached < 0) {
        cached = static_cast<std::int32_t>(scratch_.edges.size());
        scratch_.edges.push_back(static_cast<std::uint32_t>(slot));
    }
    return static_cast<std::uint32_t>(cached);
}

// All the brick's vertices are refined together, in float batches.
void BrickPolygons::place_vertices(std::size_t more) {
    const std::size_t n = scratch_.edges.size();
    scratch_.crossings.resize(n);
    scratch_.roots.resize(n);
    scratch_.positions.resize(n);
    for (std::size_t v = 0; v < n; ++v) {
        const LocalEdge e = edge_of(scratch_.edges[v]);
        const float va = values_[point_index(e.a[0], e.a[1], e.a[2])];
        const float vb = values_[point_index(e.b[0], e.b[1], e.b[2])];
        const glm::dvec3 pa = global_point(e.a[0], e.a[1], e.a[2]);
        const glm::dvec3 pb = global_point(e.b[0], e.b[1], e.b[2]);
        scratch_.crossings[v] = va < 0.0f ? EdgeCrossing{pa, pb, va, vb} : EdgeCrossing{pb, pa, vb, va};
    }
    refine_edge_roots(field_, scratch_.crossings, scratch_.roots, placement_.tolerance, scratch_.refine);
    piece_.vertices.reserve(n + more);
    for (std::size_t v = 0; v < n; ++v) piece_.vertices.push_back(finish_vertex(v));
}

LocalEdge BrickPolygons::edge_of(std::uint32_t slot) const {
    const std::int64_t point = slot / 3;
    LocalEdge e;
    e.axis = static_cast<int>(slot % 3);
    e.a[0] = point % points_[0];
    e.a[1] = point / points_[0] % points_[1];
    e.a[2] = point / (points_[0] * points_[1]);
    for (int k = 0; k < 3; ++k) e.b[k] = e.a[k] + (k == e.axis ? 1 : 0);
    return e;
}

BrickVertex BrickPolygons::finish_vertex(std::size_t v) {
    const LocalEdge e = edge_of(scratch_.edges[v]);
    const EdgeRoot& root = scratch_.roots[v];
    const glm::dvec3 pa = global_point(e.a[0], e.a[1], e.a[2]);
    const glm::dvec3 pb = global_point(e.b[0], e.b[1], e.b[2]);
    const bool a_inside = values_[point_index(e.a[0], e.a[1], e.a[2])] < 0.0f;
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
    scratch_.positions[v] = position;
    Gradient at = root.field;
    if (t != s) {
        at = field_.gradient(position);
        ++piece_.refine_evaluations;
    }
    // The crossing's normal is a plane of the dual mesher's fit: one lost there cuts
    // the edge or corner of its cell. Past the crossing on either side, along the edge.
    for (double side : {1.0, -1.0}) {
        if (has_direction(at.grad)) break;
        const Gradient near = field_.gradient(position + side * kNormalProbe * (pb - pa));
        ++piece_.refine_evaluations;
        if (has_direction(near.grad)) at.grad = near.grad;
    }
    return {glm::vec3(position), unit_or_zero(at.grad)};
}

}  // namespace imp
