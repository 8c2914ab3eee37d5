#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "tape/evaluators.hpp"
#include "tape/lane_math.hpp"

namespace imp {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Float inputs spread over many magnitudes, both signs, plus special values.
std::vector<float> inputs(float max_magnitude) {
    std::vector<float> v{0.0f, -0.0f, 0.5f, -0.5f, 1.5f, -1.5f, 2.5f, -2.5f, 1.0f, -1.0f,
                         0.49999997f, -0.49999997f, 8388607.5f, -8388607.5f, 8388608.0f,
                         1e-30f, -1e-30f, 1e-40f, std::numeric_limits<float>::min(),
                         kInf, -kInf, std::numeric_limits<float>::quiet_NaN()};
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> mant(1.0f, 2.0f);
    std::uniform_int_distribution<int> expo(-40, static_cast<int>(std::log2(max_magnitude)));
    for (int i = 0; i < 20000; ++i) {
        const float m = std::ldexp(mant(rng), expo(rng));
        v.push_back(i % 2 ? m : -m);
    }
    return v;
}

TEST(LaneMath, RoundingFunctionsAreExact) {
    for (float v : inputs(1e30f)) {
        if (std::isnan(v)) {
            EXPECT_TRUE(std::isnan(lane::floor(v)) && std::isnan(lane::ceil(v)) &&
                        std::isnan(lane::round(v)));
            continue;
        }
        EXPECT_EQ(lane::floor(v), std::floor(v)) << v;
        EXPECT_EQ(lane::ceil(v), std::ceil(v)) << v;
        EXPECT_EQ(lane::round(v), std::round(v)) << v;
        EXPECT_EQ(std::signbit(lane::floor(v)), std::signbit(std::floor(v))) << v;
        EXPECT_EQ(std::signbit(lane::ceil(v)), std::signbit(std::ceil(v))) << v;
        EXPECT_EQ(std::signbit(lane::round(v)), std::signbit(std::round(v))) << v;
        EXPECT_EQ(std::signbit(lane::trunc(v)), std::signbit(std::trunc(v))) << v;
    }
}

TEST(LaneMath, ExpIsAccurateOverTheWholeRange) {
    for (float v : inputs(256.0f)) {
        const double want = std::exp(static_cast<double>(v));
        const float got = lane::exp(v);
        if (std::isnan(v)) {
            EXPECT_TRUE(std::isnan(got));
        } else if (want > std::numeric_limits<float>::max()) {
            EXPECT_EQ(got, kInf) << v;
        } else if (want < std::numeric_limits<float>::min()) {
            EXPECT_NEAR(got, want, 2e-45) << v;   // subnormal: absolute error of an ulp
        } else {
            EXPECT_NEAR(got, want, 1e-6 * want) << v;
        }
    }
}

TEST(LaneMath, LogIsAccurateOverTheWholeRange) {
    for (float v : inputs(1e38f)) {
        const double want = std::log(static_cast<double>(v));
        const float got = lane::log(v);
        if (std::isnan(want)) {
            EXPECT_TRUE(std::isnan(got)) << v;
        } else if (std::isinf(want)) {
            EXPECT_EQ(got, static_cast<float>(want)) << v;
        } else {
            EXPECT_NEAR(got, want, 1e-6 * std::fmax(std::fabs(want), 1e-3)) << v;
        }
    }
    // Near 1, log is small: the error must be relative to it.
    for (float v : {1.0f + 1e-6f, 1.0f - 1e-6f, 1.0001f, 0.9999f}) {
        const double want = std::log(static_cast<double>(v));
        EXPECT_NEAR(lane::log(v), want, 1e-6 * std::fabs(want)) << v;
    }
}

TEST(LaneMath, SinCosAreAccurateWithinTheirRange) {
    for (float v : inputs(lane::kTrigLimit)) {
        if (!(std::fabs(v) <= lane::kTrigLimit)) continue;
        const lane::SinCos sc = lane::sincos(v);
        EXPECT_NEAR(sc.s, std::sin(static_cast<double>(v)), 2e-7) << v;
        EXPECT_NEAR(sc.c, std::cos(static_cast<double>(v)), 2e-7) << v;
    }
    // Relative accuracy for small arguments, where sin x ~ x.
    for (float v : {1e-3f, -1e-5f, 1e-20f, 3e-38f})
        EXPECT_NEAR(lane::sincos(v).s, std::sin(static_cast<double>(v)), 1e-6 * std::fabs(v)) << v;
}

TEST(LaneMath, Atan2MatchesLibmIncludingSignedZerosAndInfinities) {
    const float special[] = {0.0f, -0.0f, 1.0f, -1.0f, 3.5f, -3.5f, 1e-30f, -1e-30f, 1e30f,
                             -1e30f, kInf, -kInf};
    for (float y : special)
        for (float x : special) {
            // Rounded to float: 1e-30 / 1e30 underflows to 0.
            const float want = static_cast<float>(
                std::atan2(static_cast<double>(y), static_cast<double>(x)));
            const float got = lane::atan2(y, x);
            EXPECT_NEAR(got, want, 1e-6 * std::fabs(want)) << "atan2(" << y << ", " << x << ")";
            EXPECT_EQ(std::signbit(got), std::signbit(want)) << "atan2(" << y << ", " << x << ")";
        }
    EXPECT_TRUE(std::isnan(lane::atan2(std::numeric_limits<float>::quiet_NaN(), 1.0f)));
    EXPECT_TRUE(std::isnan(lane::atan2(1.0f, std::numeric_limits<float>::quiet_NaN())));
    std::mt19937 rng(8);
    std::uniform_real_distribution<float> d(-5.0f, 5.0f);
    for (int i = 0; i < 100000; ++i) {
        const float y = d(rng), x = d(rng);
        const double want = std::atan2(static_cast<double>(y), static_cast<double>(x));
        EXPECT_NEAR(lane::atan2(y, x), want, 1e-6 * std::fabs(want)) << y << ", " << x;
    }
}

// Through the batch evaluator, including the libm fallback past kTrigLimit.
TEST(LaneMath, BatchTranscendentalsMatchDouble) {
    const std::vector<float> xs = inputs(1e6f);
    const std::vector<float> zero(xs.size(), 0.0f);
    for (Op op : {Op::Sin, Op::Cos, Op::Tan, Op::Asin, Op::Acos, Op::Atan, Op::Exp, Op::Log,
                  Op::Floor, Op::Ceil, Op::Round}) {
        Graph g;
        Tape t = Tape::compile(g, g.unary(op, g.x()));
        BatchEvaluator be(t);
        std::vector<float> out(xs.size());
        be.eval(xs.data(), zero.data(), zero.data(), xs.size(), out.data());
        for (std::size_t i = 0; i < xs.size(); ++i) {
            const double want = apply_op(op, xs[i], 0.0);
            const double fwant = static_cast<float>(want);   // may be inf or 0 in float
            if (std::isnan(want)) {
                EXPECT_TRUE(std::isnan(out[i])) << op_name(op) << " " << xs[i];
            } else if (std::isinf(fwant)) {
                EXPECT_EQ(out[i], fwant) << op_name(op) << " " << xs[i];
            } else if (fwant == 0.0) {
                EXPECT_NEAR(out[i], 0.0, 2e-45) << op_name(op) << " " << xs[i];
            } else {
                const bool trig = op == Op::Sin || op == Op::Cos;
                const double rel = op == Op::Tan ? 2e-6 : 1e-6;
                const double tol = trig ? 2e-7 : rel * std::fabs(want) + 2e-45;
                EXPECT_NEAR(out[i], want, tol) << op_name(op) << " " << xs[i];
            }
        }
    }
}

}  // namespace
}  // namespace imp
