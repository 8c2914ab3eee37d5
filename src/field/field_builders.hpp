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

// The exact distance to a box-like solid from the signed distances q_i to its slabs
// (|x| - half-width for a box): outside, the length of the positive q_i; inside, the
// largest q_i. See field_builders.cpp for how it stays differentiable on the surface.
NodeId slab_distance(Graph& g, std::initializer_list<NodeId> q);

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
