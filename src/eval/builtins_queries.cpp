// Query builtins: a shape's field at a point (value, gradients, normal, curvature)
// and its box. Thin bindings of src/query; where an answer does not exist (no normal
// at a cone's apex) the builtin fails with the query's reason rather than return nan.

#include <cmath>

#include <fmt/format.h>

#include "eval/builtins.hpp"
#include "eval/error.hpp"
#include "field/adopt.hpp"
#include "field/custom.hpp"
#include "query/curvature.hpp"
#include "query/point_queries.hpp"
#include "query/tape_memo.hpp"
#include "query/tighten_bounds.hpp"

namespace imp {

namespace {

// Argument 0: a shape, a profile (as the prism it sweeps along z), or a field (taken
// as the shape it defines).
Shape queried_shape(const Arguments& args, CallContext& ctx) {
    const Value& v = args.get(0);
    if (v.is_shape()) return v.as_shape();
    if (v.is_profile()) return v.as_profile().region;
    if (v.is_field())
        return make_field_shape(ctx.graph_ptr(),
                                copy_subgraph(*v.as_field().graph, v.as_field().node, ctx.graph()));
    args.type_error(0, "shape, profile or field");
}

// Argument 0's tape, compiled once per shape for all of the interpreter's queries.
std::shared_ptr<const Tape> queried_tape(const Arguments& args, CallContext& ctx) {
    return ctx.tapes().tape_for(queried_shape(args, ctx));
}

glm::dvec3 point(const Arguments& args) {
    const glm::dvec3 p = args.vec3(1);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        args.fail(1, fmt::format("`{}` needs a finite point for `p`", args.builtin().name));
    return p;
}

// The optional step `eps`, when given.
std::optional<double> step(const Arguments& args, std::size_t i) {
    if (!args.has(i)) return std::nullopt;
    const double h = args.number(i);
    if (!(h > 0.0) || !std::isfinite(h))
        args.fail(i, fmt::format("`{}` needs a positive number for `eps`, got {}", args.builtin().name,
                                 format_number(h)));
    return h;
}

// The value of a query result (a copy: results are often temporaries), or a script
// error with its reason.
template <class T>
T answer(const QueryResult<T>& r, CallContext& ctx) {
    if (!r) ctx.error(fmt::format("`{}`: {}", ctx.builtin().name, r.why()));
    return *r;
}

}  // namespace

void register_query_builtins(BuiltinRegistry& r) {
    r.add({"value(s, p)", "queries", "The field of s (a shape or a field) at the point p.",
           "value(sphere(1), [2, 0, 0])   # 1", [](const Arguments& args, CallContext& ctx) {
               const auto tape = queried_tape(args, ctx);
               const glm::dvec3 p = point(args);
               const double v = value(*tape, p);
               if (std::isnan(v))
                   ctx.error(fmt::format("`value`: the field is undefined (nan) at {}", describe_point(p)));
               return Value::number(v);
           }});
    r.add({"grad(s, p, eps = exact)", "queries",
           "The gradient of the field at p, in world space. Exact (automatic differentiation) unless eps "
           "is given; with eps: h it is the central difference (f(p + h e_i) - f(p - h e_i)) / 2h, whose "
           "error is O(h^2) (exact for quadrics).",
           "grad(sphere(1), [0, 2, 0])   # [0, 1, 0]", [](const Arguments& args, CallContext& ctx) {
               const auto tape = queried_tape(args, ctx);
               const glm::dvec3 p = point(args);
               const auto h = step(args, 2);
               return Value::vec3(answer(h ? gradient_central(*tape, p, *h) : gradient(*tape, p), ctx));
           }});
    r.add({"grad_forward(s, p, eps)", "queries",
           "The forward-difference gradient (f(p + h e_i) - f(p)) / h with h = eps, as the lab computed "
           "it: its error is O(h), which is why its length changes with eps.",
           "grad_forward(sphere(1), [1, 0, 0], eps: 0.01)", [](const Arguments& args, CallContext& ctx) {
               const auto tape = queried_tape(args, ctx);
               const glm::dvec3 p = point(args);
               const double h = *step(args, 2);
               return Value::vec3(answer(gradient_forward(*tape, p, h), ctx));
           }});
    r.add({"normal(s, p)", "queries",
           "The outward unit normal grad f / |grad f| at p. Fails where the gradient vanishes.",
           "normal(box(2), [1, 0.2, 0])   # [1, 0, 0]", [](const Arguments& args, CallContext& ctx) {
               const auto tape = queried_tape(args, ctx);
               return Value::vec3(answer(normal(*tape, point(args)), ctx));
           }});
    r.add({"curvature(s, p, eps = exact)", "queries",
           "The mean curvature H = 1/2 div(grad f / |grad f|) of the level set through p, from exact "
           "second derivatives: 1/r on a sphere of radius r, positive where the surface is convex. "
           "With eps: h, the discrete version (central differences of the normalised central-difference "
           "gradient, error O(h^2)). Fails where the gradient vanishes (a cone's apex). On a crease (an edge or "
           "corner of CSG) it is the sharper side's.",
           "curvature(sphere(2), [2, 0, 0])   # 0.5", [](const Arguments& args, CallContext& ctx) {
               const auto tape = queried_tape(args, ctx);
               const glm::dvec3 p = point(args);
               if (const auto h = step(args, 2))
                   return Value::number(answer(mean_curvature_discrete(*tape, p, *h), ctx));
               return Value::number(answer(curvatures(*tape, p), ctx).mean);
           }});
    r.add({"gauss_curvature(s, p)", "queries",
           "The Gaussian curvature K = k1 k2 of the level set through p: 1/r^2 on a sphere, 0 on a "
           "cylinder, negative at saddles. Fails where the gradient vanishes.",
           "gauss_curvature(hyperboloid(), [1, 0, 0])   # -1", [](const Arguments& args, CallContext& ctx) {
               const auto tape = queried_tape(args, ctx);
               return Value::number(answer(curvatures(*tape, point(args)), ctx).gauss);
           }});
    r.add({"principal_curvatures(s, p)", "queries",
           "The principal curvatures [k1, k2] at p, k1 >= k2: H +- sqrt(H^2 - K). Fails where the "
           "gradient vanishes.",
           "principal_curvatures(cylinder(0.5), [0.5, 0, 0])   # [2, 0]",
           [](const Arguments& args, CallContext& ctx) {
               const auto tape = queried_tape(args, ctx);
               const Curvatures c = answer(curvatures(*tape, point(args)), ctx);
               return Value::vector({Value::number(c.k1), Value::number(c.k2)});
           }});
    r.add({"bounds(s)", "queries",
           "A conservative box [[min], [max]] around s, computed from its field by interval arithmetic "
           "(starting from the per-operation box rules): nothing of s lies outside it. For an unbounded "
           "shape it is the text \"unbounded (...)\" naming the open sides, as in \"unbounded (x, y, -z)\"; "
           "for an empty one, \"empty\". Open sides are searched out to 1e6.",
           "bounds(sphere(1) - box(2).move(0, 0, 1))", [](const Arguments& args, CallContext& ctx) {
               const Shape s = queried_shape(args, ctx);
               Bounds b = tightened_bounds(*ctx.tapes().tape_for(s), s.bounds);
               if (b.is_empty()) return Value::string("empty");
               if (!args.get(0).is_profile()) {
                   if (!b.is_bounded()) return Value::string("unbounded (" + b.open_axes() + ")");
                   return Value::vector({Value::vec3(b.lo), Value::vec3(b.hi)});
               }
               // A profile's box is [[x0, y0], [x1, y1]]: it has no extent along z.
               b.lo.z = b.hi.z = 0.0;
               if (!b.is_bounded()) return Value::string("unbounded (" + b.open_axes() + ")");
               return Value::vector({Value::vector({Value::number(b.lo.x), Value::number(b.lo.y)}),
                                     Value::vector({Value::number(b.hi.x), Value::number(b.hi.y)})});
           }});
}

}  // namespace imp
