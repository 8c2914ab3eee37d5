#include "mesh/dual_contouring.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <optional>
#include <utility>

#include "base/stopwatch.hpp"
#include "mesh/mesh.hpp"
#include "mesh/qef.hpp"

namespace imp {

namespace {

// The brick's cells for dual_faces.hpp, by global index.
struct BrickCells {
    const BrickRange& range;
    const DualScratch& scratch;
    const BrickPolygons& polygons;
    const BrickPiece& piece;

    const DualCell* cell(const CellIndex& c) const {
        std::int64_t l[3];
        for (int a = 0; a < 3; ++a) {
            l[a] = c[a] - range.first[a];
            if (l[a] < 0 || l[a] >= range.cells[a]) return nullptr;
        }
        const DualCell& d = scratch.cells[static_cast<std::size_t>(l[0] + range.cells[0] * (l[1] + range.cells[1] * l[2]))];
        return d.case_id != 0 ? &d : nullptr;
    }
    std::uint32_t crossing(const CellIndex& c, int edge) const {
        const int corner = cube_faces().low_corner[edge];
        const std::size_t point = polygons.point_index(c[0] - range.first[0] + (corner & 1),
                                                       c[1] - range.first[1] + (corner >> 1 & 1),
                                                       c[2] - range.first[2] + (corner >> 2 & 1));
        return static_cast<std::uint32_t>(polygons.vertex_on_edge(point * 3 + static_cast<std::size_t>(edge / 4)));
    }
    // As stored, in float: the faces across bricks decide from the welded mesh's floats,
    // and the same quad must split the same way wherever it is made.
    glm::dvec3 position(std::uint32_t v) const { return glm::dvec3(piece.vertices[v].position); }
    glm::dvec3 normal(std::uint32_t v) const { return glm::dvec3(piece.vertices[v].normal); }
};

struct TriangleList {
    std::vector<std::uint32_t>& out;
    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) { out.insert(out.end(), {a, b, c}); }
};

// Float batches of Newton steps onto the surface, and double steps after.
constexpr int kFloatRounds = 3;
constexpr int kDoubleSteps = 4;

// Crossings whose normals are this close (the cosine of 20 degrees) lie on one face.
constexpr double kSameFace = 0.94;
// See off_smooth: the cosines of 30 and 11.5 degrees, and a distance in cells.
constexpr float kWideCos = 0.8660254f;
constexpr float kShallowCos = 0.98f;
constexpr double kFarFromMean = 0.3;
// Rounds of unfolding (unfold below): each puts back the vertices of the triangles
// that fold.
constexpr int kUnfoldPasses = 2;
// Vertices of one cell keep at least this far apart (in cells), and closer than
// kCellMatesNear, their triangles are checked for crossings (dual_untangle.hpp).
constexpr double kCellMatesApart = 1e-3;
constexpr double kCellMatesNear = 0.5;
// Newton steps that stall this near the surface (in cells) have done what they can.
constexpr double kNearEnough = 1e-2;
// A fit held in its cell this far (in cells) from its crossings' planes may go to the
// cell beside it where they meet (borrow_neighbour), but no nearer than kBorrowApart
// to the vertices around it there.
constexpr double kBorrowMiss = 1e-3;
// sharpen_creases: an edge whose middle lies this far off the surface (in cells) cuts
// a crease, and the crease's two corners across it, whose middle lies within this
// share of that, are joined instead.
constexpr double kCreaseCut = 0.01;
constexpr double kCreaseOn = 0.1;
// Newton steps, and how far in cells they may take it, from a borrower's line onto a
// curved rim in a grid plane.
constexpr int kBorrowSteps = 8;
constexpr double kBorrowSettle = 0.05;
// A fit in its cell whose planes all pass within this distance (in cells) is an edge
// or corner whatever its fan says (fan_faces_out).
constexpr double kExactFit = 1e-4;

glm::vec3 unit_or_zero(glm::vec3 g) {
    const float len = glm::length(g);
    return std::isfinite(len) && len > 0.0f ? g / len : glm::vec3(0.0f);
}

class BrickDual {
public:
    BrickDual(const Grid& grid, const BrickRange& range, std::span<const float> values, MeshField& field,
              const VertexPlacement& placement, double merge_tolerance, DualScratch& scratch)
        : grid_(grid), range_(range), field_(field), scratch_(scratch), piece_(&scratch.polygons.pieces),
          polygons_(grid, range, values, field, placement, scratch.polygons, piece_), placement_(placement),
          merge_tolerance_(merge_tolerance) {}

