#pragma once
// A mesh's topology report with all its counts, for test failure messages.

#include <string>

#include "mesh/topology.hpp"

namespace imp::test {

inline std::string describe(const TopologyReport& r) {
    return r.summary() + " (boundary " + std::to_string(r.boundary_edges) + ", non-manifold edges " +
           std::to_string(r.nonmanifold_edges) + ", misoriented " + std::to_string(r.misoriented_edges) +
           ", non-manifold vertices " + std::to_string(r.nonmanifold_vertices) + ", degenerate " +
           std::to_string(r.degenerate_triangles) + ")";
}

}  // namespace imp::test
