#include "self_intersection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include <gmpxx.h>

#include "mesh/mesher.hpp"
#include "test_shapes.hpp"

namespace imp {
namespace {

using test::self_intersections;
using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;
using Corners = std::array<glm::vec3, 3>;

Mesh indexed(std::vector<glm::vec3> positions, std::vector<std::uint32_t> indices) {
    Mesh m;
    m.positions.assign(positions.begin(), positions.end());
    m.normals.assign(positions.size(), glm::vec3(0, 0, 1));
    m.indices.assign(indices.begin(), indices.end());
    return m;
}

// Triangles with corners of their own: no vertex index shared.
Mesh soup(const std::vector<Corners>& triangles) {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
    for (const Corners& t : triangles)
        for (const glm::vec3& p : t) {
            indices.push_back(std::uint32_t(positions.size()));
            positions.push_back(p);
        }
    return indexed(positions, indices);
}

// What the check finds, once it is seen to find the same with each triangle's corners
// rotated, their winding reversed, the triangles in reverse order and the mesh mirrored:
// each changes the signs or the order in which the predicates see things.
Pairs checked(const Mesh& mesh) {
    const Pairs found = self_intersections(mesh);
    const std::size_t n = mesh.triangle_count();
    Mesh rotated = mesh, rewound = mesh, reordered = mesh, mirrored = mesh;
    for (std::size_t t = 0; t < n; ++t) {
        for (std::size_t i = 0; i < 3; ++i) {
            rotated.indices[3 * t + i] = mesh.indices[3 * t + (i + 1) % 3];
            reordered.indices[3 * t + i] = mesh.indices[3 * (n - 1 - t) + i];
        }
        std::swap(rewound.indices[3 * t + 1], rewound.indices[3 * t + 2]);
    }
    for (glm::vec3& p : mirrored.positions) p.x = -p.x;
    Pairs back;
    for (const auto& [i, j] : self_intersections(reordered)) back.emplace_back(n - 1 - j, n - 1 - i);
    std::sort(back.begin(), back.end());
    EXPECT_EQ(self_intersections(rotated), found) << "with each triangle's corners rotated";
    EXPECT_EQ(self_intersections(rewound), found) << "with the winding reversed";
    EXPECT_EQ(back, found) << "with the triangles in reverse order";
    EXPECT_EQ(self_intersections(mirrored), found) << "mirrored";
    return found;
}

const Corners kFloor = {glm::vec3(0, 0, 0), glm::vec3(2, 0, 0), glm::vec3(0, 2, 0)};
const Pairs kFirstTwo = {{0, 1}};

TEST(SelfIntersection, CrossingTrianglesAreFound) {
    const Corners through = {glm::vec3(0.5f, 0.5f, -1), glm::vec3(0.5f, 0.5f, 1), glm::vec3(-1, -1, 0)};
    EXPECT_EQ(checked(soup({kFloor, through})), kFirstTwo);
    const Corners beside = {glm::vec3(2.5f, 0.5f, -1), glm::vec3(2.5f, 0.5f, 1), glm::vec3(1.5f, 1, 0)};
    EXPECT_EQ(checked(soup({kFloor, beside})), Pairs{});
}

TEST(SelfIntersection, VertexOnAnotherTrianglesInteriorIsFound) {
    const Corners apex_down = {glm::vec3(0.5f, 0.5f, 0), glm::vec3(0, 0, 1), glm::vec3(1, 0, 1)};
    EXPECT_EQ(checked(soup({kFloor, apex_down})), kFirstTwo);
    // On its side: found too.
    const Corners on_edge = {glm::vec3(1, 1, 0), glm::vec3(2, 2, 1), glm::vec3(2, 2, -1)};
    EXPECT_EQ(checked(soup({kFloor, on_edge})), kFirstTwo);
}

TEST(SelfIntersection, CoplanarOverlapIsFound) {
    const Corners overlapping = {glm::vec3(0.5f, 0.5f, 0), glm::vec3(3, 0.5f, 0), glm::vec3(0.5f, 3, 0)};
    EXPECT_EQ(checked(soup({kFloor, overlapping})), kFirstTwo);
    const Corners inside = {glm::vec3(0.25f, 0.25f, 0), glm::vec3(0.5f, 0.25f, 0), glm::vec3(0.25f, 0.5f, 0)};
    EXPECT_EQ(checked(soup({kFloor, inside})), kFirstTwo);
    // Sharing one point of their sides without sharing a vertex index: a touch.
    const Corners touching = {glm::vec3(1, 1, 0), glm::vec3(3, 1, 0), glm::vec3(1, 3, 0)};
    EXPECT_EQ(checked(soup({kFloor, touching})), kFirstTwo);
    const Corners apart = {glm::vec3(1.25f, 1, 0), glm::vec3(3, 1, 0), glm::vec3(1.25f, 3, 0)};
    EXPECT_EQ(checked(soup({kFloor, apart})), Pairs{});
}

TEST(SelfIntersection, EdgeFoldedOntoItsNeighbourIsFound) {
    // Triangles 0 1 2 and 1 0 3 share the edge 0-1; 3 decides how they meet.
    auto with_fourth = [](glm::vec3 p) {
        return indexed({glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), p}, {0, 1, 2, 1, 0, 3});
    };
    EXPECT_EQ(checked(with_fourth(glm::vec3(0.5f, 2, 0))), kFirstTwo);   // folded flat on it
    EXPECT_EQ(checked(with_fourth(glm::vec3(0.5f, -1, 0))), Pairs{});    // flat, across the edge
    EXPECT_EQ(checked(with_fourth(glm::vec3(0.5f, 1, 1))), Pairs{});     // bent up
    EXPECT_EQ(checked(with_fourth(glm::vec3(0.5f, 1, -1))), Pairs{});    // bent down
}

TEST(SelfIntersection, TriangleRepeatedIsFound) {
    const std::vector<glm::vec3> corners = {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)};
    EXPECT_EQ(checked(indexed(corners, {0, 1, 2, 1, 2, 0})), kFirstTwo);
    EXPECT_EQ(checked(indexed(corners, {0, 1, 2, 0, 2, 1})), kFirstTwo);
}

