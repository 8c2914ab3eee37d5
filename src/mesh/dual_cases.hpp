#pragma once
// What the dual mesher reads from the marching-cubes cases (case_table.hpp) and the
// cube's faces, as tables: it asks them for every crossing and polygon.
//
// A cell's polygons each get one dual vertex. The dual mesh's faces sit around the
// crossings: the four cells around a crossed grid edge each hold one polygon through
// that crossing, and their dual vertices make a quad (edge_rings gives the cells, in
// order). Two of those polygons meet along a segment on the face their cells share.

#include <array>
#include <cstdint>
#include <vector>

namespace imp {

struct DualCase {
    std::array<std::int8_t, 12> polygon_of;   // the polygon through each edge's crossing, -1 if none
    std::array<std::int8_t, 12> next;         // the crossing after it on that polygon (counter-clockwise from outside)
    std::array<std::int8_t, 12> previous;     // and the one before
    std::array<std::uint16_t, 4> edges;       // each polygon's edges, as bits
    std::uint8_t polygon_count = 0;
    std::uint8_t ambiguous_faces = 0;         // bit f: face f has four crossings (CubeFaces' numbering)
};

std::vector<DualCase> make_dual_cases();

// By case id, as cube_cases(). Inline: asked for every crossing.
inline const std::vector<DualCase>& dual_cases() {
    static const std::vector<DualCase> table = make_dual_cases();
    return table;
}

// Face 2 * axis + side holds the corners whose bit `axis` is `side`; the cell across
// it is one step along `axis`, up for side 1.
struct CubeFaces {
    std::array<std::uint16_t, 6> edges;                   // each face's four edges, as bits
    std::array<std::array<std::int8_t, 12>, 12> between;  // the face two edges share, -1 if none
    // Each edge seen from the cell one step along an axis: the same grid edge, as that
    // cell numbers it (for an edge on the face between them).
    std::array<std::array<std::int8_t, 12>, 3> across;
    std::array<std::uint8_t, 12> low_corner;              // edge_corners(e)[0]
};
CubeFaces make_cube_faces();
inline const CubeFaces& cube_faces() {
    static const CubeFaces table = make_cube_faces();
    return table;
}

// The four cells around a grid edge along an axis, counter-clockwise seen from the
// axis's positive end: cell r is the edge's lower grid point plus offset[r].
struct EdgeRing {
    std::array<std::array<int, 3>, 4> offset;
    std::array<std::int8_t, 4> edge;          // the grid edge, as cell r numbers it
    std::array<std::int8_t, 4> face_to_next;  // cell r's face shared with cell r + 1 (mod 4)
};
std::array<EdgeRing, 3> make_edge_rings();
inline const std::array<EdgeRing, 3>& edge_rings() {
    static const std::array<EdgeRing, 3> table = make_edge_rings();
    return table;
}

}  // namespace imp
