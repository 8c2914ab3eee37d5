#include "mesh/case_table.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace imp {

std::array<int, 2> edge_corners(int edge) {
    const int axis = edge / 4;
    const int rest = edge % 4;   // the bits of the two other axes, lower axis first
    int c = 0;
    int bit = 0;
    for (int a = 0; a < 3; ++a) {
        if (a == axis) continue;
        if (rest >> bit & 1) c |= 1 << a;
        ++bit;
    }
    return {c, c | 1 << axis};
}

int edge_between(int a, int b) {
    const int diff = a ^ b;
    if (std::popcount(static_cast<unsigned>(diff)) != 1)
        throw std::logic_error("edge_between: corners are not adjacent");
    const int axis = std::countr_zero(static_cast<unsigned>(diff));
    const int c = a & b;
    int rest = 0;
    int bit = 0;
    for (int k = 0; k < 3; ++k) {
        if (k == axis) continue;
        if (c >> k & 1) rest |= 1 << bit;
        ++bit;
    }
    return axis * 4 + rest;
}

bool edges_share_face(int a, int b) {
    if (a == b) return false;
    const auto ca = edge_corners(a), cb = edge_corners(b);
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            bool all = true;
            for (int c : {ca[0], ca[1], cb[0], cb[1]}) all = all && (c >> axis & 1) == side;
            if (all) return true;
        }
    return false;
}

namespace {

// The four corners of each face, counter-clockwise seen from outside the cube.
// Face (axis, side): the corners with that axis bit equal to side.
std::array<std::array<int, 4>, 6> face_cycles() {
    std::array<std::array<int, 4>, 6> faces{};
    for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3;
        const int v = (axis + 2) % 3;
        for (int side = 0; side < 2; ++side) {
            const int base = side << axis;
            // (u, v, axis) is right-handed, so u -> v turns counter-clockwise seen
            // from +axis; seen from -axis the same walk is clockwise, so reverse it.
            std::array<int, 4> cycle{base, base | 1 << u, base | 1 << u | 1 << v, base | 1 << v};
            if (side == 0) std::swap(cycle[1], cycle[3]);
            faces[axis * 2 + side] = cycle;
        }
    }
    return faces;
}

CubeCase build_case(int inside_bits, const std::array<std::array<int, 4>, 6>& faces) {
    auto inside = [&](int corner) { return (inside_bits >> corner & 1) != 0; };
    // next_edge[e]: the crossing that follows crossing e on the surface.
    std::array<int, 12> next_edge;
    next_edge.fill(-1);
    for (const auto& face : faces) {
        // Crossings on this face's sides, in walking order, and which way they go.
        std::array<int, 4> crossing{};
        std::array<bool, 4> entering{};
        int count = 0;
        for (int s = 0; s < 4; ++s) {
            const int a = face[s];
            const int b = face[(s + 1) % 4];
            if (inside(a) == inside(b)) continue;
            crossing[count] = edge_between(a, b);
            entering[count] = inside(b);
            ++count;
        }
        // Join each entering crossing to the next leaving one along the walk.
        for (int i = 0; i < count; ++i) {
            if (!entering[i]) continue;
            for (int j = 1; j < count; ++j) {
                const int k = (i + j) % count;
                if (!entering[k]) {
                    next_edge[crossing[i]] = crossing[k];
                    break;
                }
            }
        }
    }
    CubeCase result;
    std::array<bool, 12> used{};
    for (int start = 0; start < 12; ++start) {
        if (next_edge[start] < 0 || used[start]) continue;
        std::vector<std::uint8_t> polygon;
        for (int e = start; !used[e]; e = next_edge[e]) {
            if (e < 0) throw std::logic_error("cube case: open contour");
            used[e] = true;
            polygon.push_back(static_cast<std::uint8_t>(e));
        }
        result.polygons.push_back(std::move(polygon));
    }
    return result;
}

std::array<CubeCase, 256> build_cases() {
    const auto faces = face_cycles();
    std::array<CubeCase, 256> cases;
    for (int bits = 0; bits < 256; ++bits) cases[bits] = build_case(bits, faces);
    return cases;
}

}  // namespace

const std::array<CubeCase, 256>& cube_cases() {
    static const std::array<CubeCase, 256> cases = build_cases();
    return cases;
}

}  // namespace imp
