#include "field/linear_algebra.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace imp {

glm::dvec3 symmetric_eigenvalues(const glm::dmat3& m) {
    // The trigonometric closed form: shift by the mean eigenvalue, scale to unit
    // spread, and read the three roots off cos(phi + 2 pi k / 3).
    const double off = m[0][1] * m[0][1] + m[0][2] * m[0][2] + m[1][2] * m[1][2];
    glm::dvec3 e;
    if (off == 0.0) {
        e = {m[0][0], m[1][1], m[2][2]};
    } else {
        const double q = (m[0][0] + m[1][1] + m[2][2]) / 3.0;
        const double spread = (m[0][0] - q) * (m[0][0] - q) + (m[1][1] - q) * (m[1][1] - q) +
                              (m[2][2] - q) * (m[2][2] - q) + 2.0 * off;
        const double p = std::sqrt(spread / 6.0);
        const glm::dmat3 b = (m - q * glm::dmat3(1.0)) / p;
        const double r = std::clamp(glm::determinant(b) / 2.0, -1.0, 1.0);
        const double phi = std::acos(r) / 3.0;
        const double largest = q + 2.0 * p * std::cos(phi);
        const double smallest = q + 2.0 * p * std::cos(phi + 2.0 * std::numbers::pi / 3.0);
        e = {smallest, 3.0 * q - largest - smallest, largest};
    }
    std::sort(&e[0], &e[0] + 3);
    return e;
}

double largest_singular_value(const glm::dmat3& m) {
    return std::sqrt(std::max(symmetric_eigenvalues(glm::transpose(m) * m)[2], 0.0));
}

glm::dmat3 linear_part(const glm::dmat4& m) { return glm::dmat3(m); }

bool is_invertible_affine(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0) return false;
    const glm::dmat3 l = linear_part(m);
    const double size = largest_singular_value(l);
    return size > 0.0 && std::fabs(glm::determinant(l)) > 1e-12 * size * size * size;
}

}  // namespace imp
