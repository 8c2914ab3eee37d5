#pragma once
// Curvature at many points at once, in parallel (one Jet evaluator per worker):
// what the mesher's colour stage calls with its vertices. Entry i is empty where
// curvature is undefined at points[i] (a vanishing gradient), never NaN.

#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "field/shape.hpp"
#include "query/curvature.hpp"

namespace imp {

std::vector<std::optional<Curvatures>> curvatures_at(const Shape& s,
                                                     std::span<const glm::dvec3> points);
std::vector<std::optional<Curvatures>> curvatures_at(const Shape& s,
                                                     std::span<const glm::vec3> points);

}  // namespace imp
