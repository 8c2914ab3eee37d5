#include <gtest/gtest.h>

#include "mesh/topology.hpp"

namespace imp {
namespace {

// A tetrahedron with its triangles counter-clockwise seen from outside.
Mesh tetrahedron(glm::vec3 offset = glm::vec3(0.0f)) {
    Mesh m;
    m.positions = {offset + glm::vec3(0, 0, 0), offset + glm::vec3(1, 0, 0),
                   offset + glm::vec3(0, 1, 0), offset + glm::vec3(0, 0, 1)};
    m.normals.assign(4, glm::vec3(0, 0, 1));
    m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    return m;
}

TEST(Topology, TetrahedronIsAClosedSphere) {
    const TopologyReport r = analyze_topology(tetrahedron());
    EXPECT_TRUE(r.closed_manifold());
    EXPECT_EQ(r.vertices, 4u);
    EXPECT_EQ(r.edges, 6u);
    EXPECT_EQ(r.triangles, 4u);
    EXPECT_EQ(r.components, 1u);
    EXPECT_EQ(r.euler_characteristic, 2);
    EXPECT_NEAR(r.signed_volume, 1.0 / 6.0, 1e-12);
    EXPECT_NEAR(r.area, 1.5 + std::sqrt(3.0) / 2.0, 1e-6);
    EXPECT_EQ(r.summary(), "closed manifold, 1 component, chi 2, genus 0");
}

TEST(Topology, InsideOutMeshHasNegativeVolume) {
    Mesh m = tetrahedron();
    for (std::size_t t = 0; t < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
    const TopologyReport r = analyze_topology(m);
    EXPECT_TRUE(r.closed_manifold());
    EXPECT_NEAR(r.signed_volume, -1.0 / 6.0, 1e-12);
}

TEST(Topology, OneFlippedTriangleIsMisoriented) {
    Mesh m = tetrahedron();
    std::swap(m.indices[1], m.indices[2]);
    const TopologyReport r = analyze_topology(m);
    EXPECT_EQ(r.misoriented_edges, 3u);
    EXPECT_FALSE(r.closed_manifold());
}

TEST(Topology, MissingTriangleLeavesABoundary) {
    Mesh m = tetrahedron();
    m.indices.resize(9);
    const TopologyReport r = analyze_topology(m);
    EXPECT_EQ(r.boundary_edges, 3u);
    EXPECT_FALSE(r.closed_manifold());
    EXPECT_TRUE(r.manifold_with_boundary());
    EXPECT_EQ(r.euler_characteristic, 1);   // a disc
}

TEST(Topology, TwoTetrahedraTouchingAtAVertexAreNotAManifold) {
    // The second tetrahedron is the first mirrored through the origin, which they share.
    Mesh m = tetrahedron();
    for (int v = 1; v < 4; ++v) m.positions.push_back(-m.positions[v]);
    const std::uint32_t mirrored[4] = {0, 4, 5, 6};
    for (std::size_t t = 0; t < 12; t += 3)   // mirroring flips the winding back
        m.indices.insert(m.indices.end(), {mirrored[m.indices[t]], mirrored[m.indices[t + 2]],
                                           mirrored[m.indices[t + 1]]});
    m.positions.push_back(glm::vec3(9));      // and a vertex nothing uses
    const TopologyReport r = analyze_topology(m);
    EXPECT_EQ(r.nonmanifold_vertices, 1u);
    EXPECT_EQ(r.unreferenced_vertices, 1u);
    EXPECT_EQ(r.boundary_edges, 0u);
    EXPECT_EQ(r.misoriented_edges, 0u);
    EXPECT_NEAR(r.signed_volume, 2.0 / 6.0, 1e-12);
    EXPECT_FALSE(r.closed_manifold());
}

TEST(Topology, ThreeTrianglesOnOneEdgeAreNotAManifold) {
    Mesh m = tetrahedron();
    m.positions.push_back(glm::vec3(-1, -1, 0));
    m.indices.insert(m.indices.end(), {0, 1, 4});
    const TopologyReport r = analyze_topology(m);
    EXPECT_EQ(r.nonmanifold_edges, 1u);
    EXPECT_FALSE(r.manifold_with_boundary());
}

TEST(Topology, DegenerateTrianglesAreCounted) {
    Mesh m = tetrahedron();
    m.positions.push_back(glm::vec3(2, 0, 0));   // on the line through vertices 0 and 1
    m.indices.insert(m.indices.end(), {0, 1, 4, 0, 0, 2});
    const TopologyReport r = analyze_topology(m);
    EXPECT_EQ(r.degenerate_triangles, 2u);
    EXPECT_FALSE(r.manifold_with_boundary());
}

TEST(Topology, IndicesPastTheEndAreReportedNotFollowed) {
    Mesh m = tetrahedron();
    m.indices.insert(m.indices.end(), {0, 1, 99});
    const TopologyReport r = analyze_topology(m);
    EXPECT_EQ(r.bad_indices, 1u);
    EXPECT_FALSE(r.closed_manifold());
}

TEST(Topology, TwoSeparateTetrahedraAreTwoComponents) {
    Mesh m = tetrahedron();
    const Mesh b = tetrahedron(glm::vec3(5, 0, 0));
    for (auto p : b.positions) m.positions.push_back(p);
    for (auto i : b.indices) m.indices.push_back(i + 4);
    const TopologyReport r = analyze_topology(m);
    EXPECT_TRUE(r.closed_manifold());
    EXPECT_EQ(r.components, 2u);
    EXPECT_EQ(r.euler_characteristic, 4);
    EXPECT_EQ(r.summary(), "closed manifold, 2 components, chi 4, genus 0");
}

}  // namespace
}  // namespace imp
