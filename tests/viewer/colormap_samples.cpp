// Prints the exporter's colormaps, sRGB decoding and automatic ranges, one sample a
// line,
//   map NAME T R G B        (colormap_srgb)
//   linear C L              (srgb_to_linear)
//   values CASE V...        a data set, then for each colormap
//   range CASE NAME LO HI   (auto_range over that data set)
// with full double precision, so that the viewer's test can hold its JavaScript
// colormaps and range rule to the C++ ones sample for sample.

#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "color/color_range.hpp"
#include "color/colormap.hpp"

namespace {

constexpr imp::Colormap kMaps[] = {imp::Colormap::jet, imp::Colormap::hsv, imp::Colormap::viridis,
                                   imp::Colormap::coolwarm, imp::Colormap::gray};

// Data sets that exercise every branch of the rule: float noise around one value of
// either sign, spreads just under and over the tolerance, one sign and both, creases,
// bumps on a plane, undefined values, signed zeros, tiny magnitudes, nothing at all.
std::vector<std::pair<std::string, std::vector<double>>> range_cases() {
    std::mt19937_64 rng(15);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> normal(0.3, 1.0);
    const auto make = [&](int n, auto value) {
        std::vector<double> v;
        for (int i = 0; i < n; ++i) v.push_back(value(i));
        return v;
    };
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    constexpr double kInf = std::numeric_limits<double>::infinity();
    return {
        {"sphere", make(3000, [&](int) { return 1.0 + 2.4e-7 * (u(rng) - 0.5); })},
        {"inside_out", make(3000, [&](int) { return -0.5 * (1.0 + 3e-7 * (u(rng) - 0.5)); })},
        {"just_one_value", make(3000, [&](int) { return 2.0 * (1.0 + 0.9e-5 * u(rng)); })},
        {"just_two_values", make(3000, [&](int) { return 2.0 * (1.0 + 1.2e-5 * u(rng)); })},
        {"saddle", make(3000, [&](int) { return -0.2 - 0.8 * u(rng); })},
        {"both_signs", make(3000, [&](int) { return normal(rng); })},
        {"crease", make(3000, [&](int i) { return i % 97 == 0 ? (i % 2 ? 1e6 : -1e6) * u(rng) : 1.0 + u(rng); })},
        {"plane_with_bumps", make(3000, [&](int i) { return i % 41 == 0 ? (i % 2 ? 5.0 : -5.0) : i % 37 == 0 ? -1e-3 : 0.0; })},
        {"undefined", make(3000, [&](int i) { return i % 5 == 0 ? kNaN : i % 7 == 0 ? (i % 2 ? kInf : -kInf) : u(rng) - 0.7; })},
        {"signed_zeros", make(100, [&](int i) { return i % 2 ? -0.0 : 0.0; })},
        {"tiny", make(3000, [&](int) { return 1e-300 * (1.0 + u(rng)); })},
        {"nothing", {}},
    };
}

}  // namespace

int main() {
    using imp::Colormap;
    constexpr int kSteps = 1024;
    for (Colormap map : kMaps) {
        const std::string_view name = imp::colormap_name(map);
        // Evenly spaced points, plus each map's own knots (t = k / 32) and both ends.
        for (int k = 0; k <= kSteps; ++k) {
            const double t = static_cast<double>(k) / kSteps + (k % 7 == 3 ? 1e-4 : 0.0);
            const glm::dvec3 c = imp::colormap_srgb(map, t);
            std::printf("map %.*s %.17g %.17g %.17g %.17g\n", static_cast<int>(name.size()), name.data(), t, c.r, c.g,
                        c.b);
        }
    }
    for (int k = 0; k <= 255; ++k) {
        const double c = k / 255.0;
        std::printf("linear %.17g %.17g\n", c, imp::srgb_to_linear(c));
    }
    for (const auto& [label, values] : range_cases()) {
        std::printf("values %s", label.c_str());
        for (double v : values) std::printf(" %.17g", v);
        std::printf("\n");
        for (Colormap map : kMaps) {
            const std::string_view name = imp::colormap_name(map);
            const imp::ColorRange r = imp::auto_range(values, map);
            std::printf("range %s %.*s %.17g %.17g\n", label.c_str(), static_cast<int>(name.size()), name.data(), r.lo,
                        r.hi);
        }
    }
    return 0;
}
