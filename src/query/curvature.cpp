#include "query/curvature.hpp"

#include <algorithm>
#include <cmath>

#include "query/creases.hpp"
#include "query/point_queries.hpp"

namespace imp {

glm::dmat3 adjugate(const glm::dmat3& a) {
    // glm is [column][row]; cof(r, c) is the signed minor that drops row r, column c,
    // and adj(r, c) = cof(c, r).
    auto m = [&](int r, int c) { return a[c][r]; };
    auto cof = [&](int r, int c) {
        const int r0 = (r + 1) % 3, r1 = (r + 2) % 3, c0 = (c + 1) % 3, c1 = (c + 2) % 3;
        return m(r0, c0) * m(r1, c1) - m(r0, c1) * m(r1, c0);
    };
    glm::dmat3 adj;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) adj[c][r] = cof(c, r);
    return adj;
}

namespace {
bool finite(const glm::dmat3& m) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

// Why the curvature at a jet is undefined, or nullptr where it is defined; `len` is
// the length of its gradient.
const char* undefined_because(const Jet& jet, double len) {
    const glm::dvec3 g = jet.grad;
    if (!std::isfinite(g.x) || !std::isfinite(g.y) || !std::isfinite(g.z))
        return "the field is not differentiable there";
    if (len <= kVanishingGradient) return "the gradient vanishes there";
    if (!finite(jet.hess)) return "the field has no second derivatives there";
    return nullptr;
}

// H and K where they are defined.
double mean_of(const Jet& jet, double len) {
    const glm::dvec3 g = jet.grad;
    const glm::dmat3& h = jet.hess;
    const double trace = h[0][0] + h[1][1] + h[2][2];
    const double len2 = len * len;
    return (len2 * trace - glm::dot(g, h * g)) / (2.0 * len2 * len);
}

double gauss_of(const Jet& jet, double len) {
    const double len2 = len * len;
    return glm::dot(jet.grad, adjugate(jet.hess) * jet.grad) / (len2 * len2);
}

// How far k1 and k2 lie from H.
double principal_spread(double mean, double gauss) { return std::sqrt(std::max(mean * mean - gauss, 0.0)); }

// H, K, k1 and k2 where the jet defines them.
Curvatures defined_curvatures(const Jet& jet, double len) {
    Curvatures c;
    c.mean = mean_of(jet, len);
    c.gauss = gauss_of(jet, len);
    const double spread = principal_spread(c.mean, c.gauss);
    c.k1 = c.mean + spread;
    c.k2 = c.mean - spread;
    return c;
}
}  // namespace

QueryResult<Curvatures> curvatures_from_jet(const Jet& jet, glm::dvec3 p) {
    using Result = QueryResult<Curvatures>;
    const double len = glm::length(jet.grad);
    if (const char* why = undefined_because(jet, len))
        return Result::undefined("curvature is undefined at " + describe_point(p) + ": " + why);
    return Result::defined(defined_curvatures(jet, len));
}

std::optional<Curvatures> curvatures_from_jet(const Jet& jet) {
    const double len = glm::length(jet.grad);
    if (undefined_because(jet, len)) return std::nullopt;
    return defined_curvatures(jet, len);
}

std::optional<double> curvature_from_jet(const Jet& jet, CurvatureKind kind) {
    const double len = glm::length(jet.grad);
    if (undefined_because(jet, len)) return std::nullopt;
    const double mean = mean_of(jet, len);
    if (kind == CurvatureKind::mean) return mean;
    const double gauss = gauss_of(jet, len);
    if (kind == CurvatureKind::gauss) return gauss;
    const double spread = principal_spread(mean, gauss);
    return kind == CurvatureKind::max ? mean + spread : mean - spread;
}

QueryResult<Curvatures> curvatures(const Tape& tape, glm::dvec3 p) {
    BranchJetEvaluator eval(tape);
    const Jet jet = eval.eval(p, crease_tolerance(p));
    if (const auto crease = crease_after(eval, p)) return QueryResult<Curvatures>::defined(crease->sharpest);
    return curvatures_from_jet(jet, p);
}

QueryResult<double> mean_curvature_discrete(const Tape& tape, glm::dvec3 p, double h) {
    require_step(h);
    PointEvaluator eval(tape);
    auto central_gradient = [&](glm::dvec3 q) {
        glm::dvec3 g;
        for (int i = 0; i < 3; ++i) {
            glm::dvec3 step(0.0);
            step[i] = h;
            g[i] = (eval.eval(q + step) - eval.eval(q - step)) / (2.0 * h);
        }
        return g;
    };
    // No level set passes regularly through a point where the gradient vanishes.
    const double here = glm::length(central_gradient(p));
    if (!std::isfinite(here) || here <= kVanishingGradient)
        return QueryResult<double>::undefined("curvature is undefined at " + describe_point(p) +
                                              ": the gradient vanishes there");
    double divergence = 0.0;
    for (int i = 0; i < 3; ++i) {
        glm::dvec3 step(0.0);
        step[i] = h;
        const glm::dvec3 ga = central_gradient(p + step), gb = central_gradient(p - step);
        const double la = glm::length(ga), lb = glm::length(gb);
        if (!std::isfinite(la) || !std::isfinite(lb) || la <= kVanishingGradient ||
            lb <= kVanishingGradient)
            return QueryResult<double>::undefined(
                "curvature is undefined at " + describe_point(p) +
                ": the gradient vanishes or is undefined within eps of it");
        divergence += (ga[i] / la - gb[i] / lb) / (2.0 * h);
    }
    return QueryResult<double>::defined(0.5 * divergence);
}

}  // namespace imp
