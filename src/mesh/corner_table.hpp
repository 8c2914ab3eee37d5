#pragma once
// A closed triangle mesh as a corner table, for edge collapses (simplify.hpp): each
// triangle's three corners, and for each corner the corner across the edge it faces.
// Walking around a vertex, finding its neighbours and collapsing an edge then cost
// time in the size of the fans involved, not the mesh.
//
// Corner c of triangle c / 3 sits at vertex(c); next(c) and previous(c) go round the
// triangle counter-clockwise (seen from outside), and the edge facing c runs from
// next(c) to previous(c). opposite(c) is the corner facing the same edge the other
// way, in the neighbouring triangle. The table keeps the triangles in order of their
// lowest vertex, so that a fan's lie close together in memory; input_triangle says
// which one each was.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory_resource>
#include <span>
#include <vector>

namespace imp {

inline constexpr std::uint32_t kNoCorner = UINT32_MAX;

// A vertex u's neighbours counter-clockwise seen from outside: triangle i of the fan is
// (u, at[i], at[i + 1]), i + 1 taken modulo size, and u's corner in it is corner[i].
struct Fan {
    static constexpr int kMax = 48;
    int size = 0;
    std::array<std::uint32_t, kMax> at;
    std::array<std::uint32_t, kMax> corner;
    int next(int i) const { return i + 1 == size ? 0 : i + 1; }
    int previous(int i) const { return i == 0 ? size - 1 : i - 1; }
    int find(std::uint32_t v) const;   // the i with at[i] = v, or -1
};

class CornerTable {
public:
    // Edges used by other than exactly two triangles, in opposite directions, get no
    // opposite corners: the fans through them do not close, and their vertices stay.
    // `elsewhere`, where given, counts per vertex its triangles that are not in
    // `indices` (a mesh's part): a vertex with any has no closed fan, and keeps that
    // many triangles whatever happens here. The table's arrays come from `memory`.
    CornerTable(std::span<const std::uint32_t> indices, std::size_t vertex_count,
                std::span<const std::uint32_t> elsewhere = {},
                std::pmr::memory_resource* memory = std::pmr::get_default_resource());

    static std::uint32_t next(std::uint32_t c) { return c % 3 == 2 ? c - 2 : c + 1; }
    static std::uint32_t previous(std::uint32_t c) { return c % 3 == 0 ? c + 2 : c - 1; }
    std::uint32_t vertex(std::uint32_t c) const { return vertex_[c]; }
    std::uint32_t opposite(std::uint32_t c) const { return opposite_[c]; }
    bool live(std::uint32_t triangle) const { return vertex_[3 * std::size_t(triangle)] != kDead; }
    std::size_t triangle_count() const { return vertex_.size() / 3; }   // live and dead
    std::uint32_t valence(std::uint32_t v) const { return valence_[v]; }   // its live triangles

    // v's fan, or false where its triangles do not close into one disc of at most
    // Fan::kMax.
    bool fan(std::uint32_t v, Fan& out) const;

    // Collapses the edge from u to fan.at[j] = v, u's fan as fan() gave it: u's
    // triangles take v in its place, the two on the edge die. Collapses whose closed
    // fans are disjoint touch disjoint corners and may run at once.
    void collapse(std::uint32_t u, const Fan& fan, int j);

    // The triangles' corners (a dead one's first is not a vertex), in the table's order.
    std::span<const std::uint32_t> corners() const { return vertex_; }
    // Which of the triangles given to the constructor triangle t is.
    std::uint32_t input_triangle(std::uint32_t t) const { return input_triangle_[t]; }

private:
    static constexpr std::uint32_t kDead = UINT32_MAX;
    std::pmr::vector<std::uint32_t> vertex_;     // per corner; kDead on a dead triangle's first
    std::pmr::vector<std::uint32_t> opposite_;   // per corner
    std::pmr::vector<std::uint32_t> input_triangle_;
    std::pmr::vector<std::uint32_t> some_corner_;   // per vertex: one of its live corners
    std::pmr::vector<std::uint32_t> valence_;
};

}  // namespace imp
