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
//
// A case may also join the inside corners across some of those faces (each entering
// crossing then goes to the leaving one before it): the dual mesher does so where the
// face's bilinear saddle is inside (brick_polygons.hpp). Any choice read from the
// face's own four values alone keeps the two cells' segments alike.

#include <array>
#include <cstdint>
#include <vector>

namespace imp {

struct CubeCase {
    // Each polygon is a cycle of edge numbers (0..11), counter-clockwise from outside.
    std::vector<std::vector<std::uint8_t>> polygons;
};

// Cases by id: ids 0..255 are the inside-corner bit patterns with no face joined;
// the variants that join the inside corners across faces follow (cube_case_id).
const std::vector<CubeCase>& cube_cases();

// The faces (bit 2 * axis + side, the corners whose bit `axis` is `side`) with two
// diagonal inside corners.
std::uint8_t ambiguous_faces(std::uint8_t inside_bits);
// The case of a cell whose inside corners join across `joined` (a subset of
// ambiguous_faces(inside_bits)), and the inside-corner bits of a case.
std::uint16_t cube_case_id(std::uint8_t inside_bits, std::uint8_t joined);
std::uint8_t cube_case_signs(std::uint16_t id);

// The two corners of edge e, lower one first.
std::array<int, 2> edge_corners(int edge);

// The edge joining corners a and b (which must differ in exactly one bit).
int edge_between(int a, int b);

// Whether two distinct edges lie on a common face of the cube.
bool edges_share_face(int a, int b);

}  // namespace imp
