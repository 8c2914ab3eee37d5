#pragma once
// Curvature at mesh vertices, for colouring: float jets evaluated in batches on all
// cores, turned into curvatures by the query library's formulas. Float is plenty for
// a colour, and for the float curvature a file stores; point queries keep doubles.

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "query/curvature.hpp"
#include "tape/tape.hpp"

namespace imp {

// Entry i is the chosen curvature at points[i], NaN where it is undefined there (the
// gradient vanishes or is not finite, or there are no second derivatives). `threads`
// as MeshOptions::threads (0: all cores).
std::vector<double> vertex_curvatures(const Tape& tape, std::span<const glm::vec3> points,
                                      CurvatureKind kind, int threads = 0);

}  // namespace imp
