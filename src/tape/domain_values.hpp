#pragma once
// The values the scalar evaluators compute; their arithmetic is in
// dual_arithmetic.hpp and interval_arithmetic.hpp.

#include <glm/glm.hpp>

namespace imp {

// A first-order jet: f and grad f at a point.
struct Gradient {
    double value = 0.0;
    glm::dvec3 grad{0.0};
};

// A second-order jet: f, grad f and the (symmetric) Hessian of f at a point.
// Where an op is not differentiable the jet takes one side deterministically: abs at 0
// takes the + side, min/max on a tie take the left operand, floor/ceil/round/mod's
// floor have zero derivatives.
struct Jet {
    double value = 0.0;
    glm::dvec3 grad{0.0};
    glm::dmat3 hess{0.0};
};

struct Interval {
    double lo = 0.0;
    double hi = 0.0;
};

}  // namespace imp
