#include <cmath>
#include <stdexcept>

#include "tape/evaluators.hpp"

namespace imp {

PointEvaluator::PointEvaluator(const Tape& tape) : tape_(tape), slots_(tape.slot_count()) {
    if (tape.empty()) throw std::invalid_argument("PointEvaluator: the tape is empty");
}

double PointEvaluator::value(glm::dvec3 p) {
    double* s = slots_.data();
    for (const Instruction& in : tape_.instructions()) {
        const double a = s[in.a];
        const double b = s[in.b];
        double r = 0.0;
        // Each case is the same expression as imp::apply_op's (tests hold them equal).
        switch (in.op) {
        case Op::Const: r = in.constant; break;
        case Op::X: r = p.x; break;
        case Op::Y: r = p.y; break;
        case Op::Z: r = p.z; break;
        case Op::Neg: r = -a; break;
        case Op::Abs: r = std::fabs(a); break;
        case Op::Square: r = a * a; break;
        case Op::Sqrt: r = std::sqrt(a); break;
        case Op::Sin: r = std::sin(a); break;
        case Op::Cos: r = std::cos(a); break;
        case Op::Tan: r = std::tan(a); break;
        case Op::Asin: r = std::asin(a); break;
        case Op::Acos: r = std::acos(a); break;
        case Op::Atan: r = std::atan(a); break;
        case Op::Exp: r = std::exp(a); break;
        case Op::Log: r = std::log(a); break;
        case Op::Floor: r = std::floor(a); break;
        case Op::Ceil: r = std::ceil(a); break;
        case Op::Round: r = std::round(a); break;
        case Op::Add: r = a + b; break;
        case Op::Sub: r = a - b; break;
        case Op::Mul: r = a * b; break;
        case Op::Div: r = a / b; break;
        case Op::Min: r = std::fmin(a, b); break;
        case Op::Max: r = std::fmax(a, b); break;
        case Op::Atan2: r = std::atan2(a, b); break;
        case Op::Pow: r = std::pow(a, b); break;
        case Op::Mod: r = a - b * std::floor(a / b); break;
        }
        s[in.out] = r;
    }
    return s[tape_.result_slot()];
}

}  // namespace imp
