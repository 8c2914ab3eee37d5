#pragma once
// Interval arithmetic: for each op, an interval that contains op(a, b) for every a and
// b in the operand intervals, as RealArithmetic computes it in double. Basic arithmetic
// rounds to nearest, which is monotonic, so evaluating at the endpoints already bounds
// the rounded results; libm functions are only faithful to about an ulp, so their
// endpoint values are widened outward by a few ulps.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <vector>

#include <glm/glm.hpp>

#include "tape/domain_values.hpp"
#include "tape/tape.hpp"

namespace imp {

namespace interval {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

inline constexpr Interval kEverything{-kInf, kInf};

inline double down(double v) { return std::nextafter(std::nextafter(v, -kInf), -kInf); }
inline double up(double v) { return std::nextafter(std::nextafter(v, kInf), kInf); }

// [f(lo), f(hi)] widened, for an increasing libm function f.
template <class F>
inline Interval increasing(Interval a, F f) { return {down(f(a.lo)), up(f(a.hi))}; }

inline bool contains_zero(Interval a) { return a.lo <= 0.0 && 0.0 <= a.hi; }

// The hull of some values (NaN ones, from 0 * inf or inf / inf at an endpoint, are
// skipped: they stand for limits the other values already bound).
inline Interval hull(std::initializer_list<double> values) {
    Interval r{kInf, -kInf};
    for (double v : values) {
        r.lo = std::fmin(r.lo, v);
        r.hi = std::fmax(r.hi, v);
    }
    return r;
}

inline Interval intersect(Interval a, Interval b) { return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)}; }

inline Interval abs(Interval a) {
    if (a.lo >= 0.0) return a;
    if (a.hi <= 0.0) return {-a.hi, -a.lo};
    return {0.0, std::max(-a.lo, a.hi)};
}

inline Interval square(Interval a) {
    const Interval m = abs(a);
    return {m.lo * m.lo, m.hi * m.hi};
}

inline Interval sqrt(Interval a) {
    if (a.hi < 0.0) return kEverything;
    // sqrt is correctly rounded, so no widening; the negative part is undefined.
    return {std::sqrt(std::max(a.lo, 0.0)), std::sqrt(a.hi)};
}

// Whether some phase + 2 k pi lies in [lo, hi], give or take rounding (answering yes
// when unsure only widens the result).
inline bool hits(double lo, double hi, double phase) {
    const double k = std::ceil((lo - phase) / kTwoPi - 1e-9);
    return phase + k * kTwoPi <= hi + 1e-9 * std::max(1.0, std::fabs(hi));
}

// sin over [lo, hi] if phase = 0; cos is sin shifted by pi/2: maxima of sin at
// pi/2 + 2k pi, of cos at 2k pi.
inline Interval sin_or_cos(Interval a, bool cosine) {
    if (!(a.hi - a.lo < kTwoPi) || std::fabs(a.lo) > 1e15 || std::fabs(a.hi) > 1e15)
        return {-1.0, 1.0};
    const double max_phase = cosine ? 0.0 : kPi / 2;
    const double min_phase = cosine ? kPi : -kPi / 2;
    auto f = [cosine](double v) { return cosine ? std::cos(v) : std::sin(v); };
    Interval r = hull({f(a.lo), f(a.hi)});
    r = {down(r.lo), up(r.hi)};
    if (hits(a.lo, a.hi, max_phase)) r.hi = 1.0;
    if (hits(a.lo, a.hi, min_phase)) r.lo = -1.0;
    return {std::max(r.lo, -1.0), std::min(r.hi, 1.0)};
}

inline Interval tan(Interval a) {
    // Increasing between the poles at pi/2 + k pi; a pole inside means anything.
    if (!(a.hi - a.lo < kPi) || std::fabs(a.lo) > 1e15 || std::fabs(a.hi) > 1e15)
        return kEverything;
    const double k = std::ceil((a.lo - kPi / 2) / kPi - 1e-9);
    if (kPi / 2 + k * kPi <= a.hi + 1e-9 * std::max(1.0, std::fabs(a.hi))) return kEverything;
    return increasing(a, [](double v) { return std::tan(v); });
}

