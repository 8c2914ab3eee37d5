// Shape builtins: primitives, quadrics, custom fields, CSG, blends, offsets and
// transforms. Each is a thin binding of the shape library (src/field): it reads and
// checks the arguments, calls the library, and turns the library's complaints
// (ShapeError) into script errors that name the builtin and the argument.

#include <array>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "eval/builtins.hpp"
#include "eval/error.hpp"
#include "eval/shape_args.hpp"
#include "field/shapes.hpp"

namespace imp {

namespace {

// Runs a library call; a ShapeError becomes a script error at argument i.
template <class F>
Value build(const Arguments& args, std::size_t i, F&& make) {
    return Value::shape(shape_call(args, i, make));
}

// A number k (meaning [k, k, k]) or a 3-vector.
glm::dvec3 number_or_vec3(const Arguments& args, std::size_t i) {
    const Value& v = args.get(i);
    if (v.is_number()) return glm::dvec3(v.as_number());
    if (v.is_vector()) return args.vec3(i);
    args.type_error(i, "number or vector of 3 numbers");
}

// A vector of `rows` rows of 4 numbers, as written (row by row).
std::vector<std::array<double, 4>> matrix_rows(const Arguments& args, std::size_t i, const Value& v) {
    std::vector<std::array<double, 4>> rows;
    for (const Value& row : v.as_vector()) {
        if (!row.is_vector() || row.as_vector().size() != 4)
            args.fail(i, fmt::format("`{}` needs rows of 4 numbers for `{}`", args.builtin().name,
                                     args.builtin().params[i].name));
        std::array<double, 4> r{};
        for (std::size_t c = 0; c < 4; ++c) {
            const Value& item = row.as_vector()[c];
            if (!item.is_number())
                args.fail(i, fmt::format("`{}` needs numbers in `{}`, got {}", args.builtin().name,
                                         args.builtin().params[i].name, item.type_name()));
            r[c] = item.as_number();
        }
        rows.push_back(r);
    }
    return rows;
}

// Four rows of four numbers as a glm matrix (glm is indexed [column][row]).
glm::dmat4 matrix4(const Arguments& args, std::size_t i, const Value& v) {
    const auto rows = matrix_rows(args, i, v);
    if (rows.size() != 4)
        args.fail(i, fmt::format("`{}` needs a 4x4 matrix (4 rows of 4 numbers) for `{}`, got {} rows",
                                 args.builtin().name, args.builtin().params[i].name, rows.size()));
    glm::dmat4 m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m[c][r] = rows[r][c];
    return m;
}

// A vector argument: 3 numbers, or for a profile also 2 (the third is then `third`).
glm::dvec3 vector_for(const Arguments& args, std::size_t i, bool profile, double third) {
    const Value& v = args.get(i);
    if (profile && v.is_vector() && v.as_vector().size() == 2 && v.as_vector()[0].is_number() &&
        v.as_vector()[1].is_number())
        return {v.as_vector()[0].as_number(), v.as_vector()[1].as_number(), third};
    return args.vec3(i);
}

void register_primitives(BuiltinRegistry& r) {
    r.add({"sphere(r, center = [0, 0, 0])", "shapes",
           "A ball of radius r; its field |p - center| - r is the exact signed distance.",
           "sphere(1.5, [0, 0, 1])", [](const Arguments& args, CallContext& ctx) {
               const double radius = positive_arg(args, 0);
               const glm::dvec3 c = args.vec3_or(1, glm::dvec3(0.0));
               return build(args, 1, [&] { return make_sphere(ctx.graph_ptr(), radius, c); });
           }});
    r.add({"box(size, center = [0, 0, 0])", "shapes",
           "An axis-aligned box with full edge lengths `size` (a number for a cube, or [sx, sy, sz]). "
           "Exact signed distance, inside and out.",
           "box([2, 1, 0.5])", [](const Arguments& args, CallContext& ctx) {
               const glm::dvec3 size = number_or_vec3(args, 0);
               const glm::dvec3 c = args.vec3_or(1, glm::dvec3(0.0));
               return build(args, 0, [&] { return make_box(ctx.graph_ptr(), size, c); });
           }});
    r.add({"rounded_box(size, radius, center = [0, 0, 0])", "shapes",
           "A box of the same outer size as box(size) whose edges and corners are rounded with `radius` "
           "(0 up to half the shortest edge). Exact signed distance.",
           "rounded_box([4, 2.5, 0.5], 0.1)", [](const Arguments& args, CallContext& ctx) {
               const glm::dvec3 size = number_or_vec3(args, 0);
               const double radius = args.number(1);
               const glm::dvec3 c = args.vec3_or(2, glm::dvec3(0.0));
               return build(args, 1, [&] { return make_rounded_box(ctx.graph_ptr(), size, radius, c); });
           }});
    r.add({"cylinder(r, h = infinite)", "shapes",
           "A cylinder of radius r around the z axis: infinite along z without h, or capped with full "
           "height h, centred at the origin. Exact signed distance.",
           "cylinder(0.5, 2)", [](const Arguments& args, CallContext& ctx) {
               const double radius = positive_arg(args, 0);
               if (!args.has(1)) return build(args, 0, [&] { return make_infinite_cylinder(ctx.graph_ptr(), radius); });
               const double h = positive_arg(args, 1);
               return build(args, 1, [&] { return make_capped_cylinder(ctx.graph_ptr(), radius, h); });
           }});
    r.add({"capsule(a, b, r)", "shapes",
           "All points within r of the segment from point a to point b. Exact signed distance.",
           "capsule([-1, 0, 0], [1, 0, 0], 0.5)", [](const Arguments& args, CallContext& ctx) {
               const glm::dvec3 a = args.vec3(0), b = args.vec3(1);
               const double radius = positive_arg(args, 2);
               return build(args, 0, [&] { return make_capsule(ctx.graph_ptr(), a, b, radius); });
           }});
    r.add({"torus(R, r)", "shapes",
           "A ring around the z axis: a tube of radius r whose centre line is a circle of radius R. "
           "Exact signed distance.",
           "torus(1, 0.25)", [](const Arguments& args, CallContext& ctx) {
               const double major = positive_arg(args, 0), minor = positive_arg(args, 1);
               return build(args, 0, [&] { return make_torus(ctx.graph_ptr(), major, minor); });
           }});
    r.add({"plane(normal, offset = 0)", "shapes",
           "The half-space normal . p <= offset. The field (normal . p - offset) / |normal| is the signed "
           "distance to the plane. Unbounded: intersect it with something, or use bounded().",
           "plane([0, 0, 1], 0.5)", [](const Arguments& args, CallContext& ctx) {
               const glm::dvec3 n = args.vec3(0);
               const double offset = args.has(1) ? finite_arg(args, 1) : 0.0;
               return build(args, 0, [&] { return make_plane(ctx.graph_ptr(), n, offset); });
           }});
}

void register_quadrics(BuiltinRegistry& r) {
    r.add({"ellipsoid(a, b, c)", "shapes",
           "The quadric x^2/a^2 + y^2/b^2 + z^2/c^2 - 1 with semi-axes a, b, c (not a distance).",
           "ellipsoid(0.9, 0.6, 0.4)", [](const Arguments& args, CallContext& ctx) {
               const double a = positive_arg(args, 0), b = positive_arg(args, 1), c = positive_arg(args, 2);
               return build(args, 0, [&] { return make_ellipsoid(ctx.graph_ptr(), a, b, c); });
           }});
    r.add({"cone(t = 1)", "shapes",
           "The double cone x^2 + y^2 - t^2 z^2 around the z axis (t = 1: the lab's x^2 + y^2 - z^2). "
           "Unbounded; its apex has no normal.",
           "cone(0.5)", [](const Arguments& args, CallContext& ctx) {
               const double t = args.has(0) ? positive_arg(args, 0) : 1.0;
               return build(args, 0, [&] { return make_cone(ctx.graph_ptr(), t); });
           }});
    r.add({"paraboloid()", "shapes", "The quadric x^2 + y^2 - z, open upwards. Unbounded.",
           "paraboloid().move(0, 0, -1)", [](const Arguments& args, CallContext& ctx) {
               return build(args, 0, [&] { return make_paraboloid(ctx.graph_ptr()); });
           }});
    r.add({"hyperboloid(sheets = 1)", "shapes",
           "x^2 + y^2 - z^2 - 1 (one sheet) or, with sheets: 2, x^2 + y^2 - z^2 + 1 (two sheets). "
           "Unbounded.",
           "hyperboloid(sheets: 2)", [](const Arguments& args, CallContext& ctx) {
               const long long sheets = args.has(0) ? args.integer(0) : 1;
               if (sheets != 1 && sheets != 2)
                   args.fail(0, fmt::format("`hyperboloid` needs 1 or 2 for `sheets`, got {}", sheets));
               return build(args, 0, [&] { return make_hyperboloid(ctx.graph_ptr(), static_cast<int>(sheets)); });
           }});
    r.add({"quadric(coefficients)", "shapes",
           "The quadric p^T Q p with p = (x, y, z, 1): ten coefficients [A, B, C, D, E, F, G, H, I, J] for "
           "Ax^2 + 2Bxy + 2Cxz + 2Dx + Ey^2 + 2Fyz + 2Gy + Hz^2 + 2Iz + J, or Q itself as four rows of four "
           "numbers, which must be symmetric. Usually written as the literal quadric[...].",
           "quadric[1, 0, 0, 0, 1, 0, 0, 0, 0, -0.64]   # x^2 + y^2 = 0.8^2",
           [](const Arguments& args, CallContext& ctx) {
               const Value& v = args.get(0);
               if (!v.is_vector()) args.type_error(0, "vector of 10 numbers or 4 rows of 4");
               const auto& items = v.as_vector();
               const bool rows = !items.empty() && items[0].is_vector();
               if (rows) {
                   const glm::dmat4 q = matrix4(args, 0, v);
                   return build(args, 0, [&] { return make_quadric(ctx.graph_ptr(), q); });
               }
               if (items.size() != 10)
                   args.fail(0, fmt::format("`quadric` needs 10 coefficients A..J or 4 rows of 4 numbers, got {} "
                                            "item{}", items.size(), items.size() == 1 ? "" : "s"));
               std::array<double, 10> k{};
               for (std::size_t i = 0; i < 10; ++i) {
                   if (!items[i].is_number())
                       args.fail(0, fmt::format("`quadric` needs numbers as coefficients, got {} for coefficient {}",
                                                items[i].type_name(), static_cast<char>('A' + i)));
                   k[i] = items[i].as_number();
               }
               return build(args, 0, [&] { return make_quadric(ctx.graph_ptr(), k); });
           }});
}

void register_custom(BuiltinRegistry& r) {
    r.add({"shape(f)", "shapes",
           "Turns a field built from x, y and z (or a number) into a shape: f < 0 is inside. Nothing is "
           "known about where it is negative, so bounds() searches for it.",
           "shape(x*x + y*y - z)", [](const Arguments& args, CallContext& ctx) {
               const Value& v = args.get(0);
               NodeId node;
               if (v.is_number()) node = ctx.graph().constant(v.as_number());
               else if (v.is_field()) node = copy_subgraph(*v.as_field().graph, v.as_field().node, ctx.graph());
               else args.type_error(0, "field or number");
               return build(args, 0, [&] { return make_field_shape(ctx.graph_ptr(), node); });
           }});
    r.add({"gyroid(period, thickness)", "shapes",
           "A triply periodic gyroid sheet with cells `period` long and walls about `thickness` thick: "
           "|sin(sx)cos(sy) + sin(sy)cos(sz) + sin(sz)cos(sx)| / s - thickness/2 with s = 2 pi / period. "
           "Unbounded: intersect it with a part.",
           "gyroid(0.8, 0.08) & sphere(2)", [](const Arguments& args, CallContext& ctx) {
               const double period = positive_arg(args, 0), thickness = positive_arg(args, 1);
               return build(args, 0, [&] { return make_gyroid(ctx.graph_ptr(), period, thickness); });
           }});
}

void register_csg(BuiltinRegistry& r) {
    r.add({"union(shapes...)", "operators",
           "The union of one or more shapes (or of one vector of them): the minimum of their fields. "
           "a | b is the same for two.",
           "union(sphere(1), box(1.5).move(1, 0, 0))", [](const Arguments& args, CallContext& ctx) {
               bool profile = false;
               const auto shapes = region_list(args, ctx, profile);
               return region_value(args, 0, profile, shape_union(shapes));
           }});
    r.add({"intersection(shapes...)", "operators",
           "The intersection of one or more shapes (or of one vector of them): the maximum of their "
           "fields. a & b is the same for two.",
           "intersection(sphere(1.2), box(2))", [](const Arguments& args, CallContext& ctx) {
               bool profile = false;
               const auto shapes = region_list(args, ctx, profile);
               return region_value(args, 0, profile, shape_intersection(shapes));
           }});
    r.add({"difference(a, b)", "operators", "a with b removed: max(a, -b). a - b is the same.",
           "difference(box(2), sphere(1.2))", [](const Arguments& args, CallContext&) {
               const auto [a, b] = region_pair(args, 0, 1);
               return region_value(args, 0, a.profile, shape_difference(a.shape, b.shape));
           }});
    r.add({"complement(s)", "operators", "Everything outside s: the field -f. Unbounded.",
           "complement(sphere(1)) & box(3)", [](const Arguments& args, CallContext&) {
               const Region s = region_arg(args, 0);
               return region_value(args, 0, s.profile, shape_complement(s.shape));
           }});

    struct Blend {
        const char* signature;
        const char* doc;
        const char* example;
        Shape (*op)(const Shape&, const Shape&, double);
        bool radius;   // k (>= 0) rather than a sharpness p (> 0)
    };
    const Blend blends[] = {
        {"smooth_union(a, b, k)",
         "The union with the crease rounded by blend radius k (the quadratic polynomial smooth minimum): "
         "min(a, b) - (k/4) h^2 with h = max(1 - |a - b|/k, 0). Where a = b it is min - k/4; where "
         "|a - b| >= k it is exactly min. k = 0 is the sharp union.",
         "smooth_union(sphere(1), sphere(0.5).move(0, 0, 1.1), 0.3)", shape_smooth_union, true},
        {"smooth_intersection(a, b, k)",
         "The intersection with the edge rounded by blend radius k: -smooth_min(-a, -b).",
         "smooth_intersection(box(2), sphere(1.3), 0.2)", shape_smooth_intersection, true},
        {"smooth_difference(a, b, k)",
         "a minus b with the cut edge rounded by blend radius k: -smooth_min(-a, b).",
         "smooth_difference(box(2), cylinder(0.5), 0.1)", shape_smooth_difference, true},
        {"blend_union(a, b, p)",
         "The lab's super-elliptic blend with sharpness p > 0: -(1/p) ln(e^(-pa) + e^(-pb)), computed "
         "without overflow. Where a = b = 0 it is -ln(2)/p; large p tends to the sharp union.",
         "blend_union(sphere(0.6).move(-0.45, 0, 0), sphere(0.6).move(0.45, 0, 0), 7)", shape_blend_union,
         false},
        {"blend_intersection(a, b, p)", "(1/p) ln(e^(pa) + e^(pb)): the blended intersection, sharpness p > 0.",
         "blend_intersection(box(2), sphere(1.3), 10)", shape_blend_intersection, false},
        {"blend_difference(a, b, p)", "(1/p) ln(e^(pa) + e^(-pb)): a minus b, blended, sharpness p > 0.",
         "blend_difference(box(2), sphere(1.3), 10)", shape_blend_difference, false},
    };
    for (const Blend& b : blends) {
        r.add({b.signature, "operators", b.doc, b.example, [b](const Arguments& args, CallContext&) {
                   // A pair, not a structured binding: Clang 14 cannot capture bindings.
                   const auto regions = region_pair(args, 0, 1);
                   const Region& s1 = regions.first;
                   const Region& s2 = regions.second;
                   const double amount = args.number(2);
                   if (b.radius ? !(amount >= 0.0) || !std::isfinite(amount) : !(amount > 0.0) || !std::isfinite(amount))
                       args.fail(2, fmt::format("`{}` needs a {} number for `{}`, got {}", args.builtin().name,
                                                b.radius ? "non-negative" : "positive",
                                                args.builtin().params[2].name, format_number(amount)));
                   return build_region(args, 2, s1.profile, [&] { return b.op(s1.shape, s2.shape, amount); });
               }});
    }

    r.add({"offset(s, d)", "operators",
           "The field f - d: grows s by d (shrinks it for d < 0) where f is a distance. An offset "
           "quadric stays a quadric.",
           "offset(box(1), 0.1)", [](const Arguments& args, CallContext&) {
               const Region s = region_arg(args, 0);
               const double d = finite_arg(args, 1);
               return build_region(args, 1, s.profile, [&] { return offset_shape(s.shape, d); });
           }});
    r.add({"shell(s, t)", "operators", "A wall of thickness t centred on the surface of s: |f| - t/2.",
           "shell(sphere(1), 0.1)", [](const Arguments& args, CallContext&) {
               const Region s = region_arg(args, 0);
               const double t = positive_arg(args, 1);
               return build_region(args, 1, s.profile, [&] { return shell_shape(s.shape, t); });
           }});
}

void register_transforms(BuiltinRegistry& r) {
    r.add({"move(s, x, y = 0, z = 0)", "transforms",
           "s translated by (x, y, z), or by a vector given as x: move(s, [1, 0, 0]). A profile moves "
           "in its plane: move(p, x, y) or move(p, [x, y]).",
           "sphere(1).move(2, 0, 0)", [](const Arguments& args, CallContext&) {
               const Region s = region_arg(args, 0);
               glm::dvec3 v;
               if (args.get(1).is_vector()) {
                   v = vector_for(args, 1, s.profile, 0.0);
                   if (args.has(2) || args.has(3))
                       args.fail(2, "`move` takes either a vector or three numbers, not both");
               } else if (s.profile) {
                   if (!args.has(2))
                       args.fail(1, "`move` needs y too when x is a number: move(p, x, y) or move(p, [x, y])");
                   v = {finite_arg(args, 1), finite_arg(args, 2), args.has(3) ? finite_arg(args, 3) : 0.0};
               } else {
                   if (!args.has(2) || !args.has(3))
                       args.fail(1, "`move` needs y and z too when x is a number: move(s, x, y, z) or move(s, [x, y, z])");
                   v = {finite_arg(args, 1), finite_arg(args, 2), finite_arg(args, 3)};
               }
               return build_region(args, 1, s.profile, [&] { return move_shape(s.shape, v); });
           }});
    r.add({"rotate(s, axis, degrees)", "transforms",
           "s turned counter-clockwise by `degrees` about `axis` (a vector through the origin), looking "
           "down the axis towards the origin.",
           "box(1).rotate([1, 1, 0], 45)", [](const Arguments& args, CallContext&) {
               const Region s = region_arg(args, 0);
               const glm::dvec3 axis = args.vec3(1);
               const double degrees = finite_arg(args, 2);
               return build_region(args, 1, s.profile, [&] { return rotate_shape(s.shape, axis, degrees); });
           }});
    const std::pair<const char*, glm::dvec3> axes[] = {
        {"rotate_x(s, degrees)", {1, 0, 0}}, {"rotate_y(s, degrees)", {0, 1, 0}}, {"rotate_z(s, degrees)", {0, 0, 1}}};
    const char* examples[] = {"cylinder(0.5).rotate_x(90)", "cylinder(0.5).rotate_y(90)", "box([2, 1, 1]).rotate_z(30)"};
    for (int i = 0; i < 3; ++i) {
        const glm::dvec3 axis = axes[i].second;
        r.add({axes[i].first, "transforms",
               fmt::format("s turned counter-clockwise by `degrees` about the {} axis.", "xyz"[i]), examples[i],
               [axis](const Arguments& args, CallContext&) {
                   const Region s = region_arg(args, 0);
                   const double degrees = finite_arg(args, 1);
                   return build_region(args, 1, s.profile, [&] { return rotate_shape(s.shape, axis, degrees); });
               }});
    }
    r.add({"scale(s, k)", "transforms",
           "s scaled by k about the origin: a number, or [kx, ky, kz] per axis (non-zero; negative "
           "mirrors). The field is f(p / k), so a scaled distance is no longer a distance, but gradients "
           "and curvature stay exact in world space.",
           "torus(0.5, 0.14).scale([1.4, 1, 1])", [](const Arguments& args, CallContext&) {
               const Region s = region_arg(args, 0);
               const glm::dvec3 k = args.get(1).is_vector() ? vector_for(args, 1, s.profile, 1.0) : number_or_vec3(args, 1);
               return build_region(args, 1, s.profile, [&] { return scale_shape(s.shape, k); });
           }});
    r.add({"mirror(s, normal)", "transforms",
           "s reflected in the plane through the origin with this normal.",
           "sphere(1).move(2, 0, 0).mirror([1, 0, 0])", [](const Arguments& args, CallContext&) {
               const Region s = region_arg(args, 0);
               const glm::dvec3 n = vector_for(args, 1, s.profile, 0.0);
               return build_region(args, 1, s.profile, [&] { return mirror_shape(s.shape, n); });
           }});
    r.add({"transform(s, m)", "transforms",
           "s mapped by the 4x4 affine matrix m (four rows of four numbers, last row [0, 0, 0, 1]) from "
           "object to world space: the result evaluates f(m^-1 p). Quadrics stay exact quadrics.",
           "transform(sphere(1), [[2, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])",
           [](const Arguments& args, CallContext&) {
               const Region s = region_arg(args, 0);
               const Value& m = args.get(1);
               if (!m.is_vector()) args.type_error(1, "4x4 matrix (4 rows of 4 numbers)");
               const glm::dmat4 matrix = matrix4(args, 1, m);
               return build_region(args, 1, s.profile, [&] { return transform_shape(s.shape, matrix); });
           }});
    r.add({"bounded(s, lo, hi)", "transforms",
           "The same shape, with the box [lo, hi] as where to mesh it: needed for unbounded shapes "
           "(planes, quadrics, gyroids), and a way to crop any shape's mesh.",
           "bounded(plane([0, 0, 1], 0), [-1, -1, -1], [1, 1, 1])", [](const Arguments& args, CallContext&) {
               const Shape& s = args.shape(0);
               const glm::dvec3 lo = args.vec3(1), hi = args.vec3(2);
               return build(args, 2, [&] { return bounded_shape(s, lo, hi); });
           }});
}

}  // namespace

void register_shape_builtins(BuiltinRegistry& registry) {
    register_primitives(registry);
    register_quadrics(registry);
    register_custom(registry);
    register_csg(registry);
    register_transforms(registry);
}

}  // namespace imp