    BrickPiece run() {
        scratch_.triangles.clear();
        scratch_.touched.clear();
        if (!polygons_.has_sign_change()) return std::move(piece_);
        Stopwatch watch;
        polygons_.extract();
        piece_.seconds_extract = watch.lap();
        polygons_.place_vertices();
        crossings_ = static_cast<std::uint32_t>(piece_.vertices.size());
        place_dual_vertices();
        piece_.seconds_refine = watch.lap();
        const BrickCells cells{range_, scratch_, polygons_, piece_};
        TriangleList out{scratch_.triangles};
        emit_interior_rings(cells, out);
        emit_interior_segments(cells, out);
        for (int pass = 0; pass < kUnfoldPasses && unfold(); ++pass) {
            scratch_.triangles.clear();
            emit_interior_rings(cells, out);
            emit_interior_segments(cells, out);
        }
        sharpen_creases();
        if (merge_tolerance_ > 0.0) merge();
        polygons_.forget_edges();
        keep_used_vertices();
        record_seam_cells();
        record_fitted();
        record_seam_borrows();
        for (std::uint32_t c : scratch_.touched) scratch_.cells[c] = DualCell{};
        if (piece_.vertices.size() <= 65536)
            piece_.small_triangles.assign(scratch_.triangles.begin(), scratch_.triangles.end());
        else
            piece_.triangles.assign(scratch_.triangles.begin(), scratch_.triangles.end());
        piece_.seconds_extract += watch.seconds();
        return std::move(piece_);
    }

private:
    std::int64_t cell_count() const { return range_.cells[0] * range_.cells[1] * range_.cells[2]; }
    CellIndex local_cell(std::uint32_t c) const {
        const std::int64_t nx = range_.cells[0], ny = range_.cells[1];
        return {c % nx, c / nx % ny, c / (nx * ny)};
    }
    CellIndex global_cell(std::uint32_t c) const {
        CellIndex l = local_cell(c);
        for (int a = 0; a < 3; ++a) l[a] += range_.first[a];
        return l;
    }

