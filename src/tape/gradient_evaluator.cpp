// The gradient evaluator: forward-mode automatic differentiation to first order, the
// jet evaluator without Hessians (a quarter of the arithmetic per op), for normals and
// root refinement where curvature is not needed.

#include <cmath>
#include <stdexcept>

#include "tape/derivative_rules.hpp"
#include "tape/evaluators.hpp"

namespace imp {

namespace {

Gradient chain(double f, double d1, const Gradient& u) { return {f, d1 * u.grad}; }

Gradient chain(const rules::Binary& r, const Gradient& a, const Gradient& b) {
    return {r.f, r.fa * a.grad + r.fb * b.grad};
}

bool is_constant(const Gradient& g) { return g.grad == glm::dvec3(0.0); }

Gradient power(const Gradient& a, const Gradient& b) {
    // With a constant operand, skip the term that would need log of a negative base.
    if (is_constant(b)) {
        const rules::Unary r = rules::power_constant_exponent(a.value, b.value);
        return chain(r.f, r.d1, a);
    }
    if (is_constant(a)) {
        const double f = std::pow(a.value, b.value);
        return chain(f, f * std::log(a.value), b);
    }
    return chain(rules::pow(a.value, b.value), a, b);
}

}  // namespace

GradientEvaluator::GradientEvaluator(const Tape& tape) : tape_(tape), slots_(tape.slot_count()) {
    if (tape.empty()) throw std::invalid_argument("GradientEvaluator: the tape is empty");
}

Gradient GradientEvaluator::eval(glm::dvec3 p) {
    Gradient* s = slots_.data();
    for (const Instruction& in : tape_.instructions()) {
        const Gradient& a = s[in.a];
        const Gradient& b = s[in.b];
        Gradient r;
        switch (in.op) {
        case Op::Const: r.value = in.constant; break;
        case Op::X: r = {p.x, {1.0, 0.0, 0.0}}; break;
        case Op::Y: r = {p.y, {0.0, 1.0, 0.0}}; break;
        case Op::Z: r = {p.z, {0.0, 0.0, 1.0}}; break;
        case Op::Neg: r = {-a.value, -a.grad}; break;
        case Op::Abs: case Op::Square: case Op::Sqrt: case Op::Sin: case Op::Cos:
        case Op::Tan: case Op::Asin: case Op::Acos: case Op::Atan: case Op::Exp:
        case Op::Log: case Op::Floor: case Op::Ceil: case Op::Round: {
            const rules::Unary u = rules::unary(in.op, a.value);
            r = chain(u.f, u.d1, a);
            break;
        }
        case Op::Add: r = {a.value + b.value, a.grad + b.grad}; break;
        case Op::Sub: r = {a.value - b.value, a.grad - b.grad}; break;
        case Op::Mul: r = {a.value * b.value, a.value * b.grad + b.value * a.grad}; break;
        case Op::Div: {
            const double q = a.value / b.value;
            r = {q, (a.grad - q * b.grad) / b.value};
            break;
        }
        case Op::Min: r = (a.value <= b.value || std::isnan(b.value)) ? a : b; break;
        case Op::Max: r = (a.value >= b.value || std::isnan(b.value)) ? a : b; break;
        case Op::Atan2: r = chain(rules::atan2(a.value, b.value), a, b); break;
        case Op::Pow: r = power(a, b); break;
        case Op::Mod: {
            const double k = std::floor(a.value / b.value);
            r = {a.value - b.value * k, a.grad - k * b.grad};
            break;
        }
        }
        s[in.out] = r;
    }
    return s[tape_.result_slot()];
}

}  // namespace imp
