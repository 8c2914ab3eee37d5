// The table's sRGB -> linear conversion against srgb_to_linear in double: how far from
// it any float goes, its order, its 8-bit colours, and the inputs it hands on.

#include "color/linear_light.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include <gtest/gtest.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "color/colormap.hpp"

namespace imp {
namespace {

float reference(float c) { return static_cast<float>(srgb_to_linear(static_cast<double>(c))); }

bool same_bits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }

// From 0.03 (below the linear part's end, 0.04045) to just past 1: 42 million floats.
const std::uint32_t kFirst = std::bit_cast<std::uint32_t>(0.03f);
const std::uint32_t kLast = std::bit_cast<std::uint32_t>(1.0f) + 16;

// The largest of f(c) over every float c from kFirst to kLast, on all cores.
template <typename F>
double largest_over_the_span(const F& f) {
    return tbb::parallel_reduce(
        tbb::blocked_range<std::uint32_t>(kFirst, kLast + 1), 0.0,
        [&f](const tbb::blocked_range<std::uint32_t>& bits, double most) {
            for (std::uint32_t b = bits.begin(); b != bits.end(); ++b) most = std::max(most, f(std::bit_cast<float>(b)));
            return most;
        },
        [](double a, double b) { return std::max(a, b); });
}

TEST(LinearLight, EveryFloatOfThePowerRangeIsWithinATenMillionthOfTheDoubleConversion) {
    const double worst = largest_over_the_span(
        [](float c) { return std::abs(static_cast<double>(srgb_to_linear_float(c)) - srgb_to_linear(c)); });
    EXPECT_LE(worst, 1e-7);
    EXPECT_GT(worst, 0.0);   // a table, not the pow: it does differ
}

TEST(LinearLight, TheConversionNeverDecreases) {
    // By how much each float's conversion falls below the one of the float before it.
    const double worst_fall = largest_over_the_span([](float c) {
        const float before = std::bit_cast<float>(std::bit_cast<std::uint32_t>(c) - 1);
        return static_cast<double>(srgb_to_linear_float(before)) - static_cast<double>(srgb_to_linear_float(c));
    });
    EXPECT_LE(worst_fall, 0.0);
}

// Linear light back to an 8-bit sRGB code, as a viewer shows it.
int eight_bit_srgb(double linear) {
    const double s = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
    return static_cast<int>(std::lround(255.0 * s));
}

TEST(LinearLight, EightBitColoursComeBackTheSame) {
    for (int k = 0; k <= 255; ++k) {
        const float c = static_cast<float>(k) / 255.0f;
        EXPECT_EQ(eight_bit_srgb(srgb_to_linear_float(c)), k) << k;
        EXPECT_NEAR(srgb_to_linear_float(c), reference(c), 1e-7) << k;
    }
}

TEST(LinearLight, OtherInputsGoThroughTheDoubleConversion) {
    const float inf = std::numeric_limits<float>::infinity();
    for (float c : {0.0f, -0.0f, -1e-40f, -0.5f, 1.0f, 1.5f, inf, -inf}) {
        EXPECT_TRUE(same_bits(srgb_to_linear_float(c), reference(c))) << c;
    }
    EXPECT_TRUE(std::isnan(srgb_to_linear_float(std::nanf(""))));
    EXPECT_EQ(srgb_to_linear_float(1.0f), 1.0f);
    EXPECT_EQ(srgb_to_linear_float(0.0f), 0.0f);
}

TEST(LinearLight, DarkComponentsAreWithinAFloatStep) {
    // Below 0.03, down to the smallest floats: the linear part, c / 12.92, where a
    // fixed tolerance would say nothing.
    const std::uint32_t first = std::bit_cast<std::uint32_t>(std::numeric_limits<float>::denorm_min());
    for (std::uint32_t b = first; b < kFirst; b += 997) {
        const float c = std::bit_cast<float>(b);
        const float got = srgb_to_linear_float(c), want = reference(c);
        ASSERT_LE(std::abs(static_cast<double>(got) - want), std::abs(std::nextafter(want, 1.0f) - want)) << c;
    }
}

TEST(LinearLight, ConvertsEachComponent) {
    const glm::vec3 srgb(0.2f, 0.5f, 0.9f);
    EXPECT_EQ(linear_light(srgb),
              glm::vec3(srgb_to_linear_float(0.2f), srgb_to_linear_float(0.5f), srgb_to_linear_float(0.9f)));
    const glm::dvec3 exact = srgb_to_linear(glm::dvec3(srgb));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(linear_light(srgb)[k], exact[k], 1e-7) << k;
    EXPECT_NEAR(linear_light(glm::vec3(0.5f)).g, 0.214041, 1e-6);   // the usual mid grey
}

}  // namespace
}  // namespace imp
