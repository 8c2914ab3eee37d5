#include "tape/common_direction.hpp"

#include <cmath>
#include <vector>

namespace imp {

namespace {

// Unit vectors closer to the boundary than this are on it.
constexpr double kEps = 1e-9;

bool finite(glm::dvec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

bool common_direction(std::span<const glm::dvec3> normals) {
    std::vector<glm::dvec3> units;
    for (glm::dvec3 n : normals) {
        const double l = glm::length(n);
        if (l > 0.0 && finite(n)) units.push_back(n / l);
    }
    const auto inside = [&units](glm::dvec3 d, double slack) {
        const double l = glm::length(d);
        if (!(l > 0.0)) return false;
        for (glm::dvec3 u : units)
            if (!(glm::dot(u, d) > slack * l)) return false;
        return true;
    };
    if (units.empty()) return true;
    glm::dvec3 sum(0.0);
    for (glm::dvec3 u : units) sum += u;
    if (inside(sum, kEps)) return true;
    // Otherwise the closed cone {d : u . d >= 0}, if it has an interior, is spanned by
    // rays along the edges where two of its faces meet (u_i x u_j) or, where all the
    // u lie in one plane with normal c, by rays in that plane across a face (c x u_k),
    // and the sum of its rays lies inside it.
    glm::dvec3 rays(0.0);
    const auto add_if_in_cone = [&](glm::dvec3 r) {
        const double l = glm::length(r);
        if (!(l > kEps)) return;
        for (double sign : {1.0, -1.0})
            if (inside(sign * r / l, -kEps)) rays += sign * r / l;
    };
    for (std::size_t i = 0; i < units.size(); ++i) {
        for (std::size_t j = i + 1; j < units.size(); ++j) {
            const glm::dvec3 c = glm::cross(units[i], units[j]);
            if (!(glm::length(c) > kEps)) continue;
            const glm::dvec3 edge = glm::normalize(c);
            add_if_in_cone(edge);
            for (glm::dvec3 u : units) add_if_in_cone(glm::cross(edge, u));
        }
    }
    return inside(rays, kEps);
}

}  // namespace imp
