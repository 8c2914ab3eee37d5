#pragma once
// Arguments that may be a solid shape or a 2D profile. Operations that leave z alone
// (CSG, blends, offsets, turns about z, repeats) work on both, and their result is of
// the same kind as their operands; a solid and a profile never mix.

#include <string>
#include <vector>

#include "eval/builtin_registry.hpp"

namespace imp {

// Said wherever a profile is given where a solid is needed.
inline constexpr const char* kProfileIsNotASolid = "a 2D profile is not a solid: extrude(...) or revolve(...) it";

struct Region {
    Shape shape;           // a profile's region (the prism it sweeps along z)
    bool profile = false;
};

// A number argument that must be positive (or finite), with the standard error.
double positive_arg(const Arguments& args, std::size_t i);
double finite_arg(const Arguments& args, std::size_t i);

// Argument i as a shape or a profile; a type error otherwise.
Region region_arg(const Arguments& args, std::size_t i);

// Arguments i and j, which must be of one kind.
std::pair<Region, Region> region_pair(const Arguments& args, std::size_t i, std::size_t j);

// The variadic shapes or profiles of union(...) and intersection(...): the arguments,
// or one vector of them, all of one kind.
std::vector<Shape> region_list(const Arguments& args, CallContext& ctx, bool& profile);

// The result as a value of the operands' kind. For profiles the result must still lie
// in the plane; otherwise the error is reported at argument i.
Value region_value(const Arguments& args, std::size_t i, bool profile, Shape result);

// Runs a library call; a ShapeError becomes a script error at argument i that names
// the builtin and the argument.
[[noreturn]] void shape_error(const Arguments& args, std::size_t i, const std::exception& e);

template <class F>
auto shape_call(const Arguments& args, std::size_t i, F&& make) -> decltype(make()) {
    try {
        return make();
    } catch (const ShapeError& e) {
        shape_error(args, i, e);
    }
}

// shape_call, then region_value.
template <class F>
Value build_region(const Arguments& args, std::size_t i, bool profile, F&& make) {
    return region_value(args, i, profile, shape_call(args, i, make));
}

}  // namespace imp
