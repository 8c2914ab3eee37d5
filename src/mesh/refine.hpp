#pragma once
// Vertex refinement: linear interpolation of the sampled values gives a first guess
// of where the field crosses zero on a cell edge; a few safeguarded Newton steps on
// the exact double field then move it onto the surface.

#include <glm/glm.hpp>

#include "mesh/mesh_field.hpp"

namespace imp {

struct EdgeRoot {
    double s = 0.0;      // 0 at the inside end, 1 at the outside end
    Gradient field;      // value and gradient at the returned point
    int evaluations = 0; // gradient evaluations it took
};

// Finds the crossing on the segment from `inside` (sampled value v_in < 0) to
// `outside` (v_out >= 0, or NaN). Stops once |f| <= tolerance * |grad f|, or when the
// bracket has shrunk to nothing. The result always lies on the segment, even where
// the double field disagrees with the sampled signs.
EdgeRoot refine_edge_root(MeshField& field, glm::dvec3 inside, glm::dvec3 outside,
                          float v_in, float v_out, double tolerance);

}  // namespace imp
