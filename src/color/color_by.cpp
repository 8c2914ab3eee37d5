#include "color/color_by.hpp"

#include <string>

#include "base/user_error.hpp"
#include "source/suggest.hpp"

namespace imp {

ColorBy parse_color_by(std::string_view name) {
    if (name == "mean") return ColorBy::mean;
    if (name == "gauss") return ColorBy::gauss;
    if (name == "kmax") return ColorBy::kmax;
    if (name == "kmin") return ColorBy::kmin;
    if (name == "none") return ColorBy::none;
    throw UserError("unknown curvature '" + std::string(name) + "' to colour by" +
                      did_you_mean(name, {"mean", "gauss", "kmax", "kmin", "none"}) + " (expected one of " +
                      std::string(color_by_names()) + ")");
}

std::string_view color_by_name(ColorBy by) {
    switch (by) {
        case ColorBy::mean: return "mean";
        case ColorBy::gauss: return "gauss";
        case ColorBy::kmax: return "kmax";
        case ColorBy::kmin: return "kmin";
        case ColorBy::none: return "none";
    }
    return "?";
}

std::string_view color_by_names() { return "mean, gauss, kmax, kmin, none"; }

}  // namespace imp
