// The batch evaluator: float values at kBatch points per pass, slots laid out
// slot-major, so each op is one tight loop over contiguous lanes that the compiler
// vectorises (no branches inside the lane loops; the operands never alias the output,
// see tape.hpp).

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tape/evaluators.hpp"
#include "tape/lane_inputs.hpp"
#include "tape/lane_math.hpp"
#include "tape/target_clones.hpp"
#include "tape/walk.hpp"

namespace imp {

namespace {

constexpr std::size_t kLanes = BatchEvaluator::kBatch;

template <class F>
IMP_LANE_LOOP void lanes1(float* __restrict out, const float* __restrict a, F f) {
    for (std::size_t i = 0; i < kLanes; ++i) out[i] = f(a[i]);
}

template <class F>
IMP_LANE_LOOP void lanes2(float* __restrict out, const float* __restrict a, const float* __restrict b,
                   F f) {
    for (std::size_t i = 0; i < kLanes; ++i) out[i] = f(a[i], b[i]);
}

// Lanes whose argument is too large for lane::sincos's range reduction (or is inf or
// NaN) are redone with libm. A separate pass, so the main loop stays branch-free; in
// meshing it almost never finds a lane to redo.
template <class F>
IMP_LANE_LOOP void trig_fallback(float* __restrict out, const float* __restrict a, F f) {
    if (lane::beyond_trig_range(a, kLanes) == 0) return;
    for (std::size_t i = 0; i < kLanes; ++i)
        if (!(std::fabs(a[i]) <= lane::kTrigLimit)) out[i] = f(a[i]);
}

// Values only, in float, one row of kLanes per slot.
struct ValueLanes {
    using Out = float*;
    using In = const float*;

    const LaneInputs<float, kLanes>& inputs;

    IMP_LANE_LOOP void constant(Out o, double c) const { std::fill(o, o + kLanes, lane::constant(c)); }
    IMP_LANE_LOOP void coordinate(Out o, int axis) const { std::copy_n(inputs.row(axis), kLanes, o); }

    IMP_LANE_LOOP static void neg(Out o, In a) { lanes1(o, a, [](float v) { return -v; }); }
    IMP_LANE_LOOP static void abs(Out o, In a) { lanes1(o, a, [](float v) { return std::fabs(v); }); }
    IMP_LANE_LOOP static void square(Out o, In a) { lanes1(o, a, [](float v) { return v * v; }); }
    IMP_LANE_LOOP static void sqrt(Out o, In a) { lanes1(o, a, [](float v) { return std::sqrt(v); }); }
    IMP_LANE_LOOP static void sin(Out o, In a) {
        lanes1(o, a, [](float v) { return lane::sincos(v).s; });
        trig_fallback(o, a, [](float v) { return std::sin(v); });
    }
    IMP_LANE_LOOP static void cos(Out o, In a) {
        lanes1(o, a, [](float v) { return lane::sincos(v).c; });
        trig_fallback(o, a, [](float v) { return std::cos(v); });
    }
    IMP_LANE_LOOP static void tan(Out o, In a) {
        lanes1(o, a, lane::tan);
        trig_fallback(o, a, [](float v) { return std::tan(v); });
    }
    IMP_LANE_LOOP static void asin(Out o, In a) { lanes1(o, a, lane::asin); }
    IMP_LANE_LOOP static void acos(Out o, In a) { lanes1(o, a, lane::acos); }
    IMP_LANE_LOOP static void atan(Out o, In a) { lanes1(o, a, lane::atan); }
    IMP_LANE_LOOP static void exp(Out o, In a) { lanes1(o, a, lane::exp); }
    IMP_LANE_LOOP static void log(Out o, In a) { lanes1(o, a, lane::log); }
    IMP_LANE_LOOP static void floor(Out o, In a) { lanes1(o, a, lane::floor); }
    IMP_LANE_LOOP static void ceil(Out o, In a) { lanes1(o, a, lane::ceil); }
    IMP_LANE_LOOP static void round(Out o, In a) { lanes1(o, a, lane::round); }

    IMP_LANE_LOOP static void add(Out o, In a, In b) { lanes2(o, a, b, [](float u, float v) { return u + v; }); }
    IMP_LANE_LOOP static void sub(Out o, In a, In b) { lanes2(o, a, b, [](float u, float v) { return u - v; }); }
    IMP_LANE_LOOP static void mul(Out o, In a, In b) { lanes2(o, a, b, [](float u, float v) { return u * v; }); }
    IMP_LANE_LOOP static void div(Out o, In a, In b) { lanes2(o, a, b, [](float u, float v) { return u / v; }); }
    IMP_LANE_LOOP static void min(Out o, In a, In b) { lanes2(o, a, b, lane::min); }
    IMP_LANE_LOOP static void max(Out o, In a, In b) { lanes2(o, a, b, lane::max); }
    IMP_LANE_LOOP static void atan2(Out o, In a, In b) { lanes2(o, a, b, lane::atan2); }
    IMP_LANE_LOOP static void pow(Out o, In a, In b) {
        lanes2(o, a, b, [](float u, float v) { return std::pow(u, v); });
    }
    IMP_LANE_LOOP static void mod(Out o, In a, In b) {
        lanes2(o, a, b, [](float u, float v) { return u - v * lane::floor(u / v); });
    }
};

}  // namespace

BatchEvaluator::BatchEvaluator(const Tape& tape)
    : tape_(tape), slots_(std::size_t{tape.slot_count()} * kBatch, 0.0f) {
    if (tape.empty()) throw std::invalid_argument("BatchEvaluator: the tape is empty");
}

// Cloned for AVX2 (8 lanes per instruction instead of SSE2's 4), picked at load time.
IMP_AVX2_CLONES
void BatchEvaluator::eval(const float* xs, const float* ys, const float* zs, std::size_t n,
                          float* out) {
    float* const base = slots_.data();
    auto slot = [base](std::uint32_t s) { return base + std::size_t{s} * kBatch; };
    for (std::size_t start = 0; start < n; start += kBatch) {
        const std::size_t m = std::min(kBatch, n - start);
        inputs_.load(xs, ys, zs, start, m);
        ValueLanes domain{inputs_};
        walk(tape_, domain, slot);
        const float* const result = slot(tape_.result_slot());
        std::copy(result, result + m, out + start);
    }
}

}  // namespace imp
