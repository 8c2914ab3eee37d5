// Normals as the files hold them: the mesh's own made unit, or, where a vertex has none,
// the area-weighted normal of its faces.

#include "export/unit_normals.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sample_meshes.hpp"

namespace imp {
namespace {

TEST(UnitNormals, OwnNormalsAreMadeUnitWithoutAnArray) {
    Mesh mesh = test::icosphere(2.0f, 2);
    mesh.normals[0] *= 5.0f;
    mesh.normals[1] = glm::vec3(1e-30f, 0.0f, 0.0f);   // tiny but not zero: still a direction
    const UnitNormals normals(mesh);
    EXPECT_FALSE(normals.repaired());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const glm::vec3 n = normals[v];
        EXPECT_EQ(n, *unit_in_float(glm::dvec3(mesh.normals[v]))) << v;
        EXPECT_NEAR(glm::dot(n, n), 1.0f, 2e-7f) << v;
    }
    EXPECT_EQ(normals[1], glm::vec3(1.0f, 0.0f, 0.0f));
}

TEST(UnitNormals, NormalsUnitAlreadyAreHeldAsTheyAre) {
    Mesh mesh = test::icosphere(2.0f, 2);
    for (glm::vec3& n : mesh.normals) n = glm::vec3(glm::normalize(glm::dvec3(n)));   // unit in double, then float
    const UnitNormals normals(mesh);
    ASSERT_TRUE(normals.as_stored().has_value());
    EXPECT_EQ(normals.as_stored()->data(), mesh.normals.data());   // the mesh's own array, not a copy
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) EXPECT_EQ(normals[v], mesh.normals[v]) << v;

    // One normal a little too long (1e-6 in its length, past four float steps of n.n):
    // then every normal is made unit.
    mesh.normals[7] *= 1.000001f;
    EXPECT_FALSE(unit_as_stored(mesh.normals[7]));
    const UnitNormals remade(mesh);
    EXPECT_FALSE(remade.as_stored().has_value());
    EXPECT_FALSE(remade.repaired());
    EXPECT_EQ(remade[7], *unit_in_float(glm::dvec3(mesh.normals[7])));
}

TEST(UnitNormals, UnitAsStoredAllowsFourFloatStepsOfTheSquaredLength) {
    EXPECT_TRUE(unit_as_stored(glm::vec3(0.0f, 0.0f, -1.0f)));
    EXPECT_TRUE(unit_as_stored(glm::vec3(std::sqrt(1.0f + 0x1p-22f), 0.0f, 0.0f)));
    EXPECT_FALSE(unit_as_stored(glm::vec3(std::sqrt(1.0f + 0x1p-20f), 0.0f, 0.0f)));
    EXPECT_FALSE(unit_as_stored(glm::vec3(0.5f, 0.5f, 0.5f)));
    EXPECT_FALSE(unit_as_stored(glm::vec3(std::nanf(""), 0.0f, 1.0f)));
    EXPECT_FALSE(unit_as_stored(glm::vec3(INFINITY, 0.0f, 0.0f)));
}

TEST(UnitNormals, VerticesWithoutANormalTakeTheirFaces) {
    Mesh mesh = test::icosphere(1.0f, 1);
    const Mesh original = mesh;
    mesh.normals[3] = glm::vec3(0.0f);
    mesh.normals[4] = glm::vec3(std::nanf(""), 0.0f, 1.0f);
    const UnitNormals normals(mesh);
    EXPECT_TRUE(normals.repaired());
    for (std::size_t v : {3u, 4u}) {
        EXPECT_NEAR(glm::length(normals[v]), 1.0f, 1e-6f);
        EXPECT_GT(glm::dot(normals[v], glm::normalize(mesh.positions[v])), 0.95f) << v;
    }
    for (std::size_t v = 5; v < mesh.positions.size(); ++v) EXPECT_EQ(normals[v], *unit_in_float(glm::dvec3(original.normals[v])));
}

TEST(UnitNormals, AMeshWithoutNormalsTakesItsFacesEverywhere) {
    Mesh mesh = test::icosphere(1.0f, 1);
    mesh.normals.clear();
    mesh.positions.push_back(glm::vec3(5.0f));   // on no triangle: it has no direction at all
    const UnitNormals normals(mesh);
    EXPECT_TRUE(normals.repaired());
    for (std::size_t v = 0; v + 1 < mesh.positions.size(); ++v) {
        EXPECT_GT(glm::dot(normals[v], glm::normalize(mesh.positions[v])), 0.95f) << v;
    }
    EXPECT_EQ(normals[mesh.positions.size() - 1], glm::vec3(0.0f, 0.0f, 1.0f));
}

TEST(UnitNormals, UnitInFloatRefusesZeroAndNonFiniteVectors) {
    EXPECT_FALSE(unit_in_float(glm::dvec3(0.0)).has_value());
    EXPECT_FALSE(unit_in_float(glm::dvec3(INFINITY, 0.0, 0.0)).has_value());
    EXPECT_EQ(*unit_in_float(glm::dvec3(0.0, -3.0, 0.0)), glm::vec3(0.0f, -1.0f, 0.0f));
}

}  // namespace
}  // namespace imp
