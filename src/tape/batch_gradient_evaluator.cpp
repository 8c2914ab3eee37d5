// The batch gradient evaluator: forward-mode differentiation in float over kBatch
// lanes. Each slot holds four rows (the value and its three partials), and each
// instruction is a few branch-free loops over them, which the compiler vectorises as
// it does the batch evaluator's. The rules are the gradient evaluator's, in float.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tape/evaluators.hpp"
#include "tape/lane_math.hpp"
#include "tape/lane_rows.hpp"
#include "tape/target_clones.hpp"
#include "tape/walk.hpp"

namespace imp {

namespace {

constexpr std::size_t kLanes = BatchGradientEvaluator::kBatch;

// One slot's rows: the value and its partials along x, y, z.
using Rows = LaneRows<float, kLanes>;

// out = f(a), out' = f'(a) a': the chain rule for a unary op whose derivative factor
// k(a) is computed beside its value. A partial of a that is exactly 0 stays 0 even
// where k is infinite: sqrt of a sum that is flat at 0 (the outside term of a box's
// distance, everywhere inside the box) is flat too, not 0 * inf = NaN. The double
// evaluators never meet this there, since the field keeps that sum above 1e-200, a
// constant that is 0 in float.
template <class F>
IMP_LANE_LOOP void chain1(Rows o, Rows a, F f) {
    float value[kLanes], k[kLanes];
    const float* __restrict av = a.v();
    for (std::size_t i = 0; i < kLanes; ++i) {
        const auto r = f(av[i]);
        value[i] = r.value;
        k[i] = r.slope;
    }
    std::copy(value, value + kLanes, o.v());
    for (int axis = 0; axis < 3; ++axis) {
        float* __restrict od = o.g(axis);
        const float* __restrict ad = a.g(axis);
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
IMP_LANE_LOOP void chain1_split(Rows o, Rows a, Value value, Slope slope) {
    float f[kLanes], k[kLanes];
    const float* __restrict av = a.v();
    for (std::size_t i = 0; i < kLanes; ++i) f[i] = value(av[i]);
    for (std::size_t i = 0; i < kLanes; ++i) k[i] = slope(av[i], f[i]);
    std::copy(f, f + kLanes, o.v());
    for (int axis = 0; axis < 3; ++axis) {
        float* __restrict od = o.g(axis);
        const float* __restrict ad = a.g(axis);
        for (std::size_t i = 0; i < kLanes; ++i) od[i] = ad[i] == 0.0f ? 0.0f : k[i] * ad[i];
    }
}

// Lanes whose argument is beyond lane::sincos's range (or inf or NaN) are redone with
// libm, as in the batch evaluator.
template <class F>
IMP_LANE_LOOP void trig_fallback(Rows o, Rows a, F f) {
    if (lane::beyond_trig_range(a.v(), kLanes) == 0) return;
    for (std::size_t i = 0; i < kLanes; ++i) {
        if (std::fabs(a.v()[i]) <= lane::kTrigLimit) continue;
        const ValueSlope r = f(a.v()[i]);
        o.v()[i] = r.value;
        for (int axis = 0; axis < 3; ++axis) o.g(axis)[i] = r.slope * a.g(axis)[i];
    }
}

IMP_LANE_LOOP void fill(Rows o, float value, float dx, float dy, float dz) {
    std::fill(o.v(), o.v() + kLanes, value);
    std::fill(o.g(0), o.g(0) + kLanes, dx);
    std::fill(o.g(1), o.g(1) + kLanes, dy);
    std::fill(o.g(2), o.g(2) + kLanes, dz);
}

IMP_LANE_LOOP void coordinate(Rows o, const float* in, int axis) {
    std::copy(in, in + kLanes, o.v());
    for (int k = 0; k < 3; ++k) std::fill(o.g(k), o.g(k) + kLanes, k == axis ? 1.0f : 0.0f);
}

// Sums and differences: the partials combine the same way as the values.
template <class F>
IMP_LANE_LOOP void linear2(Rows o, Rows a, Rows b, F f) {
    for (int row = 0; row < 4; ++row) {
        float* __restrict out = o.row(row);
        const float* __restrict x = a.row(row);
        const float* __restrict y = b.row(row);
        for (std::size_t i = 0; i < kLanes; ++i) out[i] = f(x[i], y[i]);
    }
}

IMP_LANE_LOOP void multiply(Rows o, Rows a, Rows b) {
    const float* __restrict av = a.v();
    const float* __restrict bv = b.v();
    for (int axis = 0; axis < 3; ++axis) {
        float* __restrict od = o.g(axis);
        const float* __restrict ad = a.g(axis);
        const float* __restrict bd = b.g(axis);
        for (std::size_t i = 0; i < kLanes; ++i) od[i] = av[i] * bd[i] + bv[i] * ad[i];
    }
    float* __restrict ov = o.v();
    for (std::size_t i = 0; i < kLanes; ++i) ov[i] = av[i] * bv[i];
}

IMP_LANE_LOOP void divide(Rows o, Rows a, Rows b) {
    const float* __restrict av = a.v();
    const float* __restrict bv = b.v();
    float* __restrict ov = o.v();
    for (std::size_t i = 0; i < kLanes; ++i) ov[i] = av[i] / bv[i];
    for (int axis = 0; axis < 3; ++axis) {
        float* __restrict od = o.g(axis);
        const float* __restrict ad = a.g(axis);
        const float* __restrict bd = b.g(axis);
        for (std::size_t i = 0; i < kLanes; ++i) od[i] = (ad[i] - ov[i] * bd[i]) / bv[i];
    }
}

// The left operand where `take_left`, else the right one, value and partials alike.
template <class Pick>
IMP_LANE_LOOP void select(Rows o, Rows a, Rows b, Pick take_left) {
    bool left[kLanes];
    for (std::size_t i = 0; i < kLanes; ++i) left[i] = take_left(a.v()[i], b.v()[i]);
    for (int row = 0; row < 4; ++row) {
        float* __restrict out = o.row(row);
        const float* __restrict x = a.row(row);
        const float* __restrict y = b.row(row);
        for (std::size_t i = 0; i < kLanes; ++i) out[i] = left[i] ? x[i] : y[i];
    }
}

// atan2(a, b): d = (b a' - a b') / (a^2 + b^2).
IMP_LANE_LOOP void angle(Rows o, Rows a, Rows b) {
    float inv_r2[kLanes];
    for (std::size_t i = 0; i < kLanes; ++i) {
        inv_r2[i] = 1.0f / (a.v()[i] * a.v()[i] + b.v()[i] * b.v()[i]);
    }
    for (int axis = 0; axis < 3; ++axis) {
        float* __restrict od = o.g(axis);
        const float* __restrict ad = a.g(axis);
        const float* __restrict bd = b.g(axis);
        const float* __restrict av = a.v();
        const float* __restrict bv = b.v();
        for (std::size_t i = 0; i < kLanes; ++i) od[i] = (bv[i] * ad[i] - av[i] * bd[i]) * inv_r2[i];
    }
    float* __restrict ov = o.v();
    for (std::size_t i = 0; i < kLanes; ++i) ov[i] = lane::atan2(a.v()[i], b.v()[i]);
}

// a mod b = a - b floor(a / b), floor's derivative being 0.
IMP_LANE_LOOP void modulo(Rows o, Rows a, Rows b) {
    float k[kLanes];
    for (std::size_t i = 0; i < kLanes; ++i) k[i] = lane::floor(a.v()[i] / b.v()[i]);
    for (int axis = 0; axis < 3; ++axis) {
        float* __restrict od = o.g(axis);
        const float* __restrict ad = a.g(axis);
        const float* __restrict bd = b.g(axis);
        for (std::size_t i = 0; i < kLanes; ++i) od[i] = ad[i] - k[i] * bd[i];
    }
    float* __restrict ov = o.v();
    for (std::size_t i = 0; i < kLanes; ++i) ov[i] = a.v()[i] - b.v()[i] * k[i];
}

// a^b lane by lane through libm (rare in fields), with the gradient evaluator's rule:
// a constant operand drops the term that would need the log of a negative base.
IMP_LANE_LOOP void power(Rows o, Rows a, Rows b) {
    for (std::size_t i = 0; i < kLanes; ++i) {
        const float u = a.v()[i], w = b.v()[i];
        const bool b_constant = b.g(0)[i] == 0.0f && b.g(1)[i] == 0.0f && b.g(2)[i] == 0.0f;
        const bool a_constant = a.g(0)[i] == 0.0f && a.g(1)[i] == 0.0f && a.g(2)[i] == 0.0f;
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
        o.v()[i] = f;
        for (int axis = 0; axis < 3; ++axis) {
            // A zero partial contributes nothing, even where the other factor is inf.
            const float da = a.g(axis)[i], db = b.g(axis)[i];
            o.g(axis)[i] = (da == 0.0f ? 0.0f : ka * da) + (db == 0.0f ? 0.0f : kb * db);
        }
    }
}

// Values and gradients in float: four rows per slot.
struct GradientLanes {
    using Out = Rows;
    using In = Rows;

    const LaneInputs<float, kLanes>& inputs;

    IMP_LANE_LOOP static void constant(Out o, double c) { fill(o, lane::constant(c), 0.0f, 0.0f, 0.0f); }
    IMP_LANE_LOOP void coordinate(Out o, int axis) const { imp::coordinate(o, inputs.row(axis), axis); }

    IMP_LANE_LOOP static void neg(Out o, In a) { chain1(o, a, [](float u) { return ValueSlope{-u, -1.0f}; }); }
    IMP_LANE_LOOP static void abs(Out o, In a) {
        chain1(o, a, [](float u) { return ValueSlope{std::fabs(u), u >= 0.0f ? 1.0f : -1.0f}; });
    }
    IMP_LANE_LOOP static void square(Out o, In a) {
        chain1(o, a, [](float u) { return ValueSlope{u * u, 2.0f * u}; });
    }
    IMP_LANE_LOOP static void sqrt(Out o, In a) {
        chain1(o, a, [](float u) {
            const float s = std::sqrt(u);
            return ValueSlope{s, 0.5f / s};
        });
    }
    IMP_LANE_LOOP static void sin(Out o, In a) {
        chain1_split(o, a, [](float u) { return lane::sincos(u).s; },
                     [](float u, float) { return lane::sincos(u).c; });
        trig_fallback(o, a, [](float u) { return ValueSlope{std::sin(u), std::cos(u)}; });
    }
    IMP_LANE_LOOP static void cos(Out o, In a) {
        chain1_split(o, a, [](float u) { return lane::sincos(u).c; },
                     [](float u, float) { return -lane::sincos(u).s; });
        trig_fallback(o, a, [](float u) { return ValueSlope{std::cos(u), -std::sin(u)}; });
    }
    IMP_LANE_LOOP static void tan(Out o, In a) {
        chain1_split(o, a, lane::tan, [](float, float t) { return 1.0f + t * t; });
        trig_fallback(o, a, [](float u) {
            const float t = std::tan(u);
            return ValueSlope{t, 1.0f + t * t};
        });
    }
    IMP_LANE_LOOP static void asin(Out o, In a) {
        chain1(o, a, [](float u) {
            return ValueSlope{lane::asin(u), 1.0f / std::sqrt((1.0f - u) * (1.0f + u))};
        });
    }
    IMP_LANE_LOOP static void acos(Out o, In a) {
        chain1(o, a, [](float u) {
            return ValueSlope{lane::acos(u), -1.0f / std::sqrt((1.0f - u) * (1.0f + u))};
        });
    }
    IMP_LANE_LOOP static void atan(Out o, In a) {
        chain1(o, a, [](float u) { return ValueSlope{lane::atan(u), 1.0f / (1.0f + u * u)}; });
    }
    IMP_LANE_LOOP static void exp(Out o, In a) {
        chain1(o, a, [](float u) {
            const float e = lane::exp(u);
            return ValueSlope{e, e};
        });
    }
    IMP_LANE_LOOP static void log(Out o, In a) { chain1(o, a, [](float u) { return ValueSlope{lane::log(u), 1.0f / u}; }); }
    IMP_LANE_LOOP static void floor(Out o, In a) { chain1(o, a, [](float u) { return ValueSlope{lane::floor(u), 0.0f}; }); }
    IMP_LANE_LOOP static void ceil(Out o, In a) { chain1(o, a, [](float u) { return ValueSlope{lane::ceil(u), 0.0f}; }); }
    IMP_LANE_LOOP static void round(Out o, In a) { chain1(o, a, [](float u) { return ValueSlope{lane::round(u), 0.0f}; }); }

    IMP_LANE_LOOP static void add(Out o, In a, In b) { linear2(o, a, b, [](float u, float w) { return u + w; }); }
    IMP_LANE_LOOP static void sub(Out o, In a, In b) { linear2(o, a, b, [](float u, float w) { return u - w; }); }
    IMP_LANE_LOOP static void mul(Out o, In a, In b) { multiply(o, a, b); }
    IMP_LANE_LOOP static void div(Out o, In a, In b) { divide(o, a, b); }
    // Ties take the left operand; a NaN right operand yields the left one.
    IMP_LANE_LOOP static void min(Out o, In a, In b) { select(o, a, b, [](float u, float w) { return u <= w || w != w; }); }
    IMP_LANE_LOOP static void max(Out o, In a, In b) { select(o, a, b, [](float u, float w) { return u >= w || w != w; }); }
    IMP_LANE_LOOP static void atan2(Out o, In a, In b) { angle(o, a, b); }
    IMP_LANE_LOOP static void pow(Out o, In a, In b) { power(o, a, b); }
    IMP_LANE_LOOP static void mod(Out o, In a, In b) { modulo(o, a, b); }
};

}  // namespace

BatchGradientEvaluator::BatchGradientEvaluator(const Tape& tape)
    : tape_(tape), slots_(std::size_t{tape.slot_count()} * 4 * kBatch, 0.0f) {
    if (tape.empty()) throw std::invalid_argument("BatchGradientEvaluator: the tape is empty");
}

// Cloned for AVX2, picked at load time, as the batch evaluator is.
IMP_AVX2_CLONES
void BatchGradientEvaluator::eval(const float* xs, const float* ys, const float* zs,
                                  std::size_t n, float* value, float* gx, float* gy, float* gz) {
    float* const base = slots_.data();
    auto rows = [base](std::uint32_t s) { return Rows{base + std::size_t{s} * 4 * kBatch}; };
    for (std::size_t start = 0; start < n; start += kBatch) {
        const std::size_t m = std::min(kBatch, n - start);
        inputs_.load(xs, ys, zs, start, m);
        GradientLanes domain{inputs_};
        walk(tape_, domain, rows);
        const Rows r = rows(tape_.result_slot());
        std::copy(r.v(), r.v() + m, value + start);
        std::copy(r.g(0), r.g(0) + m, gx + start);
        std::copy(r.g(1), r.g(1) + m, gy + start);
        std::copy(r.g(2), r.g(2) + m, gz + start);
    }
}

}  // namespace imp
