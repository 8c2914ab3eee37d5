// The batch jet evaluator: forward-mode differentiation to second order in double over
// kBatch lanes. A slot holds ten rows: the value, the three partials and the six
// distinct entries of the symmetric Hessian. Each op applies the jet evaluator's chain
// rule, with the same slopes from derivative_rules.hpp, row by row in loops the compiler
// vectorises; products with an exactly zero derivative are zero, so an infinite slope
// over a flat operand gives 0, not NaN.
//
// Double, not double: curvature is a quotient of second derivatives, and fields built
// from distances (a box's or a capped cylinder's outside term sqrt(q^2), a blend's
// quadratic) cancel terms of size 1/|q| in their Hessians close to a face. In double
// that leaves no correct digit for a vertex within 1e-7 of the face.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tape/derivative_rules.hpp"
#include "tape/evaluators.hpp"
#include "tape/target_clones.hpp"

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
    double* r[kRows];
    double* v() const { return r[0]; }
    double* g(int i) const { return r[1 + i]; }
    double* h(int k) const { return r[4 + k]; }
    // All derivatives 0, in one fill: nine fills of one row each cost several times
    // more (each becomes a short `rep stos`, whose start-up dominates), and constants
    // and coordinates are set again in every batch.
    void zero_derivatives() const { std::fill(r[1], r[1] + (kRows - 1) * kLanes, 0.0); }
};

// x * k, but 0 where x is 0 (even for an infinite or NaN k).
inline double scaled(double x, double k) { return x == 0.0 ? 0.0 : x * k; }

// f(u): grad = f' grad u, hess = f' hess u + f'' grad u grad u^T.
inline void apply_unary(Rows o, Rows a, const double* f, const double* d1, const double* d2) {
    std::copy(f, f + kLanes, o.v());
    for (int i = 0; i < 3; ++i) {
        double* __restrict out = o.g(i);
        const double* __restrict in = a.g(i);
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = scaled(in[l], d1[l]);
    }
    for (int k = 0; k < 6; ++k) {
        double* __restrict out = o.h(k);
        const double* __restrict hk = a.h(k);
        const double* __restrict gi = a.g(kI[k]);
        const double* __restrict gj = a.g(kJ[k]);
        for (std::size_t l = 0; l < kLanes; ++l)
            out[l] = scaled(hk[l], d1[l]) + scaled(gi[l] * gj[l], d2[l]);
    }
}

// The op is a template argument, so that rules::unary's switch folds away in the loop.
template <Op op>
inline void unary(Rows o, Rows a) {
    double f[kLanes], d1[kLanes], d2[kLanes];
    const double* __restrict u = a.v();
    for (std::size_t l = 0; l < kLanes; ++l) {
        const rules::Unary s = rules::unary(op, u[l]);
        f[l] = s.f;
        d1[l] = s.d1;
        d2[l] = s.d2;
    }
    apply_unary(o, a, f, d1, d2);
}

// f(a, b) from its partials: grad = fa ga + fb gb, hess = fa Ha + fb Hb + faa ga ga^T
// + fab (ga gb^T + gb ga^T) + fbb gb gb^T.
struct Partials {
    double f[kLanes], fa[kLanes], fb[kLanes], faa[kLanes], fab[kLanes], fbb[kLanes];
};

inline void apply_binary(Rows o, Rows a, Rows b, const Partials& p) {
    std::copy(p.f, p.f + kLanes, o.v());
    for (int i = 0; i < 3; ++i) {
        double* __restrict out = o.g(i);
        const double* __restrict ga = a.g(i);
        const double* __restrict gb = b.g(i);
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = scaled(ga[l], p.fa[l]) + scaled(gb[l], p.fb[l]);
    }
    for (int k = 0; k < 6; ++k) {
        double* __restrict out = o.h(k);
        const double* __restrict ha = a.h(k);
        const double* __restrict hb = b.h(k);
        const double* __restrict ai = a.g(kI[k]);
        const double* __restrict aj = a.g(kJ[k]);
        const double* __restrict bi = b.g(kI[k]);
        const double* __restrict bj = b.g(kJ[k]);
        for (std::size_t l = 0; l < kLanes; ++l)
            out[l] = scaled(ha[l], p.fa[l]) + scaled(hb[l], p.fb[l]) + scaled(ai[l] * aj[l], p.faa[l]) +
                     scaled(ai[l] * bj[l] + bi[l] * aj[l], p.fab[l]) + scaled(bi[l] * bj[l], p.fbb[l]);
    }
}

