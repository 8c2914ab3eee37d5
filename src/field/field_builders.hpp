#pragma once
// Small helpers for writing fields as graph expressions, shared by the shape files.
// Internal to src/field.

#include <initializer_list>
#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "field/shape.hpp"

namespace imp::build {

// k * a, with the graph's simplifications (k = 1 and k = -1 add no node).
NodeId scaled(Graph& g, double k, NodeId a);

// c . p + k for p = (x, y, z), skipping zero terms.
NodeId linear(Graph& g, glm::dvec3 c, double k);

// sqrt(a^2 + b^2 [+ c^2]).
NodeId length(Graph& g, std::initializer_list<NodeId> parts);

// Like length, but the square root never sees an exact 0: used where whole regions
// have every part 0 (inside a box), so that derivatives there are 0 rather than 0/0.
NodeId length_away_from_zero(Graph& g, std::initializer_list<NodeId> parts);

// A shape value around a finished node.
Shape make_shape(std::shared_ptr<Graph> g, NodeId node, Bounds bounds, double growth,
                 std::string kind);

// Throws ShapeError("<what> must be positive (got v)") unless v > 0 and finite.
void require_positive(double v, const char* what);
void require_finite(double v, const char* what);
void require_finite(glm::dvec3 v, const char* what);

// "1.5", "(1, 0, 2)": numbers as error messages show them.
std::string show(double v);
std::string show(glm::dvec3 v);

}  // namespace imp::build
