// The fast sRGB -> linear conversion against srgb_to_linear in double, for every float
// where it computes anything of its own, and the cases it hands on.

#include "export/linear_light.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "export/colormap.hpp"

namespace imp {
namespace {

float reference(float c) { return static_cast<float>(srgb_to_linear(static_cast<double>(c))); }

bool same_bits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }

TEST(LinearLight, EveryFloatOfThePowerRangeMatchesTheDoubleConversion) {
    // From 0.03 (below the linear part's end, 0.04045) to just past 1: 42 million floats.
    const std::uint32_t first = std::bit_cast<std::uint32_t>(0.03f);
    const std::uint32_t last = std::bit_cast<std::uint32_t>(1.0f) + 16;
    const std::size_t mismatches = tbb::parallel_reduce(
        tbb::blocked_range<std::uint32_t>(first, last + 1), std::size_t{0},
        [](const tbb::blocked_range<std::uint32_t>& bits, std::size_t n) {
            for (std::uint32_t b = bits.begin(); b != bits.end(); ++b) {
                const float c = std::bit_cast<float>(b);
                n += same_bits(srgb_to_linear_float(c), reference(c)) ? 0 : 1;
            }
            return n;
        },
        [](std::size_t a, std::size_t b) { return a + b; });
    EXPECT_EQ(mismatches, 0u);
}

// Every float of the same span through the batch conversion, on the AVX2 path (where
// the CPU has it) and on the portable one, in runs that start anywhere.
TEST(LinearLight, BatchesMatchTheDoubleConversionOnEveryPath) {
    const std::uint32_t first = std::bit_cast<std::uint32_t>(0.03f);
    const std::uint32_t last = std::bit_cast<std::uint32_t>(1.0f) + 16;
    for (const bool allow_avx2 : {true, false}) {
        const std::size_t mismatches = tbb::parallel_reduce(
            tbb::blocked_range<std::uint32_t>(first, last + 1, 1u << 16), std::size_t{0},
            [allow_avx2](const tbb::blocked_range<std::uint32_t>& bits, std::size_t n) {
                std::vector<float> in(bits.size()), out(bits.size());
                for (std::uint32_t b = bits.begin(); b != bits.end(); ++b) in[b - bits.begin()] = std::bit_cast<float>(b);
                srgb_to_linear_floats(in.data(), out.data(), in.size(), allow_avx2);
                for (std::size_t k = 0; k < in.size(); ++k) n += same_bits(out[k], reference(in[k])) ? 0 : 1;
                return n;
            },
            [](std::size_t a, std::size_t b) { return a + b; });
        EXPECT_EQ(mismatches, 0u) << (allow_avx2 ? "AVX2" : "portable");
    }
}

TEST(LinearLight, BatchesHandEveryOtherInputToTheDoubleConversion) {
    const float inf = std::numeric_limits<float>::infinity();
    // Out-of-range values among in-range ones, across a run's end (7 is no multiple of
    // the lanes), converted in place.
    std::vector<float> values;
    for (int i = 0; i < 300; ++i) {
        for (float c : {0.0f, -0.0f, 1e-40f, 0.01f, 0.04045f, 0.5f, -0.5f, 1.5f, inf, -inf, std::nanf(""), 0.9f, 1.0f}) {
            values.push_back(c * (i % 2 ? 1.0f : 0.999f));
        }
    }
    for (const bool allow_avx2 : {true, false}) {
        for (const std::size_t n : {std::size_t{7}, values.size()}) {
            std::vector<float> converted(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(n));
            srgb_to_linear_floats(converted.data(), converted.data(), n, allow_avx2);
            for (std::size_t k = 0; k < n; ++k) {
                if (std::isnan(values[k])) {
                    EXPECT_TRUE(std::isnan(converted[k])) << k;
                } else {
                    EXPECT_TRUE(same_bits(converted[k], reference(values[k]))) << k << ": " << values[k];
                }
            }
        }
    }
}

TEST(LinearLight, OtherInputsGoThroughTheDoubleConversion) {
    const float inf = std::numeric_limits<float>::infinity();
    for (float c : {0.0f, -0.0f, 1e-40f, 0.01f, 0.04045f, -0.5f, 1.5f, inf, -inf}) {
        EXPECT_TRUE(same_bits(srgb_to_linear_float(c), reference(c))) << c;
    }
    EXPECT_TRUE(std::isnan(srgb_to_linear_float(std::nanf(""))));
    EXPECT_EQ(srgb_to_linear_float(1.0f), 1.0f);
    EXPECT_EQ(srgb_to_linear_float(0.0f), 0.0f);
}

TEST(LinearLight, RepeatedComponentsComeBackTheSame) {
    // Components that come again, among others that take their remembered slots.
    for (int round = 0; round < 3; ++round) {
        for (int i = 0; i < 20000; ++i) {
            const float c = 0.05f + 0.9f * static_cast<float>((i * 7919) % 20000) / 20000.0f;
            ASSERT_TRUE(same_bits(srgb_to_linear_float(c), reference(c))) << c;
            const float again = i % 2 ? 0.5f : 0.75f;
            ASSERT_TRUE(same_bits(srgb_to_linear_float(again), reference(again)));
        }
    }
}

TEST(LinearLight, ConvertsEachComponent) {
    const glm::vec3 srgb(0.2f, 0.5f, 0.9f);
    EXPECT_EQ(linear_light(srgb), glm::vec3(srgb_to_linear(glm::dvec3(srgb))));
    EXPECT_NEAR(linear_light(glm::vec3(0.5f)).g, 0.214041, 1e-6);   // the usual mid grey
}

}  // namespace
}  // namespace imp
