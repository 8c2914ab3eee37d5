#pragma once
// The marching-cubes case table, derived at startup from one rule per cube face
// rather than typed in.
//
// Corners are numbered by their offset bits: corner c sits at (c & 1, c >> 1 & 1,
// c >> 2 & 1). Edge e runs along axis e / 4 from corner edge_corners(e)[0] (whose
// bit for that axis is 0) to edge_corners(e)[1].
//
// For every pattern of inside corners (bit c set when corner c has f < 0), each face
// is walked counter-clockwise as seen from outside the cube, and each crossing that
// enters the inside is joined to the next crossing that leaves it. On a face with
// two diagonal inside corners this keeps them apart. The rule reads only the face's
// own four signs, so the two cells sharing a face draw the same segments there (in
// opposite directions), which is what makes the mesh watertight. Chaining the
// segments gives closed polygons whose vertex order winds counter-clockwise seen
// from outside (f > 0).

#include <array>
#include <cstdint>
#include <vector>

namespace imp {

struct CubeCase {
    // Each polygon is a cycle of edge numbers (0..11), counter-clockwise from outside.
    std::vector<std::vector<std::uint8_t>> polygons;
};

// The 256 cases, indexed by the inside-corner bit pattern.
const std::array<CubeCase, 256>& cube_cases();

// The two corners of edge e, lower one first.
std::array<int, 2> edge_corners(int edge);

// The edge joining corners a and b (which must differ in exactly one bit).
int edge_between(int a, int b);

// Whether two distinct edges lie on a common face of the cube.
bool edges_share_face(int a, int b);

}  // namespace imp
