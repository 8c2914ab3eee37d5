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

CubeCase build_case(int inside_bits, int joined, const std::array<std::array<int, 4>, 6>& faces) {
    auto inside = [&](int corner) { return (inside_bits >> corner & 1) != 0; };
    // next_edge[e]: the crossing that follows crossing e on the surface.
    std::array<int, 12> next_edge;
    next_edge.fill(-1);
    for (int f = 0; f < 6; ++f) {
        const auto& face = faces[f];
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
        // Join each entering crossing to the next leaving one along the walk, or on a
        // face whose inside corners join, to the one before it.
        const bool join = count == 4 && (joined >> f & 1);
        for (int i = 0; i < count; ++i) {
            if (!entering[i]) continue;
            for (int j = 1; j < count; ++j) {
                const int k = join ? (i + count - j) % count : (i + j) % count;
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

// Keeps the bits of `value` that `mask` selects, packed from bit 0 up.
int compress(int value, int mask) {
    int out = 0, bit = 0;
    for (int b = 0; b < 8; ++b)
        if (mask >> b & 1) out |= (value >> b & 1) << bit++;
    return out;
}

int spread(int packed, int mask) {
    int out = 0, bit = 0;
    for (int b = 0; b < 8; ++b)
        if (mask >> b & 1) out |= (packed >> bit++ & 1) << b;
    return out;
}

struct CaseTable {
    std::vector<CubeCase> cases;
    std::vector<std::uint8_t> signs;               // by id
    std::array<std::uint8_t, 256> ambiguous{};     // by inside bits
    std::array<std::uint16_t, 256> first_joined{}; // the id of the first variant, by inside bits
};

CaseTable build_table() {
    const auto faces = face_cycles();
    CaseTable t;
    for (int bits = 0; bits < 256; ++bits) {
        for (int f = 0; f < 6; ++f) {
            int inside_corners = 0, diagonal = 0;
            for (int c : faces[f]) inside_corners += bits >> c & 1;
            // Two inside corners on a face are diagonal when opposite in its walk.
            if (inside_corners == 2 && (bits >> faces[f][0] & 1) == (bits >> faces[f][2] & 1)) diagonal = 1;
            t.ambiguous[bits] = static_cast<std::uint8_t>(t.ambiguous[bits] | diagonal << f);
        }
        t.cases.push_back(build_case(bits, 0, faces));
        t.signs.push_back(static_cast<std::uint8_t>(bits));
    }
    for (int bits = 0; bits < 256; ++bits) {
        const int mask = t.ambiguous[bits];
        t.first_joined[bits] = static_cast<std::uint16_t>(t.cases.size());
        for (int packed = 1; packed < 1 << std::popcount(static_cast<unsigned>(mask)); ++packed) {
            t.cases.push_back(build_case(bits, spread(packed, mask), faces));
            t.signs.push_back(static_cast<std::uint8_t>(bits));
        }
    }
    return t;
}

const CaseTable& case_table() {
    static const CaseTable table = build_table();
    return table;
}

}  // namespace

const std::vector<CubeCase>& cube_cases() { return case_table().cases; }

std::uint8_t ambiguous_faces(std::uint8_t inside_bits) { return case_table().ambiguous[inside_bits]; }

std::uint16_t cube_case_id(std::uint8_t inside_bits, std::uint8_t joined) {
    if (joined == 0) return inside_bits;
    const CaseTable& t = case_table();
    return static_cast<std::uint16_t>(t.first_joined[inside_bits] + compress(joined, t.ambiguous[inside_bits]) - 1);
}

std::uint8_t cube_case_signs(std::uint16_t id) { return case_table().signs[id]; }

}  // namespace imp
