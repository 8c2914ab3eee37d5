// The jet evaluator: forward-mode automatic differentiation to second order. Each slot
// holds f, grad f and the Hessian of f with respect to (x, y, z); each op combines its
// operands' jets by the chain rule with the exact derivatives of derivative_rules.hpp.

#include <cmath>
#include <stdexcept>

#include "tape/derivative_rules.hpp"
#include "tape/evaluators.hpp"

namespace imp {

namespace {

glm::dmat3 outer(glm::dvec3 u, glm::dvec3 v) { return glm::outerProduct(u, v); }

glm::dmat3 symmetric_outer(glm::dvec3 u, glm::dvec3 v) { return outer(u, v) + outer(v, u); }

bool is_constant(const Jet& j) {
    return j.grad == glm::dvec3(0.0) && j.hess == glm::dmat3(0.0);
}

// f(u): grad = f' grad u, hess = f' hess u + f'' grad u grad u^T.
Jet chain(const rules::Unary& r, const Jet& u) {
    return {r.f, r.d1 * u.grad, r.d1 * u.hess + r.d2 * outer(u.grad, u.grad)};
}

// f(a, b) from its partials.
Jet chain(const rules::Binary& r, const Jet& a, const Jet& b) {
    Jet j;
    j.value = r.f;
    j.grad = r.fa * a.grad + r.fb * b.grad;
    j.hess = r.fa * a.hess + r.fb * b.hess + r.faa * outer(a.grad, a.grad) +
             r.fab * symmetric_outer(a.grad, b.grad) + r.fbb * outer(b.grad, b.grad);
    return j;
}

Jet power(const Jet& a, const Jet& b) {
    // A constant operand drops the terms that would need log of a negative base.
    if (is_constant(b)) return chain(rules::power_constant_exponent(a.value, b.value), a);
    if (is_constant(a)) return chain(rules::power_constant_base(a.value, b.value), b);
    return chain(rules::pow(a.value, b.value), a, b);
}

Jet divide(const Jet& a, const Jet& b) {
    // From a = q b: grad q = (grad a - q grad b) / b, and
    // hess q = (hess a - q hess b - grad q grad b^T - grad b grad q^T) / b.
    Jet q;
    q.value = a.value / b.value;
    q.grad = (a.grad - q.value * b.grad) / b.value;
    q.hess = (a.hess - q.value * b.hess - symmetric_outer(q.grad, b.grad)) / b.value;
    return q;
}

// Floored modulo a - b floor(a/b); floor is locally constant.
Jet modulo(const Jet& a, const Jet& b) {
    const double k = std::floor(a.value / b.value);
    return {a.value - b.value * k, a.grad - k * b.grad, a.hess - k * b.hess};
}

// The chosen operand of min/max (std::fmin/fmax semantics for NaN); ties take a.
const Jet& pick_min(const Jet& a, const Jet& b) {
    return (a.value <= b.value || std::isnan(b.value)) ? a : b;
}
const Jet& pick_max(const Jet& a, const Jet& b) {
    return (a.value >= b.value || std::isnan(b.value)) ? a : b;
}

}  // namespace

JetEvaluator::JetEvaluator(const Tape& tape) : tape_(tape), slots_(tape.slot_count()) {
    if (tape.empty()) throw std::invalid_argument("JetEvaluator: the tape is empty");
}

Jet JetEvaluator::eval(glm::dvec3 p) {
    Jet* s = slots_.data();
    for (const Instruction& in : tape_.instructions()) {
        const Jet& a = s[in.a];
        const Jet& b = s[in.b];
        Jet r;
        switch (in.op) {
        case Op::Const: r.value = in.constant; break;
        case Op::X: r.value = p.x; r.grad = {1.0, 0.0, 0.0}; break;
        case Op::Y: r.value = p.y; r.grad = {0.0, 1.0, 0.0}; break;
        case Op::Z: r.value = p.z; r.grad = {0.0, 0.0, 1.0}; break;
        case Op::Neg: r = {-a.value, -a.grad, -a.hess}; break;
        case Op::Abs: case Op::Square: case Op::Sqrt: case Op::Sin: case Op::Cos:
        case Op::Tan: case Op::Asin: case Op::Acos: case Op::Atan: case Op::Exp:
        case Op::Log: case Op::Floor: case Op::Ceil: case Op::Round:
            r = chain(rules::unary(in.op, a.value), a);
            break;
        case Op::Add: r = {a.value + b.value, a.grad + b.grad, a.hess + b.hess}; break;
        case Op::Sub: r = {a.value - b.value, a.grad - b.grad, a.hess - b.hess}; break;
        case Op::Mul:
            r.value = a.value * b.value;
            r.grad = a.value * b.grad + b.value * a.grad;
            r.hess = a.value * b.hess + b.value * a.hess + symmetric_outer(a.grad, b.grad);
            break;
        case Op::Div: r = divide(a, b); break;
        case Op::Min: r = pick_min(a, b); break;
        case Op::Max: r = pick_max(a, b); break;
        case Op::Atan2: r = chain(rules::atan2(a.value, b.value), a, b); break;
        case Op::Pow: r = power(a, b); break;
        case Op::Mod: r = modulo(a, b); break;
        }
        s[in.out] = r;
    }
    return s[tape_.result_slot()];
}

}  // namespace imp