inline void add(Rows o, Rows a, Rows b, double sign) {
    for (int row = 0; row < kRows; ++row) {
        double* __restrict out = o.r[row];
        const double* __restrict x = a.r[row];
        const double* __restrict y = b.r[row];
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = x[l] + sign * y[l];
    }
}

inline void multiply(Rows o, Rows a, Rows b) {
    const double* __restrict av = a.v();
    const double* __restrict bv = b.v();
    for (int k = 0; k < 6; ++k) {
        double* __restrict out = o.h(k);
        const double* __restrict ha = a.h(k);
        const double* __restrict hb = b.h(k);
        const double* __restrict ai = a.g(kI[k]);
        const double* __restrict aj = a.g(kJ[k]);
        const double* __restrict bi = b.g(kI[k]);
        const double* __restrict bj = b.g(kJ[k]);
        for (std::size_t l = 0; l < kLanes; ++l)
            out[l] = av[l] * hb[l] + bv[l] * ha[l] + ai[l] * bj[l] + bi[l] * aj[l];
    }
    for (int i = 0; i < 3; ++i) {
        double* __restrict out = o.g(i);
        const double* __restrict ga = a.g(i);
        const double* __restrict gb = b.g(i);
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = av[l] * gb[l] + bv[l] * ga[l];
    }
    double* __restrict ov = o.v();
    for (std::size_t l = 0; l < kLanes; ++l) ov[l] = av[l] * bv[l];
}

// From a = q b: grad q = (grad a - q grad b) / b and
// hess q = (hess a - q hess b - grad q grad b^T - grad b grad q^T) / b.
inline void divide(Rows o, Rows a, Rows b) {
    const double* __restrict av = a.v();
    const double* __restrict bv = b.v();
    double* __restrict q = o.v();
    for (std::size_t l = 0; l < kLanes; ++l) q[l] = av[l] / bv[l];
    for (int i = 0; i < 3; ++i) {
        double* __restrict out = o.g(i);
        const double* __restrict ga = a.g(i);
        const double* __restrict gb = b.g(i);
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = (ga[l] - q[l] * gb[l]) / bv[l];
    }
    for (int k = 0; k < 6; ++k) {
        double* __restrict out = o.h(k);
        const double* __restrict ha = a.h(k);
        const double* __restrict hb = b.h(k);
        const double* __restrict qi = o.g(kI[k]);
        const double* __restrict qj = o.g(kJ[k]);
        const double* __restrict bi = b.g(kI[k]);
        const double* __restrict bj = b.g(kJ[k]);
        for (std::size_t l = 0; l < kLanes; ++l)
            out[l] = (ha[l] - q[l] * hb[l] - qi[l] * bj[l] - bi[l] * qj[l]) / bv[l];
    }
}

template <class Pick>
inline void select(Rows o, Rows a, Rows b, Pick take_left) {
    bool left[kLanes];
    for (std::size_t l = 0; l < kLanes; ++l) left[l] = take_left(a.v()[l], b.v()[l]);
    for (int row = 0; row < kRows; ++row) {
        double* __restrict out = o.r[row];
        const double* __restrict x = a.r[row];
        const double* __restrict y = b.r[row];
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = left[l] ? x[l] : y[l];
    }
}

inline void modulo(Rows o, Rows a, Rows b) {
    double k[kLanes];
    for (std::size_t l = 0; l < kLanes; ++l) k[l] = std::floor(a.v()[l] / b.v()[l]);
    for (int row = 0; row < kRows; ++row) {
        double* __restrict out = o.r[row];
        const double* __restrict x = a.r[row];
        const double* __restrict y = b.r[row];
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = x[l] - k[l] * y[l];
    }
}

