#pragma once
// When a min, max or abs of a field is tied at a point, so that the point may sit on a
// kink of the field (a crease of a CSG shape): its two branches a and b (for abs(u),
// u and -u) agree there within `tolerance` of distance, to first order,
//   |a - b| <= tolerance |grad a - grad b|,
// that is, the set where a = b passes within `tolerance` of the point. Exactly equal
// values are tied whatever the gradients. Written once for the scalar jet evaluator
// and the batch one, which only nominates points for it (with a wider tolerance).

#include <cmath>

namespace imp {

// `gap` is |grad a - grad b|.
inline bool branches_tied(double a, double b, double gap, double tolerance) {
    return a == b || std::fabs(a - b) <= tolerance * gap;
}

}  // namespace imp