// asin/acos: defined on [-1, 1]; the rest of the range is dropped.
inline Interval inverse_sine(Interval a, bool cosine) {
    if (a.hi < -1.0 || a.lo > 1.0) return kEverything;
    const Interval c{std::max(a.lo, -1.0), std::min(a.hi, 1.0)};
    if (cosine) return {down(std::acos(c.hi)), up(std::acos(c.lo))};
    return increasing(c, [](double v) { return std::asin(v); });
}

inline Interval log(Interval a) {
    if (a.hi < 0.0) return kEverything;
    if (a.lo <= 0.0) return {-kInf, up(std::log(a.hi))};
    return increasing(a, [](double v) { return std::log(v); });
}

inline Interval mul(Interval a, Interval b) {
    return hull({a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi});
}

inline Interval div(Interval a, Interval b) {
    if (contains_zero(b)) return kEverything;
    return hull({a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi});
}

// atan2(a, b), the angle of (b, a) in [-pi, pi].
inline Interval atan2(Interval a, Interval b) {
    const Interval all{down(-kPi), up(kPi)};
    // Around the origin, or across the branch cut on the negative b axis, anything.
    if (contains_zero(a) && (b.lo < 0.0 || contains_zero(b))) return all;
    // Elsewhere the angle is continuous over the box, and the box is convex and misses
    // the origin, so its extremes are at corners.
    Interval r = hull({std::atan2(a.lo, b.lo), std::atan2(a.lo, b.hi), std::atan2(a.hi, b.lo),
                       std::atan2(a.hi, b.hi)});
    return intersect({down(r.lo), up(r.hi)}, all);
}

// a^n for an integer n, with a^0 = 1 everywhere (as std::pow has it).
inline Interval integer_power(Interval a, double n) {
    if (n == 0.0) return {1.0, 1.0};
    auto p = [n](double v) { return std::pow(v, n); };
    const bool even = std::fmod(n, 2.0) == 0.0;
    if (n < 0.0 && contains_zero(a)) return kEverything;
    if (even && contains_zero(a)) {
        const double m = std::max(-a.lo, a.hi);
        return {0.0, up(p(m))};
    }
    // Monotonic on the interval (it has one sign, or n is odd and positive).
    const Interval r = hull({p(a.lo), p(a.hi)});
    return {down(r.lo), up(r.hi)};
}

inline Interval pow(Interval a, Interval b) {
    if (b.lo == b.hi && std::isfinite(b.lo) && std::floor(b.lo) == b.lo)
        return integer_power(a, b.lo);
    // Otherwise the base must be non-negative: drop the negative part, which only
    // integer exponents define, unless the exponent range may hold integers.
    if (a.hi < 0.0) return kEverything;
    if (a.lo < 0.0) {
        // (Infinite exponents are defined for negative bases too: (-2)^inf = inf.)
        if (b.lo != b.hi || !std::isfinite(b.lo)) return kEverything;
        a.lo = 0.0;
    }
    // For a >= 0, a^b is monotonic in a for each b and in b for each a, so its
    // extremes over the box are at corners.
    const Interval r = hull({std::pow(a.lo, b.lo), std::pow(a.lo, b.hi), std::pow(a.hi, b.lo),
                             std::pow(a.hi, b.hi)});
    return {down(r.lo), up(r.hi)};
}

