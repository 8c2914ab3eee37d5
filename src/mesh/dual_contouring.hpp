#pragma once
// Dual contouring over a brick's cells, made manifold after Dual Marching Cubes
// (Nielson 2004): each marching-cubes polygon of a cell (brick_polygons.hpp) gets one
// vertex, placed by the quadric error function of its crossings and their exact
// normals (qef.hpp), inside the cell. So a cell the surface passes through twice gets
// two vertices, and the mesh has marching cubes' topology, while vertices sit on the
// sharp edges and corners the cells hold. The faces are quads around the crossed grid
// edges (dual_faces.hpp says how, and where a crossing stays instead).
//
// The brick makes the faces whose cells are all its own. Those that join cells of
// different bricks are made once the pieces are welded (dual_seams.hpp), from the
// cells on the pieces' outer layers (BrickPiece::seam_cells) and the crossings on
// their faces, which the pieces keep as shared vertices.

#include <cstdint>
#include <span>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "mesh/brick_polygons.hpp"
#include "mesh/dual_faces.hpp"
#include "mesh/dual_merge.hpp"
#include "mesh/extract.hpp"

namespace imp {

// A polygon whose vertex went to a cell beside its own, and where it was.
struct BorrowedCell {
    std::uint32_t polygon;
    std::uint32_t cell;          // the cell it went to, by local index
    glm::dvec3 own_position;     // the placement in its own cell...
    bool own_feature;            // ...whether that was an edge or corner...
    std::uint8_t own_fitted;     // ...and whether it was fitted
    bool kept;                   // false once it gave the cell back
    double value;                // the field at the borrowed place...
    glm::dvec3 gradient;         // ...and its gradient
    // A second place on the edge, nearest the first's own (-1: none), where the first
    // comes too near a vertex there.
    std::int64_t second_cell = -1;
    glm::dvec3 second_position{0.0};
    double second_value = 0.0;
    glm::dvec3 second_gradient{0.0};
    // Or that second place across a seam (its cell_key), tried once the pieces are
    // welded where it gives the cell back.
    bool second_across_seam = false;
    std::uint64_t seam_second = 0;
};

// Reusable per-thread memory, so bricks do not allocate.
struct DualScratch {
    BrickPolygonScratch polygons;
    std::vector<DualCell> cells;             // per local cell; case 0 where it has no polygon
    std::vector<std::uint32_t> touched;      // the cells with polygons, in order
    std::vector<glm::dvec3> dual_positions;  // per polygon
    std::vector<glm::dvec3> means;           // per polygon: its crossings' mean, in its vertex's box
    std::vector<glm::vec3> feature_normals;  // per polygon: its crossings' mean normal where its vertex is on an edge or corner, else 0
    std::vector<float> xs, ys, zs, value, gx, gy, gz;
    std::vector<std::uint8_t> settled;       // per polygon: on the surface within float's reach
    std::vector<std::uint8_t> fitted;        // per polygon: placed off the mean where triangles may cross (FittedVertex)
    std::vector<glm::vec3> facing;           // per polygon: the sum of its crossings' normals
    std::vector<double> values_at;           // per polygon: the field at its vertex...
    std::vector<glm::dvec3> gradients_at;    // ...and its gradient, from the last batch that took it
    std::vector<std::uint32_t> active;       // the polygons still settling
    std::vector<std::uint32_t> triangles;    // the piece's triangles, being built
    std::vector<std::int32_t> renumber;      // old vertex index -> kept index, or -1
    std::vector<Qef> qefs;                   // per polygon: its crossings' planes
    std::vector<std::uint32_t> crossings_of; // per polygon: where its crossings start (and one more)
    std::vector<BorrowedCell> borrows;       // the polygons whose vertex went to a cell beside theirs
    std::vector<SeamBorrow> seam_borrows;    // by polygon: those whose fit lies across a seam
    std::vector<std::uint32_t> feature_fits; // the polygons whose fit kept two or three planes
    struct Side {
        std::uint64_t key;                    // its two ends, the lower first
        std::uint32_t corner;                 // the triangles' index of the corner opposite
    };
    std::vector<Side> sides;                 // sharpen_creases: sides opposite a crease corner
    std::vector<std::uint8_t> flipped;       // ...and the triangles it flipped
    MergeScratch merge;
};

class DualContouring final : public Extractor {
public:
    // Cells merge where their crossings' planes pass within `merge_tolerance` (world
    // units) of one vertex (dual_merge.hpp); 0: every cell keeps its own.
    DualContouring(const Grid& grid, const VertexPlacement& placement, double merge_tolerance = 0.0);
    BrickPiece extract(const BrickRange& range, std::span<const float> values, MeshField& field) override;

private:
    const Grid& grid_;
    VertexPlacement placement_;
    double merge_tolerance_;
    tbb::enumerable_thread_specific<DualScratch> scratch_;
};

// How far, in cells, dual vertices keep inside their cell's faces.
inline constexpr double kDualVertexInset = 2e-4;

// How near, in cells, a vertex that went to the cell beside its own (on the edge or
// corner its fit missed) may come to the other vertices around it there.
inline constexpr double kBorrowApart = 0.05;

// Eigenvalues of a cell's normal matrix below this fraction of the largest count as
// zero: smooth surfaces stay one plane, edges down to a few degrees stay edges.
inline constexpr double kQefRankTolerance = 1e-2;

}  // namespace imp
