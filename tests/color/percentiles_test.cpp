// The percentiles of the finite values and of their magnitudes, against sorted copies:
// spread, clustered, duplicated and adversarially ordered values.

#include "color/percentiles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace imp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The finite values (or their magnitudes), sorted.
std::vector<double> sorted_finite(const std::vector<double>& values, OrderBy by) {
    std::vector<double> out;
    for (double v : values) {
        if (std::isfinite(v)) out.push_back(by == OrderBy::magnitude ? std::abs(v) : v);
    }
    std::sort(out.begin(), out.end());
    return out;
}

// numpy's percentile of sorted values: linear between the order statistics either side.
double reference_percentile(const std::vector<double>& sorted, double pct) {
    const double x = pct / 100.0 * static_cast<double>(sorted.size() - 1);
    const auto i = static_cast<std::size_t>(std::floor(x));
    if (i + 1 >= sorted.size()) return sorted[i];
    return sorted[i] + (x - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

// Percentiles at both ends, at ranks 1 and n - 2, at the colour range's and in the middle.
std::vector<double> percentiles_to_check(std::size_t finite) {
    std::vector<double> pcts = {0.0, 2.0, 50.0, 98.0, 100.0};
    if (finite > 2) {
        const double step = 100.0 / static_cast<double>(finite - 1);
        pcts.insert(pcts.end(), {step, 100.0 - step, 2.0 + 0.5 * step});
    }
    std::sort(pcts.begin(), pcts.end());
    return pcts;
}

// Ordered by value and by magnitude, with the percentiles asked for together and one
// by one, the percentiles are the sorted copy's.
void expect_percentiles(const std::vector<double>& values, const char* what) {
    for (OrderBy by : {OrderBy::value, OrderBy::magnitude}) {
        const char* order = by == OrderBy::value ? "by value" : "by magnitude";
        const std::vector<double> sorted = sorted_finite(values, by);
        ASSERT_EQ(count_finite(values), sorted.size()) << what;
        const std::vector<double> pcts = percentiles_to_check(sorted.size());
        ASSERT_EQ(pcts.size(), sorted.size() > 2 ? 8u : 5u);
        const std::vector<double> together =
            finite_percentiles(values, {pcts[0], pcts[1], pcts[2], pcts[3], pcts[4]}, by);
        ASSERT_EQ(together.size(), 5u);
        for (std::size_t k = 0; k < 5; ++k) {
            EXPECT_EQ(together[k], reference_percentile(sorted, pcts[k])) << what << ", " << order << ", " << pcts[k];
        }
        for (double pct : pcts) {
            EXPECT_EQ(finite_percentiles(values, {pct}, by).at(0), reference_percentile(sorted, pct))
                << what << ", " << order << ", " << pct << " alone";
        }
    }
}

TEST(FinitePercentiles, SpreadValuesOfBothSigns) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> normal(0.0, 3.0);
    std::vector<double> v(100000);
    for (double& x : v) x = normal(rng);
    expect_percentiles(v, "normal");
    std::uniform_real_distribution<double> wide(-1e300, 1e300);
    for (double& x : v) x = wide(rng);
    expect_percentiles(v, "wide");
}

TEST(FinitePercentiles, ClusteredValuesWithAFewWildOnes) {
    // A sphere's mean curvature up to float noise, and a crease's wild values.
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> noise(-1e-7, 1e-7);
    std::vector<double> v(200000);
    for (double& x : v) x = 1.0 + noise(rng);
    for (std::size_t i = 0; i < v.size(); i += 97) v[i] = (i % 2 ? 1e6 : -1e6) * noise(rng) * 1e7;
    expect_percentiles(v, "clustered");
}

TEST(FinitePercentiles, ManyEqualValuesAndSignedZeros) {
    std::vector<double> v(50000, 0.0);
    for (std::size_t i = 0; i < v.size(); i += 3) v[i] = -0.0;
    for (std::size_t i = 0; i < 600; ++i) v[i * 7] = -2.0;
    for (std::size_t i = 0; i < 700; ++i) v[i * 11 + 1] = 5.0;
    expect_percentiles(v, "zeros");
    // -0 counts as 0, so that no range shows -0.
    EXPECT_FALSE(std::signbit(finite_percentiles(std::vector<double>{-0.0, -0.0}, {0.0}).at(0)));
    EXPECT_FALSE(std::signbit(finite_percentiles(std::vector<double>{-0.0, -0.0}, {100.0}).at(0)));
    expect_percentiles(std::vector<double>(1000, 0.25), "all equal");
}

TEST(FinitePercentiles, UndefinedValuesAreLeftOut) {
    std::vector<double> v;
    for (int i = 0; i < 20000; ++i) v.push_back(i % 5 == 0 ? kNaN : i % 7 == 0 ? (i % 2 ? kInf : -kInf) : i * 0.5);
    expect_percentiles(v, "with NaN and infinities");
    expect_percentiles({kNaN, 3.0, kNaN}, "one finite");
    expect_percentiles({2.0, 1.0}, "two");
}

TEST(FinitePercentiles, OrdersThatDefeatASample) {
    // Every 16th value the smallest: a sample taken at a stride sees only those.
    const std::size_t n = 4096 * 16;
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = i % 16 == 0 ? -1.0 - static_cast<double>(i) : static_cast<double>(i);
    expect_percentiles(v, "interleaved");
    std::sort(v.begin(), v.end());
    expect_percentiles(v, "sorted");
    std::reverse(v.begin(), v.end());
    expect_percentiles(v, "reversed");
}

TEST(FinitePercentiles, MagnitudesOrderBothSignsTogether) {
    const std::vector<double> v = {-3.0, 1.0, -0.5, kNaN, 2.0, -0.0, -kInf};
    EXPECT_EQ(finite_percentiles(v, {0.0, 25.0, 50.0, 75.0, 100.0}, OrderBy::magnitude),
              (std::vector<double>{0.0, 0.5, 1.0, 2.0, 3.0}));
    EXPECT_EQ(finite_percentiles(v, {0.0, 25.0, 50.0, 75.0, 100.0}), (std::vector<double>{-3.0, -0.5, 0.0, 1.0, 2.0}));
    EXPECT_FALSE(std::signbit(finite_percentiles(v, {0.0}, OrderBy::magnitude)[0]));
    // Asked for in descending order, the same values.
    EXPECT_EQ(finite_percentiles(v, {100.0, 50.0, 0.0}), (std::vector<double>{2.0, 0.0, -3.0}));
}

TEST(FinitePercentiles, ManyDistinctValuesSelectExactly) {
    // Two million distinct values in a scrambled order; the median lies halfway between
    // the order statistics n/2 - 1 and n/2.
    std::vector<double> v(2000000);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<double>((i * 7919) % v.size());
    const std::vector<double> got = finite_percentiles(v, {0.0, 50.0, 100.0});
    EXPECT_EQ(got[0], 0.0);
    EXPECT_EQ(got[1], static_cast<double>(v.size() / 2) - 0.5);
    EXPECT_EQ(got[2], static_cast<double>(v.size() - 1));
}

TEST(FinitePercentiles, PercentilesAreClampedAndNoFiniteValueGivesNone) {
    const std::vector<double> v = {1.0, kNaN, 2.0};
    EXPECT_EQ(finite_percentiles(v, {-5.0, 150.0}), (std::vector<double>{1.0, 2.0}));
    EXPECT_TRUE(finite_percentiles(std::vector<double>{kNaN, kInf}, {50.0}).empty());
    EXPECT_TRUE(finite_percentiles(std::vector<double>{}, {50.0}).empty());
    EXPECT_TRUE(finite_percentiles(v, {}).empty());
}

}  // namespace
}  // namespace imp
