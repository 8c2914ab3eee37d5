// The area-weighted normal sums at vertices.

#include "mesh/area_normals.hpp"

#include <gtest/gtest.h>

namespace imp {
namespace {

TEST(AreaNormals, EachVertexSumsTwiceTheAreasOfItsTrianglesFacingOutwards) {
    // A unit square in z = 0 as two counter-clockwise triangles (normal +z, each of
    // area 1/2), a triangle of area 1 facing -y that shares vertex 1, a vertex no
    // triangle uses and a triangle with no area.
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {3, 0, 2}, {9, 9, 9}, {5, 5, 5}};
    mesh.indices = {0, 1, 2, 0, 2, 3, 1, 4, 0, 6, 6, 6};
    const std::vector<glm::dvec3> sums = area_normal_sums(mesh);
    ASSERT_EQ(sums.size(), mesh.positions.size());
    EXPECT_EQ(sums[0], glm::dvec3(0, -2, 2));   // both square triangles and the -y one
    EXPECT_EQ(sums[1], glm::dvec3(0, -2, 1));
    EXPECT_EQ(sums[2], glm::dvec3(0, 0, 2));
    EXPECT_EQ(sums[3], glm::dvec3(0, 0, 1));
    EXPECT_EQ(sums[4], glm::dvec3(0, -2, 0));
    EXPECT_EQ(sums[5], glm::dvec3(0.0));
    EXPECT_EQ(sums[6], glm::dvec3(0.0));
}

}  // namespace
}  // namespace imp
