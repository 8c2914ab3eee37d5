#pragma once
// Cells merged in a brick's octree where the surface is flat or gently curved: the dual
// mesher's adaptivity, after the adaptive contouring of Ju, Losasso, Schaefer and Warren
// (2002) with the topology test of Gerstner and Pajarola (2000).
//
// The brick less its outer layer of cells is tiled by aligned blocks of 2, 4, 8 and 16
// cells (8 at most in the mesher's bricks of 16), tried in that order, each from its
// eight halves. A block whose halves all merged (or hold no surface) merges into one
// vertex when
// - its topology is what one vertex can stand for: its corners make a case of one
//   polygon with no ambiguous face, and the sign at the middle of each of its edges,
//   of its faces and of the block agrees with one of the corners around it;
// - the planes of all its crossings (their points and exact normals) are one smooth
//   sheet's (the fit has rank 1: edges and corners stay in their cells, whose vertices
//   lie on them), and every one of those planes passes within the tolerance of the
//   point on the surface where the block's vertex goes;
// - the vertices of the cells next to the block lie within the tolerance of the planes
//   of the crossings they share with it: a quad that loses a corner to the block
//   becomes a triangle, which cannot choose its diagonal as the quad did;
// - the fan of the new vertex is one disc: a cycle of three or more triangles, none
//   folded (facing against its corners' normals), no two joining the same neighbours.
// Merging maps the cells' vertices to one, so a quad whose four cells lie in two
// blocks vanishes, and one whose cells lie in three becomes a triangle: the mesh over
// the blocks is that of dual contouring on the octree. A block stays whole when one
// of its halves did not merge. Cells whose polygons share a cell or an ambiguous face,
// and the brick's outer cells (whose triangles the seams make), never merge, so every
// fan is the brick's own to check, and the mesh is the same for any thread count.

#include <array>
#include <cstdint>
#include <memory_resource>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/brick.hpp"
#include "mesh/dual_faces.hpp"
#include "mesh/mesh_field.hpp"
#include "mesh/qef.hpp"

namespace imp {

// What a brick knows of its cells and polygons.
struct MergeView {
    std::array<std::int64_t, 3> cells{};        // the brick's, per axis
    const std::array<std::vector<double>, 3>* planes = nullptr;   // the brick's grid planes per axis
    std::span<const std::uint8_t> inside;       // per local grid point, x fastest: 1 where inside
    std::span<const DualCell> cell;             // per local cell, x fastest; case 0: no polygon
    std::span<const std::uint32_t> touched;     // the local cells with polygons
    std::uint32_t first_dual = 0;               // polygon q's vertex is first_dual + q
    std::span<const Qef> qef;                   // per polygon
    std::span<const std::uint32_t> crossings_of;   // per polygon: where its crossings start in crossing_ids (and one more)
    std::span<const std::uint32_t> crossing_ids;   // the polygons' crossings, concatenated
    std::span<const std::uint8_t> crossing_edges;  // and the cube edge each lies on
    std::span<const glm::dvec3> crossing_positions; // per crossing vertex
};

// A vertex that now stands for a block of cells.
struct MergedVertex {
    std::uint32_t polygon = 0;   // whose vertex slot it took
    glm::dvec3 mean{0.0};        // the block's crossings' mean, inside its vertex's box
    bool fitted = false;         // held at a side of the block (FittedVertex)
};

struct MergeScratch {
    struct Block {
        std::uint32_t rep = 0;   // the polygon whose vertex slot it takes
        Qef qef;
        glm::dvec3 position{0.0};
        glm::dvec3 mean{0.0};
        glm::vec3 normal{0.0f};
        bool held = false;
    };
    // Level 0 is the cells (a merged cell's slot is its polygon), level k blocks of 2^k.
    struct Level {
        std::vector<std::uint8_t> state;     // per block
        std::vector<std::uint32_t> slot;     // per merged block: into blocks (level 0: its polygon)
        std::vector<Block> blocks;
        std::vector<std::uint32_t> merged, stuck;   // block indices
    };
    std::array<Level, 5> levels;
    std::vector<std::uint32_t> parent;          // per polygon: the polygon whose vertex it merged into
    std::vector<std::uint32_t> next;            // per piece vertex, during a level
    std::vector<std::uint32_t> candidate_of;    // per piece vertex, during a level: the candidate it is the vertex of
    struct Candidate {
        std::uint32_t block;
        std::uint32_t vertex;    // its rep's
        BrickVertex before;      // what that vertex was
        bool failed;
    };
    std::vector<Candidate> candidates;          // blocks of this level whose vertex is placed, awaiting their fans
    std::vector<std::uint32_t> tried;           // blocks of this level with a merged half
    struct Spoke {
        std::uint32_t candidate, from, to;
        bool folds;
    };
    std::vector<Spoke> spokes, sorted_spokes;
    std::vector<std::uint32_t> spoke_start;     // per candidate, while grouping
    std::vector<std::uint8_t> moving;           // per piece vertex, during a level: a candidate's child's
    std::vector<std::uint32_t> nearby;          // the triangles (first index) the candidates' fans are made of
    std::vector<std::uint32_t> ends;
    std::vector<std::uint8_t> seen;
    std::vector<MergedVertex> merged;
};

// Merges the brick's cells, rewriting `triangles` (the brick's, over the piece's
// vertices) and the merged blocks' vertices in `vertices`. Afterwards `scratch.parent`
// maps each polygon to itself or to the polygon whose vertex it became, and
// `scratch.merged` lists the vertices that stand for blocks. Returns the field
// evaluations it took.
std::size_t merge_cells(const MergeView& view, MeshField& field, double tolerance, double exact,
                        std::pmr::vector<BrickVertex>& vertices, std::vector<std::uint32_t>& triangles,
                        MergeScratch& scratch);

}  // namespace imp