TEST(SelfIntersection, SharedVertexAndCrossingElsewhereIsFound) {
    // Triangles 0 1 2 and 0 3 4 share vertex 0 at the origin.
    auto fan = [](glm::vec3 c, glm::vec3 d) {
        return indexed({glm::vec3(0, 0, 0), glm::vec3(1, -1, 0), glm::vec3(1, 1, 0), c, d}, {0, 1, 2, 0, 3, 4});
    };
    // Across each other along the x axis, though no side of one passes through the other.
    EXPECT_EQ(checked(fan(glm::vec3(1, 0, -1), glm::vec3(1, 0, 1))), kFirstTwo);
    EXPECT_EQ(checked(fan(glm::vec3(-1, 0, -1), glm::vec3(-1, 0, 1))), Pairs{});
    // Coplanar: one in the other's corner, reaching past its far side or short of it.
    EXPECT_EQ(checked(fan(glm::vec3(2, -1, 0), glm::vec3(2, 0, 0))), kFirstTwo);
    EXPECT_EQ(checked(fan(glm::vec3(0.5f, -0.25f, 0), glm::vec3(0.5f, 0, 0))), kFirstTwo);
    // Then side by side.
    EXPECT_EQ(checked(fan(glm::vec3(1, 1, 0), glm::vec3(-1, 1, 0))), kFirstTwo);  // along 0-2, not sharing index 2
    EXPECT_EQ(checked(fan(glm::vec3(1, 1.5f, 0), glm::vec3(-1, 1, 0))), Pairs{});
}

