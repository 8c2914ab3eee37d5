#include "field/primitives.hpp"

#include <algorithm>
#include <cmath>

#include "field/field_builders.hpp"
#include "field/transforms.hpp"

namespace imp {

using build::length;
using build::make_shape;
using build::require_finite;
using build::require_positive;

namespace {

void require_positive_size(glm::dvec3 size, const char* what) {
    for (int i = 0; i < 3; ++i)
        if (!(size[i] > 0.0) || !std::isfinite(size[i]))
            throw ShapeError(std::string(what) + " must have positive, finite sides (got " +
                             build::show(size) + ")");
}

Shape centred(Shape s, glm::dvec3 center) {
    require_finite(center, "centre");
    return center == glm::dvec3(0.0) ? s : move_shape(s, center);
}

// The exact box distance for half-extents h: q = |p| - h per axis.
NodeId box_distance(Graph& g, glm::dvec3 half) {
    return build::slab_distance(g, {g.sub(g.abs(g.x()), g.constant(half.x)),
                                    g.sub(g.abs(g.y()), g.constant(half.y)),
                                    g.sub(g.abs(g.z()), g.constant(half.z))});
}

}  // namespace

Shape make_sphere(std::shared_ptr<Graph> g, double r, glm::dvec3 center) {
    require_positive(r, "radius");
    Graph& gr = *g;
    const NodeId f = gr.sub(length(gr, {gr.x(), gr.y(), gr.z()}), gr.constant(r));
    return centred(make_shape(g, f, Bounds::box(glm::dvec3(-r), glm::dvec3(r)), 1.0, "sphere"),
                   center);
}

Shape make_box(std::shared_ptr<Graph> g, glm::dvec3 size, glm::dvec3 center) {
    require_positive_size(size, "size");
    const glm::dvec3 half = size / 2.0;
    return centred(make_shape(g, box_distance(*g, half), Bounds::box(-half, half), 1.0, "box"),
                   center);
}

Shape make_rounded_box(std::shared_ptr<Graph> g, glm::dvec3 size, double radius,
                       glm::dvec3 center) {
    require_positive_size(size, "size");
    require_finite(radius, "radius");
    const glm::dvec3 half = size / 2.0;
    const double limit = std::min({half.x, half.y, half.z});
    if (radius < 0.0 || radius > limit)
        throw ShapeError("radius must be between 0 and half the shortest side, " +
                         build::show(limit) + " (got " + build::show(radius) + ")");
    // A box shrunk by the radius, then offset outwards by it: exact, since offsetting
    // a distance field by r gives the distance to the r-neighbourhood.
    Graph& gr = *g;
    const NodeId f = gr.sub(box_distance(gr, half - glm::dvec3(radius)), gr.constant(radius));
    return centred(make_shape(g, f, Bounds::box(-half, half), 1.0, "rounded_box"), center);
}

Shape make_infinite_cylinder(std::shared_ptr<Graph> g, double r) {
    require_positive(r, "radius");
    Graph& gr = *g;
    const NodeId f = gr.sub(length(gr, {gr.x(), gr.y()}), gr.constant(r));
    const double inf = std::numeric_limits<double>::infinity();
    return make_shape(g, f, Bounds::box({-r, -r, -inf}, {r, r, inf}), 1.0, "cylinder");
}

Shape make_capped_cylinder(std::shared_ptr<Graph> g, double r, double h) {
    require_positive(r, "radius");
    require_positive(h, "height");
    Graph& gr = *g;
    const NodeId radial = gr.sub(length(gr, {gr.x(), gr.y()}), gr.constant(r));
    const NodeId axial = gr.sub(gr.abs(gr.z()), gr.constant(h / 2.0));
    return make_shape(g, build::slab_distance(gr, {radial, axial}), Bounds::box({-r, -r, -h / 2}, {r, r, h / 2}),
                      1.0, "cylinder");
}

Shape make_capsule(std::shared_ptr<Graph> g, glm::dvec3 a, glm::dvec3 b, double r) {
    require_finite(a, "first end point");
    require_finite(b, "second end point");
    require_positive(r, "radius");
    Graph& gr = *g;
    const glm::dvec3 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    NodeId px = gr.sub(gr.x(), gr.constant(a.x));
    NodeId py = gr.sub(gr.y(), gr.constant(a.y));
    NodeId pz = gr.sub(gr.z(), gr.constant(a.z));
    if (len2 > 0.0) {
        // t: the parameter of the closest point on the segment, clamped to [0, 1].
        const NodeId along = build::linear(gr, ab / len2, -glm::dot(a, ab) / len2);
        const NodeId t = gr.min(gr.max(along, gr.constant(0.0)), gr.constant(1.0));
        px = gr.sub(px, build::scaled(gr, ab.x, t));
        py = gr.sub(py, build::scaled(gr, ab.y, t));
        pz = gr.sub(pz, build::scaled(gr, ab.z, t));
    }
    const NodeId f = gr.sub(length(gr, {px, py, pz}), gr.constant(r));
    const Bounds box = Bounds::box(glm::min(a, b) - glm::dvec3(r), glm::max(a, b) + glm::dvec3(r));
    return make_shape(g, f, box, 1.0, "capsule");
}

Shape make_torus(std::shared_ptr<Graph> g, double R, double r) {
    require_positive(R, "major radius");
    require_positive(r, "minor radius");
    Graph& gr = *g;
    const NodeId ring = gr.sub(length(gr, {gr.x(), gr.y()}), gr.constant(R));
    const NodeId f = gr.sub(length(gr, {ring, gr.z()}), gr.constant(r));
    const double out = R + r;
    return make_shape(g, f, Bounds::box({-out, -out, -r}, {out, out, r}), 1.0, "torus");
}

Shape make_plane(std::shared_ptr<Graph> g, glm::dvec3 normal, double offset) {
    require_finite(normal, "normal");
    require_finite(offset, "offset");
    // Scaled by the largest component first, so that |normal| cannot overflow.
    const double largest = std::max({std::fabs(normal.x), std::fabs(normal.y), std::fabs(normal.z)});
    if (!(largest > 0.0)) throw ShapeError("normal must not be the zero vector");
    const double len = glm::length(normal / largest);
    const glm::dvec3 n = normal / largest / len;
    const double d = offset / largest / len;
    Bounds box = Bounds::everything();
    // Only a plane facing along an axis closes a side of an axis-aligned box.
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        if (n[j] != 0.0 || n[k] != 0.0) continue;
        if (n[i] > 0.0) box.hi[i] = d;
        else box.lo[i] = -d;
    }
    return make_shape(g, build::linear(*g, n, -d), box, 1.0, "plane");
}

}  // namespace imp
