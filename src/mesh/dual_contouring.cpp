#include "mesh/dual_contouring.hpp"

#include <algorithm>
#include <cmath>

#include "base/stopwatch.hpp"
#include "mesh/dual_brick.hpp"

namespace imp {

namespace {

// Rounds of unfolding (unfold, dual_settle.cpp): each puts back the vertices of the
// triangles that fold.
constexpr int kUnfoldPasses = 2;

}  // namespace

BrickPiece BrickDual::run() {
    scratch_.triangles.clear();
    scratch_.touched.clear();
    if (!polygons_.has_sign_change()) return std::move(piece_);
    Stopwatch watch;
    polygons_.extract();
    piece_.seconds_extract = watch.lap();
    polygons_.place_vertices(scratch_.polygons.polygon_sizes.size());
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

// One vertex per polygon, where its crossings' planes best meet inside its cell.
void BrickDual::place_dual_vertices() {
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
        if (fit.held && fit.rank == 3) fit = edge_through_cell(q, qef, fit, ids, sizes[q], cell_lo, cell_hi);
        glm::dvec3 x = glm::clamp(fit.position, lo, hi);
        glm::dvec3 facing(0.0);
        for (std::uint8_t v = 0; v < sizes[q]; ++v) facing += glm::dvec3(piece_.vertices[ids[v]].normal);
        // A fit that leaves the polygon's fan folded is no feature; one on a face of
        // the cell (held there, or kept off the face it lay on) is not asked about
        // the triangles in that face. Held on a face, the edge may still pass through
        // the vertex box short of where it leaves the cell (cutting the cell's corner
        // off, by crossings close together, whose fan folds): its point there is
        // exact. Or the edge it missed may lie in that face, through the crossings
        // there; failing both, the mean is safer.
        // An exact fit is not asked at all: where an edge cuts a cell's corner off,
        // the fan joins the crossings on its two faces straight and folds, while
        // the real faces, made with the neighbours' vertices on the same edge, do
        // not (and unfold still checks those).
        const bool on_face = fit.held || x != fit.position;
        const double exact = kExactFit * (cell_hi.x - cell_lo.x);
        const bool exact_in_cell = !fit.held && fit.error <= double(sizes[q]) * exact * exact;
        bool feature = fit.rank >= 2 && (exact_in_cell || fan_faces_out(x, q, ids, edges, sizes[q], on_face));
        if (fit.rank >= 2 && !feature && fit.held) {
            const double side = cell_hi.x - cell_lo.x;
            if (const std::optional<glm::dvec3> cut = edge_cutting_corner(qef, ids, sizes[q], lo, hi, side)) {
                x = *cut;
                feature = true;
            } else {
                const glm::dvec3 in_face = glm::clamp(crossings_in_face_of(x, q, ids, sizes[q]), lo, hi);
                if (fan_faces_out(in_face, q, ids, edges, sizes[q], true)) {
                    x = in_face;
                    feature = true;
                }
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

// The crossings whose four cells are all this brick's.
void BrickDual::emit_interior_rings(const BrickCells& cells, TriangleList& out) {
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
void BrickDual::emit_interior_segments(const BrickCells& cells, TriangleList& out) {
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
void BrickDual::merge() {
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
void BrickDual::keep_used_vertices() {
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

// The cells next to the brick's faces, whose polygons meet other bricks' there. They
// are counted first: the piece's arrays live in an arena, where a vector that grows
// leaves its old storage behind.
void BrickDual::record_seam_cells() {
    auto outer = [&](std::uint32_t c) {
        const CellIndex l = local_cell(c);
        bool on_face = false;
        for (int a = 0; a < 3; ++a) on_face = on_face || l[a] == 0 || l[a] == range_.cells[a] - 1;
        return on_face;
    };
    piece_.seam_cells.reserve(static_cast<std::size_t>(std::count_if(scratch_.touched.begin(), scratch_.touched.end(), outer)));
    for (std::uint32_t c : scratch_.touched) {
        if (!outer(c)) continue;
        const DualCell& cell = scratch_.cells[c];
        const CellIndex g = global_cell(c);
        piece_.seam_cells.push_back({cell_key(g[0], g[1], g[2]),
                                     static_cast<std::uint32_t>(scratch_.renumber[cell.first]), cell.case_id});
    }
}

// Those whose fit lies across a seam, unless the checks here sent them to their
// mean (which leaves them unfitted).
void BrickDual::record_seam_borrows() {
    for (const SeamBorrow& b : scratch_.seam_borrows) {
        const std::uint32_t q = b.vertex;
        if (!scratch_.fitted[q]) continue;
        SeamBorrow kept = b;
        kept.vertex = static_cast<std::uint32_t>(scratch_.renumber[crossings_ + q]);
        kept.normal = glm::normalize(scratch_.facing[q]);
        piece_.seam_borrows.push_back(kept);
    }
}

void BrickDual::record_fitted() {
    const auto fitted = std::count_if(scratch_.fitted.begin(), scratch_.fitted.end(), [](std::uint8_t f) { return f != 0; });
    piece_.fitted.reserve(static_cast<std::size_t>(fitted));
    for (std::size_t q = 0; q < scratch_.fitted.size(); ++q)
        if (scratch_.fitted[q])
            piece_.fitted.push_back({static_cast<std::uint32_t>(scratch_.renumber[crossings_ + q]), scratch_.means[q]});
}

DualContouring::DualContouring(const Grid& grid, const VertexPlacement& placement, double merge_tolerance)
    : grid_(grid), placement_(placement), merge_tolerance_(merge_tolerance) {}

BrickPiece DualContouring::extract(const BrickRange& range, std::span<const float> values, MeshField& field) {
    return BrickDual(grid_, range, values, field, placement_, merge_tolerance_, scratch_.local()).run();
}

}  // namespace imp