TEST(SelfIntersection, OneUlpAboveIsCleanAndTouchingIsFound) {
    // A large triangle in the plane z = x and a small one reaching down to a point of it
    // near the origin: the coordinates' magnitudes differ so much that double
    // arithmetic cannot tell the point's side of the plane.
    const Corners tilted = {glm::vec3(-0x1p30f, -0x1p30f, -0x1p30f), glm::vec3(0x1p30f, -0x1p30f, 0x1p30f),
                            glm::vec3(0, 0x1p30f, 0)};
    const float x = 1.2345678e-6f;
    auto reaching_to = [&](float z) {
        return soup({tilted, {glm::vec3(x, 0, z), glm::vec3(0, 1, 1), glm::vec3(1, 0, 2)}});
    };
    EXPECT_EQ(checked(reaching_to(x)), kFirstTwo);
    EXPECT_EQ(checked(reaching_to(std::nextafter(x, 1.0f))), Pairs{});
    EXPECT_EQ(test::orientation(tilted[0], tilted[1], tilted[2], glm::vec3(x, 0, std::nextafter(x, 1.0f))), 1);
    EXPECT_EQ(test::orientation(tilted[0], tilted[1], tilted[2], glm::vec3(x, 0, std::nextafter(x, 0.0f))), -1);

    // The same in one plane: a large triangle below the line y = x, a small one above
    // it reaching down to a point near the origin.
    const Corners below = {glm::vec3(-0x1p30f, -0x1p30f, 0), glm::vec3(0x1p30f, -0x1p30f, 0),
                           glm::vec3(0x1p30f, 0x1p30f, 0)};
    auto reaching_to_line = [&](float y) {
        return soup({below, {glm::vec3(x, y, 0), glm::vec3(0, 1, 0), glm::vec3(-1, 1, 0)}});
    };
    EXPECT_EQ(checked(reaching_to_line(x)), kFirstTwo);
    EXPECT_EQ(checked(reaching_to_line(std::nextafter(x, 1.0f))), Pairs{});
    EXPECT_EQ(checked(reaching_to_line(std::nextafter(x, 0.0f))), kFirstTwo);
}

TEST(SelfIntersection, PointThatDoublesPutOnTheWrongSideIsClean) {
    // The small triangle's first corner lies left of the big one's side from (-X, -Y) to
    // (X, Y), just off it; evaluated in doubles, that orientation comes out negative.
    const float x = 1183507456.0f, y = 1414579328.0f;
    const Corners big = {glm::vec3(-x, -y, 0), glm::vec3(x, y, 0), glm::vec3(x, -y, 0)};
    const Corners small = {glm::vec3(1.0223220586776733f, 1.221923589706421f, 0), glm::vec3(0, 2, 0),
                           glm::vec3(-1, 1, 0)};
    EXPECT_EQ(checked(soup({big, small})), Pairs{});
}

TEST(SelfIntersection, DegenerateTrianglesAreReportedAsThemselves) {
    const Mesh m = indexed({glm::vec3(0, 0, 0), glm::vec3(1, 1, 1), glm::vec3(3, 3, 3), glm::vec3(0, 1, 0)},
                           {0, 1, 3, 0, 1, 2, 3, 3, 0});
    EXPECT_EQ(checked(m), (Pairs{{1, 1}, {2, 2}}));
}

TEST(SelfIntersection, LimitCapsThePairs) {
    std::vector<Corners> fan;  // all through the z axis: every pair meets along it
    for (int i = 0; i < 6; ++i) {
        const float c = std::cos(0.5f * float(i)), s = std::sin(0.5f * float(i));
        fan.push_back({glm::vec3(c, s, -1), glm::vec3(-c, -s, -1), glm::vec3(0, 0, 1)});
    }
    EXPECT_EQ(self_intersections(soup(fan), 100).size(), 15u);
    EXPECT_EQ(self_intersections(soup(fan), 4).size(), 4u);
}

