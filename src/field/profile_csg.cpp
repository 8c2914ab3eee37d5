#include "field/profile_csg.hpp"

#include <cmath>
#include <numbers>

#include "field/adopt.hpp"
#include "field/blends.hpp"
#include "field/csg.hpp"
#include "field/field_builders.hpp"
#include "field/offsets.hpp"

namespace imp {

namespace {

void require_profile_size(double r) {
    if (!(r >= 0.0) || !std::isfinite(r))
        throw ShapeError("radius must be a non-negative number (got " + build::show(r) + ")");
}

// |(u, v)| for u, v >= 0, with the square root kept away from 0 (as in
// slab_distance), so that where both vanish the derivatives are 0, not 0/0.
NodeId guarded_length(Graph& g, NodeId u, NodeId v) {
    constexpr double kTiny = 1e-100;
    return g.sqrt(g.max(g.add(g.square(u), g.square(v)), g.constant(kTiny * kTiny)));
}

NodeId round_min(Graph& g, NodeId a, NodeId b, double r) {
    const NodeId rr = g.constant(r), zero = g.constant(0.0);
    const NodeId u = g.max(g.sub(rr, a), zero), v = g.max(g.sub(rr, b), zero);
    return g.sub(g.max(g.min(a, b), rr), guarded_length(g, u, v));
}

NodeId round_max(Graph& g, NodeId a, NodeId b, double r) {
    const NodeId rr = g.constant(r), zero = g.constant(0.0);
    const NodeId u = g.max(g.add(a, rr), zero), v = g.max(g.add(b, rr), zero);
    return g.add(g.min(g.max(a, b), g.constant(-r)), guarded_length(g, u, v));
}

NodeId chamfer_min(Graph& g, NodeId a, NodeId b, double r) {
    const NodeId cut = build::scaled(g, std::numbers::sqrt2 / 2.0, g.sub(g.add(a, b), g.constant(r)));
    return g.min(g.min(a, b), cut);
}

NodeId chamfer_max(Graph& g, NodeId a, NodeId b, double r) {
    const NodeId cut = build::scaled(g, std::numbers::sqrt2 / 2.0, g.add(g.add(a, b), g.constant(r)));
    return g.max(g.max(a, b), cut);
}

// One of the six: the field of the profile, and the box that holds for it. Where
// a, b >= 0 (outside both boxes) the round union is at least min(a, b) - (sqrt 2 - 1) r
// (its lowest point, at a = b = 0) and the chamfer min(a, b) - r / sqrt 2; the
// intersections are >= max(a, b) and the differences >= max(a, -b) >= a, so the sharp
// operation's box holds for them.
Shape profiled(const Shape& a, const Shape& other, double r, Combine how, bool round, const char* kind) {
    require_profile_size(r);
    if (r == 0.0)
        return how == Combine::Union ? shape_union(a, other)
               : how == Combine::Intersection ? shape_intersection(a, other)
                                                : shape_difference(a, other);
    const Shape b = adopt(other, a.graph);
    Graph& g = *a.graph;
    if (how == Combine::Union) {
        const NodeId node = round ? round_min(g, a.node, b.node, r) : chamfer_min(g, a.node, b.node, r);
        return blended_union(a, b, node, round ? (std::numbers::sqrt2 - 1.0) * r : r / std::numbers::sqrt2, kind);
    }
    const NodeId second = how == Combine::Difference ? g.neg(b.node) : b.node;
    Shape out = how == Combine::Intersection ? shape_intersection(a, b) : shape_difference(a, b);
    out.node = round ? round_max(g, a.node, second, r) : chamfer_max(g, a.node, second, r);
    out.kind = kind;
    return out;
}

}  // namespace

Shape shape_round_union(const Shape& a, const Shape& b, double r) {
    return profiled(a, b, r, Combine::Union, true, "round_union");
}
Shape shape_chamfer_union(const Shape& a, const Shape& b, double r) {
    return profiled(a, b, r, Combine::Union, false, "chamfer_union");
}
Shape shape_round_intersection(const Shape& a, const Shape& b, double r) {
    return profiled(a, b, r, Combine::Intersection, true, "round_intersection");
}
Shape shape_chamfer_intersection(const Shape& a, const Shape& b, double r) {
    return profiled(a, b, r, Combine::Intersection, false, "chamfer_intersection");
}
Shape shape_round_difference(const Shape& a, const Shape& b, double r) {
    return profiled(a, b, r, Combine::Difference, true, "round_difference");
}
Shape shape_chamfer_difference(const Shape& a, const Shape& b, double r) {
    return profiled(a, b, r, Combine::Difference, false, "chamfer_difference");
}

Shape round_edges_shape(const Shape& s, double r) {
    build::require_positive(r, "radius");
    Shape out = offset_shape(s, r);
    out.kind = "round_edges";
    return out;
}

}  // namespace imp
