// The batch evaluator: float values at kBatch points per pass, slots laid out
// slot-major, so each instruction is one tight loop over contiguous lanes that the
// compiler vectorises (no branches inside the lane loops; the operands never alias the
// output, see tape.hpp).

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tape/evaluators.hpp"
#include "tape/lane_math.hpp"
#include "tape/target_clones.hpp"

namespace imp {

namespace {

constexpr std::size_t kLanes = BatchEvaluator::kBatch;

template <class F>
inline void lanes1(float* __restrict out, const float* __restrict a, F f) {
    for (std::size_t i = 0; i < kLanes; ++i) out[i] = f(a[i]);
}

template <class F>
inline void lanes2(float* __restrict out, const float* __restrict a, const float* __restrict b,
                   F f) {
    for (std::size_t i = 0; i < kLanes; ++i) out[i] = f(a[i], b[i]);
}

// std::fmin/fmax semantics (a NaN operand yields the other one) written as selects, so
// they compile to packed compares and blends; libm's fminf is not vectorised.
inline float min_lane(float a, float b) { return (a < b || b != b) ? a : b; }
inline float max_lane(float a, float b) { return (a > b || b != b) ? a : b; }

// Lanes whose argument is too large for lane::sincos's range reduction (or is inf or
// NaN) are redone with libm. A separate pass, so the main loop stays branch-free; in
// meshing it almost never finds a lane to redo.
template <class F>
inline void trig_fallback(float* __restrict out, const float* __restrict a, F f) {
    if (lane::beyond_trig_range(a, kLanes) == 0) return;
    for (std::size_t i = 0; i < kLanes; ++i)
        if (!(std::fabs(a[i]) <= lane::kTrigLimit)) out[i] = f(a[i]);
}

}  // namespace

BatchEvaluator::BatchEvaluator(const Tape& tape)
    : tape_(tape), slots_(std::size_t{tape.slot_count()} * kBatch + 3 * kBatch, 0.0f) {
    if (tape.empty()) throw std::invalid_argument("BatchEvaluator: the tape is empty");
}

// Cloned for AVX2 (8 lanes per instruction instead of SSE2's 4), picked at load time.
IMP_AVX2_CLONES
void BatchEvaluator::eval(const float* xs, const float* ys, const float* zs, float* out,
                          std::size_t n) {
    // The three input rows sit after the slots; lanes past n are zero so that the
    // full-width lane loops never read uninitialised memory.
    float* const base = slots_.data();
    float* const in_x = base + std::size_t{tape_.slot_count()} * kBatch;
    float* const in_y = in_x + kBatch;
    float* const in_z = in_y + kBatch;
    auto slot = [base](std::uint32_t s) { return base + std::size_t{s} * kBatch; };

    for (std::size_t start = 0; start < n; start += kBatch) {
        const std::size_t m = std::min(kBatch, n - start);
        std::copy(xs + start, xs + start + m, in_x);
        std::copy(ys + start, ys + start + m, in_y);
        std::copy(zs + start, zs + start + m, in_z);
        std::fill(in_x + m, in_x + kBatch, 0.0f);
        std::fill(in_y + m, in_y + kBatch, 0.0f);
        std::fill(in_z + m, in_z + kBatch, 0.0f);

        for (const Instruction& ins : tape_.instructions()) {
            float* const o = slot(ins.out);
            const float* const a = slot(ins.a);
            const float* const b = slot(ins.b);
            switch (ins.op) {
            case Op::Const: std::fill(o, o + kBatch, lane::constant(ins.constant)); break;
            case Op::X: std::copy(in_x, in_x + kBatch, o); break;
            case Op::Y: std::copy(in_y, in_y + kBatch, o); break;
            case Op::Z: std::copy(in_z, in_z + kBatch, o); break;
            case Op::Neg: lanes1(o, a, [](float v) { return -v; }); break;
            case Op::Abs: lanes1(o, a, [](float v) { return std::fabs(v); }); break;
            case Op::Square: lanes1(o, a, [](float v) { return v * v; }); break;
            case Op::Sqrt: lanes1(o, a, [](float v) { return std::sqrt(v); }); break;
            case Op::Sin:
                lanes1(o, a, [](float v) { return lane::sincos(v).s; });
                trig_fallback(o, a, [](float v) { return std::sin(v); });
                break;
            case Op::Cos:
                lanes1(o, a, [](float v) { return lane::sincos(v).c; });
                trig_fallback(o, a, [](float v) { return std::cos(v); });
                break;
            case Op::Tan:
                lanes1(o, a, lane::tan);
                trig_fallback(o, a, [](float v) { return std::tan(v); });
                break;
            case Op::Asin: lanes1(o, a, lane::asin); break;
            case Op::Acos: lanes1(o, a, lane::acos); break;
            case Op::Atan: lanes1(o, a, lane::atan); break;
            case Op::Exp: lanes1(o, a, lane::exp); break;
            case Op::Log: lanes1(o, a, lane::log); break;
            case Op::Floor: lanes1(o, a, lane::floor); break;
            case Op::Ceil: lanes1(o, a, lane::ceil); break;
            case Op::Round: lanes1(o, a, lane::round); break;
            case Op::Add: lanes2(o, a, b, [](float u, float v) { return u + v; }); break;
            case Op::Sub: lanes2(o, a, b, [](float u, float v) { return u - v; }); break;
            case Op::Mul: lanes2(o, a, b, [](float u, float v) { return u * v; }); break;
            case Op::Div: lanes2(o, a, b, [](float u, float v) { return u / v; }); break;
            case Op::Min: lanes2(o, a, b, min_lane); break;
            case Op::Max: lanes2(o, a, b, max_lane); break;
            case Op::Atan2: lanes2(o, a, b, lane::atan2); break;
            case Op::Pow: lanes2(o, a, b, [](float u, float v) { return std::pow(u, v); }); break;
            case Op::Mod:
                lanes2(o, a, b, [](float u, float v) { return u - v * lane::floor(u / v); });
                break;
            }
        }
        const float* const result = slot(tape_.result_slot());
        std::copy(result, result + m, out + start);
    }
}

}  // namespace imp
