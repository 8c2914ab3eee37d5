#pragma once
// Meshing a test field with the dual mesher over a cube, and comparing meshes, for
// the mesh tests.

#include <algorithm>

#include "mesh/mesher.hpp"
#include "test_shapes.hpp"

namespace imp::test {

// The box [-h, h]^3.
inline Bounds cube_box(double h) { return Bounds::box(glm::dvec3(-h), glm::dvec3(h)); }

inline MeshResult dual_mesh(const Field& f, Bounds box, int resolution, int threads = 0) {
    MeshOptions o;
    o.box = box;
    o.resolution = resolution;
    o.threads = threads;
    o.method = MeshMethod::dual;
    return mesh_tape(f.tape, o);
}

// The same with cells merged within `cells` of a cell (MeshOptions::merge_tolerance).
inline MeshResult merged_mesh(const Field& f, Bounds box, int resolution, double cells, int threads = 0) {
    MeshOptions o;
    o.box = box;
    o.resolution = resolution;
    o.threads = threads;
    o.method = MeshMethod::dual;
    const glm::dvec3 extent = box.hi - box.lo;
    o.merge_tolerance = cells * std::max({extent.x, extent.y, extent.z}) / resolution;
    return mesh_tape(f.tape, o);
}

// The same positions, normals and triangles, bit for bit.
inline bool same_mesh(const Mesh& a, const Mesh& b) {
    return a.positions == b.positions && a.normals == b.normals && a.indices == b.indices;
}

}  // namespace imp::test
