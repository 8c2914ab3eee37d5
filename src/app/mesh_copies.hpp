#pragma once
// Meshing copies apart once (field/copy_pattern.hpp): where the shape is a polar
// array or a finite repeat whose copies stay apart, `imp mesh` meshes the first copy
// at the whole shape's cell size, colours it, and places it once per copy
// (mesh/placed_copies.hpp). The result is the union's surface, each copy meshed
// alike; the time and memory of meshing are those of one copy.

#include "app/mesh_request.hpp"
#include "field/copy_pattern.hpp"
#include "mesh/mesh.hpp"

namespace imp {

// The pattern to place, if meshing `shape` may mesh one copy: its copies stay apart,
// and nothing clips it (no --bounds, no bounded() box).
const CopyPattern* placeable_copies(const Shape& shape, const MeshRequest& request);

// How far inside its cell every vertex of the first copy's mesh must lie, in cells, so
// that the placed copies stay apart after rounding to float.
inline constexpr double kCopyMarginCells = 1e-3;

// Whether every vertex of `first`, the first copy's mesh at this cell size, lies inside
// the first copy's cell by kCopyMarginCells: then no two placed copies meet.
bool first_copy_stays_in_its_cell(const Mesh& first, const CopyPattern& pattern, double cell);

}  // namespace imp
