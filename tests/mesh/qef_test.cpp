#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "mesh/qef.hpp"

namespace imp {
namespace {

const glm::dvec3 kLo(0.0), kHi(1.0);   // the cell

void expect_near(glm::dvec3 want, glm::dvec3 got, double tol) {
    EXPECT_NEAR(got.x, want.x, tol);
    EXPECT_NEAR(got.y, want.y, tol);
    EXPECT_NEAR(got.z, want.z, tol);
}

TEST(Qef, ThreeFacesMeetAtTheirCorner) {
    // A box corner at (0.7, 0.6, 0.8), crossings on each face, normals of any length.
    const glm::dvec3 corner(0.7, 0.6, 0.8);
    Qef q;
    q.add({0.7, 0.1, 0.2}, {2.0, 0.0, 0.0});
    q.add({0.7, 0.3, 0.9}, {1.0, 0.0, 0.0});
    q.add({0.2, 0.6, 0.1}, {0.0, 1.0, 0.0});
    q.add({0.9, 0.6, 0.5}, {0.0, 3.0, 0.0});
    q.add({0.1, 0.2, 0.8}, {0.0, 0.0, 1.0});
    const Qef::Solution s = q.solve(kLo, kHi);
    EXPECT_EQ(s.rank, 3);
    expect_near(corner, s.position, 1e-12);
    EXPECT_LT(s.error, 1e-24);
}

TEST(Qef, TwoFacesPutTheVertexOnTheirEdgeNextToTheMean) {
    // Faces x = 0.5 and y = 0.25: the edge runs along z; the vertex takes the mean's z.
    Qef q;
    q.add({0.5, 0.1, 0.2}, {1.0, 0.0, 0.0});
    q.add({0.5, 0.9, 0.6}, {1.0, 0.0, 0.0});
    q.add({0.8, 0.25, 0.4}, {0.0, 1.0, 0.0});
    q.add({0.3, 0.25, 0.8}, {0.0, 1.0, 0.0});
    const Qef::Solution s = q.solve(kLo, kHi);
    EXPECT_EQ(s.rank, 2);
    expect_near({0.5, 0.25, q.mean().z}, s.position, 1e-12);
}

TEST(Qef, OneFacePutsTheVertexOnItAboveTheMean) {
    Qef q;
    const glm::dvec3 n = glm::normalize(glm::dvec3(1.0, 2.0, 2.0));
    const glm::dvec3 on(0.5, 0.5, 0.5);
    // Points on the plane through `on` with normal n.
    const glm::dvec3 u = glm::normalize(glm::cross(n, glm::dvec3(1.0, 0.0, 0.0)));
    const glm::dvec3 v = glm::cross(n, u);
    q.add(on + 0.2 * u, n);
    q.add(on - 0.1 * u + 0.3 * v, n);
    q.add(on + 0.05 * v, n);
    const Qef::Solution s = q.solve(kLo, kHi);
    EXPECT_EQ(s.rank, 1);
    EXPECT_NEAR(glm::dot(n, s.position - on), 0.0, 1e-12);
    expect_near(q.mean(), s.position, 1e-12);   // the mean lies on the plane already
}

TEST(Qef, NearlyParallelNormalsDoNotThrowTheVertexAway) {
    // A gently curved surface: normals a millionth apart would put the corner of their
    // planes far away; within the tolerance they count as one plane.
    Qef q;
    q.add({0.4, 0.5, 0.5}, {1.0, 1e-7, 0.0});
    q.add({0.4, 0.2, 0.7}, {1.0, -1e-7, 1e-7});
    q.add({0.4, 0.8, 0.3}, {1.0, 0.0, -1e-7});
    const Qef::Solution s = q.solve(kLo, kHi);
    EXPECT_EQ(s.rank, 1);
    expect_near({0.4, q.mean().y, q.mean().z}, s.position, 1e-6);
}

TEST(Qef, AnEdgeOutsideTheCellGivesTheBestPointInside) {
    // Two planes whose edge passes outside the cell next to the crossings' mean: the
    // vertex is where the error is least inside the cell, on its side y = 0.
    Qef q;
    q.add({0.9, 0.1, 0.5}, glm::normalize(glm::dvec3(1.0, 0.05, 0.0)));
    q.add({0.95, 0.3, 0.5}, glm::normalize(glm::dvec3(1.0, -0.05, 0.0)));
    const Qef::Solution s = q.solve(kLo, kHi, 1e-9);
    EXPECT_EQ(s.rank, 2);
    EXPECT_TRUE(glm::all(glm::greaterThanEqual(s.position, kLo)) && glm::all(glm::lessThanEqual(s.position, kHi)));
    EXPECT_DOUBLE_EQ(s.position.y, 0.0);
    double least = INFINITY;
    for (int i = 0; i <= 40; ++i)
        for (int j = 0; j <= 40; ++j)
            for (int k = 0; k <= 40; k += 10) least = std::min(least, q.error_at(glm::dvec3(i, j, k) / 40.0));
    EXPECT_LE(s.error, least * (1.0 + 1e-6));
    // The lower-rank answer, a point on one plane, is worse.
    EXPECT_LT(s.error, q.error_at({0.925, 0.2, 0.5}));
}

TEST(Qef, NearestFindsTheEdgeOutsideTheCell) {
    // Faces x = 1.02 and y = 1.01, just outside the cell, crossings inside it near
    // them: the edge along z, at the height of the point it is asked from.
    Qef q;
    q.add({1.02, 0.4, 0.3}, {1.0, 0.0, 0.0});
    q.add({1.02, 0.7, 0.6}, {1.0, 0.0, 0.0});
    q.add({0.5, 1.01, 0.2}, {0.0, 1.0, 0.0});
    EXPECT_TRUE(q.solve(kLo, kHi).held);
    const Qef::Solution s = q.nearest({0.3, 0.2, 0.45});
    EXPECT_EQ(s.rank, 2);
    expect_near({1.02, 1.01, 0.45}, s.position, 1e-12);
    EXPECT_LT(s.error, 1e-24);
    // A corner is the same from anywhere.
    q.add({0.2, 0.3, 0.9}, {0.0, 0.0, 1.0});
    expect_near({1.02, 1.01, 0.9}, q.nearest({0.0, 0.0, 0.0}).position, 1e-12);
}

TEST(Qef, TwoFacesLeaveTheirEdgesDirectionFree) {
    // Faces x + y = 1 and z = 0.5 meet along (1, -1, 0).
    Qef q;
    const glm::dvec3 n = glm::normalize(glm::dvec3(1.0, 1.0, 0.0));
    q.add({0.5, 0.5, 0.2}, n);
    q.add({0.8, 0.2, 0.7}, n);
    q.add({0.3, 0.4, 0.5}, {0.0, 0.0, 1.0});
    const glm::dvec3 d = q.free_direction();
    EXPECT_NEAR(std::fabs(glm::dot(d, glm::normalize(glm::dvec3(1.0, -1.0, 0.0)))), 1.0, 1e-12);
}

TEST(Qef, MergedQefsSolveAsOne) {
    Qef a, b, both;
    const glm::dvec3 points[] = {{0.7, 0.1, 0.2}, {0.2, 0.6, 0.1}, {0.1, 0.2, 0.8}};
    const glm::dvec3 normals[] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
    for (int i = 0; i < 3; ++i) {
        (i < 2 ? a : b).add(points[i], normals[i]);
        both.add(points[i], normals[i]);
    }
    a.add(b);
    EXPECT_EQ(a.count(), 3u);
    expect_near(both.solve(kLo, kHi).position, a.solve(kLo, kHi).position, 1e-15);
}

TEST(Qef, WithoutCrossingsTheVertexIsTheCellsCentre) {
    const Qef q;
    const Qef::Solution s = q.solve(kLo, kHi);
    EXPECT_EQ(s.rank, 0);
    expect_near({0.5, 0.5, 0.5}, s.position, 0.0);
}

}  // namespace
}  // namespace imp
