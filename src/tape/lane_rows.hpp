#pragma once
// One slot of a derivative lane evaluator: kRows rows of kLanes lanes, one after another
// in memory. Row 0 is the value, rows 1 to 3 the partials along x, y and z, and, for
// second order, rows 4 to 9 the six distinct entries of the symmetric Hessian.

#include <cstddef>

namespace imp {

// Hessian entry k of a slot is d2f / dx_i dx_j with i = kHessianRow[k], j = kHessianColumn[k].
inline constexpr int kHessianRow[6] = {0, 0, 0, 1, 1, 2};
inline constexpr int kHessianColumn[6] = {0, 1, 2, 1, 2, 2};

template <class T, std::size_t kLanes>
struct LaneRows {
    T* base;

    T* row(int r) const { return base + r * kLanes; }
    T* v() const { return base; }
    T* g(int axis) const { return base + (1 + axis) * kLanes; }
    T* h(int k) const { return base + (4 + k) * kLanes; }
};

}  // namespace imp
