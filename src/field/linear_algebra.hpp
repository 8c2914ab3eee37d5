#pragma once
// The little dense linear algebra the shape library needs: eigenvalues of symmetric
// 3x3 matrices (quadric bounds, growth rates) and checked affine inverses (transforms).

#include <glm/glm.hpp>

namespace imp {

// The eigenvalues of a symmetric matrix, smallest first.
glm::dvec3 symmetric_eigenvalues(const glm::dmat3& m);

// The largest stretch |L v| / |v| of a linear map.
double largest_singular_value(const glm::dmat3& m);

// True when m is finite, its last row is (0, 0, 0, 1) and its linear part is
// invertible (relative to its size, so that tiny but regular maps are accepted).
bool is_invertible_affine(const glm::dmat4& m);

// The linear part (upper-left 3x3) of an affine map.
glm::dmat3 linear_part(const glm::dmat4& m);

}  // namespace imp
