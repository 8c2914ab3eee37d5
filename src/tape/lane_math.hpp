#pragma once
// Float math for the batch evaluator's lane loops, written without branches or libm
// calls so that GCC vectorises it at the baseline x86-64 (SSE2) without -ffast-math:
// libm's sinf/expf/logf/floorf are opaque calls (or, for floor, SSE4.1 instructions)
// that keep a loop scalar. Selects are ternaries, which compile to packed compares and
// blends. Accuracy: a few float ulps (relative error below 1e-6) over the ranges
// stated per function; outside them the caller falls back to libm.

#include <bit>
#include <numbers>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace imp::lane {

inline constexpr float kInf = std::numeric_limits<float>::infinity();
inline constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// A tape constant as a float lane value. Constants too small for a normal float keep
// their sign as the smallest normal float instead of becoming 0: fields use such
// constants (1e-100, say) to keep a term off a kink, which works in float only if the
// constant stays on the same side of 0. Values move by 1.2e-38 at most.
inline float constant(double c) {
    const float f = static_cast<float>(c);
    return (c != 0.0 && std::fabs(f) < std::numeric_limits<float>::min())
               ? std::copysign(std::numeric_limits<float>::min(), f)
               : f;
}

// std::fmin/fmax semantics (a NaN operand yields the other one) written as selects, so
// they compile to packed compares and blends; libm's fminf is not vectorised.
inline float min(float a, float b) { return (a < b || b != b) ? a : b; }
inline float max(float a, float b) { return (a > b || b != b) ? a : b; }

// Floats at or above 2^23 in magnitude are integers already.
inline constexpr float kIntegral = 8388608.0f;

// Rounds to the nearest integer (ties to even) for |v| < 2^22: adding 1.5 * 2^23
// pushes the fraction bits out of the mantissa. Needs strict float semantics, which
// is what we compile with (no -ffast-math).
inline float round_even(float v) {
    constexpr float kMagic = 12582912.0f;
    return (v + kMagic) - kMagic;
}

// Truncation toward zero through int32 (cvttps2dq). Where v would not fit, c is 0 (so
// the conversion is always defined) and v - c adds v back: such floats are integers
// already, and inf and NaN pass through. copysign keeps trunc(-0.5) = -0. (Written
// with arithmetic rather than a second select, which GCC would not vectorise for AVX2.)
inline float trunc(float v) {
    const float c = std::fabs(v) < kIntegral ? v : 0.0f;
    const float t = static_cast<float>(static_cast<std::int32_t>(c));
    return std::copysign(t + (v - c), v);
}

inline float floor(float v) {
    const float t = trunc(v);
    return t > v ? t - 1.0f : t;
}

inline float ceil(float v) {
    const float t = trunc(v);
    return t < v ? t + 1.0f : t;
}

// Halfway cases away from zero, as std::round. |v| - trunc(|v|) is exact.
inline float round(float v) {
    const float m = std::fabs(v);
    const float t = trunc(m);
    const float r = m - t >= 0.5f ? t + 1.0f : t;
    return std::copysign(r, v);
}

// Below this magnitude sin and cos reduce accurately with a three-part pi/2 (each part
// has few enough bits that k * part is exact for k < 2^13).
inline constexpr float kTrigLimit = 8192.0f;

// How many of the n arguments lie beyond kTrigLimit (or are inf or NaN): a loop that
// vectorises, so the lanes that need libm are looked for one by one only when some do.
inline int beyond_trig_range(const float* v, std::size_t n) {
    int count = 0;
    for (std::size_t i = 0; i < n; ++i) count += std::fabs(v[i]) <= kTrigLimit ? 0 : 1;
    return count;
}

struct SinCos {
    float s, c;
};

// sin and cos of v for |v| <= kTrigLimit (other lanes give garbage, finite or NaN).
inline SinCos sincos(float v) {
    constexpr float kTwoOverPi = 0.636619772367581343f;
    constexpr float kPiOver2A = 1.5703125f;                  // 10 significant bits
    constexpr float kPiOver2B = 4.83751296997070312e-4f;     // next bits
    constexpr float kPiOver2C = 7.54978995489188216e-8f;     // the rest
    const float x = std::fabs(v) <= kTrigLimit ? v : 0.0f;
    const float k = round_even(x * kTwoOverPi);
    const float r = ((x - k * kPiOver2A) - k * kPiOver2B) - k * kPiOver2C;   // |r| <~ pi/4
    const float r2 = r * r;
    // Taylor series to r^9 and r^10: truncation error below 2e-9 on |r| <= pi/4.
    const float s = r + r * r2 * (-1.0f / 6 + r2 * (1.0f / 120 + r2 * (-1.0f / 5040 +
                                   r2 * (1.0f / 362880))));
    const float c = 1.0f + r2 * (-0.5f + r2 * (1.0f / 24 + r2 * (-1.0f / 720 +
                                   r2 * (1.0f / 40320 + r2 * (-1.0f / 3628800)))));
    // Quadrant q = k mod 4: sin x = (s, c, -s, -c)[q], cos x = (c, -s, -c, s)[q].
    const std::int32_t q = static_cast<std::int32_t>(k) & 3;
    const float sin_abs = (q & 1) ? c : s;
    const float cos_abs = (q & 1) ? s : c;
    return {(q & 2) ? -sin_abs : sin_abs, ((q + 1) & 2) ? -cos_abs : cos_abs};
}

// tan x = sin x / cos x. Near a pole the reduced argument makes the small one of them
// (sin or cos of r) accurate relative to itself, so the ratio keeps its precision.
inline float tan(float v) {
    const SinCos sc = sincos(v);
    return sc.s / sc.c;
}

