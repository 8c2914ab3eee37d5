#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "mesh/case_table.hpp"

namespace imp {
namespace {

bool inside(int bits, int corner) { return (bits >> corner & 1) != 0; }

TEST(CaseTable, EdgesAndCornersAgree) {
    for (int e = 0; e < 12; ++e) {
        const auto c = edge_corners(e);
        EXPECT_EQ(c[0] ^ c[1], 1 << (e / 4)) << "edge " << e;
        EXPECT_EQ(c[0] & (1 << (e / 4)), 0) << "edge " << e;
        EXPECT_EQ(edge_between(c[0], c[1]), e);
        EXPECT_EQ(edge_between(c[1], c[0]), e);
    }
    EXPECT_THROW(edge_between(0, 3), std::logic_error);
}

TEST(CaseTable, EveryCrossingEdgeIsUsedExactlyOnce) {
    const auto& cases = cube_cases();
    EXPECT_TRUE(cases[0].polygons.empty());
    EXPECT_TRUE(cases[255].polygons.empty());
    for (std::size_t id = 0; id < cases.size(); ++id) {
        const int bits = cube_case_signs(static_cast<std::uint16_t>(id));
        std::array<int, 12> uses{};
        for (const auto& polygon : cases[id].polygons) {
            EXPECT_GE(polygon.size(), 3u) << "case " << id;
            for (int e : polygon) ++uses[e];
        }
        for (int e = 0; e < 12; ++e) {
            const auto c = edge_corners(e);
            const int expected = inside(bits, c[0]) != inside(bits, c[1]) ? 1 : 0;
            EXPECT_EQ(uses[e], expected) << "case " << id << " edge " << e;
        }
    }
}

TEST(CaseTable, SingleCornerCutsOffOneTriangle) {
    // Corner 0 alone inside: a triangle on the three edges at corner 0, counter-
    // clockwise seen from outside, i.e. from the (1, 1, 1) side: x edge, y edge, z edge.
    const auto& polygons = cube_cases()[1].polygons;
    ASSERT_EQ(polygons.size(), 1u);
    const std::vector<int> expected{edge_between(0, 1), edge_between(0, 2), edge_between(0, 4)};
    EXPECT_EQ(std::vector<int>(polygons[0].begin(), polygons[0].end()), expected);
}

TEST(CaseTable, DiagonalInsideCornersOnAFaceStaySeparate) {
    // Corners 0 and 3 share the face z = 0 diagonally: two separate triangles.
    EXPECT_EQ(cube_cases()[1 | 8].polygons.size(), 2u);
    // Four corners in a checkerboard: each isolated, four triangles.
    EXPECT_EQ(cube_cases()[0b01101001].polygons.size(), 4u);
    EXPECT_EQ(cube_cases()[0b10010110].polygons.size(), 4u);
}

TEST(CaseTable, EveryChoiceOfJoinedFacesHasItsOwnCase) {
    // A case per subset of each pattern's faces with diagonal inside corners; the
    // patterns' own ids are their bits.
    std::set<std::uint16_t> ids;
    for (int bits = 0; bits < 256; ++bits) {
        const std::uint8_t faces = ambiguous_faces(static_cast<std::uint8_t>(bits));
        for (int joined = 0; joined < 64; ++joined) {
            if ((joined & ~faces) != 0) continue;
            const std::uint16_t id = cube_case_id(static_cast<std::uint8_t>(bits), static_cast<std::uint8_t>(joined));
            EXPECT_LT(id, cube_cases().size());
            EXPECT_EQ(cube_case_signs(id), bits);
            EXPECT_TRUE(ids.insert(id).second) << "case " << bits << " joined " << joined;
            if (joined == 0) {
                EXPECT_EQ(id, bits);
            }
        }
    }
    EXPECT_EQ(ids.size(), cube_cases().size());
    // Corners 0 and 3 lie diagonally on the face z = 0 (face 4), and 0 and 6 on x = 0.
    EXPECT_EQ(ambiguous_faces(1 | 8), 1 << 4);
    EXPECT_EQ(ambiguous_faces(1 | 64), 1 << 0);
    EXPECT_EQ(ambiguous_faces(1 | 2), 0);
}

TEST(CaseTable, InsideCornersJoinedAcrossAFaceShareOnePolygon) {
    // Corners 0 and 3 inside: joined across z = 0, their six crossings make one band.
    const auto& joined = cube_cases()[cube_case_id(1 | 8, 1 << 4)].polygons;
    ASSERT_EQ(joined.size(), 1u);
    EXPECT_EQ(joined[0].size(), 6u);
    // All four of the checkerboard's inside corners joined across all six faces: a
    // tunnel-free shell around the four outside ones, each cut off alone.
    const std::uint8_t checker = 0b01101001;
    EXPECT_EQ(ambiguous_faces(checker), 63);
    EXPECT_EQ(cube_cases()[cube_case_id(checker, 63)].polygons.size(), 4u);
    for (const auto& polygon : cube_cases()[cube_case_id(checker, 63)].polygons) EXPECT_EQ(polygon.size(), 3u);
}

// The directed segments a case draws on the face where `axis` has bit `side`, as
// pairs of corner pairs (the crossing edges), in the cube's own corner numbering.
std::set<std::pair<std::pair<int, int>, std::pair<int, int>>> face_segments(std::uint16_t id, int axis, int side) {
    std::set<std::pair<std::pair<int, int>, std::pair<int, int>>> out;
    auto on_face = [&](int e) {
        const auto c = edge_corners(e);
        return (c[0] >> axis & 1) == side && (c[1] >> axis & 1) == side;
    };
    for (const auto& polygon : cube_cases()[id].polygons)
        for (std::size_t n = 0; n < polygon.size(); ++n) {
            const int e = polygon[n], f = polygon[(n + 1) % polygon.size()];
            if (!on_face(e) || !on_face(f)) continue;
            const auto a = edge_corners(e), b = edge_corners(f);
            out.insert({{a[0], a[1]}, {b[0], b[1]}});
        }
    return out;
}

TEST(CaseTable, NeighbouringCellsDrawOppositeSegmentsOnTheirSharedFace) {
    // Cell A and its neighbour B along `axis`: A's side-1 face is B's side-0 face, and
    // A's corner c there is B's corner c with the axis bit cleared. Both read the
    // shared face's signs, and whether its inside corners join, alike; their other
    // faces may join or not.
    for (int axis = 0; axis < 3; ++axis)
        for (int a = 0; a < 256; ++a)
            for (int b = 0; b < 256; ++b) {
                bool agree = true;
                for (int c = 0; c < 8; ++c)
                    if ((c >> axis & 1) && inside(a, c) != inside(b, c & ~(1 << axis))) agree = false;
                if (!agree) continue;
                const int face_a = 2 * axis + 1, face_b = 2 * axis;
                const std::uint8_t others_a = ambiguous_faces(std::uint8_t(a)) & ~(1 << face_a);
                const std::uint8_t others_b = ambiguous_faces(std::uint8_t(b)) & ~(1 << face_b);
                const bool shared_ambiguous = (ambiguous_faces(std::uint8_t(a)) >> face_a & 1) != 0;
                for (int join = 0; join < (shared_ambiguous ? 2 : 1); ++join) {
                    const std::uint16_t id_a = cube_case_id(std::uint8_t(a), std::uint8_t(others_a | join << face_a));
                    const std::uint16_t id_b = cube_case_id(std::uint8_t(b), std::uint8_t(join << face_b));
                    const std::uint16_t id_b_others = cube_case_id(std::uint8_t(b), std::uint8_t(others_b | join << face_b));
                    std::set<std::pair<std::pair<int, int>, std::pair<int, int>>> from_b;
                    for (const auto& [p, q] : face_segments(id_b, axis, 0)) {
                        auto lift = [&](std::pair<int, int> e) {
                            return std::pair{e.first | 1 << axis, e.second | 1 << axis};
                        };
                        from_b.insert({lift(q), lift(p)});   // reversed
                    }
                    ASSERT_EQ(face_segments(id_a, axis, 1), from_b) << "axis " << axis << " cases " << a << ", " << b;
                    ASSERT_EQ(face_segments(id_b_others, axis, 0), face_segments(id_b, axis, 0));
                }
            }
}

}  // namespace
}  // namespace imp
