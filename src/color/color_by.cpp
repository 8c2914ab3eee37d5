#include "color/color_by.hpp"

#include <string>

#include "base/name_table.hpp"
#include "base/user_error.hpp"
#include "source/suggest.hpp"

namespace imp {

namespace {

constexpr NamedValue<ColorBy> kColorBys[] = {
    {"mean", ColorBy::mean}, {"gauss", ColorBy::gauss}, {"kmax", ColorBy::kmax},
    {"kmin", ColorBy::kmin}, {"none", ColorBy::none},
};

}  // namespace

ColorBy parse_color_by(std::string_view name) {
    if (auto by = value_named<ColorBy>(kColorBys, name)) return *by;
    throw UserError("unknown curvature '" + std::string(name) + "' to colour by" +
                    did_you_mean(name, names_in<ColorBy>(kColorBys)) + " (expected one of " +
                    std::string(color_by_names()) + ")");
}

std::string_view color_by_name(ColorBy by) { return name_of<ColorBy>(kColorBys, by); }

std::string_view color_by_names() {
    static const std::string names = joined_names<ColorBy>(kColorBys);
    return names;
}

}  // namespace imp