TEST(SelfIntersection, RejectsMeshesItCannotCheck) {
    EXPECT_THROW(self_intersections(indexed({glm::vec3(0)}, {0, 0})), std::invalid_argument);
    EXPECT_THROW(self_intersections(indexed({glm::vec3(0), glm::vec3(1)}, {0, 1, 2})), std::invalid_argument);
    const glm::vec3 nowhere(0, std::nanf(""), 0);
    EXPECT_THROW(self_intersections(indexed({glm::vec3(0), glm::vec3(1), nowhere}, {0, 1, 2})), std::invalid_argument);
}

TEST(SelfIntersection, ClosedPolyhedraAreClean) {
    const Mesh tetrahedron = indexed({glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)},
                                     {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3});
    EXPECT_EQ(checked(tetrahedron), Pairs{});

    std::vector<glm::vec3> octahedron_corners;
    for (int axis = 0; axis < 3; ++axis)
        for (float s : {1.0f, -1.0f}) {
            glm::vec3 p(0);
            p[axis] = s;
            octahedron_corners.push_back(p);
        }
    std::vector<std::uint32_t> octahedron_faces;
    for (std::uint32_t x : {0u, 1u})
        for (std::uint32_t y : {2u, 3u})
            for (std::uint32_t z : {4u, 5u}) octahedron_faces.insert(octahedron_faces.end(), {x, y, z});
    EXPECT_EQ(checked(indexed(octahedron_corners, octahedron_faces)), Pairs{});

    std::vector<glm::vec3> cube_corners;
    for (int i = 0; i < 8; ++i) cube_corners.emplace_back(i & 1, i >> 1 & 1, i >> 2 & 1);
    const Mesh cube = indexed(cube_corners, {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                             2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5});
    EXPECT_EQ(checked(cube), Pairs{});
    // The same cube with one corner pushed through the opposite face.
    Mesh dented = cube;
    dented.positions[7] = glm::vec3(0.5f, 0.5f, -0.5f);
    EXPECT_FALSE(checked(dented).empty());
}

// Marching cubes at `resolution` over the cube [-half, half]^3.
MeshOptions grid(double half, int resolution) {
    MeshOptions o;
    o.box = Bounds::box(glm::dvec3(-half), glm::dvec3(half));
    o.resolution = resolution;
    return o;
}

TEST(SelfIntersection, MarchingCubesSurfacesAreClean) {
    const test::Field sphere = test::sphere(1.0), torus = test::torus(0.8, 0.3);
    const Mesh round = mesh_tape(sphere.tape, grid(1.3, 40)).mesh;
    ASSERT_GT(round.triangle_count(), 1000u);
    EXPECT_EQ(checked(round), Pairs{});
    EXPECT_EQ(checked(mesh_tape(torus.tape, grid(1.2, 60)).mesh), Pairs{});
}

TEST(SelfIntersection, MarchingCubesSphereCrossingItsCopyIsFound) {
    const test::Field sphere = test::sphere(1.0);
    const Mesh one = mesh_tape(sphere.tape, grid(1.3, 24)).mesh;
    Mesh two = one;
    const auto n = std::uint32_t(one.positions.size());
    for (const glm::vec3& p : one.positions) two.positions.push_back(p + glm::vec3(0.5f, 0, 0));
    for (std::uint32_t v : one.indices) two.indices.push_back(v + n);
    EXPECT_GT(self_intersections(two, 1000000).size(), 100u);
}