    // One vertex per polygon, where its crossings' planes best meet inside its cell.
    void place_dual_vertices() {
        if (scratch_.cells.size() < static_cast<std::size_t>(cell_count())) scratch_.cells.resize(cell_count());
        const auto& sizes = scratch_.polygons.polygon_sizes;
        const std::uint32_t* ids = scratch_.polygons.polygon_vertices.data();
        const std::uint8_t* edges = scratch_.polygons.polygon_edges.data();
        const std::size_t n = sizes.size();
        scratch_.dual_positions.resize(n);
        scratch_.feature_normals.resize(n);
        scratch_.means.resize(n);
        scratch_.fitted.resize(n);
        scratch_.facing.resize(n);
        scratch_.qefs.resize(n);
        scratch_.borrows.clear();
        scratch_.seam_borrows.clear();
        scratch_.feature_fits.clear();
        for (std::size_t q = 0; q < n; ++q) {
            const std::uint32_t c = scratch_.polygons.polygon_cells[q];
            DualCell& cell = scratch_.cells[c];
            if (cell.case_id == 0) {
                cell = {scratch_.polygons.polygon_cases[q], crossings_ + static_cast<std::uint32_t>(q)};
                scratch_.touched.push_back(c);
            }
            Qef& qef = scratch_.qefs[q];
            qef = Qef{};
            for (std::uint8_t v = 0; v < sizes[q]; ++v)
                qef.add_unit(scratch_.polygons.positions[ids[v]], glm::dvec3(piece_.vertices[ids[v]].normal));
            // Fitted in the whole cell, as an edge may lie in one of its faces, then kept
            // off the faces.
            const auto [cell_lo, cell_hi] = cell_box(q);
            const auto [lo, hi] = vertex_box(q);
            Qef::Solution fit = qef.solve(cell_lo, cell_hi, kQefRankTolerance);
            const bool left_cell = fit.held && fit.rank >= 2;
            if (fit.held && fit.rank == 3) fit = edge_through_cell(qef, fit, ids, sizes[q], cell_lo, cell_hi);
            glm::dvec3 x = glm::clamp(fit.position, lo, hi);
            glm::dvec3 facing(0.0);
            for (std::uint8_t v = 0; v < sizes[q]; ++v) facing += glm::dvec3(piece_.vertices[ids[v]].normal);
            // A fit that leaves the polygon's fan folded is no feature; one on a face of
            // the cell (held there, or kept off the face it lay on) is not asked about
            // the triangles in that face. Held on a face, the edge it missed may lie in
            // that face, through the crossings there; failing that, the mean is safer.
            // An exact fit is not asked at all: where an edge cuts a cell's corner off,
            // the fan joins the crossings on its two faces straight and folds, while
            // the real faces, made with the neighbours' vertices on the same edge, do
            // not (and unfold still checks those).
            const bool on_face = fit.held || x != fit.position;
            const double exact = kExactFit * (cell_hi.x - cell_lo.x);
            const bool exact_in_cell = !fit.held && fit.error <= double(sizes[q]) * exact * exact;
            bool feature = fit.rank >= 2 && (exact_in_cell || fan_faces_out(x, q, ids, edges, sizes[q], on_face));
            if (fit.rank >= 2 && !feature && fit.held) {
                const glm::dvec3 in_face = glm::clamp(crossings_in_face_of(x, q, ids, sizes[q]), lo, hi);
                if (fan_faces_out(in_face, q, ids, edges, sizes[q], true)) {
                    x = in_face;
                    feature = true;
                }
            }
            if (fit.rank >= 2 && !feature) x = glm::clamp(qef.mean(), lo, hi);
            scratch_.means[q] = glm::clamp(qef.mean(), lo, hi);
            scratch_.fitted[q] = fit.held || (feature && off_smooth(ids, sizes[q], glm::distance(x, scratch_.means[q]) /
                                                                                   (cell_hi.x - cell_lo.x)));
            scratch_.dual_positions[q] = x;
            if (left_cell && borrow_neighbour(q, qef, feature)) {
                feature = true;
                scratch_.fitted[q] = 1;
            } else if (fit.rank >= 2) {
                scratch_.feature_fits.push_back(static_cast<std::uint32_t>(q));
            }
            // On an edge or corner the gradient is one side's; the crossings' mean normal
            // faces every side the vertex's triangles lie on.
            scratch_.feature_normals[q] = feature ? glm::vec3(glm::normalize(facing)) : glm::vec3(0.0f);
            scratch_.facing[q] = glm::vec3(facing);
            ids += sizes[q];
            edges += sizes[q];
        }
        keep_borrowers_apart();
        complete_corners();
        onto_creases_in_margins();
        settle_dual_vertices();
    }

