#include "scenes.hpp"

#include <memory>

#include "field/shapes.hpp"

namespace imp::bench {

namespace {

Bounds cube(double h) { return Bounds::box(glm::dvec3(-h), glm::dvec3(h)); }

}  // namespace

Scene two_spheres() {
    auto g = std::make_shared<Graph>();
    const Shape left = move_shape(make_sphere(g, 1.0), {-0.5, 0.0, 0.0});
    const Shape right = move_shape(make_sphere(g, 1.0), {0.5, 0.0, 0.0});
    return {"two_spheres", shape_union(left, right), cube(2.0)};
}

Scene pierced_part() {
    auto g = std::make_shared<Graph>();
    const Shape rod = make_infinite_cylinder(g, 0.5);
    const Shape rods[] = {rod, rotate_shape(rod, {1, 0, 0}, 90.0), rotate_shape(rod, {0, 1, 0}, 90.0)};
    const Shape body = shape_intersection(make_sphere(g, 1.0), make_box(g, glm::dvec3(1.5)));
    return {"pierced_part", shape_difference(body, shape_union(rods)), cube(1.0)};
}

Scene gyroid_sphere() {
    auto g = std::make_shared<Graph>();
    Graph& gr = *g;
    const NodeId half = gr.constant(0.5);
    const NodeId x = gr.div(gr.x(), half), y = gr.div(gr.y(), half), z = gr.div(gr.z(), half);
    auto sin = [&](NodeId a) { return gr.unary(Op::Sin, a); };
    auto cos = [&](NodeId a) { return gr.unary(Op::Cos, a); };
    const NodeId field = gr.add(gr.add(gr.mul(sin(x), cos(y)), gr.mul(sin(y), cos(z))),
                                gr.mul(sin(z), cos(x)));
    const Shape gyroid = make_field_shape(g, field);
    return {"gyroid_sphere", shape_intersection(make_sphere(g, 3.0), gyroid), cube(5.0)};
}

Scene blended_slab() {
    auto g = std::make_shared<Graph>();
    const Shape slab = move_shape(make_box(g, {4.0, 4.0, 1.0}), {0.0, 0.0, 0.5});
    const Shape ball = move_shape(make_sphere(g, 2.0), {2.0, 2.0, 0.0});
    return {"blended_slab", shape_smooth_union(slab, ball, 0.125), cube(5.0)};
}

}  // namespace imp::bench
