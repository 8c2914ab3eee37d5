// improper_contact's quick tests in double (a triangle's far corners well off the
// other's plane; nearly parallel triangles apart as seen along an axis) must decide
// as the exact case analysis alone does. Triangles on a small lattice, most of them
// sharing corners, many coplanar, touching at corners and edges, put every case to it.

#include "mesh/triangle_contact.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace imp {
namespace {

struct Lattice {
    float scale, offset;
    glm::vec3 at(int i, int j, int k) const { return glm::vec3(i, j, k) * scale + glm::vec3(offset); }
};

TEST(TriangleContact, QuickTestsDecideAsTheCasesDo) {
    std::mt19937 random(7);
    std::uniform_int_distribution<int> coordinate(0, 3);
    std::uniform_int_distribution<int> pick(0, 7);
    // Exact lattices, and ones whose points are not exact multiples (rounded floats).
    for (const Lattice lattice : {Lattice{1.0f, 0.0f}, Lattice{0.1f, 0.37f}, Lattice{1e-3f, -2.5f}}) {
        std::size_t improper = 0, proper = 0;
        for (int round = 0; round < 4000; ++round) {
            // Eight points, some coplanar by construction (z = 0), shared by the pairs.
            std::array<glm::vec3, 8> points;
            for (int p = 0; p < 8; ++p)
                points[p] = lattice.at(coordinate(random), coordinate(random), p < 4 ? 0 : coordinate(random));
            for (int pair = 0; pair < 16; ++pair) {
                std::array<std::uint32_t, 3> va{}, vb{};
                for (auto* v : {&va, &vb})
                    for (std::uint32_t& i : *v) i = std::uint32_t(pick(random));
                const ContactTriangle a = contact_triangle(va, {points[va[0]], points[va[1]], points[va[2]]});
                const ContactTriangle b = contact_triangle(vb, {points[vb[0]], points[vb[1]], points[vb[2]]});
                if (a.axis < 0 || b.axis < 0 || va[0] == va[1] || va[1] == va[2] || va[0] == va[2] ||
                    vb[0] == vb[1] || vb[1] == vb[2] || vb[0] == vb[2])
                    continue;
                const bool expected = improper_contact_by_cases(a, b);
                ASSERT_EQ(improper_contact(a, b), expected) << "round " << round << ", pair " << pair;
                ASSERT_EQ(improper_contact(b, a), expected) << "round " << round << ", pair " << pair << ", swapped";
                ++(expected ? improper : proper);
            }
        }
        // Both outcomes, many times over.
        EXPECT_GT(improper, 5000u);
        EXPECT_GT(proper, 5000u);
    }
}

}  // namespace
}  // namespace imp
