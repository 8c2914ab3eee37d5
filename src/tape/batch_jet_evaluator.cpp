// The batch jet evaluator: forward-mode differentiation to second order in double over
// kBatch lanes. A slot holds ten rows: the value, the three partials and the six
// distinct entries of the symmetric Hessian. Each op applies the jet evaluator's chain
// rule, with the same slopes from derivative_rules.hpp, row by row in loops the compiler
// vectorises; products with an exactly zero derivative are zero, so an infinite slope
// over a flat operand gives 0, not NaN.
//
// Double, not float: curvature is a quotient of second derivatives, and fields built
// from distances (a box's or a capped cylinder's outside term sqrt(q^2), a blend's
// quadratic) cancel terms of size 1/|q| in their Hessians close to a face. In float
// that leaves no correct digit for a vertex within 1e-7 of the face.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "tape/derivative_rules.hpp"
#include "tape/evaluators.hpp"
#include "tape/lane_rows.hpp"
#include "tape/target_clones.hpp"
#include "tape/walk.hpp"

namespace imp {

namespace {

constexpr std::size_t kLanes = BatchJetEvaluator::kBatch;
constexpr int kRows = 10;

using Rows = LaneRows<double, kLanes>;

// All derivatives 0, in one fill: nine fills of one row each cost several times more
// (each becomes a short `rep stos`, whose start-up dominates), and constants and
// coordinates are set again in every batch.
IMP_LANE_LOOP void zero_derivatives(Rows o) { std::fill(o.g(0), o.g(0) + (kRows - 1) * kLanes, 0.0); }

// x * k, but 0 where x is 0 (even for an infinite or NaN k).
IMP_LANE_LOOP double scaled(double x, double k) { return x == 0.0 ? 0.0 : x * k; }

// What one Hessian entry (i, j) of an op's result is made of: the operands' entries
// and the partials along i and j.
struct HessianTerms {
    const double* ha;
    const double* hb;
    const double* ai;
    const double* aj;
    const double* bi;
    const double* bj;
};

// o's six Hessian rows, each entry(terms, lane) over the lanes: the one loop that every
// op's second-order chain rule fills in. The terms take their Hessian entries from a
// and b, and the first operand's partials from grad_a (a, unless the rule needs its
// result's own, as division does).
template <class Entry>
IMP_LANE_LOOP void hessian_rows(Rows o, Rows a, Rows b, Entry entry, Rows grad_a) {
    for (int k = 0; k < 6; ++k) {
        const int i = kHessianRow[k], j = kHessianColumn[k];
        const HessianTerms t{a.h(k), b.h(k), grad_a.g(i), grad_a.g(j), b.g(i), b.g(j)};
        double* __restrict out = o.h(k);
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = entry(t, l);
    }
}

template <class Entry>
IMP_LANE_LOOP void hessian_rows(Rows o, Rows a, Rows b, Entry entry) { hessian_rows(o, a, b, entry, a); }

// As hessian_rows for the three partials: o.g(i)[l] = entry(a.g(i), b.g(i), l).
template <class Entry>
IMP_LANE_LOOP void gradient_rows(Rows o, Rows a, Rows b, Entry entry) {
    for (int i = 0; i < 3; ++i) {
        double* __restrict out = o.g(i);
        const double* ga = a.g(i);
        const double* gb = b.g(i);
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = entry(ga, gb, l);
    }
}

// Every row the same way: o.row(r)[l] = entry(a.row(r)[l], b.row(r)[l], l).
template <class Entry>
IMP_LANE_LOOP void all_rows(Rows o, Rows a, Rows b, Entry entry) {
    for (int row = 0; row < kRows; ++row) {
        double* __restrict out = o.row(row);
        const double* __restrict x = a.row(row);
        const double* __restrict y = b.row(row);
        for (std::size_t l = 0; l < kLanes; ++l) out[l] = entry(x[l], y[l], l);
    }
}

// f(u): grad = f' grad u, hess = f' hess u + f'' grad u grad u^T.
IMP_LANE_LOOP void apply_unary(Rows o, Rows a, const double* f, const double* d1, const double* d2) {
    std::copy(f, f + kLanes, o.v());
    gradient_rows(o, a, a, [d1](const double* g, const double*, std::size_t l) { return scaled(g[l], d1[l]); });
    hessian_rows(o, a, a, [d1, d2](const HessianTerms& t, std::size_t l) {
        return scaled(t.ha[l], d1[l]) + scaled(t.ai[l] * t.aj[l], d2[l]);
    });
}

// The op is a template argument, so that rules::unary's switch folds away in the loop.
template <Op op>
IMP_LANE_LOOP void unary(Rows o, Rows a) {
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

    void set(std::size_t l, const rules::Binary& r) {
        f[l] = r.f;
        fa[l] = r.fa;
        fb[l] = r.fb;
        faa[l] = r.faa;
        fab[l] = r.fab;
        fbb[l] = r.fbb;
    }
};

IMP_LANE_LOOP void apply_binary(Rows o, Rows a, Rows b, const Partials& p) {
    std::copy(p.f, p.f + kLanes, o.v());
    gradient_rows(o, a, b, [&p](const double* ga, const double* gb, std::size_t l) {
        return scaled(ga[l], p.fa[l]) + scaled(gb[l], p.fb[l]);
    });
    hessian_rows(o, a, b, [&p](const HessianTerms& t, std::size_t l) {
        return scaled(t.ha[l], p.fa[l]) + scaled(t.hb[l], p.fb[l]) + scaled(t.ai[l] * t.aj[l], p.faa[l]) +
               scaled(t.ai[l] * t.bj[l] + t.bi[l] * t.aj[l], p.fab[l]) + scaled(t.bi[l] * t.bj[l], p.fbb[l]);
    });
}

IMP_LANE_LOOP void multiply(Rows o, Rows a, Rows b) {
    const double* __restrict av = a.v();
    const double* __restrict bv = b.v();
    hessian_rows(o, a, b, [av, bv](const HessianTerms& t, std::size_t l) {
        return av[l] * t.hb[l] + bv[l] * t.ha[l] + t.ai[l] * t.bj[l] + t.bi[l] * t.aj[l];
    });
    gradient_rows(o, a, b, [av, bv](const double* ga, const double* gb, std::size_t l) {
        return av[l] * gb[l] + bv[l] * ga[l];
    });
    double* __restrict ov = o.v();
    for (std::size_t l = 0; l < kLanes; ++l) ov[l] = av[l] * bv[l];
}

// From a = q b: grad q = (grad a - q grad b) / b and
// hess q = (hess a - q hess b - grad q grad b^T - grad b grad q^T) / b.
IMP_LANE_LOOP void divide(Rows o, Rows a, Rows b) {
    const double* __restrict av = a.v();
    const double* __restrict bv = b.v();
    double* __restrict q = o.v();
    for (std::size_t l = 0; l < kLanes; ++l) q[l] = av[l] / bv[l];
    gradient_rows(o, a, b, [q, bv](const double* ga, const double* gb, std::size_t l) {
        return (ga[l] - q[l] * gb[l]) / bv[l];
    });
    // The quotient's own partials stand in for a's.
    hessian_rows(o, a, b, [q, bv](const HessianTerms& t, std::size_t l) {
        return (t.ha[l] - q[l] * t.hb[l] - t.ai[l] * t.bj[l] - t.bi[l] * t.aj[l]) / bv[l];
    }, o);
}

template <class Pick>
IMP_LANE_LOOP void select(Rows o, Rows a, Rows b, Pick take_left) {
    bool left[kLanes];
    for (std::size_t l = 0; l < kLanes; ++l) left[l] = take_left(a.v()[l], b.v()[l]);
    all_rows(o, a, b, [&left](double x, double y, std::size_t l) { return left[l] ? x : y; });
}

IMP_LANE_LOOP void modulo(Rows o, Rows a, Rows b) {
    double k[kLanes];
    for (std::size_t l = 0; l < kLanes; ++l) k[l] = std::floor(a.v()[l] / b.v()[l]);
    all_rows(o, a, b, [&k](double x, double y, std::size_t l) { return x - k[l] * y; });
}

IMP_LANE_LOOP void angle(Rows o, Rows a, Rows b) {
    Partials p;
    for (std::size_t l = 0; l < kLanes; ++l) p.set(l, rules::atan2(a.v()[l], b.v()[l]));
    apply_binary(o, a, b, p);
}

IMP_LANE_LOOP bool constant_lane(Rows s, std::size_t l) {
    for (int row = 1; row < kRows; ++row)
        if (s.row(row)[l] != 0.0) return false;
    return true;
}

// Lane by lane (pow is rare in fields), with the jet evaluator's choice: a constant
// operand drops the terms needing log of a negative base.
IMP_LANE_LOOP void power(Rows o, Rows a, Rows b) {
    Partials p;
    for (std::size_t l = 0; l < kLanes; ++l) {
        const double u = a.v()[l], w = b.v()[l];
        if (constant_lane(b, l)) {
            const rules::Unary e = rules::power_constant_exponent(u, w);
            p.set(l, {e.f, e.d1, 0.0, e.d2, 0.0, 0.0});
        } else if (constant_lane(a, l)) {
            const rules::Unary e = rules::power_constant_base(u, w);
            p.set(l, {e.f, 0.0, e.d1, 0.0, 0.0, e.d2});
        } else {
            p.set(l, rules::pow(u, w));
        }
    }
    apply_binary(o, a, b, p);
}

// Marks the lanes where min(a, b), max(a, b) or abs (a = u, b = -u) is tied: the rule
// of branch_ties.hpp in squares, with no square root per lane.
template <class Difference>
IMP_LANE_LOOP void mark_ties(const double* tolerance, std::uint8_t* tied, Difference difference) {
    for (std::size_t l = 0; l < kLanes; ++l) {
        double d, gap2 = 0.0;
        difference(l, d, gap2);
        tied[l] |= static_cast<std::uint8_t>(d == 0.0 || d * d <= tolerance[l] * tolerance[l] * gap2);
    }
}

IMP_LANE_LOOP void mark_operand_ties(Rows a, Rows b, const double* tolerance, std::uint8_t* tied) {
    mark_ties(tolerance, tied, [a, b](std::size_t l, double& d, double& gap2) {
        d = a.v()[l] - b.v()[l];
        for (int i = 0; i < 3; ++i) gap2 += (a.g(i)[l] - b.g(i)[l]) * (a.g(i)[l] - b.g(i)[l]);
    });
}

// abs(u): |u - (-u)| <= t |grad u - (-grad u)|, halved on both sides.
IMP_LANE_LOOP void mark_sign_ties(Rows u, const double* tolerance, std::uint8_t* tied) {
    mark_ties(tolerance, tied, [u](std::size_t l, double& d, double& gap2) {
        d = u.v()[l];
        for (int i = 0; i < 3; ++i) gap2 += u.g(i)[l] * u.g(i)[l];
    });
}

// Values, gradients and Hessians in double: ten rows per slot.
struct JetLanes {
    using Out = Rows;
    using In = Rows;

