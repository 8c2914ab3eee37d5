#include "color/color_range.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "base/user_error.hpp"

namespace imp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(ColorRange, PercentileInterpolatesBetweenOrderStatistics) {
    const std::vector<double> v = {4.0, 1.0, 3.0, 2.0, 5.0};   // sorted: 1 2 3 4 5
    EXPECT_DOUBLE_EQ(*percentile(v, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(*percentile(v, 50.0), 3.0);
    EXPECT_DOUBLE_EQ(*percentile(v, 100.0), 5.0);
    EXPECT_DOUBLE_EQ(*percentile(v, 10.0), 1.4);   // 0.1 * 4 = 0.4 of the way from 1 to 2
    EXPECT_FALSE(percentile(std::vector<double>{kNaN}, 50.0).has_value());
}

TEST(ColorRange, AutoClipsOutliersAtTheSecondAndNinetyEighthPercentiles) {
    // 1001 values 1.000 .. 2.000, plus a crease's few wild values either side.
    std::vector<double> v;
    for (int i = 0; i <= 1000; ++i) v.push_back(1.0 + i / 1000.0);
    for (int i = 0; i < 5; ++i) {
        v.push_back(1e6);
        v.push_back(-1e6);
    }
    const ColorRange r = auto_range(v, Colormap::viridis);
    // 1011 sorted values: the 2nd percentile sits at index 20.2, the 98th at 989.8;
    // the five low outliers shift the ramp's indices by 5.
    EXPECT_NEAR(r.lo, 1.0 + 15.2 / 1000.0, 1e-12);
    EXPECT_NEAR(r.hi, 1.0 + 984.8 / 1000.0, 1e-12);
    // On coolwarm the magnitudes' 98th percentile: index 989.8 of 1011 magnitudes, of
    // which the ten outliers are the largest.
    const ColorRange diverging = auto_range(v, Colormap::coolwarm);
    EXPECT_NEAR(diverging.hi, 1.0 + 989.8 / 1000.0, 1e-12);
    EXPECT_EQ(diverging.lo, -diverging.hi);
}

TEST(ColorRange, AutoIgnoresUndefinedValues) {
    std::vector<double> v;
    for (int i = 0; i <= 100; ++i) v.push_back(i);
    v.push_back(kNaN);
    v.push_back(std::numeric_limits<double>::infinity());
    const ColorRange r = auto_range(v, Colormap::jet);
    EXPECT_DOUBLE_EQ(r.lo, 2.0);
    EXPECT_DOUBLE_EQ(r.hi, 98.0);
    EXPECT_EQ(auto_range(v, Colormap::coolwarm), (ColorRange{-98.0, 98.0}));
}

TEST(ColorRange, DivergingIsSymmetricAboutZeroAndSequentialKeepsTheClippedRange) {
    std::vector<double> v;
    for (int i = 0; i <= 100; ++i) v.push_back(-1.0 + 4.0 * i / 100.0);   // -1 .. 3
    const ColorRange diverging = auto_range(v, Colormap::coolwarm);
    EXPECT_NEAR(diverging.hi, 2.92, 1e-12);   // the 98th percentile of |v|
    EXPECT_EQ(diverging.lo, -diverging.hi);
    for (Colormap map : {Colormap::jet, Colormap::hsv, Colormap::viridis, Colormap::gray}) {
        const ColorRange r = auto_range(v, map);
        EXPECT_NEAR(r.lo, -0.92, 1e-12) << colormap_name(map);
        EXPECT_NEAR(r.hi, 2.92, 1e-12) << colormap_name(map);
    }
}

TEST(ColorRange, DivergingCentresOneSignedDataOnZeroToo) {
    // A saddle's Gaussian curvature: negative everywhere, so blue everywhere.
    std::vector<double> v;
    for (int i = 0; i <= 100; ++i) v.push_back(-3.0 + 2.0 * i / 100.0);   // -3 .. -1
    const ColorRange diverging = auto_range(v, Colormap::coolwarm);
    EXPECT_NEAR(diverging.lo, -2.96, 1e-12);
    EXPECT_EQ(diverging.hi, -diverging.lo);
    for (double x : v) EXPECT_LT(range_position(diverging, x), 0.5);
    const ColorRange sequential = auto_range(v, Colormap::viridis);
    EXPECT_NEAR(sequential.lo, -2.96, 1e-12);
    EXPECT_NEAR(sequential.hi, -1.04, 1e-12);
}

TEST(ColorRange, TheMagnitudesPercentileSeesBothSigns) {
    // A plane with a few bumps either way: the 2nd and 98th percentiles are both 0, but
    // 3% of the values are +-5, so the 98th percentile of |v| is 5.
    std::vector<double> v(1000, 0.0);
    for (int i = 0; i < 15; ++i) {
        v[10 * i] = 5.0;
        v[10 * i + 1] = -5.0;
    }
    EXPECT_EQ(auto_range(v, Colormap::coolwarm), (ColorRange{-1.0, 1.0}));   // one value, 0
    for (int i = 0; i < 7; ++i) v[600 + i] = -1e-3;   // these move the 2nd percentile off 0
    EXPECT_EQ(auto_range(v, Colormap::coolwarm), (ColorRange{-5.0, 5.0}));
}

// Values that agree to 1e-5 relative are one value, whatever the noise between them.
TEST(ColorRange, NearlyEqualValuesAreOneValue) {
    // A unit sphere's H as the library computes it: 1 up to float noise of a few 1e-7.
    std::vector<double> sphere;
    for (int i = 0; i <= 1000; ++i) sphere.push_back(1.0 + 2.4e-7 * ((i * 37 % 1001) / 1000.0 - 0.3));
    const ColorRange warm = auto_range(sphere, Colormap::coolwarm);
    EXPECT_NEAR(warm.hi, 1.0 + 2.4e-7 * 0.68, 1e-15);   // the 98th percentile: 980/1000 - 0.3
    EXPECT_EQ(warm.lo, -warm.hi);
    const ColorRange jet = auto_range(sphere, Colormap::jet);
    EXPECT_EQ(jet.lo, 0.0);
    EXPECT_EQ(jet.hi, warm.hi);
    for (double x : sphere) {
        ASSERT_GT(range_position(warm, x), 1.0 - 1e-6);   // coolwarm's red
        ASSERT_GT(range_position(jet, x), 1.0 - 1e-6);    // jet's dark red
    }
    // Inside out, or a concave one: the other end.
    std::vector<double> concave;
    for (double x : sphere) concave.push_back(-0.25 * x);
    const ColorRange cool = auto_range(concave, Colormap::coolwarm);
    EXPECT_NEAR(cool.lo, -0.25 * warm.hi, 1e-15);
    EXPECT_EQ(cool.hi, -cool.lo);
    const ColorRange gray = auto_range(concave, Colormap::gray);
    EXPECT_EQ(gray.lo, cool.lo);
    EXPECT_EQ(gray.hi, 0.0);
    for (double x : concave) ASSERT_LT(range_position(gray, x), 1e-6);
    // Exactly equal, and all zero (a plane: the middle of every map).
    EXPECT_EQ(auto_range(std::vector<double>(50, 0.5), Colormap::coolwarm), (ColorRange{-0.5, 0.5}));
    EXPECT_EQ(auto_range(std::vector<double>(50, 0.5), Colormap::viridis), (ColorRange{0.0, 0.5}));
    for (Colormap map : {Colormap::coolwarm, Colormap::jet}) {
        EXPECT_EQ(auto_range(std::vector<double>(50, 0.0), map), (ColorRange{-1.0, 1.0}));
        EXPECT_EQ(auto_range(std::vector<double>(3, kNaN), map), (ColorRange{-1.0, 1.0}));
        EXPECT_EQ(auto_range(std::vector<double>{}, map), (ColorRange{-1.0, 1.0}));
    }
}

TEST(ColorRange, ValuesThatDifferByMoreThanTheToleranceSpanTheMap) {
    // 1 and 1 + 3e-5: a real, if small, variation keeps its full range.
    std::vector<double> v;
    for (int i = 0; i <= 100; ++i) v.push_back(1.0 + 3e-5 * i / 100.0);
    const ColorRange r = auto_range(v, Colormap::jet);
    EXPECT_NEAR(r.lo, 1.0 + 0.06e-5, 1e-15);
    EXPECT_NEAR(r.hi, 1.0 + 2.94e-5, 1e-15);
}

TEST(ColorRange, PositionIsClampedToTheUnitInterval) {
    const ColorRange r{-2.0, 2.0};
    EXPECT_DOUBLE_EQ(range_position(r, 0.0), 0.5);
    EXPECT_DOUBLE_EQ(range_position(r, 1.0), 0.75);
    EXPECT_DOUBLE_EQ(range_position(r, 9.0), 1.0);
    EXPECT_DOUBLE_EQ(range_position(r, -9.0), 0.0);
}

TEST(ColorRange, ParsesAutoAndExplicitRanges) {
    EXPECT_FALSE(parse_range("auto").fixed.has_value());
    const RangeSpec s = parse_range(" -0.5 , +2e1 ");
    ASSERT_TRUE(s.fixed.has_value());
    EXPECT_DOUBLE_EQ(s.fixed->lo, -0.5);
    EXPECT_DOUBLE_EQ(s.fixed->hi, 20.0);
    EXPECT_EQ(resolve_range(s, std::vector<double>{100.0, 200.0}, Colormap::coolwarm), (ColorRange{-0.5, 20.0}));
}

std::string range_error(const std::string& text) {
    try {
        parse_range(text);
    } catch (const UserError& e) {
        return e.what();
    }
    return "no error";
}

TEST(ColorRange, RejectsMalformedRangesClearly) {
    EXPECT_EQ(range_error("1,1"), "invalid range '1,1': LO must be less than HI");
    EXPECT_EQ(range_error("2,1"), "invalid range '2,1': LO must be less than HI");
    EXPECT_EQ(range_error("x,1"), "invalid range 'x,1': LO is not a finite number");
    EXPECT_EQ(range_error("0,inf"), "invalid range '0,inf': HI is not a finite number");
    EXPECT_EQ(range_error("1"), "invalid range '1': expected auto or LO,HI (two numbers, e.g. -1,1)");
    EXPECT_EQ(range_error("1,2,3"), "invalid range '1,2,3': expected auto or LO,HI (two numbers, e.g. -1,1)");
    EXPECT_EQ(range_error(""), "invalid range '': expected auto or LO,HI (two numbers, e.g. -1,1)");
    EXPECT_EQ(range_error("1,"), "invalid range '1,': HI is not a finite number");
}

}  // namespace
}  // namespace imp
