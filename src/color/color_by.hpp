#pragma once
// What a surface is coloured by (--color): a curvature of the field at each vertex,
// or nothing (plain grey).

#include <string_view>

namespace imp {

enum class ColorBy { mean, gauss, kmax, kmin, none };

// "mean", "gauss", "kmax", "kmin", "none". Throws UserError naming them otherwise.
ColorBy parse_color_by(std::string_view name);
std::string_view color_by_name(ColorBy by);
std::string_view color_by_names();   // "mean, gauss, kmax, kmin, none"

}  // namespace imp
