#pragma once
// A box around a shape computed from its field by interval arithmetic, tighter than
// the per-op rules of Shape::bounds (which it starts from and never exceeds): a
// sphere minus most of itself gets the box of what is left, and a custom field
// shape(expr), which has no rule box, gets one at all.
//
// Each of the six sides is found by a best-first k-d search: boxes whose interval
// lower bound is > 0 are certainly outside and dropped, and the box reaching furthest
// out along that side is split next. When the furthest box is thin enough, its outer
// face is the answer. Sides the rules leave open are searched out to +-domain; if
// inside-candidate boxes still reach that end, the side stays open (infinite). When
// some side is open, the others are searched again 1000 times further out, and those
// that move with the domain are open too (a paraboloid is open along x, y and +z).

#include <cstddef>

#include "field/shape.hpp"
#include "tape/tape.hpp"

namespace imp {

struct BoundsSearch {
    double domain = 1e6;            // how far out to look along open sides
    double resolution = 1.0 / 128;  // box size, relative to the shape's size, to stop at
    std::size_t max_splits = 4000;  // per side; when spent, the answer is what is known
};

// The box around the field of `tape` within `rule` (the shape's Shape::bounds).
// Conservative: f >= 0 outside the result (within +-domain along open sides). Returns
// Bounds::nothing() (is_empty) when intervals prove f > 0 everywhere: an empty shape.
Bounds tightened_bounds(const Tape& tape, const Bounds& rule, const BoundsSearch& search = {});

}  // namespace imp
