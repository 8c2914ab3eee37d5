#include "field/blends.hpp"

#include <cmath>
#include <numbers>

#include "field/adopt.hpp"
#include "field/csg.hpp"
#include "field/field_builders.hpp"

namespace imp {

// Both blends are a smooth function of a and b that the textbook forms write with
// min(a, b) and |a - b|. Those two have kinks exactly where a = b, and the blend's
// derivatives there come out right only if the evaluator's choice of branch for min
// and of sign for abs at a tie happen to agree. So each blend is written as
//
//   max(near, far - penalty)
//
// where `near` is a form with no kink at a = b (but less accurate, or overflowing,
// far from it), `far` is the textbook form (exact everywhere, kinked at a = b), and
// `penalty` > 0 near a = b and 0 elsewhere. Mathematically near = far, so the max
// takes `near` strictly around a = b and either one (both correct) elsewhere.

NodeId smooth_min(Graph& g, NodeId a, NodeId b, double k) {
    const NodeId d = g.sub(a, b);
    const NodeId half_sum = g.add(build::scaled(g, 0.5, a), build::scaled(g, 0.5, b));
    // For |a - b| <= k: (a + b)/2 - k/4 - (a - b)^2 / (4k); below min elsewhere.
    const NodeId near = g.sub(g.sub(half_sum, g.constant(k / 4.0)),
                              build::scaled(g, 1.0 / (4.0 * k), g.square(d)));
    const NodeId h = g.max(g.sub(g.constant(1.0), build::scaled(g, 1.0 / k, g.abs(d))),
                           g.constant(0.0));
    // The textbook form would subtract (k/4) h^2; subtracting twice that is the penalty.
    const NodeId far = g.sub(g.min(a, b), build::scaled(g, k / 2.0, g.square(h)));
    return g.max(near, far);
}

NodeId blend_min(Graph& g, NodeId a, NodeId b, double p) {
    const NodeId d = g.sub(a, b);
    const NodeId half_sum = g.add(build::scaled(g, 0.5, a), build::scaled(g, 0.5, b));
    // (a + b)/2 - (1/p) ln(2 cosh(p (a - b) / 2)): smooth, and -infinity (never NaN)
    // once the exponentials overflow.
    const NodeId half_pd = build::scaled(g, p / 2.0, d);
    const NodeId cosh2 = g.add(g.unary(Op::Exp, half_pd), g.unary(Op::Exp, g.neg(half_pd)));
    const NodeId near = g.sub(half_sum, build::scaled(g, 1.0 / p, g.unary(Op::Log, cosh2)));
    // min(a, b) - (1/p) ln(1 + e^(-p |a - b|)): the exponent is never positive.
    const NodeId ad = g.abs(d);
    const NodeId far = g.sub(g.min(a, b),
                             build::scaled(g, 1.0 / p,
                                           g.unary(Op::Log, g.add(g.constant(1.0),
                                                                  g.unary(Op::Exp, build::scaled(g, -p, ad))))));
    // Penalty w (1 - |d|/w)^2 for |d| < w = 4/p, where near cannot overflow.
    const double w = 4.0 / p;
    const NodeId t = g.max(g.sub(g.constant(1.0), build::scaled(g, 1.0 / w, ad)), g.constant(0.0));
    return g.max(near, g.sub(far, build::scaled(g, w, g.square(t))));
}

namespace {

void require_blend_radius(double k) {
    if (!(k >= 0.0) || !std::isfinite(k))
        throw ShapeError("blend radius must be a non-negative number (got " + build::show(k) + ")");
}

Shape blended(const Shape& a, NodeId node, Bounds box, double growth, const char* kind) {
    return build::make_shape(a.graph, node, box, growth, kind);
}

}  // namespace

Shape blended_union(const Shape& a, const Shape& b, NodeId node, double reach, const char* kind) {
    const double growth = std::min(a.growth, b.growth);
    Shape out = blended(a, node, grown_bounds(a.bounds.united(b.bounds), growth, reach), growth, kind);
    if (auto box = combined_meshing_box(a, b, Combine::Union)) out.meshing_box = box->padded(reach);
    return out;
}

Shape shape_smooth_union(const Shape& a, const Shape& other, double k) {
    require_blend_radius(k);
    if (k == 0.0) return shape_union(a, other);
    const Shape b = adopt(other, a.graph);
    return blended_union(a, b, smooth_min(*a.graph, a.node, b.node, k), k / 4.0, "smooth_union");
}

Shape shape_smooth_intersection(const Shape& a, const Shape& other, double k) {
    require_blend_radius(k);
    if (k == 0.0) return shape_intersection(a, other);
    const Shape b = adopt(other, a.graph);
    Graph& g = *a.graph;
    // It is >= max(a, b): inside it lies inside both.
    const Shape sharp = shape_intersection(a, b);
    Shape out = blended(a, g.neg(smooth_min(g, g.neg(a.node), g.neg(b.node), k)), sharp.bounds,
                        sharp.growth, "smooth_intersection");
    out.meshing_box = sharp.meshing_box;
    return out;
}

Shape shape_smooth_difference(const Shape& a, const Shape& other, double k) {
    require_blend_radius(k);
    if (k == 0.0) return shape_difference(a, other);
    const Shape b = adopt(other, a.graph);
    Graph& g = *a.graph;
    Shape out = blended(a, g.neg(smooth_min(g, g.neg(a.node), b.node, k)), a.bounds, a.growth,
                        "smooth_difference");
    out.meshing_box = combined_meshing_box(a, b, Combine::Difference);
    return out;
}

namespace {
void require_sharpness(double p) { build::require_positive(p, "sharpness"); }
}  // namespace

Shape shape_blend_union(const Shape& a, const Shape& other, double p) {
    require_sharpness(p);
    const Shape b = adopt(other, a.graph);
    return blended_union(a, b, blend_min(*a.graph, a.node, b.node, p), std::numbers::ln2 / p,
                         "blend_union");
}

Shape shape_blend_intersection(const Shape& a, const Shape& other, double p) {
    require_sharpness(p);
    const Shape b = adopt(other, a.graph);
    Graph& g = *a.graph;
    const Shape sharp = shape_intersection(a, b);
    Shape out = blended(a, g.neg(blend_min(g, g.neg(a.node), g.neg(b.node), p)), sharp.bounds,
                        sharp.growth, "blend_intersection");
    out.meshing_box = sharp.meshing_box;
    return out;
}

Shape shape_blend_difference(const Shape& a, const Shape& other, double p) {
    require_sharpness(p);
    const Shape b = adopt(other, a.graph);
    Graph& g = *a.graph;
    Shape out = blended(a, g.neg(blend_min(g, g.neg(a.node), b.node, p)), a.bounds, a.growth,
                        "blend_difference");
    out.meshing_box = combined_meshing_box(a, b, Combine::Difference);
    return out;
}

}  // namespace imp
