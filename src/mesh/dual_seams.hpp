#pragma once
// The dual mesher's faces between cells of different bricks, made once the pieces are
// welded: around the crossings on the bricks' faces (the pieces' shared vertices), and
// along the segments on those faces that do not flip (dual_faces.hpp). Each piece makes
// those of the crossings it numbered and of its own outer cells, so the triangles are
// the same for any thread count, in piece order after the pieces' own.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "mesh/brick.hpp"
#include "mesh/mesh.hpp"
#include "mesh/weld.hpp"

namespace imp {

// First the vertices held beside a seam go to the edge or corner their fit found
// across it (SeamBorrow), where that keeps them apart from the vertices there.
// `welded` must hold the pieces' vertex ids (weld_pieces with keep_vertex_ids). Appends
// to mesh.indices and returns how many triangles each piece added, in order (each lies
// within a cell of its piece's brick). Runs on TBB, in the caller's task arena.
std::vector<std::uint32_t> add_seam_triangles(std::span<const BrickPiece* const> pieces, const WeldResult& welded,
                                              const BrickGrid& bricks, Mesh& mesh);

// Removes the vertices no triangle uses (crossings the dual mesh dropped), keeping the
// others' order, and moves each entry of `first` (vertex ids, increasing) to the
// first kept vertex at or after it.
void drop_unused_vertices(Mesh& mesh, std::span<std::uint32_t> first);

}  // namespace imp