// atan a for 0 <= a <= 1: reduced to |u| <= tan(pi/8) by atan a = pi/4 + atan u,
// u = (a - 1) / (a + 1), then the Taylor series to u^19 (error below 5e-10).
inline float atan_unit(float a) {
    constexpr float kTanPiOver8 = 0.414213562373095049f;
    constexpr float kPiOver4 = std::numbers::pi_v<float> / 4;
    const bool reduce = a > kTanPiOver8;
    const float u = reduce ? (a - 1.0f) / (a + 1.0f) : a;
    const float u2 = u * u;
    float p = 1.0f / 19;
    p = p * -u2 + 1.0f / 17;
    p = p * -u2 + 1.0f / 15;
    p = p * -u2 + 1.0f / 13;
    p = p * -u2 + 1.0f / 11;
    p = p * -u2 + 1.0f / 9;
    p = p * -u2 + 1.0f / 7;
    p = p * -u2 + 1.0f / 5;
    p = p * -u2 + 1.0f / 3;
    p = p * -u2 + 1.0f;
    return (reduce ? kPiOver4 : 0.0f) + u * p;
}

// atan2(y, x) with std::atan2's results for signed zeros and infinities: the smaller of
// |x|, |y| over the larger goes through atan_unit, then the octant is restored.
inline float atan2(float y, float x) {
    constexpr float kPi = std::numbers::pi_v<float>;
    const float ax = std::fabs(x), ay = std::fabs(y);
    const bool steep = ay > ax;
    const float lo = steep ? ax : ay, hi = steep ? ay : ax;
    // 0/0 is the angle 0, inf/inf the angle pi/4 (then mirrored below).
    const float ratio = hi == 0.0f ? 0.0f : (lo == hi ? 1.0f : lo / hi);
    float r = atan_unit(ratio);
    r = steep ? kPi / 2 - r : r;
    r = std::signbit(x) ? kPi - r : r;
    r = std::copysign(r, y);
    return (x != x || y != y) ? kNaN : r;
}

inline float atan(float v) { return atan2(v, 1.0f); }

// asin and acos through atan2; (1 - v)(1 + v) is exact enough near +-1, and outside
// [-1, 1] the square root is NaN, as asin and acos are.
inline float asin(float v) { return atan2(v, std::sqrt((1.0f - v) * (1.0f + v))); }
inline float acos(float v) { return atan2(std::sqrt((1.0f - v) * (1.0f + v)), v); }

// e^v for every float v (overflow to inf, underflow through the subnormals to 0, NaN).
inline float exp(float v) {
    constexpr float kLog2e = 1.44269504088896341f;
    constexpr float kLn2Hi = 0.693359375f;                // 9 significant bits
    constexpr float kLn2Lo = -2.12194440054690583e-4f;
    // Past these the result is inf or 0 anyway; clamping keeps k in range (NaN goes low
    // and is put back at the end).
    const float x = v <= 89.0f ? (v >= -110.0f ? v : -110.0f) : 89.0f;
    const float k = round_even(x * kLog2e);
    const float r = (x - k * kLn2Hi) - k * kLn2Lo;   // |r| <= ln2 / 2
    // Taylor series to r^7: truncation error below 6e-9 on |r| <= ln2 / 2.
    const float p = 1.0f + r * (1.0f + r * (0.5f + r * (1.0f / 6 + r * (1.0f / 24 +
                               r * (1.0f / 120 + r * (1.0f / 720 + r * (1.0f / 5040)))))));
    // 2^k in two factors, each a normal float, so over- and underflow happen in the
    // multiplication, correctly rounded.
    const std::int32_t ki = static_cast<std::int32_t>(k);
    const std::int32_t k1 = ki / 2, k2 = ki - k1;
    const float s1 = std::bit_cast<float>((k1 + 127) << 23);
    const float s2 = std::bit_cast<float>((k2 + 127) << 23);
    const float e = p * s1 * s2;
    return v != v ? v : e;
}

// Natural log: -inf at 0, NaN below 0 and for NaN, inf at inf; subnormals handled.
inline float log(float v) {
    constexpr float kLn2 = 0.693147180559945309f;
    constexpr float kSqrt2 = 1.41421356237309505f;
    constexpr float kMinNormal = std::numeric_limits<float>::min();
    // Scale subnormals into the normal range (2^23) and remember it in the exponent.
    const bool subnormal = v < kMinNormal;
    const float x = subnormal ? v * 8388608.0f : v;
    const std::int32_t bits = std::bit_cast<std::int32_t>(x);
    std::int32_t e = ((bits >> 23) & 0xff) - 127 - (subnormal ? 23 : 0);
    float m = std::bit_cast<float>((bits & 0x7fffff) | 0x3f800000);   // [1, 2)
    const bool high = m > kSqrt2;
    m = high ? m * 0.5f : m;                                           // [sqrt(1/2), sqrt(2)]
    e = high ? e + 1 : e;
    // log m = 2 atanh(s), s = (m - 1) / (m + 1), |s| <= 0.172: series to s^11.
    const float s = (m - 1.0f) / (m + 1.0f);
    const float s2 = s * s;
    const float t = 2.0f * s * (1.0f + s2 * (1.0f / 3 + s2 * (1.0f / 5 + s2 * (1.0f / 7 +
                                          s2 * (1.0f / 9 + s2 * (1.0f / 11))))));
    float r = static_cast<float>(e) * kLn2 + t;
    r = v == 0.0f ? -kInf : r;
    r = v == kInf ? kInf : r;
    return (v < 0.0f || v != v) ? kNaN : r;
}

}  // namespace imp::lane
