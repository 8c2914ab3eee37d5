#pragma once
// The closest two vertices of a mesh, by position: what welding by position would
// merge first. For statistics and tests.

#include <cstdint>
#include <limits>

#include "mesh/mesh.hpp"

namespace imp {

struct ClosestPair {
    double distance = std::numeric_limits<double>::infinity();   // infinite: fewer than two vertices
    std::uint32_t a = 0, b = 0;
};

// Exact: the vertices are hashed into cubes as large as the shortest triangle edge,
// which bounds the closest distance, so the closest pair lies in neighbouring cubes.
// A mesh without triangles is taken as points, in cubes sized from its bounding box.
ClosestPair closest_vertex_pair(const Mesh& mesh);

}  // namespace imp
