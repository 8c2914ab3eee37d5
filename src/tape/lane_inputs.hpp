#pragma once
// The x, y and z rows a lane evaluator reads its coordinates from: one batch of points
// at a time, in the lanes' own number type. Lanes past the batch's end are zero, so
// that full-width lane loops never read uninitialised memory.

#include <algorithm>
#include <array>
#include <cstddef>

namespace imp {

template <class T, std::size_t kLanes>
class LaneInputs {
public:
    // Rows from xs, ys, zs[start, start + count), count <= kLanes.
    void load(const float* xs, const float* ys, const float* zs, std::size_t start,
              std::size_t count) {
        const float* const from[3] = {xs, ys, zs};
        for (int axis = 0; axis < 3; ++axis) {
            T* const to = rows_.data() + axis * kLanes;
            std::copy(from[axis] + start, from[axis] + start + count, to);
            std::fill(to + count, to + kLanes, T{0});
        }
    }

    const T* row(int axis) const { return rows_.data() + axis * kLanes; }

private:
    alignas(64) std::array<T, 3 * kLanes> rows_{};
};

}  // namespace imp
