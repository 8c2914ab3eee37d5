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
    // With more triangles to follow: the id of vertex v of piece p, at
    // vertex_ids[vertex_start[p] + v].
    std::vector<std::uint32_t> vertex_ids;
    std::vector<std::size_t> vertex_start;
};

// `pieces` must already be in merge order; the mesh depends only on that order.
// Runs on TBB, in the caller's task arena.
enum class WeldNumbering { by_owners, serial };
// more_triangles_follow: the caller adds triangles (the dual mesher's seams), so the
// vertex ids are kept, and vertices without a normal are left for fill_missing_normals.
enum class WeldFinish { complete, more_triangles_follow };
WeldResult weld_pieces(std::span<const BrickPiece* const> pieces,
                       WeldNumbering numbering = WeldNumbering::by_owners,
                       WeldFinish finish = WeldFinish::complete);

// Gives each vertex whose normal is zero (its exact gradient vanished) the area-weighted
// normal of its triangles, or +z where they have no area; returns how many.
std::size_t fill_missing_normals(Mesh& mesh);

}  // namespace imp
