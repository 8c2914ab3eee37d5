// The batch jet evaluator: forward-mode differentiation to second order in float over
// kBatch lanes. A slot holds ten rows: the value, the three partials and the six
// distinct entries of the symmetric Hessian. Each op applies the jet evaluator's chain
// rule row by row in loops the compiler vectorises; products with an exactly zero
// derivative are zero, so an infinite slope over a flat operand gives 0, not NaN.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tape/derivative_rules.hpp"
#include "tape/evaluators.hpp"
#include "tape/lane_math.hpp"

namespace imp {

namespace {

constexpr std::size_t kLanes = BatchJetEvaluator::kBatch;
constexpr int kRows = 10;
// Hessian entry k of a slot is d2f / dx_i dx_j with i = kI[k], j = kJ[k].
constexpr int kI[6] = {0, 0, 0, 1, 1, 2};
constexpr int kJ[6] = {0, 1, 2, 1, 2, 2};

// A slot's rows: r[0] the value, r[1..3] the partials, r[4..9] the Hessian entries,
// one after another in memory.
struct Rows {
    float* r[kRows];
    float* v() const { return r[0]; }
    float* g(int i) const { return r[1 + i]; }
    float* h(int k) const { return r[4 + k]; }
    // All derivatives 0, in one fill: nine fills of one row each cost several times
    // more (each becomes a short `rep stos`, whose start-up dominates), and constants
    // and coordinates are set again in every batch.
    void zero_derivatives() const { std::fill(r[1], r[1] + (kRows - 1) * kLanes, 0.0f); }
};

// x * k, but 0 where x is 0 (even for an infinite or NaN k).
inline float scaled(float x, float k) { return x == 0.0f ? 0.0f : x * k; }

// The value, first and second derivative of a unary op at one lane.
struct Slopes {
    float f, d1, d2;
};

// f(u): grad = f' grad u, hess = f' hess u + f'' grad u grad u^T.
inline void apply_unary(Rows o, Rows a, const float* f, const float* d1, const float* d2) {
    std::copy(f, f + kLanes, o.v());
    for (int i = 0; i < 3; ++i) {
        float* __restrict out = o.g(i);
        const float* __restrict in = a.g(i);
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = scaled(in[l], d1[l]);
    }
    for (int k = 0; k < 6; ++k) {
        float* __restrict out = o.h(k);
        const float* __restrict hk = a.h(k);
        const float* __restrict gi = a.g(kI[k]);
        const float* __restrict gj = a.g(kJ[k]);
        for (std::size_t l = 0; l < kLanes; ++l)
            out[l] = scaled(hk[l], d1[l]) + scaled(gi[l] * gj[l], d2[l]);
    }
}

template <class Rule>
inline void unary(Rows o, Rows a, Rule rule) {
    float f[kLanes], d1[kLanes], d2[kLanes];
    const float* __restrict u = a.v();
    for (std::size_t l = 0; l < kLanes; ++l) {
        const Slopes s = rule(u[l]);
        f[l] = s.f;
        d1[l] = s.d1;
        d2[l] = s.d2;
    }
    apply_unary(o, a, f, d1, d2);
}

// Trigonometric ops: the lane polynomials, each result in a loop of its own (one loop
// producing both of lane::sincos's results does not vectorise), then libm for lanes
// beyond their range. slope(u, f) and curve(f, d1) get the results before them.
template <class Value, class Slope, class Curve, class Libm>
inline void trig(Rows o, Rows a, Value value, Slope slope, Curve curve, Libm libm) {
    float f[kLanes], d1[kLanes], d2[kLanes];
    const float* __restrict u = a.v();
    for (std::size_t l = 0; l < kLanes; ++l) f[l] = value(u[l]);
    for (std::size_t l = 0; l < kLanes; ++l) d1[l] = slope(u[l], f[l]);
    for (std::size_t l = 0; l < kLanes; ++l) d2[l] = curve(f[l], d1[l]);
    if (lane::beyond_trig_range(u, kLanes) > 0) {
        for (std::size_t l = 0; l < kLanes; ++l) {
            if (std::fabs(u[l]) <= lane::kTrigLimit) continue;
            const Slopes s = libm(u[l]);
            f[l] = s.f;
            d1[l] = s.d1;
            d2[l] = s.d2;
        }
    }
    apply_unary(o, a, f, d1, d2);
}

// f(a, b) from its partials: grad = fa ga + fb gb, hess = fa Ha + fb Hb + faa ga ga^T
// + fab (ga gb^T + gb ga^T) + fbb gb gb^T.
struct Partials {
    float f[kLanes], fa[kLanes], fb[kLanes], faa[kLanes], fab[kLanes], fbb[kLanes];
};

inline void apply_binary(Rows o, Rows a, Rows b, const Partials& p) {
    std::copy(p.f, p.f + kLanes, o.v());
    for (int i = 0; i < 3; ++i) {
        float* __restrict out = o.g(i);
        const float* __restrict ga = a.g(i);
        const float* __restrict gb = b.g(i);
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = scaled(ga[l], p.fa[l]) + scaled(gb[l], p.fb[l]);
    }
    for (int k = 0; k < 6; ++k) {
        float* __restrict out = o.h(k);
        const float* __restrict ha = a.h(k);
        const float* __restrict hb = b.h(k);
        const float* __restrict ai = a.g(kI[k]);
        const float* __restrict aj = a.g(kJ[k]);
        const float* __restrict bi = b.g(kI[k]);
        const float* __restrict bj = b.g(kJ[k]);
        for (std::size_t l = 0; l < kLanes; ++l)
            out[l] = scaled(ha[l], p.fa[l]) + scaled(hb[l], p.fb[l]) + scaled(ai[l] * aj[l], p.faa[l]) +
                     scaled(ai[l] * bj[l] + bi[l] * aj[l], p.fab[l]) + scaled(bi[l] * bj[l], p.fbb[l]);
    }
}

inline void add(Rows o, Rows a, Rows b, float sign) {
    for (int row = 0; row < kRows; ++row) {
        float* __restrict out = o.r[row];
        const float* __restrict x = a.r[row];
        const float* __restrict y = b.r[row];
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = x[l] + sign * y[l];
    }
}

inline void multiply(Rows o, Rows a, Rows b) {
    const float* __restrict av = a.v();
    const float* __restrict bv = b.v();
    for (int k = 0; k < 6; ++k) {
        float* __restrict out = o.h(k);
        const float* __restrict ha = a.h(k);
        const float* __restrict hb = b.h(k);
        const float* __restrict ai = a.g(kI[k]);
        const float* __restrict aj = a.g(kJ[k]);
        const float* __restrict bi = b.g(kI[k]);
        const float* __restrict bj = b.g(kJ[k]);
        for (std::size_t l = 0; l < kLanes; ++l)
            out[l] = av[l] * hb[l] + bv[l] * ha[l] + ai[l] * bj[l] + bi[l] * aj[l];
    }
    for (int i = 0; i < 3; ++i) {
        float* __restrict out = o.g(i);
        const float* __restrict ga = a.g(i);
        const float* __restrict gb = b.g(i);
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = av[l] * gb[l] + bv[l] * ga[l];
    }
    float* __restrict ov = o.v();
    for (std::size_t l = 0; l < kLanes; ++l) ov[l] = av[l] * bv[l];
}

// From a = q b: grad q = (grad a - q grad b) / b and
// hess q = (hess a - q hess b - grad q grad b^T - grad b grad q^T) / b.
inline void divide(Rows o, Rows a, Rows b) {
    const float* __restrict av = a.v();
    const float* __restrict bv = b.v();
    float* __restrict q = o.v();
    for (std::size_t l = 0; l < kLanes; ++l) q[l] = av[l] / bv[l];
    for (int i = 0; i < 3; ++i) {
        float* __restrict out = o.g(i);
        const float* __restrict ga = a.g(i);
        const float* __restrict gb = b.g(i);
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = (ga[l] - q[l] * gb[l]) / bv[l];
    }
    for (int k = 0; k < 6; ++k) {
        float* __restrict out = o.h(k);
        const float* __restrict ha = a.h(k);
        const float* __restrict hb = b.h(k);
        const float* __restrict qi = o.g(kI[k]);
        const float* __restrict qj = o.g(kJ[k]);
        const float* __restrict bi = b.g(kI[k]);
        const float* __restrict bj = b.g(kJ[k]);
        for (std::size_t l = 0; l < kLanes; ++l)
            out[l] = (ha[l] - q[l] * hb[l] - qi[l] * bj[l] - bi[l] * qj[l]) / bv[l];
    }
}

template <class Pick>
inline void select(Rows o, Rows a, Rows b, Pick take_left) {
    bool left[kLanes];
    for (std::size_t l = 0; l < kLanes; ++l) left[l] = take_left(a.v()[l], b.v()[l]);
    for (int row = 0; row < kRows; ++row) {
        float* __restrict out = o.r[row];
        const float* __restrict x = a.r[row];
        const float* __restrict y = b.r[row];
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = left[l] ? x[l] : y[l];
    }
}

inline void modulo(Rows o, Rows a, Rows b) {
    float k[kLanes];
    for (std::size_t l = 0; l < kLanes; ++l) k[l] = lane::floor(a.v()[l] / b.v()[l]);
    for (int row = 0; row < kRows; ++row) {
        float* __restrict out = o.r[row];
        const float* __restrict x = a.r[row];
        const float* __restrict y = b.r[row];
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = x[l] - k[l] * y[l];
    }
}

inline void angle(Rows o, Rows a, Rows b) {
    Partials p;
    for (std::size_t l = 0; l < kLanes; ++l) {
        const float u = a.v()[l], w = b.v()[l];
        const float r2 = u * u + w * w, r4 = r2 * r2;
        p.f[l] = lane::atan2(u, w);
        p.fa[l] = w / r2;
        p.fb[l] = -u / r2;
        p.faa[l] = -2.0f * u * w / r4;
        p.fab[l] = (u * u - w * w) / r4;
        p.fbb[l] = 2.0f * u * w / r4;
    }
    apply_binary(o, a, b, p);
}

bool constant_lane(Rows s, std::size_t l) {
    for (int row = 1; row < kRows; ++row)
        if (s.r[row][l] != 0.0f) return false;
    return true;
}

// Through the double rules lane by lane (pow is rare in fields), with the jet
// evaluator's choice: a constant operand drops the terms needing log of a negative base.
inline void power(Rows o, Rows a, Rows b) {
    Partials p;
    for (std::size_t l = 0; l < kLanes; ++l) {
        const double u = a.v()[l], w = b.v()[l];
        rules::Binary r{};
        if (constant_lane(b, l)) {
            const rules::Unary e = rules::power_constant_exponent(u, w);
            r = {e.f, e.d1, 0.0, e.d2, 0.0, 0.0};
        } else if (constant_lane(a, l)) {
            const rules::Unary e = rules::power_constant_base(u, w);
            r = {e.f, 0.0, e.d1, 0.0, 0.0, e.d2};
        } else {
            r = rules::pow(u, w);
        }
        p.f[l] = static_cast<float>(r.f);
        p.fa[l] = static_cast<float>(r.fa);
        p.fb[l] = static_cast<float>(r.fb);
        p.faa[l] = static_cast<float>(r.faa);
        p.fab[l] = static_cast<float>(r.fab);
        p.fbb[l] = static_cast<float>(r.fbb);
    }
    apply_binary(o, a, b, p);
}

template <class F>
Slopes libm_slopes(F f, float u) {
    const rules::Unary r = f(u);
    return {static_cast<float>(r.f), static_cast<float>(r.d1), static_cast<float>(r.d2)};
}

}  // namespace

BatchJetEvaluator::BatchJetEvaluator(const Tape& tape)
    : tape_(tape), slots_((std::size_t{tape.slot_count()} * kRows + 3) * kBatch, 0.0f) {
    if (tape.empty()) throw std::invalid_argument("BatchJetEvaluator: the tape is empty");
}

[[gnu::target_clones("avx2", "default")]]
void BatchJetEvaluator::eval(const float* xs, const float* ys, const float* zs, std::size_t n,
                             Jet* out) {
    float* const base = slots_.data();
    float* const in[3] = {base + std::size_t{tape_.slot_count()} * kRows * kBatch,
                          base + (std::size_t{tape_.slot_count()} * kRows + 1) * kBatch,
                          base + (std::size_t{tape_.slot_count()} * kRows + 2) * kBatch};
    auto rows = [base](std::uint32_t s) {
        Rows r;
        for (int row = 0; row < kRows; ++row) r.r[row] = base + (std::size_t{s} * kRows + row) * kBatch;
        return r;
    };
    for (std::size_t start = 0; start < n; start += kBatch) {
        const std::size_t m = std::min(kBatch, n - start);
        const float* src[3] = {xs, ys, zs};
        for (int axis = 0; axis < 3; ++axis) {
            std::copy(src[axis] + start, src[axis] + start + m, in[axis]);
            std::fill(in[axis] + m, in[axis] + kBatch, 0.0f);
        }
        for (const Instruction& ins : tape_.instructions()) {
            const Rows o = rows(ins.out);
            const Rows a = rows(ins.a);
            const Rows b = rows(ins.b);
            switch (ins.op) {
            case Op::Const:
                std::fill(o.v(), o.v() + kLanes, lane::constant(ins.constant));
                o.zero_derivatives();
                break;
            case Op::X: case Op::Y: case Op::Z: {
                const int axis = ins.op == Op::X ? 0 : ins.op == Op::Y ? 1 : 2;
                std::copy(in[axis], in[axis] + kLanes, o.v());
                o.zero_derivatives();
                std::fill(o.g(axis), o.g(axis) + kLanes, 1.0f);
                break;
            }
            case Op::Neg:
                for (int row = 0; row < kRows; ++row)
                    for (std::size_t l = 0; l < kLanes; ++l) o.r[row][l] = -a.r[row][l];
                break;
            case Op::Abs:
                unary(o, a, [](float u) { return Slopes{std::fabs(u), u >= 0.0f ? 1.0f : -1.0f, 0.0f}; });
                break;
            case Op::Square: unary(o, a, [](float u) { return Slopes{u * u, 2.0f * u, 2.0f}; }); break;
            case Op::Sqrt:
                unary(o, a, [](float u) {
                    const float s = std::sqrt(u);
                    return Slopes{s, 0.5f / s, -0.25f / (u * s)};
                });
                break;
            case Op::Sin:
                trig(o, a, [](float u) { return lane::sincos(u).s; },
                     [](float u, float) { return lane::sincos(u).c; }, [](float f, float) { return -f; },
                     [](float u) { return libm_slopes([](double v) { return rules::unary(Op::Sin, v); }, u); });
                break;
            case Op::Cos:
                trig(o, a, [](float u) { return lane::sincos(u).c; },
                     [](float u, float) { return -lane::sincos(u).s; }, [](float f, float) { return -f; },
                     [](float u) { return libm_slopes([](double v) { return rules::unary(Op::Cos, v); }, u); });
                break;
            case Op::Tan:
                trig(o, a, lane::tan, [](float, float t) { return 1.0f + t * t; },
                     [](float t, float sec2) { return 2.0f * t * sec2; },
                     [](float u) { return libm_slopes([](double v) { return rules::unary(Op::Tan, v); }, u); });
                break;
            case Op::Asin: case Op::Acos: {
                const float sign = ins.op == Op::Asin ? 1.0f : -1.0f;
                const bool is_asin = ins.op == Op::Asin;
                unary(o, a, [sign, is_asin](float u) {
                    const float d1 = 1.0f / std::sqrt((1.0f - u) * (1.0f + u));
                    return Slopes{is_asin ? lane::asin(u) : lane::acos(u), sign * d1, sign * u * d1 * d1 * d1};
                });
                break;
            }
            case Op::Atan:
                unary(o, a, [](float u) {
                    const float d1 = 1.0f / (1.0f + u * u);
                    return Slopes{lane::atan(u), d1, -2.0f * u * d1 * d1};
                });
                break;
            case Op::Exp:
                unary(o, a, [](float u) {
                    const float e = lane::exp(u);
                    return Slopes{e, e, e};
                });
                break;
            case Op::Log: unary(o, a, [](float u) { return Slopes{lane::log(u), 1.0f / u, -1.0f / (u * u)}; }); break;
            case Op::Floor: unary(o, a, [](float u) { return Slopes{lane::floor(u), 0.0f, 0.0f}; }); break;
            case Op::Ceil: unary(o, a, [](float u) { return Slopes{lane::ceil(u), 0.0f, 0.0f}; }); break;
            case Op::Round: unary(o, a, [](float u) { return Slopes{lane::round(u), 0.0f, 0.0f}; }); break;
            case Op::Add: add(o, a, b, 1.0f); break;
            case Op::Sub: add(o, a, b, -1.0f); break;
            case Op::Mul: multiply(o, a, b); break;
            case Op::Div: divide(o, a, b); break;
            case Op::Min: select(o, a, b, [](float u, float w) { return u <= w || w != w; }); break;
            case Op::Max: select(o, a, b, [](float u, float w) { return u >= w || w != w; }); break;
            case Op::Atan2: angle(o, a, b); break;
            case Op::Pow: power(o, a, b); break;
            case Op::Mod: modulo(o, a, b); break;
            }
        }
        const Rows r = rows(tape_.result_slot());
        for (std::size_t l = 0; l < m; ++l) {
            Jet& j = out[start + l];
            j.value = r.v()[l];
            for (int i = 0; i < 3; ++i) j.grad[i] = r.g(i)[l];
            for (int k = 0; k < 6; ++k) {
                j.hess[kI[k]][kJ[k]] = r.h(k)[l];
                j.hess[kJ[k]][kI[k]] = r.h(k)[l];
            }
        }
    }
}

}  // namespace imp
