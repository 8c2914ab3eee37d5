// Welding pieces: vertex numbering by owners, on all cores, must give the ids that
// numbering in merge order gives, and fall back to it where the owners disagree.

#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "mesh/weld.hpp"

namespace imp {
namespace {

// A piece of `count` vertices at x = first, first + 1, ..., fanned into triangles, with
// the given shared vertices.
BrickPiece piece(std::uint64_t order, float first, int count, std::vector<SharedVertex> shared) {
    BrickPiece p;
    p.order = order;
    for (int v = 0; v < count; ++v)
        p.vertices.push_back({glm::vec3(first + float(v), 0.0f, 0.0f), glm::vec3(0.0f, 0.0f, 1.0f)});
    for (int v = 1; v + 1 < count; ++v)
        p.small_triangles.insert(p.small_triangles.end(), {0, std::uint16_t(v), std::uint16_t(v + 1)});
    p.shared.assign(shared.begin(), shared.end());
    return p;
}

WeldResult weld(const std::vector<BrickPiece>& pieces, WeldNumbering how) {
    std::vector<const BrickPiece*> in_order;
    for (const BrickPiece& p : pieces) in_order.push_back(&p);
    return weld_pieces(in_order, how);
}

void expect_same(const Mesh& a, const Mesh& b) {
    EXPECT_EQ(a.indices, b.indices);
    ASSERT_EQ(a.positions.size(), b.positions.size());
    for (std::size_t v = 0; v < a.positions.size(); ++v) EXPECT_EQ(a.positions[v], b.positions[v]) << v;
}

// Welds by owners, expecting it to give up and number in merge order instead.
Mesh welded_in_merge_order(const std::vector<BrickPiece>& pieces) {
    WeldResult owners = weld(pieces, WeldNumbering::by_owners);
    EXPECT_TRUE(owners.numbered_serially);
    expect_same(owners.mesh, weld(pieces, WeldNumbering::serial).mesh);
    return std::move(owners.mesh);
}

TEST(Weld, OwnersNumberTheirSharedVerticesOnce) {
    // Piece 0 owns edge 77 (its vertex 2); piece 1 has it as vertex 0, and owns edge 91
    // (its vertex 3), which piece 2 has as vertex 1.
    const std::vector<BrickPiece> pieces = {
        piece(0, 0.0f, 4, {{2, true, 77}}),
        piece(1, 2.0f, 5, {{0, false, 77}, {3, true, 91}}),
        piece(2, 5.0f, 3, {{1, false, 91}}),
    };
    const WeldResult owners = weld(pieces, WeldNumbering::by_owners);
    const WeldResult serial = weld(pieces, WeldNumbering::serial);
    EXPECT_FALSE(owners.numbered_serially);
    EXPECT_TRUE(serial.numbered_serially);
    EXPECT_EQ(owners.mesh.positions.size(), 4u + 4u + 2u);
    expect_same(owners.mesh, serial.mesh);
    // Piece 1's fan starts at its vertex 0, which is piece 0's vertex 2 (id 2).
    EXPECT_EQ(owners.mesh.indices[6], 2u);
    EXPECT_EQ(owners.mesh.positions[2], glm::vec3(2.0f, 0.0f, 0.0f));
}

TEST(Weld, AMissingOwnerFallsBackToMergeOrder) {
    // Edge 5 is foreign to both pieces: nobody owns it, so merge order decides.
    const std::vector<BrickPiece> pieces = {
        piece(0, 0.0f, 3, {{1, false, 5}}),
        piece(1, 10.0f, 3, {{2, false, 5}}),
    };
    EXPECT_EQ(welded_in_merge_order(pieces).positions.size(), 5u);
}

TEST(Weld, AnOwnerLaterInMergeOrderFallsBackToMergeOrder) {
    // Piece 1 claims edge 8, but piece 0, earlier, has it too: the ids must still be
    // the ones merge order gives (piece 0 numbers it).
    const std::vector<BrickPiece> pieces = {
        piece(0, 0.0f, 3, {{0, false, 8}}),
        piece(1, 10.0f, 3, {{1, true, 8}}),
    };
    const Mesh mesh = welded_in_merge_order(pieces);
    EXPECT_EQ(mesh.positions.size(), 5u);
    EXPECT_EQ(mesh.indices[4], 0u);   // piece 1's vertex 1 is edge 8, piece 0's vertex 0
}

TEST(Weld, TwoOwnersOfOneEdgeFallBackToMergeOrder) {
    const std::vector<BrickPiece> pieces = {
        piece(0, 0.0f, 3, {{2, true, 40}}),
        piece(1, 10.0f, 3, {{0, true, 40}}),
    };
    EXPECT_EQ(welded_in_merge_order(pieces).positions.size(), 5u);
}

}  // namespace
}  // namespace imp