    // Where a corner lies on a face of its cell, or its tip is too thin to cross the
    // cell's edges, no cell sees all three of its faces: each edge keeps its vertices
    // and the corner is cut off. A cell whose fit kept two or three planes takes the
    // corner where the planes of the cells around it all meet exactly, in its box
    // (or on it), unless a vertex around is there already.
    void complete_corners() {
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

    // A fit on an edge or corner in the margin of its cell (where a grid plane or line
    // runs along the crease), or just past it, was kept 2e-4 of a cell off it, and its
    // triangles miss the crease by up to a few times that. Where the crease is exact
    // there and within 2 kBorrowMiss of the vertex, the vertex goes onto it, unless
    // another vertex around or one of its crossings is within kBorrowApart (a crossing
    // on a grid line through the crease lies on it too).
    void onto_creases_in_margins() {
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

    // A corner the planes around polygon q meet at in a cell beside q's: in the brick,
    // corner_to_its_cell; in a cell of the next brick, q's vertex may go there once the
    // pieces are welded, as a held fit's may (SeamBorrow), unless it has such a place
    // already.
    void corner_beside(std::size_t q, glm::dvec3 corner, glm::dvec3 hair) {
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
    void corner_to_its_cell(std::size_t q, const CellIndex& c, glm::dvec3 x) {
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

    // Whether `visit` is true of any polygon of the brick's cell c (by local index).
    template <typename Visit>
    bool any_polygon_in(const CellIndex& c, Visit visit) const {
        const auto& cells = scratch_.polygons.polygon_cells;
        const std::uint32_t index = static_cast<std::uint32_t>(c[0] + range_.cells[0] * (c[1] + range_.cells[1] * c[2]));
        const DualCell& cell = scratch_.cells[index];
        if (cell.case_id == 0) return false;
        for (std::size_t o = cell.first - crossings_; o < cells.size() && cells[o] == index; ++o)
            if (visit(o)) return true;
        return false;
    }

    // A borrower that comes near another vertex of the cells around its new one (the
    // fits of one corner, a crease vertex of the cell it went to) stays in its own
    // cell: two vertices on one crease that close make slivers that fold.
    void keep_borrowers_apart() {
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

    bool near_others(const BorrowedCell& b) const {
        return vertex_near(local_cell(b.cell), scratch_.dual_positions[b.polygon], b.polygon);
    }

    // Whether a vertex of the cells around c but polygon `except`'s lies within
    // kBorrowApart of x.
    bool vertex_near(const CellIndex& c, glm::dvec3 x, std::size_t except) const {
        const double apart = kBorrowApart * cell_size(except);
        return any_cell_around(c, range_.cells, [&](const CellIndex& around) {
            return any_polygon_in(around, [&](std::size_t o) {
                return o != except && glm::distance(scratch_.dual_positions[o], x) < apart;
            });
        });
    }

    void give_back(BorrowedCell& b) {
        const std::uint32_t q = b.polygon;
        b.kept = false;
        scratch_.dual_positions[q] = b.own_position;
        scratch_.feature_normals[q] = b.own_feature ? glm::vec3(glm::normalize(scratch_.facing[q])) : glm::vec3(0.0f);
        scratch_.fitted[q] = b.own_fitted;
    }

    // A cell beside a polygon's: in the brick, by local index, or across a seam with
    // the next brick, by key.
    struct Neighbour {
        enum Kind { none, in_brick, across_seam } kind = none;
        std::int64_t local = -1;
        std::uint64_t key = 0;
        CellIndex cell{};        // by local index, outside the brick's range across a seam
        glm::dvec3 at{0.0};      // the point, in the cell's vertex box
    };

    // A sharp edge or corner that pokes into a cell without taking any of its grid
    // points has no crossings there, and one that passes a cell by near its side has
    // none in it: the cells beside it hold their fits at their sides, a chamfer up to a
    // cell deep. Where polygon q's fit was held in its cell, and the edge or corner it
    // missed (nearest its crossings' mean, as an unheld fit would be) lies in a cell
    // beside its own, in the brick, and on the surface, the vertex goes there;
    // keep_borrowers_apart then keeps it off the vertices around it. Across a seam the
    // neighbour's vertices are not known yet: the fit is recorded (SeamBorrow), and
    // the vertex goes there once the pieces are welded (dual_seams.hpp).
    bool borrow_neighbour(std::size_t q, const Qef& qef, bool in_cell_feature) {
        const glm::dvec3 here = scratch_.dual_positions[q];
        const std::optional<PlaceBeside> first = fit_beside(q, qef, qef.mean());
        if (!first) return false;
        if (first->target.kind == Neighbour::across_seam) {
            SeamBorrow s{static_cast<std::uint32_t>(q), first->target.key, first->position, glm::vec3(0.0f)};
            const std::optional<PlaceBeside> second = fit_beside(q, qef, here);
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
        const std::optional<PlaceBeside> second = fit_beside(q, qef, here);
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

    // How near the surface, over the gradient's length, a point near x counts as on it:
    // what the vertices are settled to, or float's reach there.
    double surface_reach(glm::dvec3 x) const {
        const glm::dvec3 a = glm::abs(x);
        return std::max(placement_.tolerance.batch, 2.0 * FLT_EPSILON * std::max({a.x, a.y, a.z}));
    }

    bool on_surface(glm::dvec3 x) {
        const Gradient at = field_.gradient(x);
        ++piece_.refine_evaluations;
        return std::fabs(at.value) <= surface_reach(x) * glm::length(at.grad);
    }

    // The point of the edge or corner polygon q's fit missed that is nearest `from`,
    // where it lies on the surface in a cell beside q's, and q's own place misses it.
    struct PlaceBeside {
        glm::dvec3 position;
        Neighbour target;
        Gradient at;
    };
    std::optional<PlaceBeside> fit_beside(std::size_t q, const Qef& qef, glm::dvec3 from) {
        const Qef::Solution free = qef.nearest(from, kQefRankTolerance);
        if (free.rank < 2) return std::nullopt;
        const double miss = kBorrowMiss * cell_size(q);
        if (qef.error_at(scratch_.dual_positions[q]) <= free.error + double(qef.count()) * miss * miss) return std::nullopt;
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
            if (!in_plane || step == kBorrowSteps || !(g2 > 0.0)) return std::nullopt;
            x = glm::clamp(x - at.grad * (at.value / g2), lo, hi);
        }
    }

    // The box of a cell beside the brick's, by local index, which may lie across a
    // seam (outside the brick's own grid points).
    std::pair<glm::dvec3, glm::dvec3> cell_box_of(const CellIndex& local) const {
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
    Neighbour neighbour_holding(std::size_t q, glm::dvec3 p, glm::dvec3 hair = glm::dvec3(0.0), double slack = 0.0) const {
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

    // Newton steps along the gradient, in float batches, take each vertex onto the
    // surface (a plane's or an edge's vertex is there already) while it stays in its
    // cell; the few float cannot settle take double steps. The last batch's gradients
    // are the normals.
    void settle_dual_vertices() {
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
                if (std::fabs(value) <= batch_tolerance(q) * glm::length(g)) {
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
    void keep_cell_mates_apart() {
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
    glm::dvec3 root_towards_corner(std::size_t q, double value) {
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

    // Float steps stop within this distance of the surface, or within two float ulps of
    // the vertex's largest coordinate where that is coarser.
    double batch_tolerance(std::size_t q) const {
        const glm::dvec3 p = glm::abs(scratch_.dual_positions[q]);
        return std::max(placement_.tolerance.batch, 2.0 * FLT_EPSILON * std::max({p.x, p.y, p.z}));
    }

    // A Newton step for vertex q, taken only if it stays in the polygon's cell.
    bool step_within_cell(std::size_t q, double value, glm::dvec3 g) {
        const double g2 = glm::dot(g, g);
        if (!(g2 > 0.0) || !std::isfinite(g2) || !std::isfinite(value)) return false;
        const auto [lo, hi] = vertex_box(q);
        const glm::dvec3 next = glm::clamp(scratch_.dual_positions[q] - g * (value / g2), lo, hi);
        if (next == scratch_.dual_positions[q]) return false;
        scratch_.dual_positions[q] = next;
        return true;
    }

    double cell_size(std::size_t q) const {
        const auto [lo, hi] = cell_box(q);
        return std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    }

    std::pair<glm::dvec3, glm::dvec3> cell_box(std::size_t q) const {
        const CellIndex l = local_cell(scratch_.polygons.polygon_cells[q]);
        return {polygons_.global_point(l[0], l[1], l[2]), polygons_.global_point(l[0] + 1, l[1] + 1, l[2] + 1)};
    }

    // Where polygon q's vertex may go: its cell, less a sliver on every side, so that
    // vertices of different cells never meet (as two cells' fits of one sharp edge in
    // the face between them would) and keep off the crossings on the cell's edges.
    std::pair<glm::dvec3, glm::dvec3> vertex_box(std::size_t q) const {
        const auto [lo, hi] = cell_box(q);
        const glm::dvec3 margin = kDualVertexInset * (hi - lo);
        return {lo + margin, hi - margin};
    }

    // A corner outside the cell whose faces the cell sees: the vertex belongs on one of
    // the corner's edges that passes through the cell. The crossings are grouped by
    // their faces (normals within kSameFace of each other); each pair of faces meets
    // along an edge, and of those edges' points in the cell the one the whole fit likes
    // best wins: the pair's fit, or, where that lies beyond the cell, the middle of a
    // straight edge's part in it. None in the cell: the best point in the cell stays.
    Qef::Solution edge_through_cell(const Qef& qef, const Qef::Solution& held, const std::uint32_t* ids,
                                    std::uint8_t size, glm::dvec3 lo, glm::dvec3 hi) {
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

    // The middle of the part of the line p + t d inside the box, if it meets the box.
    static std::optional<glm::dvec3> middle_of_line_in_box(glm::dvec3 p, glm::dvec3 d, glm::dvec3 lo, glm::dvec3 hi) {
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

    // Whether a feature's fit lies where the smooth placement would not: on crossings
    // whose normals part by more than 30 degrees, or by more than 11.5 and moved more
    // than kFarFromMean cells from their mean (two planes meeting at a shallow angle
    // meet far off). Only those are checked for crossing triangles (dual_untangle.hpp):
    // a fit on normals closer together lies about where their mean settles.
    bool off_smooth(const std::uint32_t* ids, std::uint8_t size, double moved_cells) const {
        float closest = 1.0f;
        for (std::uint8_t i = 0; i < size; ++i)
            for (std::uint8_t j = i + 1; j < size; ++j)
                closest = std::min(closest, glm::dot(piece_.vertices[ids[i]].normal, piece_.vertices[ids[j]].normal));
        return closest < kWideCos || (closest < kShallowCos && moved_cells > kFarFromMean);
    }

    // The mean of the polygon's crossings in the cell faces that x lies on (or x itself,
    // with fewer than two).
    glm::dvec3 crossings_in_face_of(glm::dvec3 x, std::size_t q, const std::uint32_t* ids, std::uint8_t size) const {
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
    bool fan_faces_out(glm::dvec3 x, std::size_t q, const std::uint32_t* ids, const std::uint8_t* edges,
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

    // Where a crease passes two cells side by side that each see one of its faces, the
    // edge between their vertices crosses it, and the two triangles on that edge, whose
    // third corners lie on the crease, cut it. The edge flips to join those two corners
    // where its middle lies off the surface and theirs on it, the new triangles are no
    // slivers and fold nowhere, and no triangle joins them already.
    void sharpen_creases() {
        std::vector<std::uint32_t>& t = scratch_.triangles;
        auto on_crease = [&](std::uint32_t v) {
            return v >= crossings_ && scratch_.feature_normals[v - crossings_] != glm::vec3(0.0f);
        };
        auto position = [&](std::uint32_t v) { return glm::dvec3(piece_.vertices[v].position); };
        // The sides of triangles opposite a corner on a crease, by their two ends.
        using Side = DualScratch::Side;
        std::vector<Side>& sides = scratch_.sides;
        sides.clear();
        for (std::size_t i = 0; i < t.size(); i += 3)
            for (std::size_t k = 0; k < 3; ++k) {
                if (!on_crease(t[i + k])) continue;
                const std::uint32_t a = t[i + (k + 1) % 3], b = t[i + (k + 2) % 3];
                sides.push_back({std::uint64_t(std::min(a, b)) << 32 | std::max(a, b), static_cast<std::uint32_t>(i + k)});
            }
        if (sides.size() < 2) return;
        std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
            return x.key != y.key ? x.key < y.key : x.corner < y.corner;
        });
        auto off_surface = [&](glm::dvec3 p) {
            const Gradient at = field_.gradient(p);
            ++piece_.refine_evaluations;
            const double g = glm::length(at.grad);
            return g > 0.0 ? std::fabs(at.value) / g : INFINITY;
        };
        auto sliver_or_fold = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
            const BrickVertex &va = piece_.vertices[a], &vb = piece_.vertices[b], &vc = piece_.vertices[c];
            return triangle_quality(position(a), position(b), position(c)) < kSliverQuality ||
                   faces_against_normals(va.position, vb.position, vc.position, va.normal, vb.normal, vc.normal);
        };
        std::vector<std::uint8_t>& flipped = scratch_.flipped;
        flipped.assign(t.size() / 3, 0);
        for (std::size_t s = 0; s + 1 < sides.size(); ++s) {
            if (sides[s].key != sides[s + 1].key || (s + 2 < sides.size() && sides[s + 2].key == sides[s].key)) continue;
            const std::uint32_t c1 = sides[s].corner, c2 = sides[s + 1].corner;
            const std::size_t t1 = c1 / 3, t2 = c2 / 3;
            if (t1 == t2 || flipped[t1] || flipped[t2]) continue;
            const std::uint32_t e1 = t[c1], e2 = t[c2];
            const std::uint32_t a = t[3 * t1 + (c1 % 3 + 1) % 3], b = t[3 * t1 + (c1 % 3 + 2) % 3];
            // The other triangle runs b to a, with e2 its third corner.
            if (e1 == e2 || t[3 * t2 + (c2 % 3 + 1) % 3] != b) continue;
            const double across = off_surface(0.5 * (position(a) + position(b)));
            if (!(across > kCreaseCut * grid_.cell)) continue;
            if (!(off_surface(0.5 * (position(e1) + position(e2))) <= kCreaseOn * across)) continue;
            if (sliver_or_fold(e1, a, e2) || sliver_or_fold(e1, e2, b) || any_triangle_joins(t, e1, e2)) continue;
            t[3 * t1] = e1, t[3 * t1 + 1] = a, t[3 * t1 + 2] = e2;
            t[3 * t2] = e1, t[3 * t2 + 1] = e2, t[3 * t2 + 2] = b;
            flipped[t1] = flipped[t2] = 1;
        }
    }

    // A triangle that faces against its corners' normals folds over its neighbours: a
    // vertex of it placed on an edge or corner was put there wrongly. Such vertices go
    // back to their crossings' mean, settled onto the surface, and the faces are made
    // again; true when any went back.
    bool unfold() {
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

    void unfit(std::size_t q) {
        scratch_.feature_normals[q] = glm::vec3(0.0f);
        scratch_.fitted[q] = 0;
        const auto [lo, hi] = vertex_box(q);
        const SettledPoint p = settle_in_box(field_, scratch_.means[q], lo, hi, placement_.tolerance.exact, kDoubleSteps);
        piece_.refine_evaluations += static_cast<std::size_t>(p.evaluations);
        scratch_.dual_positions[q] = p.position;
        piece_.vertices[crossings_ + q] = {glm::vec3(p.position), unit_or_zero(glm::vec3(p.gradient))};
    }

    // The crossings whose four cells are all this brick's.
    void emit_interior_rings(const BrickCells& cells, TriangleList& out) {
        for (std::uint32_t v = 0; v < crossings_; ++v) {
            const LocalEdge e = polygons_.edge_of(scratch_.polygons.edges[v]);
            bool interior = true;
            for (int b = 0; b < 3; ++b)
                if (b != e.axis) interior = interior && e.a[b] >= 1 && e.a[b] < range_.cells[b];
            if (!interior) continue;
            emit_ring(cells, {range_.first[0] + e.a[0], range_.first[1] + e.a[1], range_.first[2] + e.a[2]}, e.axis, v,
                      out);
        }
    }

    // The segments on faces between two of this brick's cells.
    void emit_interior_segments(const BrickCells& cells, TriangleList& out) {
        for (std::uint32_t c : scratch_.touched) {
            const CellIndex l = local_cell(c);
            auto inside_brick = [&](int face) {
                const std::int64_t across = l[face / 2] + (face % 2 ? 1 : -1);
                return across >= 0 && across < range_.cells[face / 2];
            };
            const DualCell& cell = scratch_.cells[c];
            if (dual_cases()[cell.case_id].ambiguous_faces == 0) continue;
            emit_segments(cells, global_cell(c), cell, inside_brick, [](int) { return true; }, out);
        }
    }

    // Blocks of cells where the surface is flat or gently curved become one vertex
    // each (dual_merge.hpp); the others' polygons keep theirs.
    // Where each polygon's crossings start in polygon_vertices, and one more: the end.
    const std::vector<std::uint32_t>& crossing_starts() {
        const auto& sizes = scratch_.polygons.polygon_sizes;
        std::vector<std::uint32_t>& starts = scratch_.crossings_of;
        starts.resize(sizes.size() + 1);
        starts[0] = 0;
        for (std::size_t q = 0; q < sizes.size(); ++q) starts[q + 1] = starts[q] + sizes[q];
        return starts;
    }

    void merge() {
        const std::vector<std::uint32_t>& starts = crossing_starts();
        MergeView view;
        view.cells = range_.cells;
        view.planes = &scratch_.polygons.coordinates;
        view.inside = scratch_.polygons.inside;
        view.cell = std::span<const DualCell>(scratch_.cells.data(), static_cast<std::size_t>(cell_count()));
        view.touched = scratch_.touched;
        view.first_dual = crossings_;
        view.qef = scratch_.qefs;
        view.crossings_of = starts;
        view.crossing_ids = scratch_.polygons.polygon_vertices;
        view.crossing_edges = scratch_.polygons.polygon_edges;
        view.crossing_positions = scratch_.polygons.positions;
        MergeScratch& m = scratch_.merge;
        piece_.refine_evaluations += merge_cells(view, field_, merge_tolerance_, placement_.tolerance.exact,
                                                 piece_.vertices, scratch_.triangles, m);
        if (m.merged.empty()) return;
        for (std::uint32_t q = 0; q < m.parent.size(); ++q)
            if (m.parent[q] != q) {
                scratch_.fitted[q] = 0;
                ++piece_.cells_merged;
            }
        piece_.cells_merged += m.merged.size();
        piece_.merged_vertices += m.merged.size();
        // The brick's outer cells, which the seams join, never merge: only the
        // vertices that stand for blocks change.
        for (const MergedVertex& v : m.merged) {
            scratch_.fitted[v.polygon] = v.fitted;
            scratch_.means[v.polygon] = v.mean;
        }
        merged_ = true;
    }

    // Crossings on the brick's faces stay, shared, for the faces across bricks; of the
    // others only those a face kept. A cell's vertex goes where its block merged.
    void keep_used_vertices() {
        auto& renumber = scratch_.renumber;
        renumber.assign(piece_.vertices.size(), -1);
        for (const SharedVertex& s : scratch_.polygons.shared) renumber[s.index] = 0;
        for (std::uint32_t v : scratch_.triangles)
            if (v < crossings_) renumber[v] = 0;
        for (std::size_t v = crossings_; v < piece_.vertices.size(); ++v) {
            const std::uint32_t q = static_cast<std::uint32_t>(v - crossings_);
            if (!merged_ || scratch_.merge.parent[q] == q) renumber[v] = 0;
        }
        std::int32_t next = 0;
        for (std::size_t v = 0; v < piece_.vertices.size(); ++v) {
            if (renumber[v] < 0) continue;
            piece_.vertices[static_cast<std::size_t>(next)] = piece_.vertices[v];
            renumber[v] = next++;
        }
        piece_.vertices.resize(static_cast<std::size_t>(next));
        for (std::uint32_t& v : scratch_.triangles) v = static_cast<std::uint32_t>(renumber[v]);
        piece_.shared.assign(scratch_.polygons.shared.begin(), scratch_.polygons.shared.end());
        for (SharedVertex& s : piece_.shared) s.index = static_cast<std::uint32_t>(renumber[s.index]);
    }

    // The cells next to the brick's faces, whose polygons meet other bricks' there.
    void record_seam_cells() {
        for (std::uint32_t c : scratch_.touched) {
            const CellIndex l = local_cell(c);
            bool outer = false;
            for (int a = 0; a < 3; ++a) outer = outer || l[a] == 0 || l[a] == range_.cells[a] - 1;
            if (!outer) continue;
            const DualCell& cell = scratch_.cells[c];
            const CellIndex g = global_cell(c);
            piece_.seam_cells.push_back({cell_key(g[0], g[1], g[2]),
                                         static_cast<std::uint32_t>(scratch_.renumber[cell.first]), cell.case_id});
        }
    }

    // Those whose fit lies across a seam, unless the checks here sent them to their
    // mean (which leaves them unfitted).
    void record_seam_borrows() {
        for (const SeamBorrow& b : scratch_.seam_borrows) {
            const std::uint32_t q = b.vertex;
            if (!scratch_.fitted[q]) continue;
            SeamBorrow kept = b;
            kept.vertex = static_cast<std::uint32_t>(scratch_.renumber[crossings_ + q]);
            kept.normal = glm::normalize(scratch_.facing[q]);
            piece_.seam_borrows.push_back(kept);
        }
    }

    void record_fitted() {
        for (std::size_t q = 0; q < scratch_.fitted.size(); ++q)
            if (scratch_.fitted[q])
                piece_.fitted.push_back({static_cast<std::uint32_t>(scratch_.renumber[crossings_ + q]), scratch_.means[q]});
    }

    const Grid& grid_;
    const BrickRange& range_;
    MeshField& field_;
    DualScratch& scratch_;
    BrickPiece piece_;
    BrickPolygons polygons_;
    std::uint32_t crossings_ = 0;
    const VertexPlacement& placement_;
    double merge_tolerance_;
    bool merged_ = false;
};

}  // namespace

DualContouring::DualContouring(const Grid& grid, const VertexPlacement& placement, double merge_tolerance)
    : grid_(grid), placement_(placement), merge_tolerance_(merge_tolerance) {}

BrickPiece DualContouring::extract(const BrickRange& range, std::span<const float> values, MeshField& field) {
    return BrickDual(grid_, range, values, field, placement_, merge_tolerance_, scratch_.local()).run();
}

}  // namespace imp
