#pragma once
// One brick's dual contouring (dual_contouring.hpp), step by step. Each step has a
// file of its own:
// - dual_contouring.cpp: the run, each polygon's fit, the faces, merging and what the
//   piece keeps for the seams;
// - dual_fit.cpp: the tests a fit passes to stand as an edge or corner, and the edge a
//   corner outside its cell leaves through it;
// - dual_borrow.cpp: edges and corners that pass a cell by, taken from the cells
//   beside (borrowers), and corners completed from the planes around them;
// - dual_settle.cpp: the vertices stepped onto the surface, and put back where their
//   triangles fold;
// - dual_creases.cpp: mesh edges that cut across a crease, flipped along it.
// Nothing here is used outside the dual mesher.

#include <algorithm>
#include <cfloat>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "mesh/dual_contouring.hpp"
#include "mesh/qef.hpp"

namespace imp {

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

// A fit in its cell whose planes all pass within this distance (in cells) is an edge
// or corner whatever its fan says (fan_faces_out); corners completed from the planes
// around, and fits put onto creases in their margins, must be as exact.
inline constexpr double kExactFit = 1e-4;

class BrickDual {
public:
    BrickDual(const Grid& grid, const BrickRange& range, std::span<const float> values, MeshField& field,
              const VertexPlacement& placement, double merge_tolerance, DualScratch& scratch)
        : grid_(grid), range_(range), field_(field), scratch_(scratch), piece_(&scratch.polygons.pieces),
          polygons_(grid, range, values, field, placement, scratch.polygons, piece_), placement_(placement),
          merge_tolerance_(merge_tolerance) {}

    BrickPiece run();

private:
    // dual_contouring.cpp
    void place_dual_vertices();
    void emit_interior_rings(const BrickCells& cells, TriangleList& out);
    void emit_interior_segments(const BrickCells& cells, TriangleList& out);
    void merge();
    void keep_used_vertices();
    void record_seam_cells();
    void record_seam_borrows();
    void record_fitted();

    // dual_fit.cpp
    Qef::Solution edge_through_cell(std::size_t q, const Qef& qef, const Qef::Solution& held, const std::uint32_t* ids,
                                    std::uint8_t size, glm::dvec3 lo, glm::dvec3 hi);
    bool shared_with_cell_beside(std::size_t q, glm::dvec3 p, double slack) const;
    std::optional<glm::dvec3> edge_cutting_corner(const Qef& qef, const std::uint32_t* ids, std::uint8_t size,
                                                  glm::dvec3 lo, glm::dvec3 hi, double cell) const;
    static std::optional<glm::dvec3> middle_of_line_in_box(glm::dvec3 p, glm::dvec3 d, glm::dvec3 lo, glm::dvec3 hi);
    bool off_smooth(const std::uint32_t* ids, std::uint8_t size, double moved_cells) const;
    glm::dvec3 crossings_in_face_of(glm::dvec3 x, std::size_t q, const std::uint32_t* ids, std::uint8_t size) const;
    bool fan_faces_out(glm::dvec3 x, std::size_t q, const std::uint32_t* ids, const std::uint8_t* edges,
                       std::uint8_t size, bool held) const;
    bool on_surface(glm::dvec3 x);

    // dual_borrow.cpp
    // A cell beside a polygon's: in the brick, by local index, or across a seam with
    // the next brick, by key.
    struct Neighbour {
        enum Kind { none, in_brick, across_seam } kind = none;
        std::int64_t local = -1;
        std::uint64_t key = 0;
        CellIndex cell{};        // by local index, outside the brick's range across a seam
        glm::dvec3 at{0.0};      // the point, in the cell's vertex box
    };
    // The point of the edge or corner polygon q's fit missed that is nearest `from`,
    // where it lies on the surface in a cell beside q's, and q's own place misses it.
    struct PlaceBeside {
        glm::dvec3 position;
        Neighbour target;
        Gradient at;
    };
    bool borrow_neighbour(std::size_t q, const Qef& qef, bool in_cell_feature);
    std::optional<PlaceBeside> fit_beside(std::size_t q, const Qef& qef, glm::dvec3 from);
    void keep_borrowers_apart();
    bool near_others(const BorrowedCell& b) const;
    bool vertex_near(const CellIndex& c, glm::dvec3 x, std::size_t except) const;
    void give_back(BorrowedCell& b);
    void complete_corners();
    void corner_beside(std::size_t q, glm::dvec3 corner, glm::dvec3 hair);
    void corner_to_its_cell(std::size_t q, const CellIndex& c, glm::dvec3 x);
    void onto_creases_in_margins();
    std::pair<glm::dvec3, glm::dvec3> cell_box_of(const CellIndex& local) const;
    Neighbour neighbour_holding(std::size_t q, glm::dvec3 p, glm::dvec3 hair = glm::dvec3(0.0), double slack = 0.0) const;

    // dual_settle.cpp
    void settle_dual_vertices();
    void keep_cell_mates_apart();
    glm::dvec3 root_towards_corner(std::size_t q, double value);
    bool step_within_cell(std::size_t q, double value, glm::dvec3 g);
    bool unfold();
    void unfit(std::size_t q);

    // dual_creases.cpp
    void sharpen_creases();

    // The brick's cells and polygons, shared by the steps.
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

    // How near the surface, over the gradient's length, a point near x counts as on it:
    // what the vertices are settled to, or float's reach there.
    double surface_reach(glm::dvec3 x) const {
        const glm::dvec3 a = glm::abs(x);
        return std::max(placement_.tolerance.batch, 2.0 * FLT_EPSILON * std::max({a.x, a.y, a.z}));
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

    // Where each polygon's crossings start in polygon_vertices, and one more: the end.
    const std::vector<std::uint32_t>& crossing_starts() {
        const auto& sizes = scratch_.polygons.polygon_sizes;
        std::vector<std::uint32_t>& starts = scratch_.crossings_of;
        starts.resize(sizes.size() + 1);
        starts[0] = 0;
        for (std::size_t q = 0; q < sizes.size(); ++q) starts[q + 1] = starts[q] + sizes[q];
        return starts;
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

}  // namespace imp
