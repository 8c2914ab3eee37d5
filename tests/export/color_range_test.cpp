#include "export/color_range.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "export/export_error.hpp"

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
    const ColorRange r = auto_range(v);
    // 1011 sorted values: the 2nd percentile sits at index 20.2, the 98th at 989.8;
    // the five low outliers shift the ramp's indices by 5.
    EXPECT_NEAR(r.lo, 1.0 + 15.2 / 1000.0, 1e-12);
    EXPECT_NEAR(r.hi, 1.0 + 984.8 / 1000.0, 1e-12);
}

TEST(ColorRange, AutoIgnoresUndefinedValues) {
    std::vector<double> v;
    for (int i = 0; i <= 100; ++i) v.push_back(i);
    v.push_back(kNaN);
    v.push_back(std::numeric_limits<double>::infinity());
    const ColorRange r = auto_range(v);
    EXPECT_DOUBLE_EQ(r.lo, 2.0);
    EXPECT_DOUBLE_EQ(r.hi, 98.0);
}

TEST(ColorRange, AutoIsSymmetricWhenItStraddlesZero) {
    std::vector<double> v;
    for (int i = 0; i <= 100; ++i) v.push_back(-1.0 + 4.0 * i / 100.0);   // -1 .. 3
    const ColorRange r = auto_range(v);
    EXPECT_NEAR(r.hi, 2.92, 1e-12);   // the 98th percentile
    EXPECT_DOUBLE_EQ(r.lo, -r.hi);
}

TEST(ColorRange, AutoStaysOneSidedWhenAllValuesHaveOneSign) {
    std::vector<double> v;
    for (int i = 0; i <= 100; ++i) v.push_back(-3.0 + 2.0 * i / 100.0);   // -3 .. -1
    const ColorRange r = auto_range(v);
    EXPECT_NEAR(r.lo, -2.96, 1e-12);
    EXPECT_NEAR(r.hi, -1.04, 1e-12);
}

TEST(ColorRange, DegenerateRangeWidensAboutZero) {
    // A sphere of radius 2: H = 0.5 everywhere; 0.5 lands at the top of the map.
    const ColorRange sphere = auto_range(std::vector<double>(50, 0.5));
    EXPECT_DOUBLE_EQ(sphere.lo, -0.5);
    EXPECT_DOUBLE_EQ(sphere.hi, 0.5);
    EXPECT_DOUBLE_EQ(range_position(sphere, 0.5), 1.0);
    const ColorRange inside_out = auto_range(std::vector<double>(50, -0.25));
    EXPECT_DOUBLE_EQ(range_position(inside_out, -0.25), 0.0);
    EXPECT_EQ(auto_range(std::vector<double>(50, 0.0)), (ColorRange{-1.0, 1.0}));
    EXPECT_EQ(auto_range(std::vector<double>(3, kNaN)), (ColorRange{-1.0, 1.0}));
    EXPECT_EQ(auto_range(std::vector<double>{}), (ColorRange{-1.0, 1.0}));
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
    EXPECT_EQ(resolve_range(s, std::vector<double>{100.0, 200.0}), (ColorRange{-0.5, 20.0}));
}

std::string range_error(const std::string& text) {
    try {
        parse_range(text);
    } catch (const ExportError& e) {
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