    const LaneInputs<double, kLanes>& inputs;
    // Where given, each lane's tie tolerance and its mark, set where any min, max or
    // abs is tied.
    const double* tolerance = nullptr;
    std::uint8_t* tied = nullptr;

    IMP_LANE_LOOP static void constant(Out o, double c) {
        std::fill(o.v(), o.v() + kLanes, c);
        zero_derivatives(o);
    }
    IMP_LANE_LOOP void coordinate(Out o, int axis) const {
        std::copy_n(inputs.row(axis), kLanes, o.v());
        zero_derivatives(o);
        std::fill(o.g(axis), o.g(axis) + kLanes, 1.0);
    }

    IMP_LANE_LOOP static void neg(Out o, In a) {
        for (int row = 0; row < kRows; ++row)
            for (std::size_t l = 0; l < kLanes; ++l) o.row(row)[l] = -a.row(row)[l];
    }
#define IMP_JET_LANES_UNARY(Enumerator, name) \
    IMP_LANE_LOOP static void name(Out o, In a) { unary<Op::Enumerator>(o, a); }
    IMP_LANE_LOOP void abs(Out o, In a) const {
        if (tied) mark_sign_ties(a, tolerance, tied);
        unary<Op::Abs>(o, a);
    }
    IMP_JET_LANES_UNARY(Square, square) IMP_JET_LANES_UNARY(Sqrt, sqrt)
    IMP_JET_LANES_UNARY(Sin, sin) IMP_JET_LANES_UNARY(Cos, cos) IMP_JET_LANES_UNARY(Tan, tan)
    IMP_JET_LANES_UNARY(Asin, asin) IMP_JET_LANES_UNARY(Acos, acos) IMP_JET_LANES_UNARY(Atan, atan)
    IMP_JET_LANES_UNARY(Exp, exp) IMP_JET_LANES_UNARY(Log, log) IMP_JET_LANES_UNARY(Floor, floor)
    IMP_JET_LANES_UNARY(Ceil, ceil) IMP_JET_LANES_UNARY(Round, round)
#undef IMP_JET_LANES_UNARY

