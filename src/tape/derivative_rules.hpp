#pragma once
// The calculus of each op, shared by the forward-mode evaluators (Jet, Gradient): for
// a unary op f(u), the value and f'(u), f''(u); for the binary ops without a simpler
// rule of their own (atan2, pow), the value and all first and second partials. The
// evaluators then apply the chain rule to their operands' derivatives.

#include <cmath>

#include "field/graph.hpp"

namespace imp::rules {

struct Unary {
    double f;    // f(u)
    double d1;   // f'(u)
    double d2;   // f''(u)
};

// Not for Const/X/Y/Z or binary ops. Where f is not differentiable the rule picks a
// side: abs at 0 takes +, floor/ceil/round have zero derivatives.
inline Unary unary(Op op, double u) {
    switch (op) {
    case Op::Neg: return {-u, -1.0, 0.0};
    case Op::Abs: return {std::fabs(u), u >= 0.0 ? 1.0 : -1.0, 0.0};
    case Op::Square: return {u * u, 2.0 * u, 2.0};
    case Op::Sqrt: {
        const double s = std::sqrt(u);
        return {s, 0.5 / s, -0.25 / (u * s)};
    }
    case Op::Sin: {
        double s, c;
        ::sincos(u, &s, &c);   // glibc's: both for the price of one
        return {s, c, -s};
    }
    case Op::Cos: {
        double s, c;
        ::sincos(u, &s, &c);
        return {c, -s, -c};
    }
    case Op::Tan: {
        const double t = std::tan(u), sec2 = 1.0 + t * t;
        return {t, sec2, 2.0 * t * sec2};
    }
    case Op::Asin: case Op::Acos: {
        // d/du asin = 1 / sqrt(1 - u^2); (1 - u)(1 + u) keeps precision near +-1.
        const double d1 = 1.0 / std::sqrt((1.0 - u) * (1.0 + u));
        const double d2 = u * d1 * d1 * d1;
        if (op == Op::Asin) return {std::asin(u), d1, d2};
        return {std::acos(u), -d1, -d2};
    }
    case Op::Atan: {
        const double d1 = 1.0 / (1.0 + u * u);
        return {std::atan(u), d1, -2.0 * u * d1 * d1};
    }
    case Op::Exp: {
        const double e = std::exp(u);
        return {e, e, e};
    }
    case Op::Log: return {std::log(u), 1.0 / u, -1.0 / (u * u)};
    case Op::Floor: return {std::floor(u), 0.0, 0.0};
    case Op::Ceil: return {std::ceil(u), 0.0, 0.0};
    case Op::Round: return {std::round(u), 0.0, 0.0};
    default: return {apply_op(op, u, 0.0), 0.0, 0.0};
    }
}

// u^c for a constant exponent c, as a unary rule (defined for negative u when c is an
// integer, which the general rule through log(u) is not).
inline Unary power_constant_exponent(double u, double c) {
    const double d1 = c == 0.0 ? 0.0 : c * std::pow(u, c - 1.0);
    const double d2 = (c == 0.0 || c == 1.0) ? 0.0 : c * (c - 1.0) * std::pow(u, c - 2.0);
    return {std::pow(u, c), d1, d2};
}

// c^v for a constant base c.
inline Unary power_constant_base(double c, double v) {
    const double f = std::pow(c, v), l = std::log(c);
    return {f, f * l, f * l * l};
}

struct Binary {
    double f;
    double fa, fb;          // first partials
    double faa, fab, fbb;   // second partials
};

// atan2(a, b), the angle of the point (b, a).
inline Binary atan2(double a, double b) {
    const double r2 = a * a + b * b;
    const double r4 = r2 * r2;
    return {std::atan2(a, b), b / r2, -a / r2, -2.0 * a * b / r4, (a * a - b * b) / r4,
            2.0 * a * b / r4};
}

// a^b with both operands varying: a^b = exp(b log a), so a > 0.
inline Binary pow(double a, double b) {
    const double f = std::pow(a, b);
    const double l = std::log(a);
    const double p1 = std::pow(a, b - 1.0);
    return {f,
            b * p1,
            f * l,
            b * (b - 1.0) * std::pow(a, b - 2.0),
            p1 * (1.0 + b * l),
            f * l * l};
}

}  // namespace imp::rules