inline void angle(Rows o, Rows a, Rows b) {
    Partials p;
    for (std::size_t l = 0; l < kLanes; ++l) {
        const rules::Binary r = rules::atan2(a.v()[l], b.v()[l]);
        p.f[l] = r.f;
        p.fa[l] = r.fa;
        p.fb[l] = r.fb;
        p.faa[l] = r.faa;
        p.fab[l] = r.fab;
        p.fbb[l] = r.fbb;
    }
    apply_binary(o, a, b, p);
}

bool constant_lane(Rows s, std::size_t l) {
    for (int row = 1; row < kRows; ++row)
        if (s.r[row][l] != 0.0) return false;
    return true;
}

// Lane by lane (pow is rare in fields), with the jet evaluator's choice: a constant operand drops the terms needing log of a negative base.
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
        p.f[l] = r.f;
        p.fa[l] = r.fa;
        p.fb[l] = r.fb;
        p.faa[l] = r.faa;
        p.fab[l] = r.fab;
        p.fbb[l] = r.fbb;
    }
    apply_binary(o, a, b, p);
}

}  // namespace

BatchJetEvaluator::BatchJetEvaluator(const Tape& tape)
    : tape_(tape), slots_((std::size_t{tape.slot_count()} * kRows + 3) * kBatch, 0.0) {
    if (tape.empty()) throw std::invalid_argument("BatchJetEvaluator: the tape is empty");
}

IMP_AVX2_CLONES
void BatchJetEvaluator::eval(const float* xs, const float* ys, const float* zs, std::size_t n,
                             Jet* out) {
    double* const base = slots_.data();
    double* const in[3] = {base + std::size_t{tape_.slot_count()} * kRows * kBatch,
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
            std::fill(in[axis] + m, in[axis] + kBatch, 0.0);
        }
        for (const Instruction& ins : tape_.instructions()) {
            const Rows o = rows(ins.out);
            const Rows a = rows(ins.a);
            const Rows b = rows(ins.b);
            switch (ins.op) {
            case Op::Const:
                std::fill(o.v(), o.v() + kLanes, ins.constant);
                o.zero_derivatives();
                break;
            case Op::X: case Op::Y: case Op::Z: {
                const int axis = ins.op == Op::X ? 0 : ins.op == Op::Y ? 1 : 2;
                std::copy(in[axis], in[axis] + kLanes, o.v());
                o.zero_derivatives();
                std::fill(o.g(axis), o.g(axis) + kLanes, 1.0);
                break;
            }
            case Op::Neg:
                for (int row = 0; row < kRows; ++row)
                    for (std::size_t l = 0; l < kLanes; ++l) o.r[row][l] = -a.r[row][l];
                break;
            case Op::Abs: unary<Op::Abs>(o, a); break;
            case Op::Square: unary<Op::Square>(o, a); break;
            case Op::Sqrt: unary<Op::Sqrt>(o, a); break;
            case Op::Sin: unary<Op::Sin>(o, a); break;
            case Op::Cos: unary<Op::Cos>(o, a); break;
            case Op::Tan: unary<Op::Tan>(o, a); break;
            case Op::Asin: unary<Op::Asin>(o, a); break;
            case Op::Acos: unary<Op::Acos>(o, a); break;
            case Op::Atan: unary<Op::Atan>(o, a); break;
            case Op::Exp: unary<Op::Exp>(o, a); break;
            case Op::Log: unary<Op::Log>(o, a); break;
            case Op::Floor: unary<Op::Floor>(o, a); break;
            case Op::Ceil: unary<Op::Ceil>(o, a); break;
            case Op::Round: unary<Op::Round>(o, a); break;
            case Op::Add: add(o, a, b, 1.0); break;
            case Op::Sub: add(o, a, b, -1.0); break;
            case Op::Mul: multiply(o, a, b); break;
            case Op::Div: divide(o, a, b); break;
            case Op::Min: select(o, a, b, [](double u, double w) { return u <= w || w != w; }); break;
            case Op::Max: select(o, a, b, [](double u, double w) { return u >= w || w != w; }); break;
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
