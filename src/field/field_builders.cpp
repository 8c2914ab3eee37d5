#include "field/field_builders.hpp"

#include <cmath>
#include <sstream>

namespace imp::build {

NodeId scaled(Graph& g, double k, NodeId a) { return g.mul(g.constant(k), a); }

NodeId linear(Graph& g, glm::dvec3 c, double k) {
    NodeId sum = g.constant(k);
    const NodeId axes[] = {g.x(), g.y(), g.z()};
    for (int i = 0; i < 3; ++i)
        if (c[i] != 0.0) sum = g.add(sum, scaled(g, c[i], axes[i]));
    return sum;
}

namespace {
NodeId sum_of_squares(Graph& g, std::initializer_list<NodeId> parts) {
    NodeId sum = g.constant(0.0);
    for (NodeId p : parts) sum = g.add(sum, g.square(p));
    return sum;
}
}  // namespace

NodeId length(Graph& g, std::initializer_list<NodeId> parts) {
    return g.sqrt(sum_of_squares(g, parts));
}

NodeId length_away_from_zero(Graph& g, std::initializer_list<NodeId> parts) {
    // 1e-200 moves the value by 1e-100 at most, far below any tolerance, and keeps
    // sqrt's second derivative at it (-1/(4 u^1.5)) finite, so that 0 times it is 0.
    return g.sqrt(g.max(sum_of_squares(g, parts), g.constant(1e-200)));
}

Shape make_shape(std::shared_ptr<Graph> g, NodeId node, Bounds bounds, double growth,
                 std::string kind) {
    Shape s;
    s.graph = std::move(g);
    s.node = node;
    s.bounds = bounds;
    s.growth = growth;
    s.kind = std::move(kind);
    return s;
}

std::string show(double v) {
    std::ostringstream out;
    out.precision(12);
    out << v;
    return out.str();
}

std::string show(glm::dvec3 v) {
    return "(" + show(v.x) + ", " + show(v.y) + ", " + show(v.z) + ")";
}

void require_positive(double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v))
        throw ShapeError(std::string(what) + " must be a positive number (got " + show(v) + ")");
}

void require_finite(double v, const char* what) {
    if (!std::isfinite(v))
        throw ShapeError(std::string(what) + " must be a finite number (got " + show(v) + ")");
}

void require_finite(glm::dvec3 v, const char* what) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw ShapeError(std::string(what) + " must be finite (got " + show(v) + ")");
}

}  // namespace imp::build
