#include "color/linear_light.hpp"

#include <array>
#include <cstddef>

#include "color/colormap.hpp"

namespace imp {

namespace {

constexpr std::size_t kSteps = 4096;
using Table = std::array<double, kSteps + 1>;

// Made by the first conversion, so that a run that colours nothing never pays for it.
const Table& table() {
    static const Table made = [] {
        Table t{};
        for (std::size_t i = 0; i <= kSteps; ++i) t[i] = srgb_to_linear(static_cast<double>(i) / kSteps);
        return t;
    }();
    return made;
}

float from_table(const Table& t, float c) {
    if (!(c > 0.0f && c < 1.0f)) return static_cast<float>(srgb_to_linear(c));   // the ends, beyond and NaN
    const double x = static_cast<double>(c) * kSteps;
    const auto i = static_cast<std::size_t>(x);
    return static_cast<float>(t[i] + (x - static_cast<double>(i)) * (t[i + 1] - t[i]));
}

}  // namespace

float srgb_to_linear_float(float c) { return from_table(table(), c); }

glm::vec3 linear_light(glm::vec3 srgb) {
    const Table& t = table();
    return {from_table(t, srgb.r), from_table(t, srgb.g), from_table(t, srgb.b)};
}

}  // namespace imp
