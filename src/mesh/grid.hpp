#pragma once
// The sampling grid: a regular lattice of cubic cells from an origin, and the 64-bit
// ids that name its cell edges globally, so that vertices computed by different
// bricks weld by id.

#include <array>
#include <cstdint>

#include <glm/glm.hpp>

namespace imp {

// Cells are cubes of side `cell` from the origin, except the last along each axis,
// which ends exactly at `end` (between half a cell and one and a half cells thick), so
// the grid covers a box exactly.
struct Grid {
    glm::dvec3 origin{0.0};
    glm::dvec3 end{1.0};               // the last grid plane along each axis
    double cell = 1.0;                 // edge length of a regular cell
    std::array<std::int64_t, 3> cells{1, 1, 1};   // cells along x, y, z

    double coordinate(int axis, std::int64_t i) const {
        return i >= cells[axis] ? end[axis] : origin[axis] + cell * double(i);
    }
    glm::dvec3 point(std::int64_t i, std::int64_t j, std::int64_t k) const {
        return {coordinate(0, i), coordinate(1, j), coordinate(2, k)};
    }
};

// Each index takes 20 bits, so a grid may have up to 2^20 - 1 cells along an axis.
inline constexpr std::int64_t kMaxGridCells = (std::int64_t{1} << 20) - 1;

// Every vertex lies on one cell edge, named by the grid point it starts at and its
// axis (0, 1, 2).
inline std::uint64_t edge_key(std::int64_t i, std::int64_t j, std::int64_t k, int axis) {
    return std::uint64_t(i) << 42 | std::uint64_t(j) << 22 | std::uint64_t(k) << 2 |
           std::uint64_t(axis);
}

// A cell, named by its lowest grid point.
inline std::uint64_t cell_key(std::int64_t i, std::int64_t j, std::int64_t k) { return edge_key(i, j, k, 0); }

}  // namespace imp
