#include "field/csg.hpp"

namespace imp {

namespace {
Shape combined(const Shape& a, NodeId node, Bounds bounds, const char* kind) {
    Shape s;
    s.graph = a.graph;
    s.node = node;
    s.bounds = bounds;
    s.kind = kind;
    return s;
}
}  // namespace

Shape shape_union(const Shape& a, const Shape& b) {
    return combined(a, a.graph->min(a.node, b.node), a.bounds.united(b.bounds), "union");
}

Shape shape_intersection(const Shape& a, const Shape& b) {
    return combined(a, a.graph->max(a.node, b.node), a.bounds.intersected(b.bounds),
                    "intersection");
}

Shape shape_difference(const Shape& a, const Shape& b) {
    // Removing material never grows a shape, so a's box still bounds it.
    return combined(a, a.graph->max(a.node, a.graph->neg(b.node)), a.bounds, "difference");
}

Shape shape_complement(const Shape& a) {
    return combined(a, a.graph->neg(a.node), Bounds::everything(), "complement");
}

}  // namespace imp
