#pragma once
// What each op means, in double: the single definition shared by constant folding,
// the point evaluator and the script's own arithmetic. Every other domain (intervals,
// derivatives, lanes of floats) computes these same functions.

#include <cmath>

#include <glm/glm.hpp>

namespace imp {

struct RealArithmetic {
    using Value = double;

    glm::dvec3 point{0.0};   // where x, y and z are taken

    static double constant(double c) { return c; }
    double coordinate(int axis) const { return point[axis]; }

    static double neg(double a) { return -a; }
    static double abs(double a) { return std::fabs(a); }
    static double square(double a) { return a * a; }
    static double sqrt(double a) { return std::sqrt(a); }
    static double sin(double a) { return std::sin(a); }
    static double cos(double a) { return std::cos(a); }
    static double tan(double a) { return std::tan(a); }
    static double asin(double a) { return std::asin(a); }
    static double acos(double a) { return std::acos(a); }
    static double atan(double a) { return std::atan(a); }
    static double exp(double a) { return std::exp(a); }
    static double log(double a) { return std::log(a); }
    static double floor(double a) { return std::floor(a); }
    static double ceil(double a) { return std::ceil(a); }
    static double round(double a) { return std::round(a); }

    static double add(double a, double b) { return a + b; }
    static double sub(double a, double b) { return a - b; }
    static double mul(double a, double b) { return a * b; }
    static double div(double a, double b) { return a / b; }
    // fmin/fmax: a NaN operand yields the other one.
    static double min(double a, double b) { return std::fmin(a, b); }
    static double max(double a, double b) { return std::fmax(a, b); }
    static double atan2(double a, double b) { return std::atan2(a, b); }
    static double pow(double a, double b) { return std::pow(a, b); }
    // Floored, so that the result takes the sign of the divisor (as in Python).
    static double mod(double a, double b) { return a - b * std::floor(a / b); }
};

}  // namespace imp
