// The dual vertices stepped onto the surface inside their cells, kept apart where two
// sheets share a cell, and put back at their crossings' mean where their triangles
// fold.

#include <cmath>

#include "mesh/dual_brick.hpp"

namespace imp {

namespace {

// Float batches of Newton steps onto the surface, and double steps after.
constexpr int kFloatRounds = 3;
constexpr int kDoubleSteps = 4;
// Vertices of one cell keep at least this far apart (in cells), and closer than
// kCellMatesNear, their triangles are checked for crossings (dual_untangle.hpp).
constexpr double kCellMatesApart = 1e-3;
constexpr double kCellMatesNear = 0.5;
// Newton steps that stall this near the surface (in cells) have done what they can.
constexpr double kNearEnough = 1e-2;

glm::vec3 unit_or_zero(glm::vec3 g) {
    const float len = glm::length(g);
    return std::isfinite(len) && len > 0.0f ? g / len : glm::vec3(0.0f);
}

}  // namespace

// Newton steps along the gradient, in float batches, take each vertex onto the
// surface (a plane's or an edge's vertex is there already) while it stays in its
// cell; the few float cannot settle take double steps. The last batch's gradients
// are the normals.
void BrickDual::settle_dual_vertices() {
    const std::size_t n = scratch_.dual_positions.size();
    std::vector<std::uint8_t>& settled = scratch_.settled;
    settled.assign(n, 0);
    scratch_.values_at.resize(n);
    scratch_.gradients_at.resize(n);
    // Each round evaluates the vertices the last one moved.
    std::vector<std::uint32_t>& active = scratch_.active;
    for (const BorrowedCell& b : scratch_.borrows) {
        if (!b.kept) continue;
        settled[b.polygon] = 1;
        scratch_.values_at[b.polygon] = b.value;
        scratch_.gradients_at[b.polygon] = b.gradient;
    }
    active.clear();
    for (std::size_t q = 0; q < n; ++q)
        if (!settled[q]) active.push_back(static_cast<std::uint32_t>(q));
    for (int round = 0; round < kFloatRounds && !active.empty(); ++round) {
        const std::size_t m = active.size();
        for (auto* v : {&scratch_.xs, &scratch_.ys, &scratch_.zs, &scratch_.value, &scratch_.gx, &scratch_.gy, &scratch_.gz})
            v->resize(m);
        for (std::size_t i = 0; i < m; ++i) {
            const glm::dvec3 p = scratch_.dual_positions[active[i]];
            scratch_.xs[i] = static_cast<float>(p.x);
            scratch_.ys[i] = static_cast<float>(p.y);
            scratch_.zs[i] = static_cast<float>(p.z);
        }
        field_.gradients(scratch_.xs.data(), scratch_.ys.data(), scratch_.zs.data(), m, scratch_.value.data(),
                         scratch_.gx.data(), scratch_.gy.data(), scratch_.gz.data());
        piece_.refine_evaluations += m;
        std::size_t moved = 0;
        for (std::size_t i = 0; i < m; ++i) {
            const std::uint32_t q = active[i];
            const glm::dvec3 g(scratch_.gx[i], scratch_.gy[i], scratch_.gz[i]);
            const double value = scratch_.value[i];
            scratch_.values_at[q] = value;
            scratch_.gradients_at[q] = g;
            if (std::fabs(value) <= surface_reach(scratch_.dual_positions[q]) * glm::length(g)) {
                settled[q] = 1;
            } else if (round + 1 < kFloatRounds && step_within_cell(q, value, g)) {
                active[moved++] = q;
            }
        }
        active.resize(moved);
    }
    for (std::size_t q = 0; q < n; ++q) {
        glm::dvec3 normal = scratch_.gradients_at[q];
        const double value = scratch_.values_at[q];
        if (!settled[q]) {
            bool on_surface = false;
            double at_value = value;
            for (int step = 0; step < kDoubleSteps && !on_surface; ++step) {
                const Gradient at = field_.gradient(scratch_.dual_positions[q]);
                ++piece_.refine_evaluations;
                normal = at.grad;
                at_value = at.value;
                on_surface = std::fabs(at.value) <= placement_.tolerance.exact * glm::length(at.grad);
                if (!on_surface && !step_within_cell(q, at.value, at.grad)) break;
            }
            // A vertex held off a face that is the surface is as near as it may be.
            const double off = std::fabs(at_value) / glm::length(normal);
            if (!on_surface && !(off <= kNearEnough * cell_size(q))) normal = root_towards_corner(q, at_value);
        }
        const glm::vec3 feature = scratch_.feature_normals[q];
        piece_.vertices.push_back({glm::vec3(scratch_.dual_positions[q]),
                                   feature != glm::vec3(0.0f) ? feature : unit_or_zero(glm::vec3(normal))});
    }
    keep_cell_mates_apart();
}

// Where two sheets pass through one cell (a thin wall, a narrow gap), the steps onto
// the surface may take a vertex to the other sheet, or two to the same point (held
// on the same edge of the cell): a smooth vertex that faces against its crossings,
// or comes within kCellMatesApart of its cell mate, stays at its crossings' mean.
void BrickDual::keep_cell_mates_apart() {
    const auto& cells = scratch_.polygons.polygon_cells;
    for (std::size_t q = 0; q < cells.size(); ++q) {
        const bool alone = (q == 0 || cells[q - 1] != cells[q]) && (q + 1 == cells.size() || cells[q + 1] != cells[q]);
        if (alone) continue;
        const BrickVertex& v = piece_.vertices[crossings_ + q];
        bool back = scratch_.feature_normals[q] == glm::vec3(0.0f) && glm::dot(v.normal, scratch_.facing[q]) <= 0.0f;
        const double apart = kCellMatesApart * cell_size(q), near = kCellMatesNear * cell_size(q);
        for (std::size_t p = q; !back && p-- > 0 && cells[p] == cells[q];) {
            const double d = glm::distance(glm::dvec3(piece_.vertices[crossings_ + p].position), glm::dvec3(v.position));
            back = d < apart;
            // Sheets this close may cross between their vertices: both are checked.
            if (d < near) scratch_.fitted[p] = scratch_.fitted[q] = 1;
        }
        if (!back) continue;
        scratch_.dual_positions[q] = scratch_.means[q];
        scratch_.feature_normals[q] = glm::vec3(0.0f);
        scratch_.fitted[q] = 0;
        const Gradient at = field_.gradient(scratch_.means[q]);
        ++piece_.refine_evaluations;
        piece_.vertices[crossings_ + q] = {glm::vec3(scratch_.means[q]), unit_or_zero(glm::vec3(at.grad))};
    }
}

// Where Newton steps cannot reach the surface inside the cell (a sliver of surface
// along a cell edge, the step pointing out of the cell), the surface lies between
// the vertex and the nearest corner of the other sign: it goes there, or as near as
// its box allows. Returns the gradient there.
glm::dvec3 BrickDual::root_towards_corner(std::size_t q, double value) {
    const CellIndex l = local_cell(scratch_.polygons.polygon_cells[q]);
    const glm::dvec3 x = scratch_.dual_positions[q];
    if (!std::isfinite(value)) return glm::dvec3(0.0);
    const bool x_inside = value < 0.0;
    double nearest = INFINITY;
    glm::dvec3 corner_point(0.0);
    float corner_value = 0.0f;
    for (int c = 0; c < 8; ++c) {
        const std::int64_t i = l[0] + (c & 1), j = l[1] + (c >> 1 & 1), k = l[2] + (c >> 2 & 1);
        const float v = polygons_.value_at(i, j, k);
        if ((v < 0.0f) == x_inside) continue;
        const glm::dvec3 p = polygons_.global_point(i, j, k);
        if (glm::distance(p, x) < nearest) {
            nearest = glm::distance(p, x);
            corner_point = p;
            corner_value = v;
        }
    }
    if (!std::isfinite(nearest)) return glm::dvec3(0.0);
    const float here = static_cast<float>(value);
    const EdgeRoot root = x_inside ? refine_edge_root(field_, x, corner_point, here, corner_value, placement_.tolerance.exact)
                                   : refine_edge_root(field_, corner_point, x, corner_value, here, placement_.tolerance.exact);
    piece_.refine_evaluations += static_cast<std::size_t>(root.evaluations);
    const glm::dvec3 found = x_inside ? x + root.s * (corner_point - x) : corner_point + root.s * (x - corner_point);
    const auto [lo, hi] = vertex_box(q);
    scratch_.dual_positions[q] = glm::clamp(found, lo, hi);
    if (scratch_.dual_positions[q] == found) return root.field.grad;
    ++piece_.refine_evaluations;
    return field_.gradient(scratch_.dual_positions[q]).grad;
}

// A Newton step for vertex q, taken only if it stays in the polygon's cell.
bool BrickDual::step_within_cell(std::size_t q, double value, glm::dvec3 g) {
    const double g2 = glm::dot(g, g);
    if (!(g2 > 0.0) || !std::isfinite(g2) || !std::isfinite(value)) return false;
    const auto [lo, hi] = vertex_box(q);
    const glm::dvec3 next = glm::clamp(scratch_.dual_positions[q] - g * (value / g2), lo, hi);
    if (next == scratch_.dual_positions[q]) return false;
    scratch_.dual_positions[q] = next;
    return true;
}

// A triangle that faces against its corners' normals folds over its neighbours: a
// vertex of it placed on an edge or corner was put there wrongly. Such vertices go
// back to their crossings' mean, settled onto the surface, and the faces are made
// again; true when any went back.
bool BrickDual::unfold() {
    bool any = false;
    const auto& t = scratch_.triangles;
    for (std::size_t i = 0; i < t.size(); i += 3) {
        const BrickVertex& a = piece_.vertices[t[i]];
        const BrickVertex& b = piece_.vertices[t[i + 1]];
        const BrickVertex& c = piece_.vertices[t[i + 2]];
        if (!faces_against_normals(a.position, b.position, c.position, a.normal, b.normal, c.normal)) continue;
        // A sliver's facing says nothing: three vertices along a crease make one,
        // and are right there. Whether it passes through others is checked after.
        if (triangle_quality(a.position, b.position, c.position) < kSliverQuality) continue;
        for (std::size_t k = i; k < i + 3; ++k) {
            if (t[k] < crossings_) continue;
            const std::size_t q = t[k] - crossings_;
            if (scratch_.feature_normals[q] == glm::vec3(0.0f)) continue;
            unfit(q);
            any = true;
        }
    }
    return any;
}

void BrickDual::unfit(std::size_t q) {
    scratch_.feature_normals[q] = glm::vec3(0.0f);
    scratch_.fitted[q] = 0;
    const auto [lo, hi] = vertex_box(q);
    const SettledPoint p = settle_in_box(field_, scratch_.means[q], lo, hi, placement_.tolerance.exact, kDoubleSteps);
    piece_.refine_evaluations += static_cast<std::size_t>(p.evaluations);
    scratch_.dual_positions[q] = p.position;
    piece_.vertices[crossings_ + q] = {glm::vec3(p.position), unit_or_zero(glm::vec3(p.gradient))};
}

}  // namespace imp
