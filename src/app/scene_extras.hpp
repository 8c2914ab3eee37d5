#pragma once
// The lab's visualisations as extra glTF parts beside the surface:
//   gradient_lines   the gradient vector at N vertices, 0.1 |grad f| long (times scale)
//   slice_plane      a plane through the box coloured by the field's value, with
//                    iso-contour bands and a marked zero line (the scalar cut plane)
// Both evaluate the shape's field from its compiled tape.

#include "app/mesh_request.hpp"
#include "export/scene.hpp"
#include "field/shape.hpp"
#include "mesh/mesh.hpp"
#include "tape/tape.hpp"

namespace imp {

// Lines from `count` vertices spread evenly over the mesh (every k-th by index, so
// the choice is deterministic).
LinePart gradient_lines(const Tape& tape, const Mesh& mesh, int count, double scale);

// A plane across `box` at slice.axis = slice.value, sampled on a grid of about
// `cells` squares along its longer side.
TrianglePart slice_plane(const Tape& tape, const Bounds& box, const SliceRequest& slice,
                         int cells = 256);

}  // namespace imp
