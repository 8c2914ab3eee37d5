// The order statistics and the radix selection behind them, of the values and of their
// magnitudes, against sorted copies: spread, clustered, duplicated and adversarially
// ordered values.

#include "export/order_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "export/radix_select.hpp"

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

// Ranks at both ends, at the colour range's percentiles and in the middle.
std::vector<std::size_t> ranks_to_check(std::size_t finite) {
    std::vector<std::size_t> ranks = {0, finite - 1, finite / 2, finite / 50, finite / 50 + 1,
                                      finite * 49 / 50, finite * 49 / 50 + 1, 1, finite - 2};
    ranks.erase(std::remove_if(ranks.begin(), ranks.end(), [finite](std::size_t r) { return r >= finite; }),
                ranks.end());
    return ranks;
}

// Ordered by value and by magnitude, both selections give the sorted copy's values.
void expect_order_statistics(const std::vector<double>& values, const char* what) {
    for (OrderBy by : {OrderBy::value, OrderBy::magnitude}) {
        const char* order = by == OrderBy::value ? "by value" : "by magnitude";
        const std::vector<double> sorted = sorted_finite(values, by);
        ASSERT_EQ(count_finite(values), sorted.size()) << what;
        const std::vector<std::size_t> ranks = ranks_to_check(sorted.size());
        const std::vector<double> got = finite_order_statistics(values, ranks, by);
        const std::vector<double> radix = radix_select(values, ranks, by);
        ASSERT_EQ(got.size(), ranks.size());
        for (std::size_t k = 0; k < ranks.size(); ++k) {
            EXPECT_EQ(got[k], sorted[ranks[k]]) << what << ", " << order << ", rank " << ranks[k];
            EXPECT_EQ(radix[k], sorted[ranks[k]]) << what << ", " << order << ", rank " << ranks[k] << " (radix)";
        }
    }
}

TEST(OrderStatistics, SpreadValuesOfBothSigns) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> normal(0.0, 3.0);
    std::vector<double> v(100000);
    for (double& x : v) x = normal(rng);
    expect_order_statistics(v, "normal");
    std::uniform_real_distribution<double> wide(-1e300, 1e300);
    for (double& x : v) x = wide(rng);
    expect_order_statistics(v, "wide");
}

TEST(OrderStatistics, ClusteredValuesWithAFewWildOnes) {
    // A sphere's mean curvature up to float noise, and a crease's wild values.
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> noise(-1e-7, 1e-7);
    std::vector<double> v(200000);
    for (double& x : v) x = 1.0 + noise(rng);
    for (std::size_t i = 0; i < v.size(); i += 97) v[i] = (i % 2 ? 1e6 : -1e6) * noise(rng) * 1e7;
    expect_order_statistics(v, "clustered");
}

TEST(OrderStatistics, ManyEqualValuesAndSignedZeros) {
    std::vector<double> v(50000, 0.0);
    for (std::size_t i = 0; i < v.size(); i += 3) v[i] = -0.0;
    for (std::size_t i = 0; i < 600; ++i) v[i * 7] = -2.0;
    for (std::size_t i = 0; i < 700; ++i) v[i * 11 + 1] = 5.0;
    expect_order_statistics(v, "zeros");
    const std::vector<std::size_t> rank = {0};
    EXPECT_FALSE(std::signbit(finite_order_statistics(std::vector<double>{-0.0, -0.0}, rank)[0]));
    expect_order_statistics(std::vector<double>(1000, 0.25), "all equal");
}

TEST(OrderStatistics, UndefinedValuesAreLeftOut) {
    std::vector<double> v;
    for (int i = 0; i < 20000; ++i) v.push_back(i % 5 == 0 ? kNaN : i % 7 == 0 ? (i % 2 ? kInf : -kInf) : i * 0.5);
    expect_order_statistics(v, "with NaN and infinities");
    expect_order_statistics({kNaN, 3.0, kNaN}, "one finite");
    expect_order_statistics({2.0, 1.0}, "two");
}

TEST(OrderStatistics, OrderThatMisleadsTheSample) {
    // The sample takes every (n / 4096)-th value: here those are all the smallest,
    // so its brackets are wrong and the radix selection must find the ranks.
    const std::size_t n = 4096 * 16;
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = i % 16 == 0 ? -1.0 - static_cast<double>(i) : static_cast<double>(i);
    expect_order_statistics(v, "misleading");
}

TEST(OrderStatistics, MagnitudesOrderBothSignsTogether) {
    const std::vector<double> v = {-3.0, 1.0, -0.5, kNaN, 2.0, -0.0, -kInf};
    const std::vector<std::size_t> ranks = {0, 1, 2, 3, 4};
    EXPECT_EQ(finite_order_statistics(v, ranks, OrderBy::magnitude), (std::vector<double>{0.0, 0.5, 1.0, 2.0, 3.0}));
    EXPECT_EQ(finite_order_statistics(v, ranks), (std::vector<double>{-3.0, -0.5, 0.0, 1.0, 2.0}));
    EXPECT_FALSE(std::signbit(finite_order_statistics(v, ranks, OrderBy::magnitude)[0]));
}

TEST(OrderStatistics, ABracketOfManyValuesStillSelectsExactly) {
    // The median's bracket holds about a tenth of two million distinct values: on a
    // few cores more than each collects, so the radix selection takes over.
    std::vector<double> v(2000000);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<double>((i * 7919) % v.size());
    const std::vector<std::size_t> ranks = {v.size() / 2, v.size() / 2 + 1};
    const std::vector<double> got = finite_order_statistics(v, ranks);
    EXPECT_EQ(got[0], static_cast<double>(v.size() / 2));
    EXPECT_EQ(got[1], static_cast<double>(v.size() / 2 + 1));
}

TEST(OrderStatistics, RanksBeyondTheFiniteValuesAreRefused) {
    const std::vector<double> v = {1.0, kNaN, 2.0};
    EXPECT_THROW(finite_order_statistics(v, std::vector<std::size_t>{2}), std::out_of_range);
    EXPECT_TRUE(finite_order_statistics(v, std::vector<std::size_t>{}).empty());
}

}  // namespace
}  // namespace imp
