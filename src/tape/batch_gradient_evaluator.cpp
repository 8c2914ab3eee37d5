// The batch gradient evaluator: forward-mode differentiation in float over kBatch
// lanes. Each slot holds four rows (the value and its three partials), and each
// instruction is a few branch-free loops over them, which the compiler vectorises as
// it does the batch evaluator's. The rules are the gradient evaluator's, in float.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tape/evaluators.hpp"
#include "tape/lane_math.hpp"
#include "tape/target_clones.hpp"

namespace imp {

namespace {

constexpr std::size_t kLanes = BatchGradientEvaluator::kBatch;

// One slot's rows: v the value, d[0..2] its partials along x, y, z.
struct Rows {
    float* v;
    float* d[3];
};

struct ConstRows {
    const float* v;
    const float* d[3];
};

// out = f(a), out' = f'(a) a': the chain rule for a unary op whose derivative factor
// k(a) is computed beside its value. A partial of a that is exactly 0 stays 0 even
// where k is infinite: sqrt of a sum that is flat at 0 (the outside term of a box's
// distance, everywhere inside the box) is flat too, not 0 * inf = NaN. The double
// evaluators never meet this there, since the field keeps that sum above 1e-200, a
// constant that is 0 in float.
template <class F>
inline void chain1(Rows o, ConstRows a, F f) {
    float value[kLanes], k[kLanes];
    const float* __restrict av = a.v;
    for (std::size_t i = 0; i < kLanes; ++i) {
        const auto r = f(av[i]);
        value[i] = r.value;
        k[i] = r.slope;
    }
    std::copy(value, value + kLanes, o.v);
    for (int axis = 0; axis < 3; ++axis) {
        float* __restrict od = o.d[axis];
        const float* __restrict ad = a.d[axis];
        for (std::size_t i = 0; i < kLanes; ++i) od[i] = ad[i] == 0.0f ? 0.0f : k[i] * ad[i];
    }
}

struct ValueSlope {
    float value, slope;
};

// As chain1, for ops whose value and slope vectorise only in loops of their own (the
// trigonometric ones: one loop producing both of lane::sincos's results does not).
// slope(u, f) is given the op's value f too.
template <class Value, class Slope>
inline void chain1_split(Rows o, ConstRows a, Value value, Slope slope) {
    float f[kLanes], k[kLanes];
    const float* __restrict av = a.v;
    for (std::size_t i = 0; i < kLanes; ++i) f[i] = value(av[i]);
    for (std::size_t i = 0; i < kLanes; ++i) k[i] = slope(av[i], f[i]);
    std::copy(f, f + kLanes, o.v);
    for (int axis = 0; axis < 3; ++axis) {
        float* __restrict od = o.d[axis];
        const float* __restrict ad = a.d[axis];
        for (std::size_t i = 0; i < kLanes; ++i) od[i] = ad[i] == 0.0f ? 0.0f : k[i] * ad[i];
    }
}

// Lanes whose argument is beyond lane::sincos's range (or inf or NaN) are redone with
// libm, as in the batch evaluator.
template <class F>
inline void trig_fallback(Rows o, ConstRows a, F f) {
    if (lane::beyond_trig_range(a.v, kLanes) == 0) return;
    for (std::size_t i = 0; i < kLanes; ++i) {
        if (std::fabs(a.v[i]) <= lane::kTrigLimit) continue;
        const ValueSlope r = f(a.v[i]);
        o.v[i] = r.value;
        for (int axis = 0; axis < 3; ++axis) o.d[axis][i] = r.slope * a.d[axis][i];
    }
}

inline void fill(Rows o, float value, float dx, float dy, float dz) {
    std::fill(o.v, o.v + kLanes, value);
    std::fill(o.d[0], o.d[0] + kLanes, dx);
    std::fill(o.d[1], o.d[1] + kLanes, dy);
    std::fill(o.d[2], o.d[2] + kLanes, dz);
}

inline void coordinate(Rows o, const float* in, int axis) {
    std::copy(in, in + kLanes, o.v);
    for (int k = 0; k < 3; ++k) std::fill(o.d[k], o.d[k] + kLanes, k == axis ? 1.0f : 0.0f);
}

// Sums and differences: the partials combine the same way as the values.
template <class F>
inline void linear2(Rows o, ConstRows a, ConstRows b, F f) {
    for (int row = 0; row < 4; ++row) {
        float* __restrict out = row == 0 ? o.v : o.d[row - 1];
        const float* __restrict x = row == 0 ? a.v : a.d[row - 1];
        const float* __restrict y = row == 0 ? b.v : b.d[row - 1];
        for (std::size_t i = 0; i < kLanes; ++i) out[i] = f(x[i], y[i]);
    }
}

inline void multiply(Rows o, ConstRows a, ConstRows b) {
    const float* __restrict av = a.v;
    const float* __restrict bv = b.v;
    for (int axis = 0; axis < 3; ++axis) {
        float* __restrict od = o.d[axis];
        const float* __restrict ad = a.d[axis];
        const float* __restrict bd = b.d[axis];
        for (std::size_t i = 0; i < kLanes; ++i) od[i] = av[i] * bd[i] + bv[i] * ad[i];
    }
    float* __restrict ov = o.v;
    for (std::size_t i = 0; i < kLanes; ++i) ov[i] = av[i] * bv[i];
}

inline void divide(Rows o, ConstRows a, ConstRows b) {
    const float* __restrict av = a.v;
    const float* __restrict bv = b.v;
    float* __restrict ov = o.v;
    for (std::size_t i = 0; i < kLanes; ++i) ov[i] = av[i] / bv[i];
    for (int axis = 0; axis < 3; ++axis) {
        float* __restrict od = o.d[axis];
        const float* __restrict ad = a.d[axis];
        const float* __restrict bd = b.d[axis];
        for (std::size_t i = 0; i < kLanes; ++i) od[i] = (ad[i] - ov[i] * bd[i]) / bv[i];
    }
}

// The left operand where `take_left`, else the right one, value and partials alike.
template <class Pick>
inline void select(Rows o, ConstRows a, ConstRows b, Pick take_left) {
    bool left[kLanes];
    for (std::size_t i = 0; i < kLanes; ++i) left[i] = take_left(a.v[i], b.v[i]);
    for (int row = 0; row < 4; ++row) {
        float* __restrict out = row == 0 ? o.v : o.d[row - 1];
        const float* __restrict x = row == 0 ? a.v : a.d[row - 1];
        const float* __restrict y = row == 0 ? b.v : b.d[row - 1];
        for (std::size_t i = 0; i < kLanes; ++i) out[i] = left[i] ? x[i] : y[i];
    }
}

// atan2(a, b): d = (b a' - a b') / (a^2 + b^2).
inline void angle(Rows o, ConstRows a, ConstRows b) {
    float inv_r2[kLanes];
    for (std::size_t i = 0; i < kLanes; ++i) {
        inv_r2[i] = 1.0f / (a.v[i] * a.v[i] + b.v[i] * b.v[i]);
    }
    for (int axis = 0; axis < 3; ++axis) {
        float* __restrict od = o.d[axis];
        const float* __restrict ad = a.d[axis];
        const float* __restrict bd = b.d[axis];
        const float* __restrict av = a.v;
        const float* __restrict bv = b.v;
        for (std::size_t i = 0; i < kLanes; ++i) od[i] = (bv[i] * ad[i] - av[i] * bd[i]) * inv_r2[i];
    }
    float* __restrict ov = o.v;
    for (std::size_t i = 0; i < kLanes; ++i) ov[i] = lane::atan2(a.v[i], b.v[i]);
}

// a mod b = a - b floor(a / b), floor's derivative being 0.
inline void modulo(Rows o, ConstRows a, ConstRows b) {
    float k[kLanes];
    for (std::size_t i = 0; i < kLanes; ++i) k[i] = lane::floor(a.v[i] / b.v[i]);
    for (int axis = 0; axis < 3; ++axis) {
        float* __restrict od = o.d[axis];
        const float* __restrict ad = a.d[axis];
        const float* __restrict bd = b.d[axis];
        for (std::size_t i = 0; i < kLanes; ++i) od[i] = ad[i] - k[i] * bd[i];
    }
    float* __restrict ov = o.v;
    for (std::size_t i = 0; i < kLanes; ++i) ov[i] = a.v[i] - b.v[i] * k[i];
}

// a^b lane by lane through libm (rare in fields), with the gradient evaluator's rule:
// a constant operand drops the term that would need the log of a negative base.
inline void power(Rows o, ConstRows a, ConstRows b) {
    for (std::size_t i = 0; i < kLanes; ++i) {
        const float u = a.v[i], w = b.v[i];
        const bool b_constant = b.d[0][i] == 0.0f && b.d[1][i] == 0.0f && b.d[2][i] == 0.0f;
        const bool a_constant = a.d[0][i] == 0.0f && a.d[1][i] == 0.0f && a.d[2][i] == 0.0f;
        const float f = std::pow(u, w);
        float ka = 0.0f, kb = 0.0f;   // partials along a and b
        if (b_constant) {
            ka = w == 0.0f ? 0.0f : w * std::pow(u, w - 1.0f);
        } else if (a_constant) {
            kb = f * std::log(u);
        } else {
            ka = w * std::pow(u, w - 1.0f);
            kb = f * std::log(u);
        }
        o.v[i] = f;
        for (int axis = 0; axis < 3; ++axis) {
            // A zero partial contributes nothing, even where the other factor is inf.
            const float da = a.d[axis][i], db = b.d[axis][i];
            o.d[axis][i] = (da == 0.0f ? 0.0f : ka * da) + (db == 0.0f ? 0.0f : kb * db);
        }
    }
}

}  // namespace

BatchGradientEvaluator::BatchGradientEvaluator(const Tape& tape)
    : tape_(tape), slots_((std::size_t{tape.slot_count()} * 4 + 3) * kBatch, 0.0f) {
    if (tape.empty()) throw std::invalid_argument("BatchGradientEvaluator: the tape is empty");
}

// Cloned for AVX2, picked at load time, as the batch evaluator is.
IMP_AVX2_CLONES
void BatchGradientEvaluator::eval(const float* xs, const float* ys, const float* zs,
                                  std::size_t n, float* value, float* gx, float* gy, float* gz) {
    float* const base = slots_.data();
    float* const in_x = base + std::size_t{tape_.slot_count()} * 4 * kBatch;
    float* const in_y = in_x + kBatch;
    float* const in_z = in_y + kBatch;
    auto rows = [base](std::uint32_t s) {
        float* r = base + std::size_t{s} * 4 * kBatch;
        return Rows{r, {r + kBatch, r + 2 * kBatch, r + 3 * kBatch}};
    };
    auto const_rows = [&](std::uint32_t s) {
        const Rows r = rows(s);
        return ConstRows{r.v, {r.d[0], r.d[1], r.d[2]}};
    };

    for (std::size_t start = 0; start < n; start += kBatch) {
        const std::size_t m = std::min(kBatch, n - start);
        // Lanes past n are zero, so full-width loops never read uninitialised memory.
        std::copy(xs + start, xs + start + m, in_x);
        std::copy(ys + start, ys + start + m, in_y);
        std::copy(zs + start, zs + start + m, in_z);
        std::fill(in_x + m, in_x + kBatch, 0.0f);
        std::fill(in_y + m, in_y + kBatch, 0.0f);
        std::fill(in_z + m, in_z + kBatch, 0.0f);

        for (const Instruction& ins : tape_.instructions()) {
            const Rows o = rows(ins.out);
            const ConstRows a = const_rows(ins.a);
            const ConstRows b = const_rows(ins.b);
            switch (ins.op) {
            case Op::Const: fill(o, lane::constant(ins.constant), 0.0f, 0.0f, 0.0f); break;
            case Op::X: coordinate(o, in_x, 0); break;
            case Op::Y: coordinate(o, in_y, 1); break;
            case Op::Z: coordinate(o, in_z, 2); break;
            case Op::Neg: chain1(o, a, [](float u) { return ValueSlope{-u, -1.0f}; }); break;
            case Op::Abs:
                chain1(o, a, [](float u) { return ValueSlope{std::fabs(u), u >= 0.0f ? 1.0f : -1.0f}; });
                break;
            case Op::Square: chain1(o, a, [](float u) { return ValueSlope{u * u, 2.0f * u}; }); break;
            case Op::Sqrt:
                chain1(o, a, [](float u) {
                    const float s = std::sqrt(u);
                    return ValueSlope{s, 0.5f / s};
                });
                break;
            case Op::Sin:
                chain1_split(o, a, [](float u) { return lane::sincos(u).s; },
                             [](float u, float) { return lane::sincos(u).c; });
                trig_fallback(o, a, [](float u) { return ValueSlope{std::sin(u), std::cos(u)}; });
                break;
            case Op::Cos:
                chain1_split(o, a, [](float u) { return lane::sincos(u).c; },
                             [](float u, float) { return -lane::sincos(u).s; });
                trig_fallback(o, a, [](float u) { return ValueSlope{std::cos(u), -std::sin(u)}; });
                break;
            case Op::Tan:
                chain1_split(o, a, lane::tan, [](float, float t) { return 1.0f + t * t; });
                trig_fallback(o, a, [](float u) {
                    const float t = std::tan(u);
                    return ValueSlope{t, 1.0f + t * t};
                });
                break;
            case Op::Asin:
                chain1(o, a, [](float u) {
                    return ValueSlope{lane::asin(u), 1.0f / std::sqrt((1.0f - u) * (1.0f + u))};
                });
                break;
            case Op::Acos:
                chain1(o, a, [](float u) {
                    return ValueSlope{lane::acos(u), -1.0f / std::sqrt((1.0f - u) * (1.0f + u))};
                });
                break;
            case Op::Atan:
                chain1(o, a, [](float u) { return ValueSlope{lane::atan(u), 1.0f / (1.0f + u * u)}; });
                break;
            case Op::Exp:
                chain1(o, a, [](float u) {
                    const float e = lane::exp(u);
                    return ValueSlope{e, e};
                });
                break;
            case Op::Log: chain1(o, a, [](float u) { return ValueSlope{lane::log(u), 1.0f / u}; }); break;
            case Op::Floor: chain1(o, a, [](float u) { return ValueSlope{lane::floor(u), 0.0f}; }); break;
            case Op::Ceil: chain1(o, a, [](float u) { return ValueSlope{lane::ceil(u), 0.0f}; }); break;
            case Op::Round: chain1(o, a, [](float u) { return ValueSlope{lane::round(u), 0.0f}; }); break;
            case Op::Add: linear2(o, a, b, [](float u, float w) { return u + w; }); break;
            case Op::Sub: linear2(o, a, b, [](float u, float w) { return u - w; }); break;
            case Op::Mul: multiply(o, a, b); break;
            case Op::Div: divide(o, a, b); break;
            // Ties take the left operand; a NaN right operand yields the left one.
            case Op::Min: select(o, a, b, [](float u, float w) { return u <= w || w != w; }); break;
            case Op::Max: select(o, a, b, [](float u, float w) { return u >= w || w != w; }); break;
            case Op::Atan2: angle(o, a, b); break;
            case Op::Pow: power(o, a, b); break;
            case Op::Mod: modulo(o, a, b); break;
            }
        }
        const ConstRows r = const_rows(tape_.result_slot());
        std::copy(r.v, r.v + m, value + start);
        std::copy(r.d[0], r.d[0] + m, gx + start);
        std::copy(r.d[1], r.d[1] + m, gy + start);
        std::copy(r.d[2], r.d[2] + m, gz + start);
    }
}

}  // namespace imp
