#pragma once
// Forward-mode automatic differentiation as arithmetic on jets (domain_values.hpp): a
// Gradient carries f and grad f, a Jet adds the Hessian. Each op combines its operands' jets by the chain
// rule with the exact derivatives of derivative_rules.hpp; the rules are written once,
// and the Hessian terms are there only for the Jet.

#include <cmath>

#include <glm/glm.hpp>

#include "tape/derivative_rules.hpp"
#include "tape/domain_values.hpp"

namespace imp {

template <class D>
struct DualArithmetic {
    using Value = D;
    static constexpr bool kHessian = requires(D d) { d.hess; };

    glm::dvec3 point{0.0};

    static D constant(double c) { return with_value(c); }
    D coordinate(int axis) const {
        D d = with_value(point[axis]);
        d.grad[axis] = 1.0;
        return d;
    }

    static D neg(const D& a) {
        D r{-a.value, -a.grad};
        if constexpr (kHessian) r.hess = -a.hess;
        return r;
    }
#define IMP_DUAL_UNARY(Enumerator, name) \
    static D name(const D& a) { return chain(rules::unary(Op::Enumerator, a.value), a); }
    IMP_DUAL_UNARY(Abs, abs) IMP_DUAL_UNARY(Square, square) IMP_DUAL_UNARY(Sqrt, sqrt)
    IMP_DUAL_UNARY(Sin, sin) IMP_DUAL_UNARY(Cos, cos) IMP_DUAL_UNARY(Tan, tan)
    IMP_DUAL_UNARY(Asin, asin) IMP_DUAL_UNARY(Acos, acos) IMP_DUAL_UNARY(Atan, atan)
    IMP_DUAL_UNARY(Exp, exp) IMP_DUAL_UNARY(Log, log) IMP_DUAL_UNARY(Floor, floor)
    IMP_DUAL_UNARY(Ceil, ceil) IMP_DUAL_UNARY(Round, round)
#undef IMP_DUAL_UNARY

    static D add(const D& a, const D& b) {
        D r{a.value + b.value, a.grad + b.grad};
        if constexpr (kHessian) r.hess = a.hess + b.hess;
        return r;
    }
    static D sub(const D& a, const D& b) {
        D r{a.value - b.value, a.grad - b.grad};
        if constexpr (kHessian) r.hess = a.hess - b.hess;
        return r;
    }
    static D mul(const D& a, const D& b) {
        D r{a.value * b.value, a.value * b.grad + b.value * a.grad};
        if constexpr (kHessian)
            r.hess = a.value * b.hess + b.value * a.hess + symmetric_outer(a.grad, b.grad);
        return r;
    }
    // From a = q b: grad q = (grad a - q grad b) / b, and
    // hess q = (hess a - q hess b - grad q grad b^T - grad b grad q^T) / b.
    static D div(const D& a, const D& b) {
        D q;
        q.value = a.value / b.value;
        q.grad = (a.grad - q.value * b.grad) / b.value;
        if constexpr (kHessian)
            q.hess = (a.hess - q.value * b.hess - symmetric_outer(q.grad, b.grad)) / b.value;
        return q;
    }
    // The chosen operand, with fmin/fmax's rule for NaN; ties take a.
    static bool min_takes_a(const D& a, const D& b) { return a.value <= b.value || std::isnan(b.value); }
    static bool max_takes_a(const D& a, const D& b) { return a.value >= b.value || std::isnan(b.value); }
    static D min(const D& a, const D& b) { return min_takes_a(a, b) ? a : b; }
    static D max(const D& a, const D& b) { return max_takes_a(a, b) ? a : b; }
    static D atan2(const D& a, const D& b) { return chain(rules::atan2(a.value, b.value), a, b); }
    // A constant operand drops the terms that would need log of a negative base.
    static D pow(const D& a, const D& b) {
        if (is_constant(b)) return chain(rules::power_constant_exponent(a.value, b.value), a);
        if (is_constant(a)) return chain(rules::power_constant_base(a.value, b.value), b);
        return chain(rules::pow(a.value, b.value), a, b);
    }
    // Floored modulo a - b floor(a/b); floor is locally constant.
    static D mod(const D& a, const D& b) {
        const double k = std::floor(a.value / b.value);
        D r{a.value - b.value * k, a.grad - k * b.grad};
        if constexpr (kHessian) r.hess = a.hess - k * b.hess;
        return r;
    }

private:
    static D with_value(double v) {
        D d;
        d.value = v;
        return d;
    }
    static glm::dmat3 outer(glm::dvec3 u, glm::dvec3 v) { return glm::outerProduct(u, v); }
    static glm::dmat3 symmetric_outer(glm::dvec3 u, glm::dvec3 v) { return outer(u, v) + outer(v, u); }

    static bool is_constant(const D& d) {
        if constexpr (kHessian) return d.grad == glm::dvec3(0.0) && d.hess == glm::dmat3(0.0);
        else return d.grad == glm::dvec3(0.0);
    }
    // f(u): grad = f' grad u, hess = f' hess u + f'' grad u grad u^T.
    static D chain(const rules::Unary& r, const D& u) {
        D d{r.f, r.d1 * u.grad};
        if constexpr (kHessian) d.hess = r.d1 * u.hess + r.d2 * outer(u.grad, u.grad);
        return d;
    }
    // f(a, b) from its partials.
    static D chain(const rules::Binary& r, const D& a, const D& b) {
        D d{r.f, r.fa * a.grad + r.fb * b.grad};
        if constexpr (kHessian)
            d.hess = r.fa * a.hess + r.fb * b.hess + r.faa * outer(a.grad, a.grad) +
                     r.fab * symmetric_outer(a.grad, b.grad) + r.fbb * outer(b.grad, b.grad);
        return d;
    }
};

}  // namespace imp
