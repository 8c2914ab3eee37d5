#pragma once
// Repetition by folding space: instead of a union of copies (a tape that grows with
// their number), the point is moved into the cell or sector of its nearest copy, so
// the tape holds one copy (or the few neighbours that overlap a cell) however many
// there are, and a box around one copy is bounded and simplified like s itself.
//
//   repeat        copies of s every spacing[i] along each axis with spacing[i] != 0:
//                 without end (mod), or count[i] of them, the first where s is (round,
//                 clamped to the copies there are)
//   polar_array   n copies of s turned by multiples of 360/n degrees about an axis
//                 (atan2, round, and the point turned back by the copy's angle)
//
// Cells are centred on s's box, so s need not sit at the origin. Where s is wider
// than the spacing (or than a sector) the neighbours that reach into the cell are
// folded too, and all are combined with min, so overlapping copies still unite. The
// folded field is bounded below by (a multiple of) the distance to a region that holds
// every copy, which settles boxes outside it whose cell is uncertain.

#include <glm/glm.hpp>

#include "field/shape.hpp"

namespace imp {

// Every spacing finite; at least one non-zero. Open (infinite) along repeated axes.
Shape repeat_shape(const Shape& s, glm::dvec3 spacing);

// counts[i] >= 1 copies along axis i, at s + k spacing[i] for k = 0 .. counts[i] - 1
// (a negative spacing repeats towards -axis); axes with spacing 0 are not repeated.
Shape repeat_shape(const Shape& s, glm::dvec3 spacing, glm::ivec3 counts);

// n >= 1 copies, the k-th turned counter-clockwise by 360 k / n degrees about `axis`
// (through the origin).
Shape polar_array_shape(const Shape& s, int n, glm::dvec3 axis = {0, 0, 1});

// More copies than this reach into one cell (or sector) only when the shape is much
// wider than its spacing; repeat and polar_array refuse such shapes.
inline constexpr int kMaxOverlappingCopies = 64;

}  // namespace imp
