// Edges and corners that pass a cell by: a fit held in its cell that missed the edge
// or corner beside it goes there (a borrower), kept off the vertices around; corners
// no cell sees whole are completed from the planes of the cells around them; fits in
// a cell's margin beside an exact crease go onto it.

#include <cmath>
#include <optional>

#include "mesh/dual_brick.hpp"

namespace imp {

namespace {

// A fit held in its cell whose crossings' planes pass farther than this (in cells, the
// root of their squared distances' sum) may go to the cell beside it where they meet
// (borrow_neighbour), but no nearer than kBorrowApart to the vertices around it there.
constexpr double kBorrowMiss = 1e-3;
// Newton steps, and how far in cells they may take it, from a borrower's line onto a
// curved rim in a grid plane.
constexpr int kBorrowSteps = 8;
constexpr double kBorrowSettle = 0.05;

}  // namespace

// A sharp edge or corner that pokes into a cell without taking any of its grid
// points has no crossings there, and one that passes a cell by near its side has
// none in it: the cells beside it hold their fits at their sides, a chamfer up to a
// cell deep. Where polygon q's fit was held in its cell, and the edge or corner it
// missed (nearest its crossings' mean, as an unheld fit would be, or else nearest
// its held place) lies in a cell beside its own, in the brick, and on the surface,
// the vertex goes there; keep_borrowers_apart then keeps it off the vertices around
// it. Across a seam the neighbour's vertices are not known yet: the fit is recorded
// (SeamBorrow), and the vertex goes there once the pieces are welded
// (dual_seams.hpp).
bool BrickDual::borrow_neighbour(std::size_t q, const Qef& qef, bool in_cell_feature) {
    const glm::dvec3 here = scratch_.dual_positions[q];
    std::optional<PlaceBeside> first = fit_beside(q, qef, qef.mean());
    std::optional<PlaceBeside> second = fit_beside(q, qef, here);
    // Where the point nearest the mean lies farther than the cells beside (a curved
    // crease leaves its planes' line), the point nearest the held place may not.
    if (!first) std::swap(first, second);
    if (!first) return false;
    if (first->target.kind == Neighbour::across_seam) {
        SeamBorrow s{static_cast<std::uint32_t>(q), first->target.key, first->position, glm::vec3(0.0f)};
        if (second && second->target.kind == Neighbour::across_seam &&
            glm::distance(second->position, first->position) > kBorrowApart * cell_size(q)) {
            s.has_second = true;
            s.second_cell = second->target.key;
            s.second_position = second->position;
        }
        scratch_.seam_borrows.push_back(s);
        return false;
    }
    BorrowedCell b{static_cast<std::uint32_t>(q), static_cast<std::uint32_t>(first->target.local), here,
                   in_cell_feature, scratch_.fitted[q], true, first->at.value, first->at.grad};
    if (second && glm::distance(second->position, first->position) > kBorrowApart * cell_size(q)) {
        b.second_position = second->position;
        if (second->target.kind == Neighbour::across_seam) {
            b.second_across_seam = true;
            b.seam_second = second->target.key;
        } else {
            b.second_cell = second->target.local;
            b.second_value = second->at.value;
            b.second_gradient = second->at.grad;
        }
    }
    scratch_.borrows.push_back(b);
    scratch_.dual_positions[q] = first->position;
    return true;
}

std::optional<BrickDual::PlaceBeside> BrickDual::fit_beside(std::size_t q, const Qef& qef, glm::dvec3 from) {
    const Qef::Solution free = qef.nearest(from, kQefRankTolerance);
    if (free.rank < 2) return std::nullopt;
    const double miss = kBorrowMiss * cell_size(q);
    if (qef.error_at(scratch_.dual_positions[q]) <= free.error + miss * miss) return std::nullopt;
    // On a grid plane (where a face of the shape lies), the point falls in the
    // margin between two cells' vertex boxes: it may stay there, on the crease,
    // but not cross into the next cell.
    const Neighbour target = neighbour_holding(q, free.position, glm::dvec3(0.0), 2.0 * kDualVertexInset);
    if (target.kind == Neighbour::none) return std::nullopt;
    const auto [lo, hi] = cell_box_of(target.cell);
    glm::dvec3 x = glm::clamp(free.position, lo, hi);
    const double reach = surface_reach(x);
    // A curved crease in a grid plane (a rim on a face of the shape there) leaves
    // its planes' line: Newton steps kept in the cell alternate between the face
    // and the rim's other side, and meet on the rim, a short way off.
    const double margin = 2.0 * kDualVertexInset * cell_size(q);
    bool in_plane = false;
    for (int k = 0; k < 3; ++k) in_plane = in_plane || x[k] - lo[k] <= margin || hi[k] - x[k] <= margin;
    for (int step = 0;; ++step) {
        const Gradient at = field_.gradient(x);
        ++piece_.refine_evaluations;
        const double g2 = glm::dot(at.grad, at.grad);
        if (std::fabs(at.value) <= reach * std::sqrt(g2)) {
            if (glm::distance(x, free.position) > kBorrowSettle * cell_size(q)) return std::nullopt;
            return PlaceBeside{x, target, at};
        }
        // Off the surface by less than an exact fit's planes may be (the planes' line
        // misses an exact edge by float's reach), a plain step goes onto it.
        const bool close = std::fabs(at.value) <= kExactFit * cell_size(q) * std::sqrt(g2);
        if ((!in_plane && !close) || step == kBorrowSteps || !(g2 > 0.0)) return std::nullopt;
        if (!in_plane) {
            x = glm::clamp(x - at.grad * (at.value / g2), lo, hi);
            continue;
        }
        // A step that the cell's face stops goes along the face: clamped, it would
        // make only part of its way, and the steps would close in on the rim slowly.
        glm::dvec3 g = at.grad;
        for (int k = 0; k < 3; ++k) {
            const double next = x[k] - g[k] * (at.value / g2);
            if ((next > hi[k] && hi[k] - x[k] <= margin) || (next < lo[k] && x[k] - lo[k] <= margin)) g[k] = 0.0;
        }
        // Where only the face's own gradient is left (a point in the margin beside the
        // face, on its side), the step goes onto the face.
        const double along = glm::dot(g, g);
        x = glm::clamp(along > 0.0 ? x - g * (at.value / along) : x - at.grad * (at.value / g2), lo, hi);
    }
}

// A borrower that comes near another vertex of the cells around its new one (the
// fits of one corner, a crease vertex of the cell it went to) stays in its own
// cell: two vertices on one crease that close make slivers that fold.
void BrickDual::keep_borrowers_apart() {
    for (BorrowedCell& b : scratch_.borrows) {
        if (!near_others(b)) continue;
        // Nearest its held place instead, where that is another point of the edge.
        if (b.second_cell >= 0) {
            b.cell = static_cast<std::uint32_t>(b.second_cell);
            b.value = b.second_value;
            b.gradient = b.second_gradient;
            scratch_.dual_positions[b.polygon] = b.second_position;
            if (!near_others(b)) continue;
        }
        give_back(b);
        if (b.second_across_seam)
            scratch_.seam_borrows.push_back({b.polygon, b.seam_second, b.second_position, glm::vec3(0.0f)});
    }
}

bool BrickDual::near_others(const BorrowedCell& b) const {
    return vertex_near(local_cell(b.cell), scratch_.dual_positions[b.polygon], b.polygon);
}

// Whether a vertex of the cells around c but polygon `except`'s lies within
// kBorrowApart of x.
bool BrickDual::vertex_near(const CellIndex& c, glm::dvec3 x, std::size_t except) const {
    const double apart = kBorrowApart * cell_size(except);
    return any_cell_around(c, range_.cells, [&](const CellIndex& around) {
        return any_polygon_in(around, [&](std::size_t o) {
            return o != except && glm::distance(scratch_.dual_positions[o], x) < apart;
        });
    });
}

void BrickDual::give_back(BorrowedCell& b) {
    const std::uint32_t q = b.polygon;
    b.kept = false;
    scratch_.dual_positions[q] = b.own_position;
    scratch_.feature_normals[q] = b.own_feature ? glm::vec3(glm::normalize(scratch_.facing[q])) : glm::vec3(0.0f);
    scratch_.fitted[q] = b.own_fitted;
}

// Where a corner lies on a face of its cell, or its tip is too thin to cross the
// cell's edges, no cell sees all three of its faces: each edge keeps its vertices
// and the corner is cut off. A cell whose fit kept two or three planes takes the
// corner where the planes of the cells around it all meet exactly, in its box
// (or on it), unless a vertex around is there already.
void BrickDual::complete_corners() {
    for (const std::uint32_t q : scratch_.feature_fits) {
        const CellIndex l = local_cell(scratch_.polygons.polygon_cells[q]);
        Qef around;
        any_cell_around(l, range_.cells, [&](const CellIndex& c) {
            return any_polygon_in(c, [&](std::size_t o) {
                around.add(scratch_.qefs[o]);
                return false;
            });
        });
        const Qef::Solution corner = around.nearest(around.mean(), kQefRankTolerance);
        const auto [cell_lo, cell_hi] = cell_box(q);
        const double exact = kExactFit * (cell_hi.x - cell_lo.x);
        if (corner.rank != 3 || !(corner.error <= double(around.count()) * exact * exact)) continue;
        // On the cell's face (a grid plane), rounding may put it a hair outside.
        const glm::dvec3 hair = kDualVertexInset * (cell_hi - cell_lo);
        if (glm::any(glm::lessThan(corner.position, cell_lo - hair)) ||
            glm::any(glm::greaterThan(corner.position, cell_hi + hair))) {
            corner_beside(q, corner.position, hair);
            continue;
        }
        const auto [lo, hi] = vertex_box(q);
        const glm::dvec3 x = glm::clamp(corner.position, lo, hi);
        if (vertex_near(l, x, q)) continue;
        scratch_.dual_positions[q] = x;
        scratch_.feature_normals[q] = glm::vec3(glm::normalize(glm::dvec3(scratch_.facing[q])));
        scratch_.fitted[q] = 1;
    }
}

// A corner the planes around polygon q meet at in a cell beside q's: in the brick,
// corner_to_its_cell; in a cell of the next brick, q's vertex may go there once the
// pieces are welded, as a held fit's may (SeamBorrow), unless it has such a place
// already.
void BrickDual::corner_beside(std::size_t q, glm::dvec3 corner, glm::dvec3 hair) {
    for (const SeamBorrow& b : scratch_.seam_borrows)
        if (b.vertex == q) return;
    // On a face of that cell (a grid plane), it lies in the margin there.
    const Neighbour n = neighbour_holding(q, corner, hair, 2.0 * kDualVertexInset);
    if (n.kind == Neighbour::in_brick) corner_to_its_cell(q, n.cell, n.at);
    if (n.kind != Neighbour::across_seam) return;
    scratch_.seam_borrows.push_back({static_cast<std::uint32_t>(q), n.key, n.at, glm::vec3(0.0f)});
    scratch_.fitted[q] = 1;
}

// A corner found from the planes around it (by polygon q), in the brick's cell c,
// whose own fits kept fewer planes: that cell's polygon nearest it takes it, or q's
// vertex where the cell has none (the corner's tip takes none of its grid points),
// unless another vertex around is within kBorrowApart.
void BrickDual::corner_to_its_cell(std::size_t q, const CellIndex& c, glm::dvec3 x) {
    std::size_t best = q;
    double nearest = INFINITY;
    any_polygon_in(c, [&](std::size_t o) {
        const double d = glm::distance(scratch_.dual_positions[o], x);
        if (d < nearest) {
            nearest = d;
            best = o;
        }
        return false;
    });
    if (vertex_near(c, x, best)) return;
    scratch_.dual_positions[best] = x;
    scratch_.feature_normals[best] = glm::vec3(glm::normalize(glm::dvec3(scratch_.facing[best])));
    scratch_.fitted[best] = 1;
}

// A fit on an edge or corner in the margin of its cell (where a grid plane or line
// runs along the crease), or just past it, was kept 2e-4 of a cell off it, and its
// triangles miss the crease by up to a few times that. Where the crease is exact
// there and within 2 kBorrowMiss of the vertex, the vertex goes onto it, unless
// another vertex around or one of its crossings is within kBorrowApart (a crossing
// on a grid line through the crease lies on it too).
void BrickDual::onto_creases_in_margins() {
    if (scratch_.feature_fits.empty()) return;
    const std::vector<std::uint32_t>& starts = crossing_starts();
    for (const std::uint32_t q : scratch_.feature_fits) {
        const glm::dvec3 x = scratch_.dual_positions[q];
        const auto [lo, hi] = vertex_box(q);
        if (glm::all(glm::greaterThan(x, lo)) && glm::all(glm::lessThan(x, hi))) continue;
        const auto [cell_lo, cell_hi] = cell_box(q);
        const double cell = cell_hi.x - cell_lo.x, exact = kExactFit * cell;
        const Qef& qef = scratch_.qefs[q];
        const Qef::Solution on = qef.nearest(x, kQefRankTolerance);
        if (on.rank < 2 || !(on.error <= double(qef.count()) * exact * exact)) continue;
        if (glm::distance(on.position, x) > 2.0 * kBorrowMiss * cell) continue;
        if (vertex_near(local_cell(scratch_.polygons.polygon_cells[q]), on.position, q)) continue;
        const double apart = kBorrowApart * cell;
        bool crowded = false;
        for (std::uint32_t i = starts[q]; i < starts[q + 1] && !crowded; ++i)
            crowded = glm::distance(scratch_.polygons.positions[scratch_.polygons.polygon_vertices[i]], on.position) < apart;
        if (crowded) continue;
        scratch_.dual_positions[q] = on.position;
    }
}

// The box of a cell beside the brick's, by local index, which may lie across a
// seam (outside the brick's own grid points).
std::pair<glm::dvec3, glm::dvec3> BrickDual::cell_box_of(const CellIndex& local) const {
    glm::dvec3 lo, hi;
    for (int a = 0; a < 3; ++a) {
        lo[a] = grid_.coordinate(a, range_.first[a] + local[a]);
        hi[a] = grid_.coordinate(a, range_.first[a] + local[a] + 1);
    }
    return {lo, hi};
}

// The cell beside polygon q's whose vertex box holds p, or none outside the grid.
// `hair` widens q's own box when stepping to the neighbour; within `slack` cells
// outside the neighbour's vertex box, p is taken as at its nearest point there.
BrickDual::Neighbour BrickDual::neighbour_holding(std::size_t q, glm::dvec3 p, glm::dvec3 hair, double slack) const {
    const CellIndex l = local_cell(scratch_.polygons.polygon_cells[q]);
    const auto [own_lo, own_hi] = cell_box(q);
    Neighbour n;
    bool in_brick = true;
    for (int a = 0; a < 3; ++a) {
        n.cell[a] = l[a] + (p[a] < own_lo[a] - hair[a] ? -1 : p[a] > own_hi[a] + hair[a] ? 1 : 0);
        const std::int64_t global = range_.first[a] + n.cell[a];
        if (global < 0 || global >= grid_.cells[a]) return {};
        in_brick = in_brick && n.cell[a] >= 0 && n.cell[a] < range_.cells[a];
        const double lo = grid_.coordinate(a, global), hi = grid_.coordinate(a, global + 1);
        const double margin = kDualVertexInset * (hi - lo), reach = slack * (hi - lo);
        if (p[a] < lo + margin - reach || p[a] > hi - margin + reach) return {};
        n.at[a] = std::clamp(p[a], lo + margin, hi - margin);
    }
    if (in_brick) {
        n.kind = Neighbour::in_brick;
        n.local = n.cell[0] + range_.cells[0] * (n.cell[1] + range_.cells[1] * n.cell[2]);
    } else {
        n.kind = Neighbour::across_seam;
        n.key = cell_key(range_.first[0] + n.cell[0], range_.first[1] + n.cell[1], range_.first[2] + n.cell[2]);
    }
    return n;
}

}  // namespace imp