// a - b floor(a / b). Its composition of interval ops always holds; when b has one
// sign, the result also lies between 0 and b, up to the rounding of the ops, which
// is at most a few ulps of |a| + |b|.
inline Interval mod(Interval a, Interval b) {
    const Interval q = div(a, b);
    const Interval fq{std::floor(q.lo), std::floor(q.hi)};
    Interval composed{a.lo - mul(b, fq).hi, a.hi - mul(b, fq).lo};
    if (!(composed.lo <= composed.hi)) composed = kEverything;
    if (contains_zero(b)) return composed;
    const double slack = 1e-14 * (std::max(std::fabs(a.lo), std::fabs(a.hi)) +
                                  std::max(std::fabs(b.lo), std::fabs(b.hi))) +
                         std::numeric_limits<double>::denorm_min();
    const Interval range = b.lo > 0.0 ? Interval{-slack, b.hi + slack}
                                      : Interval{b.lo - slack, slack};
    const Interval r = intersect(composed, range);
    return r.lo <= r.hi ? r : range;
}

}  // namespace interval

// The interval domain (field/scalar_domain.hpp): x, y and z range over the box
// [lo, hi]. Each min/max also records, in tape order, which operand the box proved to
// be the result everywhere in it.
struct IntervalArithmetic {
    using Value = Interval;

    glm::dvec3 lo{0.0}, hi{0.0};
    std::vector<Choice>* choices = nullptr;   // one entry per min/max instruction
    std::size_t next_choice = 0;

    static Interval constant(double c) { return {c, c}; }
    Interval coordinate(int axis) const { return {lo[axis], hi[axis]}; }

    static Interval neg(Interval a) { return {-a.hi, -a.lo}; }
    static Interval abs(Interval a) { return interval::abs(a); }
    static Interval square(Interval a) { return interval::square(a); }
    static Interval sqrt(Interval a) { return interval::sqrt(a); }
    static Interval sin(Interval a) { return interval::sin_or_cos(a, false); }
    static Interval cos(Interval a) { return interval::sin_or_cos(a, true); }
    static Interval tan(Interval a) { return interval::tan(a); }
    static Interval asin(Interval a) { return interval::inverse_sine(a, false); }
    static Interval acos(Interval a) { return interval::inverse_sine(a, true); }
    static Interval atan(Interval a) {
        return interval::increasing(a, [](double v) { return std::atan(v); });
    }
    static Interval exp(Interval a) {
        return interval::increasing(a, [](double v) { return std::exp(v); });
    }
    static Interval log(Interval a) { return interval::log(a); }
    // Exact and monotonic.
    static Interval floor(Interval a) { return {std::floor(a.lo), std::floor(a.hi)}; }
    static Interval ceil(Interval a) { return {std::ceil(a.lo), std::ceil(a.hi)}; }
    static Interval round(Interval a) { return {std::round(a.lo), std::round(a.hi)}; }

    static Interval add(Interval a, Interval b) { return {a.lo + b.lo, a.hi + b.hi}; }
    static Interval sub(Interval a, Interval b) { return {a.lo - b.hi, a.hi - b.lo}; }
    static Interval mul(Interval a, Interval b) { return interval::mul(a, b); }
    static Interval div(Interval a, Interval b) { return interval::div(a, b); }
    Interval min(Interval a, Interval b) {
        record(a.hi <= b.lo ? Choice::Left : b.hi < a.lo ? Choice::Right : Choice::Both);
        return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)};
    }
    Interval max(Interval a, Interval b) {
        record(a.lo >= b.hi ? Choice::Left : b.lo > a.hi ? Choice::Right : Choice::Both);
        return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)};
    }
    static Interval atan2(Interval a, Interval b) { return interval::atan2(a, b); }
    static Interval pow(Interval a, Interval b) { return interval::pow(a, b); }
    static Interval mod(Interval a, Interval b) { return interval::mod(a, b); }

    // One guard for every op: inf - inf and the like give NaN bounds, which mean
    // "unknown".
    static Interval settle(Interval r) { return r.lo <= r.hi ? r : interval::kEverything; }

private:
    void record(Choice c) {
        if (choices) (*choices)[next_choice] = c;
        ++next_choice;
    }
};

}  // namespace imp
