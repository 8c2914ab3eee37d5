#pragma once
// Snapping crowded vertices to grid points (after SnapMC, Raman and Wenger 2008).
//
// Marching cubes puts a vertex on every cell edge the surface crosses. Where the
// surface passes within a hair of a grid point, the vertices on the edges around that
// point crowd together, joined by sliver triangles of almost no area: distinct by
// index, but one point to anything that welds by position. Each such crowd becomes
// one vertex (the one nearest the grid point, which lies on the surface), and the
// triangles this makes degenerate are dropped. A crowd is merged only where the mesh
// stays a manifold: the triangles around the merged vertex form one fan, every vertex
// around it keeps a triangle, and the Euler characteristic is unchanged.
//
// Where it would not (sheets of the mesh that touch at the grid point, as where the
// surface passes exactly through it and the sample there reads as outside), the crowd
// is spread instead: its vertices move along their cell edges to a set distance from
// the point, off the surface by no more than that distance.

#include <cstddef>

#include "mesh/grid.hpp"
#include "mesh/mesh.hpp"

namespace imp {

struct SnapReport {
    std::size_t crowds_merged = 0;    // grid points whose crowded vertices became one
    std::size_t crowds_spread = 0;    // spread apart: merging would break the manifold
    std::size_t vertices_removed = 0;
    std::size_t triangles_removed = 0;
};

// Merges the vertices of `mesh` that lie within `reach` (world units, well under half a
// cell) of one grid point, or spreads them to `spread_to` from it. A removed vertex's place in the arrays is taken by one of the last vertices,
// so the vertices keep their order except for those few.
SnapReport snap_to_grid_points(Mesh& mesh, const Grid& grid, double reach, double spread_to);

}  // namespace imp
