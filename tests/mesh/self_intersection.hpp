#pragma once
// An exact check that a triangle mesh does not pass through or touch itself, for the
// mesh tests: every pair of triangles whose boxes touch, by mesh/triangle_contact.hpp.

#include <cstddef>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/mesh.hpp"
#include "mesh/triangle_contact.hpp"

namespace imp::test {

// Pairs (i, j) of triangle indices whose closed triangles meet where their shared
// vertex indices do not allow it:
//   - sharing no vertex index: they must not meet at all, not even at a point;
//   - sharing one: they may meet only at that vertex;
//   - sharing two: they may meet only along that edge (coplanar and on the same side
//     of it, they overlap);
//   - sharing three: the same triangle twice, always reported.
// A triangle of zero area (its corners collinear or repeated) is reported as (t, t)
// and is not tested against the others. Pairs other than these have i < j. At most
// `limit` pairs come back, sorted; with more, which ones is unspecified but fixed for
// a given mesh. Throws std::invalid_argument for indices not in threes or out of range,
// and for a triangle with a corner not finite.
std::vector<std::pair<std::size_t, std::size_t>> self_intersections(const Mesh& mesh, std::size_t limit = 16);

using imp::orientation;

}  // namespace imp::test
