#include "field/csg.hpp"

#include <algorithm>
#include <cmath>

#include "base/balanced_reduce.hpp"
#include "field/adopt.hpp"

namespace imp {

namespace {
Shape combined(const Shape& a, NodeId node, Bounds bounds, double growth, const char* kind) {
    Shape s;
    s.graph = a.graph;
    s.node = node;
    s.bounds = bounds;
    s.growth = growth;
    s.kind = kind;
    return s;
}

// Combines a list with a binary operation as a balanced tree, so that the field of
// a long list stays shallow.
template <class Op>
Shape fold(std::span<const Shape> shapes, Op op, const char* name) {
    if (shapes.empty())
        throw ShapeError(std::string(name) + " needs at least one shape");
    return reduce_balanced(shapes, op);
}
}  // namespace

double intersection_growth(double a, double b) { return std::min(a, b) / std::sqrt(2.0); }

std::optional<Bounds> combined_meshing_box(const Shape& a, const Shape& b, Combine how) {
    if (!a.meshing_box && !b.meshing_box) return std::nullopt;
    const Bounds ma = a.meshing_box.value_or(a.bounds), mb = b.meshing_box.value_or(b.bounds);
    Bounds box = how == Combine::Union ? ma.united(mb) : how == Combine::Intersection ? ma.intersected(mb) : ma;
    if (!box.is_bounded() || box.is_empty()) return std::nullopt;
    return box;
}

namespace {
// max(a, b) >= a, so when a's box is the whole intersection box a's own rate holds.
double growth_of_intersection(const Shape& a, const Shape& b, const Bounds& box) {
    auto same = [](const Bounds& u, const Bounds& v) { return u.lo == v.lo && u.hi == v.hi; };
    double g = intersection_growth(a.growth, b.growth);
    if (same(box, a.bounds)) g = std::max(g, a.growth);
    if (same(box, b.bounds)) g = std::max(g, b.growth);
    return g;
}
}  // namespace

Shape shape_union(const Shape& a, const Shape& other) {
    const Shape b = adopt(other, a.graph);
    Shape out = combined(a, a.graph->min(a.node, b.node), a.bounds.united(b.bounds),
                         std::min(a.growth, b.growth), "union");
    out.meshing_box = combined_meshing_box(a, b, Combine::Union);
    return out;
}

Shape shape_intersection(const Shape& a, const Shape& other) {
    const Shape b = adopt(other, a.graph);
    const Bounds box = a.bounds.intersected(b.bounds);
    Shape out = combined(a, a.graph->max(a.node, b.node), box, growth_of_intersection(a, b, box),
                         "intersection");
    out.meshing_box = combined_meshing_box(a, b, Combine::Intersection);
    return out;
}

Shape shape_difference(const Shape& a, const Shape& other) {
    const Shape b = adopt(other, a.graph);
    // Removing material never grows a shape, so a's box still bounds it, and
    // max(a, -b) >= a keeps a's growth rate.
    Shape out = combined(a, a.graph->max(a.node, a.graph->neg(b.node)), a.bounds, a.growth,
                         "difference");
    out.meshing_box = combined_meshing_box(a, b, Combine::Difference);
    return out;
}

Shape shape_complement(const Shape& a) {
    return combined(a, a.graph->neg(a.node), Bounds::everything(), 0.0, "complement");
}

Shape shape_union(std::span<const Shape> shapes) {
    return fold(shapes, [](const Shape& a, const Shape& b) { return shape_union(a, b); },
                "union");
}

Shape shape_intersection(std::span<const Shape> shapes) {
    return fold(shapes, [](const Shape& a, const Shape& b) { return shape_intersection(a, b); },
                "intersection");
}

}  // namespace imp
