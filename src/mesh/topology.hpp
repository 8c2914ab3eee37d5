#pragma once
// What a mesh is, topologically: whether it is a closed, consistently oriented
// 2-manifold, its Euler characteristic, and whether it faces outwards. Used by the
// tests and by the command line's statistics.

#include <cstddef>
#include <limits>
#include <string>

#include "mesh/mesh.hpp"

namespace imp {

struct TopologyReport {
    std::size_t vertices = 0;               // vertices some triangle uses
    std::size_t unreferenced_vertices = 0;
    std::size_t edges = 0;
    std::size_t triangles = 0;
    std::size_t components = 0;             // connected pieces (through edges)
    std::size_t boundary_edges = 0;         // used by one triangle
    std::size_t nonmanifold_edges = 0;      // used by three or more
    std::size_t misoriented_edges = 0;      // used twice in the same direction
    std::size_t nonmanifold_vertices = 0;   // triangles around them form several fans
    std::size_t degenerate_triangles = 0;   // a repeated index, or no area
    std::size_t bad_indices = 0;            // indices past the end of positions
    long long euler_characteristic = 0;     // V - E + F
    double signed_volume = 0.0;             // > 0 when the triangles face outwards
    double area = 0.0;
    double smallest_triangle_area = std::numeric_limits<double>::infinity();   // infinite: no triangle

    // Every edge in exactly two triangles, used in opposite directions, every vertex a
    // single fan, and no degenerate triangle.
    bool closed_manifold() const;
    // Like closed_manifold, but boundary edges are allowed.
    bool manifold_with_boundary() const;
    // A one-line summary, e.g. "closed manifold, 1 component, chi 2, genus 0".
    std::string summary() const;
};

TopologyReport analyze_topology(const Mesh& mesh);

}  // namespace imp
