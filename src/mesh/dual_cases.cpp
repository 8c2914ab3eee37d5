#include "mesh/dual_cases.hpp"

#include "mesh/case_table.hpp"

namespace imp {

std::vector<DualCase> make_dual_cases() {
    const CubeFaces faces = make_cube_faces();
    std::vector<DualCase> t(cube_cases().size());
    for (std::size_t id = 0; id < t.size(); ++id) {
        DualCase& d = t[id];
        d.polygon_of.fill(-1);
        d.next.fill(-1);
        d.previous.fill(-1);
        d.edges.fill(0);
        const auto& polygons = cube_cases()[id].polygons;
        d.polygon_count = static_cast<std::uint8_t>(polygons.size());
        for (std::size_t q = 0; q < polygons.size(); ++q) {
            const auto& cycle = polygons[q];
            for (std::size_t at = 0; at < cycle.size(); ++at) {
                const int e = cycle[at];
                d.polygon_of[e] = static_cast<std::int8_t>(q);
                d.next[e] = static_cast<std::int8_t>(cycle[(at + 1) % cycle.size()]);
                d.previous[e] = static_cast<std::int8_t>(cycle[(at + cycle.size() - 1) % cycle.size()]);
                d.edges[q] = static_cast<std::uint16_t>(d.edges[q] | 1u << e);
            }
        }
        std::uint16_t crossed = 0;
        for (int q = 0; q < d.polygon_count; ++q) crossed = static_cast<std::uint16_t>(crossed | d.edges[q]);
        for (int f = 0; f < 6; ++f)
            if ((crossed & faces.edges[f]) == faces.edges[f]) d.ambiguous_faces = static_cast<std::uint8_t>(d.ambiguous_faces | 1u << f);
    }
    return t;
}

CubeFaces make_cube_faces() {
    CubeFaces t{};
    auto on_face = [](int edge, int face) {
        const auto corners = edge_corners(edge);
        const int axis = face / 2, side = face % 2;
        return (corners[0] >> axis & 1) == side && (corners[1] >> axis & 1) == side;
    };
    for (int face = 0; face < 6; ++face)
        for (int e = 0; e < 12; ++e)
            if (on_face(e, face)) t.edges[face] = static_cast<std::uint16_t>(t.edges[face] | 1u << e);
    for (int a = 0; a < 12; ++a)
        for (int b = 0; b < 12; ++b) {
            t.between[a][b] = -1;
            for (int face = 0; face < 6; ++face)
                if (a != b && on_face(a, face) && on_face(b, face)) t.between[a][b] = static_cast<std::int8_t>(face);
        }
    for (int axis = 0; axis < 3; ++axis)
        for (int e = 0; e < 12; ++e) {
            const auto c = edge_corners(e);
            t.across[axis][e] = e / 4 == axis ? -1
                                              : static_cast<std::int8_t>(edge_between(c[0] ^ 1 << axis, c[1] ^ 1 << axis));
        }
    for (int e = 0; e < 12; ++e) t.low_corner[e] = static_cast<std::uint8_t>(edge_corners(e)[0]);
    return t;
}

std::array<EdgeRing, 3> make_edge_rings() {
    std::array<EdgeRing, 3> t{};
    for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        // (u, v, axis) is right-handed: this walk turns counter-clockwise seen from +axis.
        const int steps[4][2] = {{-1, -1}, {0, -1}, {0, 0}, {-1, 0}};
        const int faces[4] = {2 * u + 1, 2 * v + 1, 2 * u, 2 * v};
        EdgeRing& ring = t[axis];
        for (int r = 0; r < 4; ++r) {
            ring.offset[r] = {0, 0, 0};
            ring.offset[r][u] = steps[r][0];
            ring.offset[r][v] = steps[r][1];
            // The edge's lower end, as a corner of this cell.
            const int corner = (steps[r][0] < 0 ? 1 << u : 0) | (steps[r][1] < 0 ? 1 << v : 0);
            ring.edge[r] = static_cast<std::int8_t>(edge_between(corner, corner | 1 << axis));
            ring.face_to_next[r] = static_cast<std::int8_t>(faces[r]);
        }
    }
    return t;
}

}  // namespace imp
