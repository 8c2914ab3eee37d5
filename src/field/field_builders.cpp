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

NodeId slab_distance(Graph& g, std::initializer_list<NodeId> q) {
    // The textbook form is min(max q_i, 0) + |max(q, 0)|. Exactly on a face both terms
    // have a kink (max q_i = 0 and |max(q, 0)| = sqrt(0)), and derivatives there would
    // be 0 or 0/0. So the square root is kept away from 0 (the sum never drops below
    // 4e-200, which also keeps sqrt's second derivative finite) and the inside term
    // switches at 1e-100 instead of 0, where the outside term is the constant 2e-100:
    // on a face the inside term is the one that moves, with the face's normal. A slab
    // distance of slab distances (an extruded rectangle) meets q_i = 2e-100 on the
    // inner one's faces: there the outside term moves instead, and the inside term is
    // the constant (ties take the first operand, and constants go second). Either way
    // one term moves with the face's normal. Values move by 3e-100 at most.
    constexpr double kTiny = 1e-100;
    const NodeId zero = g.constant(0.0);
    NodeId largest = kNoNode, sum = zero;
    for (NodeId qi : q) {
        largest = largest == kNoNode ? qi : g.max(largest, qi);
        sum = g.add(sum, g.square(g.max(qi, zero)));
    }
    const NodeId outside = g.sqrt(g.max(sum, g.constant(4.0 * kTiny * kTiny)));
    return g.add(g.min(largest, g.constant(kTiny)), outside);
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
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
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
