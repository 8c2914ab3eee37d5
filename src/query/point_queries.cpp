#include "query/point_queries.hpp"

#include <cmath>
#include <sstream>

#include "tape/evaluators.hpp"

namespace imp {

namespace {

bool finite(glm::dvec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

QueryResult<glm::dvec3> checked_gradient(glm::dvec3 g, glm::dvec3 p) {
    if (!finite(g))
        return QueryResult<glm::dvec3>::undefined("the field is not differentiable at " +
                                                  describe_point(p));
    return QueryResult<glm::dvec3>::defined(g);
}

}  // namespace

std::string describe_point(glm::dvec3 p) {
    std::ostringstream out;
    out.precision(10);
    out << "(" << p.x << ", " << p.y << ", " << p.z << ")";
    return out.str();
}

void require_step(double h) {
    if (!(h > 0.0) || !std::isfinite(h)) {
        std::ostringstream out;
        out << "the step eps must be a positive number (got " << h << ")";
        throw QueryError(out.str());
    }
}

double value(const Tape& tape, glm::dvec3 p) {
    PointEvaluator eval(tape);
    return eval.eval(p);
}

QueryResult<glm::dvec3> gradient(const Tape& tape, glm::dvec3 p) {
    GradientEvaluator eval(tape);
    return checked_gradient(eval.eval(p).grad, p);
}

QueryResult<glm::dvec3> gradient_central(const Tape& tape, glm::dvec3 p, double h) {
    require_step(h);
    PointEvaluator eval(tape);
    glm::dvec3 g;
    for (int i = 0; i < 3; ++i) {
        glm::dvec3 step(0.0);
        step[i] = h;
        g[i] = (eval.eval(p + step) - eval.eval(p - step)) / (2.0 * h);
    }
    return checked_gradient(g, p);
}

QueryResult<glm::dvec3> gradient_forward(const Tape& tape, glm::dvec3 p, double h) {
    require_step(h);
    PointEvaluator eval(tape);
    const double f = eval.eval(p);
    glm::dvec3 g;
    for (int i = 0; i < 3; ++i) {
        glm::dvec3 step(0.0);
        step[i] = h;
        g[i] = (eval.eval(p + step) - f) / h;
    }
    return checked_gradient(g, p);
}

QueryResult<glm::dvec3> normal(const Tape& tape, glm::dvec3 p) {
    const auto g = gradient(tape, p);
    if (!g) return g;
    const double len = glm::length(*g);
    if (len <= kVanishingGradient)
        return QueryResult<glm::dvec3>::undefined("the normal is undefined at " + describe_point(p) +
                                                  ": the gradient vanishes there");
    return QueryResult<glm::dvec3>::defined(*g / len);
}

}  // namespace imp
