#include "eval/shape_args.hpp"

#include <cmath>

#include <fmt/format.h>

#include "eval/error.hpp"

namespace imp {

double positive_arg(const Arguments& args, std::size_t i) {
    const double v = args.number(i);
    if (!(v > 0.0) || !std::isfinite(v))
        args.fail(i, fmt::format("`{}` needs a positive number for `{}`, got {}", args.builtin().name,
                                 args.builtin().params[i].name, format_number(v)));
    return v;
}

double finite_arg(const Arguments& args, std::size_t i) {
    const double v = args.number(i);
    if (!std::isfinite(v))
        args.fail(i, fmt::format("`{}` needs a finite number for `{}`, got {}", args.builtin().name,
                                 args.builtin().params[i].name, format_number(v)));
    return v;
}

Region region_arg(const Arguments& args, std::size_t i) {
    const Value& v = args.get(i);
    if (v.is_shape()) return {v.as_shape(), false};
    if (v.is_profile()) return {v.as_profile().region, true};
    args.type_error(i, "shape or profile");
}

std::pair<Region, Region> region_pair(const Arguments& args, std::size_t i, std::size_t j) {
    Region a = region_arg(args, i), b = region_arg(args, j);
    if (a.profile != b.profile)
        args.fail(a.profile ? i : j,
                  fmt::format("`{}` cannot combine a shape with a profile; {}", args.builtin().name, kProfileIsNotASolid));
    return {std::move(a), std::move(b)};
}

std::vector<Shape> region_list(const Arguments& args, CallContext& ctx, bool& profile) {
    auto [values, spans, from_vector] = args.rest_spread();
    if (values.empty())
        ctx.error(fmt::format("`{}` needs at least one shape{}", ctx.builtin().name,
                              from_vector ? ", and the vector is empty" : ""));
    std::vector<Shape> shapes;
    profile = values.front().is_profile();
    for (std::size_t k = 0; k < values.size(); ++k) {
        const Value& v = values[k];
        if (!v.is_shape() && !v.is_profile())
            throw ScriptError(spans[k], fmt::format("`{}` expects shapes, got {}{}", ctx.builtin().name,
                                                    v.type_name(),
                                                    from_vector ? fmt::format(" (item {} of the vector)", k) : ""));
        if (v.is_profile() != profile)
            throw ScriptError(spans[k], fmt::format("`{}` cannot combine shapes with profiles; {}", ctx.builtin().name,
                                                    kProfileIsNotASolid));
        shapes.push_back(v.is_shape() ? v.as_shape() : v.as_profile().region);
    }
    return shapes;
}

void shape_error(const Arguments& args, std::size_t i, const std::exception& e) {
    const std::string& name = args.builtin().params.size() > i ? args.builtin().params[i].name : "";
    args.fail(i, name.empty() ? fmt::format("`{}`: {}", args.builtin().name, e.what())
                              : fmt::format("`{}` cannot use this `{}`: {}", args.builtin().name, name, e.what()));
}

Value region_value(const Arguments& args, std::size_t i, bool profile, Shape result) {
    if (!profile) return Value::shape(std::move(result));
    try {
        return Value::profile(profile_from_shape(std::move(result)));
    } catch (const ShapeError& e) {
        args.fail(i, fmt::format("`{}` cannot turn a profile out of its plane: {}", args.builtin().name, e.what()));
    }
}

}  // namespace imp