// Vertices on a coarse lattice, so that triangles drawn between them touch, overlap in
// a plane and share sides in every way; the grid must find what testing each pair alone
// finds.
TEST(SelfIntersection, GridFindsWhatEveryPairAloneShows) {
    std::vector<glm::vec3> lattice;
    for (int i = 0; i < 27; ++i)
        lattice.push_back(0.5f * glm::vec3(float(i % 3), float(i / 3 % 3), float(i / 9)));
    unsigned seed = 12345;
    auto next = [&seed](unsigned n) {
        seed = seed * 1103515245u + 12345u;
        return (seed >> 8) % n;
    };
    std::vector<std::uint32_t> indices;
    while (indices.size() < 3 * 60) {
        const std::uint32_t a = next(27), b = next(27), c = next(27);
        if (a != b && b != c && c != a) indices.insert(indices.end(), {a, b, c});
    }
    const Mesh mesh = indexed(lattice, indices);
    Pairs alone;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        const Mesh single = indexed(lattice, {indices.begin() + 3 * t, indices.begin() + 3 * t + 3});
        if (!self_intersections(single).empty()) {
            alone.emplace_back(t, t);
            continue;
        }
        for (std::size_t u = 0; u < t; ++u) {
            std::vector<std::uint32_t> two(indices.begin() + 3 * u, indices.begin() + 3 * u + 3);
            two.insert(two.end(), indices.begin() + 3 * t, indices.begin() + 3 * t + 3);
            const Pairs found = self_intersections(indexed(lattice, two));
            if (found == Pairs{{0, 1}}) alone.emplace_back(u, t);
        }
    }
    std::sort(alone.begin(), alone.end());
    EXPECT_GT(alone.size(), 100u);
    EXPECT_EQ(self_intersections(mesh, 1000000), alone);
}

// The sign of det[b - a, c - a, d - a] in rationals.
int rational_orientation(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    auto minus = [](glm::vec3 p, glm::vec3 q) {
        return std::array<mpq_class, 3>{mpq_class(p.x) - mpq_class(q.x), mpq_class(p.y) - mpq_class(q.y),
                                        mpq_class(p.z) - mpq_class(q.z)};
    };
    const auto u = minus(b, a), v = minus(c, a), w = minus(d, a);
    return sgn(u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2]) +
               u[2] * (v[0] * w[1] - v[1] * w[0]));
}

TEST(SelfIntersection, OrientationAgreesWithRationalArithmetic) {
    unsigned seed = 777;
    auto uniform = [&seed] {
        seed = seed * 1103515245u + 12345u;
        return double(seed >> 8 & 0xffff) / 65535.0 - 0.5;
    };
    auto small_integer = [&] { return std::floor(uniform() * 512.0); };
    int signs[3] = {0, 0, 0};
    auto check = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
        const int expected = rational_orientation(a, b, c, d);
        ++signs[expected + 1];
        if (test::orientation(a, b, c, d) == expected && test::orientation(b, a, c, d) == -expected)
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "the sign is " << expected;
    };
    for (int i = 0; i < 3000; ++i) {
        // Three corners of very different sizes, and a fourth point rounded onto their
        // plane: often too close to it for double arithmetic to decide.
        const double scale = std::ldexp(1.0, i % 40 - 20);
        auto corner = [&] { return glm::vec3(glm::dvec3(uniform(), uniform(), uniform()) * scale); };
        const glm::vec3 a = corner(), b = corner() * 1e6f, c = corner();
        const double s = uniform(), t = uniform();
        const glm::dvec3 da(a), near = da + s * (glm::dvec3(b) - da) + t * (glm::dvec3(c) - da);
        ASSERT_TRUE(check(a, b, c, glm::vec3(near))) << i;
        // Four points exactly on the plane z = 3x - 5y, at scales up to 2^12 apart.
        std::array<glm::vec3, 4> on_plane;
        for (glm::vec3& p : on_plane) {
            const double unit = std::ldexp(1.0, int(small_integer() + 256.0) % 13 - 6);
            const double x = small_integer() * unit, y = small_integer() * unit;
            p = glm::vec3(glm::dvec3(x, y, 3.0 * x - 5.0 * y));  // exact: at most 24 bits
        }
        ASSERT_TRUE(check(on_plane[0], on_plane[1], on_plane[2], on_plane[3])) << i;
    }
    EXPECT_GT(signs[0], 100);
    EXPECT_GT(signs[1], 100);
    EXPECT_GT(signs[2], 100);
}

}  // namespace
}  // namespace imp
