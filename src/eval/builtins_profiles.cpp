// 2D profiles and how they become solids: circle, rect, rounded_rect, polygon,
// extrude and revolve (field/profiles.hpp). Profiles combine with | & - and take the
// operations that leave z alone (see eval/shape_args.hpp).

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "eval/builtins.hpp"
#include "eval/shape_args.hpp"
#include "field/profiles.hpp"

namespace imp {

namespace {

std::optional<glm::dvec2> to_vec2(const Value& v) {
    if (!v.is_vector() || v.as_vector().size() != 2) return std::nullopt;
    const auto& items = v.as_vector();
    if (!items[0].is_number() || !items[1].is_number()) return std::nullopt;
    return glm::dvec2(items[0].as_number(), items[1].as_number());
}

// A point of the plane: a vector of 2 numbers.
glm::dvec2 vec2_arg(const Arguments& args, std::size_t i, glm::dvec2 fallback) {
    if (!args.has(i)) return fallback;
    const Value& v = args.get(i);
    const auto p = to_vec2(v);
    if (!p && v.is_vector())
        args.fail(i, fmt::format("`{}` expects a point [x, y] for `{}`, got a vector of {} {}", args.builtin().name,
                                 args.builtin().params[i].name, v.as_vector().size(),
                                 v.as_vector().size() == 1 ? "value" : "values"));
    if (!p) args.type_error(i, "point [x, y]");
    return *p;
}

// A number k (meaning [k, k]) or a vector of 2 numbers.
glm::dvec2 size_arg(const Arguments& args, std::size_t i) {
    const Value& v = args.get(i);
    if (v.is_number()) return glm::dvec2(v.as_number());
    const auto p = to_vec2(v);
    if (!p) args.type_error(i, "number or vector of 2 numbers");
    return *p;
}

const Profile& profile_arg(const Arguments& args, std::size_t i) {
    const Value& v = args.get(i);
    if (!v.is_profile())
        args.fail(i, fmt::format("`{}` expects a profile for `{}` (circle, rect, polygon, ...), got {}",
                                 args.builtin().name, args.builtin().params[i].name, v.type_name()));
    return v.as_profile();
}

template <class F>
Value build_profile(const Arguments& args, std::size_t i, F&& make) {
    return Value::profile(shape_call(args, i, make));
}

template <class F>
Value build_solid(const Arguments& args, std::size_t i, F&& make) {
    return Value::shape(shape_call(args, i, make));
}

std::vector<glm::dvec2> polygon_points(const Arguments& args, std::size_t i) {
    const Value& v = args.get(i);
    if (!v.is_vector()) args.type_error(i, "vector of points [x, y]");
    std::vector<glm::dvec2> points;
    const auto& items = v.as_vector();
    for (std::size_t k = 0; k < items.size(); ++k) {
        const auto p = to_vec2(items[k]);
        if (!p)
            args.fail(i, fmt::format("`polygon` needs points of 2 numbers [x, y] in `{}`; item {} is {}",
                                     args.builtin().params[i].name, k + 1, format_value(items[k])));
        points.push_back(*p);
    }
    return points;
}

}  // namespace

void register_profile_builtins(BuiltinRegistry& r) {
    r.add({"circle(r, center = [0, 0])", "profiles",
           "A disc of radius r in the xy plane: |p - center| - r, the exact signed distance.",
           "circle(0.5, [1, 0])", [](const Arguments& args, CallContext& ctx) {
               const double radius = positive_arg(args, 0);
               const glm::dvec2 c = vec2_arg(args, 1, glm::dvec2(0.0));
               return build_profile(args, 1, [&] { return make_circle(ctx.graph_ptr(), radius, c); });
           }});
    r.add({"rect(size, center = [0, 0])", "profiles",
           "An axis-aligned rectangle with side lengths `size` (a number for a square, or [sx, sy]). Exact "
           "signed distance.",
           "rect([2, 1])", [](const Arguments& args, CallContext& ctx) {
               const glm::dvec2 size = size_arg(args, 0);
               const glm::dvec2 c = vec2_arg(args, 1, glm::dvec2(0.0));
               return build_profile(args, 0, [&] { return make_rect(ctx.graph_ptr(), size, c); });
           }});
    r.add({"rounded_rect(size, radius, center = [0, 0])", "profiles",
           "A rectangle of the same outer size as rect(size) with its corners rounded by `radius` (0 up to "
           "half the shorter side). Exact signed distance.",
           "rounded_rect([2, 1], 0.2)", [](const Arguments& args, CallContext& ctx) {
               const glm::dvec2 size = size_arg(args, 0);
               const double radius = args.number(1);
               const glm::dvec2 c = vec2_arg(args, 2, glm::dvec2(0.0));
               return build_profile(args, 1, [&] { return make_rounded_rect(ctx.graph_ptr(), size, radius, c); });
           }});
    r.add({"polygon(points)", "profiles",
           "The polygon through `points` ([[x, y], ...], at least 3, in either order round it, closed "
           "automatically). It must be simple: no edge may cross or touch another. The field is the exact "
           "signed distance (to the nearest edge, negative inside).",
           "polygon([[0, 0], [2, 0], [1, 1.5]])", [](const Arguments& args, CallContext& ctx) {
               const std::vector<glm::dvec2> points = polygon_points(args, 0);
               return build_profile(args, 0, [&] { return make_polygon(ctx.graph_ptr(), points); });
           }});
    r.add({"extrude(profile, height, twist = 0, scale = 1)", "profiles",
           "The solid swept by the profile from z = 0 to z = height. With `twist` the section turns "
           "counter-clockwise by that many degrees over the height, and with `scale` it is scaled about the "
           "z axis by that factor at the top (0 makes a point), both in proportion to z. Straight, it keeps "
           "the profile's exact distance; twisted or scaled it is not a distance.",
           "extrude(rect([1, 0.5]), 2, twist: 90)", [](const Arguments& args, CallContext&) {
               const Profile& p = profile_arg(args, 0);
               const double height = positive_arg(args, 1);
               const double twist = args.has(2) ? finite_arg(args, 2) : 0.0;
               const double scale = args.has(3) ? args.number(3) : 1.0;
               return build_solid(args, args.has(3) ? 3 : 1, [&] { return extrude_profile(p, height, twist, scale); });
           }});
    r.add({"revolve(profile)", "profiles",
           "The solid swept by the profile's part at x >= 0 turning about the z axis: the profile's x is the "
           "distance from the axis and its y the height z, so revolve(circle(0.25, [1, 0])) is torus(1, "
           "0.25). Exact signed distance when the profile lies in x > 0 or is symmetric about x = 0 (an edge "
           "on the axis reads as surface inside).",
           "revolve(rect([0.5, 2], [1, 0]))", [](const Arguments& args, CallContext&) {
               const Profile& p = profile_arg(args, 0);
               return build_solid(args, 0, [&] { return revolve_profile(p); });
           }});
}

}  // namespace imp
