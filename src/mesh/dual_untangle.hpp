#pragma once
// The dual mesh's last check: no triangle may pass through another. A fit puts a
// vertex on the sharp edge or corner its cell holds, or holds it at a side of its cell
// (dual_contouring.hpp); where the cells resolve the surface poorly (small unioned
// spheres, thin lattice walls meeting a skin) such a vertex, with its neighbours, can
// make triangles that cut through others, or fold over their neighbours. Those
// triangles are found (crossings exactly, by triangle_contact.hpp; folds as triangles
// facing against their corners' normals), and their fitted vertices go back to their
// crossings' mean, settled onto the surface inside their cell, as a smooth surface
// would have them (a vertex whose triangles cross still goes to the mean itself). The
// triangles of the vertices moved are checked again, for a few rounds.
//
// Only triangles with a fitted corner are asked about, against the triangles whose
// boxes reach theirs: those of the pieces near them, listed in a uniform grid of
// blocks over the fitted triangles' span. Each round decides from the mesh as the
// last one left it, in no order, so the mesh is the same for any thread count.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "mesh/brick.hpp"
#include "mesh/mesh.hpp"
#include "mesh/mesh_field.hpp"

namespace imp {

// The mesh's triangles by the piece that made them: each brick's own, in the order of
// the bricks, then those each made across bricks, in the same order. A piece's
// triangles lie within a cell of its brick, and the untangling looks only at the
// pieces near the triangles it asks about.
struct TriangleGroups {
    BrickGrid bricks;
    std::vector<std::uint64_t> order;     // per piece: its brick's order, increasing
    // Per piece, the first of its own triangles and then of those across bricks; each
    // with one more entry, the end.
    std::vector<std::uint32_t> own;
    std::vector<std::uint32_t> across;
};

struct UntangleReport {
    std::size_t vertices_moved = 0;   // fitted vertices sent back to their mean
    std::size_t rounds = 0;
    // Pairs the last round found with no fitted vertex left to move (expected 0).
    std::size_t pairs_left = 0;
};

// `fitted` name the mesh's vertices, each once; `groups` cover its triangles. Moves
// mesh positions and normals; the triangles stay. `field` is the mesher's whole field; `inset` is how far, in cells,
// vertices keep inside their cell, and `tolerance` how near the surface (world units)
// Newton steps must come. Runs on TBB, in the caller's arena, but for the field's
// evaluations.
UntangleReport untangle_fitted_vertices(Mesh& mesh, std::span<const FittedVertex> fitted, const TriangleGroups& groups,
                                        MeshField& field, double inset, double tolerance);

}  // namespace imp
