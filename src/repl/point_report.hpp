#pragma once
// What :at prints: one small table of everything imp knows about a shape's field at
// a point. Each row is exact (forward-mode derivatives, no finite differences);
// where a quantity does not exist the row says why instead of printing NaN.
//
//   value                  0
//   gradient               [2, 0, 0]
//   normal                 [1, 0, 0]
//   mean curvature H       1
//   Gaussian curvature K   1
//   principal k1, k2       1, 1

#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "tape/tape.hpp"

namespace imp {

struct PointReport {
    struct Row {
        std::string label;
        std::string text;
    };
    std::vector<Row> rows;
};

// For the field of `tape` (a shape's, compiled) at p.
PointReport point_report(const Tape& tape, glm::dvec3 p);

// The rows with their labels aligned, one per line, each indented by `indent`.
std::string format_point_report(const PointReport& report, std::string_view indent = "  ");

}  // namespace imp