    IMP_LANE_LOOP static void add(Out o, In a, In b) { all_rows(o, a, b, [](double x, double y, std::size_t) { return x + y; }); }
    IMP_LANE_LOOP static void sub(Out o, In a, In b) { all_rows(o, a, b, [](double x, double y, std::size_t) { return x - y; }); }
    IMP_LANE_LOOP static void mul(Out o, In a, In b) { multiply(o, a, b); }
    IMP_LANE_LOOP static void div(Out o, In a, In b) { divide(o, a, b); }
    IMP_LANE_LOOP void min(Out o, In a, In b) const {
        if (tied) mark_operand_ties(a, b, tolerance, tied);
        select(o, a, b, [](double u, double w) { return u <= w || w != w; });
    }
    IMP_LANE_LOOP void max(Out o, In a, In b) const {
        if (tied) mark_operand_ties(a, b, tolerance, tied);
        select(o, a, b, [](double u, double w) { return u >= w || w != w; });
    }
    IMP_LANE_LOOP static void atan2(Out o, In a, In b) { angle(o, a, b); }
    IMP_LANE_LOOP static void pow(Out o, In a, In b) { power(o, a, b); }
    IMP_LANE_LOOP static void mod(Out o, In a, In b) { modulo(o, a, b); }
};

}  // namespace

BatchJetEvaluator::BatchJetEvaluator(const Tape& tape)
    : tape_(tape), slots_(std::size_t{tape.slot_count()} * kRows * kBatch, 0.0) {
    if (tape.empty()) throw std::invalid_argument("BatchJetEvaluator: the tape is empty");
}

void BatchJetEvaluator::eval(const float* xs, const float* ys, const float* zs, std::size_t n,
                             Jet* out) {
    eval(xs, ys, zs, n, out, nullptr, nullptr);
}

IMP_AVX2_CLONES
void BatchJetEvaluator::eval(const float* xs, const float* ys, const float* zs, std::size_t n,
                             Jet* out, const double* tolerance, std::uint8_t* tied) {
    double* const base = slots_.data();
    auto rows = [base](std::uint32_t s) { return Rows{base + std::size_t{s} * kRows * kBatch}; };
    alignas(64) double lane_tolerance[kLanes];
    std::uint8_t lane_tied[kLanes];
    for (std::size_t start = 0; start < n; start += kBatch) {
        const std::size_t m = std::min(kBatch, n - start);
        inputs_.load(xs, ys, zs, start, m);
        JetLanes domain{inputs_};
        if (tied) {
            std::copy(tolerance + start, tolerance + start + m, lane_tolerance);
            std::fill(lane_tolerance + m, lane_tolerance + kLanes, 0.0);
            std::fill(lane_tied, lane_tied + kLanes, std::uint8_t{0});
            domain.tolerance = lane_tolerance;
            domain.tied = lane_tied;
        }
        walk(tape_, domain, rows);
        if (tied) std::copy(lane_tied, lane_tied + m, tied + start);
        const Rows r = rows(tape_.result_slot());
        for (std::size_t l = 0; l < m; ++l) {
            Jet& j = out[start + l];
            j.value = r.v()[l];
            for (int i = 0; i < 3; ++i) j.grad[i] = r.g(i)[l];
            for (int k = 0; k < 6; ++k) {
                j.hess[kHessianRow[k]][kHessianColumn[k]] = r.h(k)[l];
                j.hess[kHessianColumn[k]][kHessianRow[k]] = r.h(k)[l];
            }
        }
    }
}

}  // namespace imp
