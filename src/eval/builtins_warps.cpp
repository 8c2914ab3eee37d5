// Domain operations (twist, bend, taper, repeat, polar_array, symmetric, elongate,
// morph) and profile CSG (round_* and chamfer_* unions, intersections and
// differences, round_edges): thin bindings of field/warps, field/repeats and
// field/profile_csg. Those that leave z alone take profiles as well as shapes.

#include <cmath>

#include <fmt/format.h>

#include "eval/builtins.hpp"
#include "eval/shape_args.hpp"
#include "field/shapes.hpp"

namespace imp {

namespace {

// An axis through the origin: a vector, or one of the coordinate fields x, y, z
// (or -x, -y, -z). Checked here, so that a zero vector is reported at the axis.
glm::dvec3 axis_arg(const Arguments& args, std::size_t i, CallContext& ctx) {
    if (!args.has(i)) return {0, 0, 1};
    const Value& v = args.get(i);
    glm::dvec3 axis;
    if (v.is_field() && v.as_field().graph == ctx.graph_ptr()) {
        const Graph& g = ctx.graph();
        NodeId n = v.as_field().node;
        double sign = 1.0;
        if (g.node(n).op == Op::Neg) {
            n = g.node(n).a;
            sign = -1.0;
        }
        if (n == g.x()) axis = {sign, 0, 0};
        else if (n == g.y()) axis = {0, sign, 0};
        else if (n == g.z()) axis = {0, 0, sign};
        else
            args.fail(i, fmt::format("`{}` needs an axis for `{}`: x, y, z or a vector, got a field other than those",
                                     args.builtin().name, args.builtin().params[i].name));
    } else {
        if (!v.is_vector()) args.type_error(i, "axis (x, y, z or a vector)");
        axis = args.vec3(i);
    }
    if (!std::isfinite(axis.x) || !std::isfinite(axis.y) || !std::isfinite(axis.z) || axis == glm::dvec3(0.0))
        args.fail(i, fmt::format("`{}` needs a finite, non-zero vector for `{}`", args.builtin().name,
                                 args.builtin().params[i].name));
    return axis;
}

// A profile turns only about z, in its own plane.
void require_plane_axis(const Arguments& args, std::size_t i, bool profile, glm::dvec3 axis) {
    if (profile && (axis.x != 0.0 || axis.y != 0.0))
        args.fail(i, fmt::format("`{}` turns a profile only about z, in its plane", args.builtin().name));
}

// A whole number in [lo, hi].
int whole_in(const Arguments& args, std::size_t i, long long lo, long long hi) {
    const long long n = args.integer(i);
    if (n < lo || n > hi)
        args.fail(i, fmt::format("`{}` needs a whole number from {} to {} for `{}`, got {}", args.builtin().name, lo, hi,
                                 args.builtin().params[i].name, n));
    return static_cast<int>(n);
}

// A number (the same along x, y and, for shapes, z) or a vector of 3 numbers (or 2
// for a profile, whose z is 0).
glm::dvec3 per_axis(const Arguments& args, std::size_t i, bool profile) {
    const Value& v = args.get(i);
    if (v.is_number()) {
        const double k = v.as_number();
        return {k, k, profile ? 0.0 : k};
    }
    if (profile && v.is_vector() && v.as_vector().size() == 2 && v.as_vector()[0].is_number() &&
        v.as_vector()[1].is_number())
        return {v.as_vector()[0].as_number(), v.as_vector()[1].as_number(), 0.0};
    if (!v.is_vector()) args.type_error(i, profile ? "number or vector of 2 numbers" : "number or vector of 3 numbers");
    return args.vec3(i);
}

// Copies per axis: one whole number for every repeated axis, or one per axis.
glm::ivec3 counts_arg(const Arguments& args, std::size_t i, bool profile) {
    constexpr int kMostCopies = 1000000;
    const glm::dvec3 c = per_axis(args, i, profile);
    glm::ivec3 out;
    for (int k = 0; k < 3; ++k) {
        if (!(c[k] >= 1.0) || c[k] > kMostCopies || std::floor(c[k]) != c[k])
            args.fail(i, fmt::format("`{}` needs whole numbers from 1 to {} for `{}`, got {}", args.builtin().name,
                                     kMostCopies, args.builtin().params[i].name, format_number(c[k])));
        out[k] = static_cast<int>(c[k]);
    }
    return out;
}

void register_warps(BuiltinRegistry& r) {
    r.add({"twist(s, degrees_per_unit, axis = z)", "transforms",
           "s twisted about `axis` (x, y, z or a vector through the origin): the section at distance h "
           "along the axis is turned counter-clockwise by degrees_per_unit * h, as rotate() turns. Not a "
           "distance away from the axis; gradients and curvature stay exact.",
           "box([1, 1, 4]).twist(30)", [](const Arguments& args, CallContext& ctx) {
               const Shape& s = args.shape(0);
               const double rate = finite_arg(args, 1);
               const glm::dvec3 axis = axis_arg(args, 2, ctx);
               return build_region(args, 2, false, [&] { return twist_shape(s, rate, axis); });
           }});
    r.add({"bend(s, degrees_per_unit)", "transforms",
           "s's x direction bent into arcs about a line parallel to y: the plane z = 0 becomes a cylinder "
           "of radius R = 180 / (pi * degrees_per_unit) around x = 0, z = R, so a part L long along x turns "
           "through L * degrees_per_unit degrees and curls towards +z (towards -z for a negative rate). "
           "Lengths along the plane z = 0 are kept; s must lie within half a turn each way (|x| < pi R) "
           "and below the centre (z < R).",
           "box([6, 1, 0.4]).bend(30)", [](const Arguments& args, CallContext&) {
               const Shape& s = args.shape(0);
               const double rate = finite_arg(args, 1);
               return build_region(args, 1, false, [&] { return bend_shape(s, rate); });
           }});
    r.add({"taper(s, rate)", "transforms",
           "s's sections across z scaled about the z axis by 1 + rate * z: rate -0.1 halves them 5 units "
           "up. The factor is taken at the nearest z within s's own z range, and where it reaches 0 "
           "(z = -1/rate, the apex) the shape ends.",
           "cylinder(1, 4).taper(-0.15)", [](const Arguments& args, CallContext&) {
               const Shape& s = args.shape(0);
               const double rate = finite_arg(args, 1);
               return build_region(args, 1, false, [&] { return taper_shape(s, rate); });
           }});
    r.add({"repeat(s, spacing, count = infinite)", "transforms",
           "Copies of s every `spacing` along each axis (a number for all axes, or [sx, sy, sz] with 0 for "
           "an axis not repeated): without end, or `count` copies per axis (a number, or one per axis) "
           "starting at s and going towards +axis (-axis for a negative spacing). Space is folded into the "
           "cell of the nearest copy, so the field costs one copy (or the few that overlap a cell) however "
           "many there are.",
           "repeat(sphere(0.3), [1, 1, 0], [5, 3, 1])", [](const Arguments& args, CallContext&) {
               const Region s = region_arg(args, 0);
               const glm::dvec3 spacing = per_axis(args, 1, s.profile);
               if (s.profile && spacing.z != 0.0)
                   args.fail(1, "`repeat` repeats a profile only in its plane: give the spacing as [sx, sy]");
               if (!args.has(2)) return build_region(args, 1, s.profile, [&] { return repeat_shape(s.shape, spacing); });
               const glm::ivec3 counts = counts_arg(args, 2, s.profile);
               return build_region(args, 1, s.profile, [&] { return repeat_shape(s.shape, spacing, counts); });
           }});
    r.add({"polar_array(s, n, axis = z)", "transforms",
           "n copies of s turned by multiples of 360/n degrees about `axis` (x, y, z or a vector through "
           "the origin): a bolt circle is polar_array(bolt.move(R, 0, 0), n). The angle is folded into the "
           "sector of the nearest copy, so the field costs one copy however large n is.",
           "polar_array(cylinder(0.2, 1).move(2, 0, 0), 8)", [](const Arguments& args, CallContext& ctx) {
               const Region s = region_arg(args, 0);
               const int n = whole_in(args, 1, 1, 1000000);
               const glm::dvec3 axis = axis_arg(args, 2, ctx);
               require_plane_axis(args, 2, s.profile, axis);
               return build_region(args, 0, s.profile, [&] { return polar_array_shape(s.shape, n, axis); });
           }});
    r.add({"symmetric(s, normal)", "transforms",
           "The half of s on the side `normal` points to, and its mirror image in the plane through the "
           "origin perpendicular to normal (x, y, z or a vector): symmetric(s, x) keeps x >= 0 and "
           "mirrors it to x < 0.",
           "sphere(0.5).move(1, 0, 0).symmetric(x)", [](const Arguments& args, CallContext& ctx) {
               const Region s = region_arg(args, 0);
               const glm::dvec3 n = axis_arg(args, 1, ctx);
               return build_region(args, 1, s.profile, [&] { return symmetric_shape(s.shape, n); });
           }});
    r.add({"elongate(s, lengths)", "transforms",
           "s cut at the planes x = 0, y = 0 and z = 0, its parts moved apart by `lengths` (a number for "
           "all axes or [lx, ly, lz], each >= 0) and the gaps filled with the cut's section: "
           "elongate(sphere(1), [2, 0, 0]) is a capsule 4 long.",
           "elongate(sphere(0.5), [1, 0, 0])", [](const Arguments& args, CallContext&) {
               const Region s = region_arg(args, 0);
               const glm::dvec3 lengths = per_axis(args, 1, s.profile);
               return build_region(args, 1, s.profile, [&] { return elongate_shape(s.shape, lengths); });
           }});
    r.add({"morph(a, b, t)", "operators",
           "The linear blend (1 - t) a + t b of two fields: a at t = 0, b at t = 1, in between a shape "
           "between the two. Not a distance even where both are.",
           "morph(sphere(1), box(1.6), 0.5)", [](const Arguments& args, CallContext&) {
               const auto regions = region_pair(args, 0, 1);   // Clang 14 cannot capture bindings
               const Region& a = regions.first;
               const Region& b = regions.second;
               const double t = finite_arg(args, 2);
               return build_region(args, 2, a.profile, [&] { return morph_shapes(a.shape, b.shape, t); });
           }});
}

void register_profile_csg(BuiltinRegistry& r) {
    struct ProfileOp {
        const char* signature;
        const char* doc;
        const char* example;
        Shape (*op)(const Shape&, const Shape&, double);
    };
    const ProfileOp ops[] = {
        {"round_union(a, b, r)",
         "The union with the crease filled by a quarter circle of radius r (where the surfaces meet at right "
         "angles): max(min(a, b), r) - |(max(r - a, 0), max(r - b, 0))|. Where either field is at least r it "
         "is min(a, b); r = 0 is the sharp union.",
         "round_union(box([2, 2, 0.5]), cylinder(0.4, 2), 0.2)", shape_round_union},
        {"round_intersection(a, b, r)",
         "The intersection with its edge rounded by a quarter circle of radius r: min(max(a, b), -r) + "
         "|(max(r + a, 0), max(r + b, 0))|.",
         "round_intersection(box(2), sphere(1.3), 0.2)", shape_round_intersection},
        {"round_difference(a, b, r)", "a minus b with the cut edge rounded by radius r: round_intersection(a, -b, r).",
         "round_difference(box(2), cylinder(0.5), 0.15)", shape_round_difference},
        {"chamfer_union(a, b, r)",
         "The union with a 45-degree chamfer in the crease, reaching r along each surface (where they meet "
         "at right angles): min(a, b, (a + b - r) / sqrt(2)).",
         "chamfer_union(box([2, 2, 0.5]), cylinder(0.4, 2), 0.2)", shape_chamfer_union},
        {"chamfer_intersection(a, b, r)",
         "The intersection with its edge cut at 45 degrees, r along each surface: max(a, b, (a + b + r) / "
         "sqrt(2)).",
         "chamfer_intersection(box(2), sphere(1.3), 0.2)", shape_chamfer_intersection},
        {"chamfer_difference(a, b, r)", "a minus b with the cut edge chamfered: chamfer_intersection(a, -b, r).",
         "chamfer_difference(box(2), cylinder(0.5), 0.15)", shape_chamfer_difference},
    };
    for (const ProfileOp& o : ops) {
        r.add({o.signature, "operators", o.doc, o.example, [o](const Arguments& args, CallContext&) {
                   const auto regions = region_pair(args, 0, 1);   // Clang 14 cannot capture bindings
                   const Region& a = regions.first;
                   const Region& b = regions.second;
                   const double radius = args.number(2);
                   if (!(radius >= 0.0) || !std::isfinite(radius))
                       args.fail(2, fmt::format("`{}` needs a non-negative number for `r`, got {}", args.builtin().name,
                                                format_number(radius)));
                   return build_region(args, 2, a.profile, [&] { return o.op(a.shape, b.shape, radius); });
               }});
    }
    r.add({"round_edges(s, r)", "operators",
           "Every convex edge and corner of s rounded with radius r, where s is a distance: the offset f - r, "
           "so faces move out by r too. Build s smaller by r to keep its size: round_edges(box(2 - 2 * r), r) "
           "is rounded_box(2, r).",
           "round_edges(box([1.6, 1.6, 0.6]), 0.2)", [](const Arguments& args, CallContext&) {
               const Region s = region_arg(args, 0);
               const double radius = positive_arg(args, 1);
               return build_region(args, 1, s.profile, [&] { return round_edges_shape(s.shape, radius); });
           }});
}

}  // namespace

void register_warp_builtins(BuiltinRegistry& registry) {
    register_warps(registry);
    register_profile_csg(registry);
}

}  // namespace imp
