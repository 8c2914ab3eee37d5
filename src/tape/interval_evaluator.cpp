// The interval evaluator: for each op, an interval that contains op(a, b) for every a
// and b in the operand intervals, as the point evaluator computes it in double. Basic
// arithmetic rounds to nearest, which is monotonic, so evaluating at the endpoints
// already bounds the rounded results; libm functions are only faithful to about an
// ulp, so their endpoint values are widened outward by a few ulps.

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "tape/evaluators.hpp"

namespace imp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

constexpr Interval kEverything{-kInf, kInf};

double down(double v) { return std::nextafter(std::nextafter(v, -kInf), -kInf); }
double up(double v) { return std::nextafter(std::nextafter(v, kInf), kInf); }

// [f(lo), f(hi)] widened, for an increasing libm function f.
template <class F>
Interval increasing(Interval a, F f) { return {down(f(a.lo)), up(f(a.hi))}; }

bool contains_zero(Interval a) { return a.lo <= 0.0 && 0.0 <= a.hi; }

// The hull of some values (NaN ones, from 0 * inf or inf / inf at an endpoint, are
// skipped: they stand for limits the other values already bound).
Interval hull(std::initializer_list<double> values) {
    Interval r{kInf, -kInf};
    for (double v : values) {
        r.lo = std::fmin(r.lo, v);
        r.hi = std::fmax(r.hi, v);
    }
    return r;
}

Interval intersect(Interval a, Interval b) { return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)}; }

Interval abs(Interval a) {
    if (a.lo >= 0.0) return a;
    if (a.hi <= 0.0) return {-a.hi, -a.lo};
    return {0.0, std::max(-a.lo, a.hi)};
}

Interval square(Interval a) {
    const Interval m = abs(a);
    return {m.lo * m.lo, m.hi * m.hi};
}

Interval sqrt(Interval a) {
    if (a.hi < 0.0) return kEverything;
    // sqrt is correctly rounded, so no widening; the negative part is undefined.
    return {std::sqrt(std::max(a.lo, 0.0)), std::sqrt(a.hi)};
}

// Whether some phase + 2 k pi lies in [lo, hi], give or take rounding (answering yes
// when unsure only widens the result).
bool hits(double lo, double hi, double phase) {
    const double k = std::ceil((lo - phase) / kTwoPi - 1e-9);
    return phase + k * kTwoPi <= hi + 1e-9 * std::max(1.0, std::fabs(hi));
}

// sin over [lo, hi] if phase = 0; cos is sin shifted by pi/2: maxima of sin at
// pi/2 + 2k pi, of cos at 2k pi.
Interval sin_or_cos(Interval a, bool cosine) {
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

Interval tan(Interval a) {
    // Increasing between the poles at pi/2 + k pi; a pole inside means anything.
    if (!(a.hi - a.lo < kPi) || std::fabs(a.lo) > 1e15 || std::fabs(a.hi) > 1e15)
        return kEverything;
    const double k = std::ceil((a.lo - kPi / 2) / kPi - 1e-9);
    if (kPi / 2 + k * kPi <= a.hi + 1e-9 * std::max(1.0, std::fabs(a.hi))) return kEverything;
    return increasing(a, [](double v) { return std::tan(v); });
}

// asin/acos: defined on [-1, 1]; the rest of the range is dropped.
Interval inverse_sine(Interval a, bool cosine) {
    if (a.hi < -1.0 || a.lo > 1.0) return kEverything;
    const Interval c{std::max(a.lo, -1.0), std::min(a.hi, 1.0)};
    if (cosine) return {down(std::acos(c.hi)), up(std::acos(c.lo))};
    return increasing(c, [](double v) { return std::asin(v); });
}

Interval log(Interval a) {
    if (a.hi < 0.0) return kEverything;
    if (a.lo <= 0.0) return {-kInf, up(std::log(a.hi))};
    return increasing(a, [](double v) { return std::log(v); });
}

Interval mul(Interval a, Interval b) {
    return hull({a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi});
}

Interval div(Interval a, Interval b) {
    if (contains_zero(b)) return kEverything;
    return hull({a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi});
}

// atan2(a, b), the angle of (b, a) in [-pi, pi].
Interval atan2(Interval a, Interval b) {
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
Interval integer_power(Interval a, double n) {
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

Interval pow(Interval a, Interval b) {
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
Interval mod(Interval a, Interval b) {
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

}  // namespace

IntervalEvaluator::IntervalEvaluator(const Tape& tape)
    : tape_(tape), slots_(tape.slot_count()), choices_(tape.choice_count(), Choice::Both) {
    if (tape.empty()) throw std::invalid_argument("IntervalEvaluator: the tape is empty");
}

Interval IntervalEvaluator::eval(glm::dvec3 lo, glm::dvec3 hi) {
    Interval* s = slots_.data();
    std::size_t choice = 0;
    for (const Instruction& in : tape_.instructions()) {
        const Interval a = s[in.a];
        const Interval b = s[in.b];
        Interval r;
        switch (in.op) {
        case Op::Const: r = {in.constant, in.constant}; break;
        case Op::X: r = {lo.x, hi.x}; break;
        case Op::Y: r = {lo.y, hi.y}; break;
        case Op::Z: r = {lo.z, hi.z}; break;
        case Op::Neg: r = {-a.hi, -a.lo}; break;
        case Op::Abs: r = abs(a); break;
        case Op::Square: r = square(a); break;
        case Op::Sqrt: r = sqrt(a); break;
        case Op::Sin: r = sin_or_cos(a, false); break;
        case Op::Cos: r = sin_or_cos(a, true); break;
        case Op::Tan: r = tan(a); break;
        case Op::Asin: r = inverse_sine(a, false); break;
        case Op::Acos: r = inverse_sine(a, true); break;
        case Op::Atan: r = increasing(a, [](double v) { return std::atan(v); }); break;
        case Op::Exp: r = increasing(a, [](double v) { return std::exp(v); }); break;
        case Op::Log: r = log(a); break;
        // Exact and monotonic.
        case Op::Floor: r = {std::floor(a.lo), std::floor(a.hi)}; break;
        case Op::Ceil: r = {std::ceil(a.lo), std::ceil(a.hi)}; break;
        case Op::Round: r = {std::round(a.lo), std::round(a.hi)}; break;
        case Op::Add: r = {a.lo + b.lo, a.hi + b.hi}; break;
        case Op::Sub: r = {a.lo - b.hi, a.hi - b.lo}; break;
        case Op::Mul: r = mul(a, b); break;
        case Op::Div: r = div(a, b); break;
        case Op::Min:
            r = {std::min(a.lo, b.lo), std::min(a.hi, b.hi)};
            choices_[choice++] = a.hi <= b.lo ? Choice::Left
                               : b.hi < a.lo  ? Choice::Right
                                              : Choice::Both;
            break;
        case Op::Max:
            r = {std::max(a.lo, b.lo), std::max(a.hi, b.hi)};
            choices_[choice++] = a.lo >= b.hi ? Choice::Left
                               : b.lo > a.hi  ? Choice::Right
                                              : Choice::Both;
            break;
        case Op::Atan2: r = atan2(a, b); break;
        case Op::Pow: r = pow(a, b); break;
        case Op::Mod: r = mod(a, b); break;
        }
        // One guard for every op: inf - inf and the like give NaN bounds, which mean
        // "unknown".
        if (!(r.lo <= r.hi)) r = kEverything;
        s[in.out] = r;
    }
    return s[tape_.result_slot()];
}

}  // namespace imp
