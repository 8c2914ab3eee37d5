#include "field/custom.hpp"

#include <numbers>

#include "field/field_builders.hpp"

namespace imp {

Shape make_field_shape(std::shared_ptr<Graph> g, NodeId node) {
    if (node >= g->size()) throw ShapeError("the field is not a node of this graph");
    return build::make_shape(std::move(g), node, Bounds::everything(), 0.0, "shape");
}

Shape make_gyroid(std::shared_ptr<Graph> g, double period, double thickness) {
    build::require_positive(period, "period");
    build::require_positive(thickness, "thickness");
    Graph& gr = *g;
    const double s = 2.0 * std::numbers::pi / period;
    const NodeId x = build::scaled(gr, s, gr.x());
    const NodeId y = build::scaled(gr, s, gr.y());
    const NodeId z = build::scaled(gr, s, gr.z());
    auto sin = [&](NodeId a) { return gr.unary(Op::Sin, a); };
    auto cos = [&](NodeId a) { return gr.unary(Op::Cos, a); };
    const NodeId field = gr.add(gr.add(gr.mul(sin(x), cos(y)), gr.mul(sin(y), cos(z))),
                                gr.mul(sin(z), cos(x)));
    const NodeId f = gr.sub(build::scaled(gr, 1.0 / s, gr.abs(field)), gr.constant(thickness / 2.0));
    return build::make_shape(g, f, Bounds::everything(), 0.0, "gyroid");
}

}  // namespace imp
