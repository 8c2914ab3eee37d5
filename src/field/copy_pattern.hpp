#pragma once
// Copies of one shape that stay apart: polar_array and finite repeat, where no copy
// reaches into another's cell or sector. The folded field is then exactly the union of
// the copies, each the first moved by a rigid map, so a mesher may mesh the first
// copy once and place it, instead of meshing every copy's surface anew.
//
// The promise is kept by the cells: each copy lies in its own open cell (a slab of the
// repeat, a wedge of the polar array), the cells are the first's images under the
// same maps, and they do not overlap. What is meshed of the first copy must lie inside
// its cell (first_cell_holds) for the placed copies to stay apart.

#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "field/shape.hpp"

namespace imp {

struct CopyPattern {
    // The field the copies make: the pattern speaks for a shape only while that
    // shape's node is this one (on the graph `first` lives on).
    NodeId whole = kNoNode;
    Shape first;
    // Rigid maps (rotation and translation) from the first copy to each copy, the
    // identity first.
    std::vector<glm::dmat4> placements;

    // The first copy's cell, in a frame of its own: a wedge about z (|angle - mid| <
    // half_angle, off the axis) or a box (open sides unbounded).
    enum class Cell { wedge, box };
    Cell cell = Cell::box;
    glm::dmat4 to_cell_frame{1.0};   // world to the cell's frame
    double mid = 0.0, half_angle = 0.0;
    Bounds box;

    // Whether p (world) lies inside the first copy's cell, by more than `margin` (a
    // distance in the world).
    bool first_cell_holds(glm::dvec3 p, double margin) const;
};

// The pattern `s` is made of, if s is such a union of copies apart.
const CopyPattern* copies_apart(const Shape& s);

// The pattern carried through the affine map m (object to world), for the shape of
// node `moved_whole` that m made of it: its first copy moved by m and its placements
// conjugated by m. None unless they stay rigid (m a similarity: a rotation, mirror,
// uniform scale or move).
std::shared_ptr<const CopyPattern> moved_pattern(const CopyPattern& pattern, const glm::dmat4& m,
                                                 NodeId moved_whole);

}  // namespace imp
