#pragma once
// Point queries on a shape's field, given as its compiled tape (tape_memo.hpp keeps
// tapes for repeated queries), in double precision: the value, the exact gradient
// (forward-mode AD), the lab's discrete gradients, and the unit normal.
// Where an answer does not exist (the field is not differentiable there, or its
// gradient vanishes) the result says why instead of holding NaN.

#include <string>

#include <glm/glm.hpp>

#include "query/query_result.hpp"
#include "tape/tape.hpp"

namespace imp {

// |grad f| at or below this counts as vanishing: no normal, no curvature.
inline constexpr double kVanishingGradient = 1e-12;

// f(p); NaN only where the field itself is undefined (sqrt of a negative number).
double value(const Tape& tape, glm::dvec3 p);

// The exact gradient, in world space.
QueryResult<glm::dvec3> gradient(const Tape& tape, glm::dvec3 p);

// (f(p + h e_i) - f(p - h e_i)) / (2h): error O(h^2), exact for quadrics.
// Throws QueryError unless h > 0.
QueryResult<glm::dvec3> gradient_central(const Tape& tape, glm::dvec3 p, double h);

// (f(p + h e_i) - f(p)) / h: error O(h). Throws QueryError unless h > 0.
QueryResult<glm::dvec3> gradient_forward(const Tape& tape, glm::dvec3 p, double h);

// grad f / |grad f|, the outward normal.
QueryResult<glm::dvec3> normal(const Tape& tape, glm::dvec3 p);

// "(1, 0, 2.5)": points as query messages show them.
std::string describe_point(glm::dvec3 p);

// Throws QueryError unless h is a positive, finite step size.
void require_step(double h);

}  // namespace imp
