#include "color/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "base/name_table.hpp"
#include "base/user_error.hpp"
#include "source/suggest.hpp"

namespace imp {

namespace {

using Table = std::array<glm::dvec3, 33>;   // samples at t = k / 32

// matplotlib's viridis (van der Walt and Smith), its 256-entry table sampled at
// t = k / 32.
constexpr Table kViridis = {{
    {0.267004, 0.004874, 0.329415}, {0.276987, 0.050151, 0.375542},
    {0.282302, 0.094624, 0.417024}, {0.282902, 0.135449, 0.453035},
    {0.278919, 0.174879, 0.482972}, {0.270788, 0.213324, 0.506643},
    {0.259266, 0.250672, 0.524378}, {0.245374, 0.286704, 0.536971},
    {0.230223, 0.321297, 0.545488}, {0.214836, 0.354470, 0.551027},
    {0.199995, 0.386377, 0.554533}, {0.186132, 0.417256, 0.556682},
    {0.173302, 0.447386, 0.557850}, {0.161265, 0.477036, 0.558125},
    {0.149668, 0.506440, 0.557329}, {0.138415, 0.535767, 0.555090},
    {0.128148, 0.565107, 0.550893}, {0.120875, 0.594465, 0.544158},
    {0.120325, 0.623765, 0.534308}, {0.130961, 0.652859, 0.520817},
    {0.155378, 0.681539, 0.503240}, {0.192974, 0.709556, 0.481231},
    {0.241467, 0.736626, 0.454543}, {0.298636, 0.762445, 0.423019},
    {0.362859, 0.786695, 0.386589}, {0.432985, 0.809056, 0.345271},
    {0.508094, 0.829231, 0.299221}, {0.587266, 0.846982, 0.248871},
    {0.669358, 0.862217, 0.195444}, {0.752867, 0.875089, 0.142650},
    {0.835913, 0.886110, 0.102462}, {0.916550, 0.896130, 0.100822},
    {0.993248, 0.906157, 0.143936},
}};

// Moreland's cool-warm diverging map ("Diverging Color Maps for Scientific
// Visualization", 2009), his published 33-sample table in 8-bit sRGB.
constexpr std::array<std::array<int, 3>, 33> kCoolWarm8 = {{
    {59, 76, 192},   {68, 90, 204},   {77, 104, 215},  {87, 117, 225},
    {98, 130, 234},  {108, 142, 241}, {119, 154, 247}, {130, 165, 251},
    {141, 176, 254}, {152, 185, 255}, {163, 194, 255}, {174, 201, 253},
    {184, 208, 249}, {194, 213, 244}, {204, 217, 238}, {213, 219, 230},
    {221, 221, 221}, {229, 216, 209}, {236, 211, 197}, {241, 204, 185},
    {245, 196, 173}, {247, 187, 160}, {247, 177, 148}, {247, 166, 135},
    {244, 154, 123}, {241, 141, 111}, {236, 127, 99},  {229, 112, 88},
    {222, 96, 77},   {213, 80, 66},   {203, 62, 56},   {192, 40, 47},
    {180, 4, 38},
}};

// The same in [0, 1], divided once here rather than at every sample.
constexpr Table kCoolWarm = [] {
    Table t{};
    for (std::size_t k = 0; k < t.size(); ++k) {
        const auto& c = kCoolWarm8[k];
        t[k] = glm::dvec3(c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
    }
    return t;
}();

// Linear interpolation between the table's neighbouring samples (in sRGB, as the
// tables' authors did), for t in [0, 1].
[[gnu::always_inline]] inline glm::dvec3 interpolate(double t, const Table& table) {
    const double x = t * 32.0;
    const int k = std::min(static_cast<int>(x), 31);   // floor: 0 <= x <= 32
    const double f = x - static_cast<double>(k);
    return glm::mix(table[k], table[k + 1], f);
}

glm::dvec3 jet(double t) {
    auto ramp = [](double x) { return std::clamp(1.5 - std::abs(x), 0.0, 1.0); };
    return {ramp(4.0 * t - 3.0), ramp(4.0 * t - 2.0), ramp(4.0 * t - 1.0)};
}

// Hue from 0 (red) to 300 degrees (magenta): the full circle would make both ends red.
glm::dvec3 hsv(double t) {
    const double h = t * 5.0;   // in sixths of the circle
    const double x = 1.0 - std::abs(std::fmod(h, 2.0) - 1.0);
    switch (static_cast<int>(std::min(std::floor(h), 4.0))) {
        case 0: return {1.0, x, 0.0};
        case 1: return {x, 1.0, 0.0};
        case 2: return {0.0, 1.0, x};
        case 3: return {0.0, x, 1.0};
        default: return {x, 0.0, 1.0};
    }
}

}  // namespace

namespace {

constexpr NamedValue<Colormap> kColormaps[] = {
    {"jet", Colormap::jet},           {"hsv", Colormap::hsv},   {"viridis", Colormap::viridis},
    {"coolwarm", Colormap::coolwarm}, {"gray", Colormap::gray},
};

}  // namespace

Colormap parse_colormap(std::string_view name) {
    if (auto map = value_named<Colormap>(kColormaps, name)) return *map;
    if (name == "grey") return Colormap::gray;
    throw UserError("unknown colormap '" + std::string(name) + "'" + did_you_mean(name, names_in<Colormap>(kColormaps)) +
                    " (expected one of " + std::string(colormap_names()) + ")");
}

std::string_view colormap_name(Colormap map) { return name_of<Colormap>(kColormaps, map); }

std::string_view colormap_names() {
    static const std::string names = joined_names<Colormap>(kColormaps);
    return names;
}

bool is_diverging(Colormap map) { return map == Colormap::coolwarm; }

namespace {

double clamp_position(double t) { return t >= 0.0 ? std::min(t, 1.0) : 0.0; }   // also maps NaN to 0

// use(f) with f the colour of a position in [0, 1] on `map`: one choice of map for a
// single colour or a whole run of them.
template <typename Use>
decltype(auto) with_map(Colormap map, const Use& use) {
    switch (map) {
        case Colormap::jet: return use(jet);
        case Colormap::hsv: return use(hsv);
        case Colormap::viridis: return use([](double t) { return interpolate(t, kViridis); });
        case Colormap::coolwarm: return use([](double t) { return interpolate(t, kCoolWarm); });
        case Colormap::gray: break;
    }
    return use([](double t) { return glm::dvec3(t); });
}

}  // namespace

glm::dvec3 colormap_srgb(Colormap map, double t) {
    return with_map(map, [t](const auto& colour) { return glm::dvec3(colour(clamp_position(t))); });
}

void colormap_srgb_floats(Colormap map, const double* t, std::size_t n, glm::vec3* out) {
    with_map(map, [&](const auto& colour) {
        for (std::size_t k = 0; k < n; ++k) out[k] = glm::vec3(colour(clamp_position(t[k])));
    });
}

double srgb_to_linear(double c) {
    c = std::clamp(c, 0.0, 1.0);
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

glm::dvec3 srgb_to_linear(glm::dvec3 c) {
    return {srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)};
}

}  // namespace imp
