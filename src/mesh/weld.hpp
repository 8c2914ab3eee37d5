#pragma once
// Merging brick pieces into one indexed mesh: vertices with the same grid edge id
// become one, and vertices without a gradient normal get the area-weighted normal of
// their triangles. Every vertex of a piece is used by one of its triangles, and no
// triangle repeats a vertex (a polygon's edges are distinct), so nothing is dropped.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "mesh/brick.hpp"
#include "mesh/mesh.hpp"

namespace imp {

struct WeldResult {
    Mesh mesh;
    std::size_t normal_fallbacks = 0;
    // Vertices are numbered on all cores by which piece owns them; where a piece
    // lacks a shared vertex it should own, serially in merge order instead. Either
    // way the ids are the same: a shared vertex takes its id where it first appears.
    bool numbered_serially = false;
    // Per piece: the id of the first vertex it numbered. A piece numbers its own
    // vertices in one run of ids, up to the next piece's first (the last piece's run
    // ends at the vertex count).
    std::vector<std::uint32_t> first_new;
};

// `pieces` must already be in merge order; the mesh depends only on that order.
// Runs on TBB, in the caller's task arena.
enum class WeldNumbering { by_owners, serial };
WeldResult weld_pieces(std::span<const BrickPiece* const> pieces,
                       WeldNumbering numbering = WeldNumbering::by_owners);

}  // namespace imp
