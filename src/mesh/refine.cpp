#include "mesh/refine.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace imp {

SettledPoint settle_in_box(MeshField& field, glm::dvec3 start, glm::dvec3 lo, glm::dvec3 hi, double tolerance,
                           int steps) {
    SettledPoint out;
    out.position = glm::clamp(start, lo, hi);
    for (int step = 0; step < steps; ++step) {
        const Gradient at = field.gradient(out.position);
        ++out.evaluations;
        out.gradient = at.grad;
        const double g2 = glm::dot(at.grad, at.grad);
        if (!(g2 > 0.0) || !std::isfinite(g2) || !std::isfinite(at.value)) break;
        if (std::fabs(at.value) <= tolerance * std::sqrt(g2)) break;
        const glm::dvec3 next = glm::clamp(out.position - at.grad * (at.value / g2), lo, hi);
        if (next == out.position) break;
        out.position = next;
    }
    return out;
}

EdgeRoot refine_edge_root(MeshField& field, glm::dvec3 inside, glm::dvec3 outside,
                          float v_in, float v_out, double tolerance) {
    constexpr int kMaxSteps = 24;
    const glm::dvec3 dir = outside - inside;
    double s_in = 0.0;    // the field is taken to be negative here...
    double s_out = 1.0;   // ...and not negative here
    double s = 0.5;
    if (std::isfinite(v_in) && std::isfinite(v_out)) {
        const double a = v_in, b = v_out;
        s = a / (a - b);
        if (!(s >= 0.0 && s <= 1.0)) s = 0.5;
    }
    EdgeRoot root;
    for (int step = 0; step < kMaxSteps; ++step) {
        const Gradient g = field.gradient(inside + s * dir);
        root = {s, g, step + 1, true};
        const double f = g.value;
        if (std::fabs(f) <= tolerance * glm::length(g.grad)) break;
        if (f < 0.0) s_in = s; else s_out = s;   // NaN counts as outside, like the samples
        if (s_out - s_in <= 1e-13) break;
        const double slope = glm::dot(g.grad, dir);
        const double newton = s - f / slope;
        s = (std::isfinite(newton) && newton > s_in && newton < s_out) ? newton
                                                                       : 0.5 * (s_in + s_out);
    }
    return root;
}

namespace {

// Newton steps in float after the first regula falsi step; edges still unsettled then
// are few (kinks, flat or undefined fields) and go to refine_edge_root.
constexpr int kBatchNewtonSteps = 3;

// Where the values at the bracket's ends are finite, the point where the line through
// them crosses 0; otherwise the middle. The outside end itself may be the root (a face
// lying on a grid plane has f = 0 there); the inside end never is (f < 0).
double falsi(double lo, double hi, double f_lo, double f_hi) {
    const double t = f_lo / (f_lo - f_hi);
    return (std::isfinite(t) && t > 0.0 && t <= 1.0) ? lo + t * (hi - lo) : 0.5 * (lo + hi);
}

class BatchRefiner {
public:
    BatchRefiner(MeshField& field, std::span<const EdgeCrossing> edges, std::span<EdgeRoot> roots,
                 const RootTolerance& tolerance, RootScratch& scratch)
        : field_(field), edges_(edges), roots_(roots), tolerance_(tolerance), s_(scratch) {}

    void run() {
        const std::size_t n = edges_.size();
        s_.s.resize(n);
        s_.lo.assign(n, 0.0);
        s_.hi.assign(n, 1.0);
        s_.f_lo.resize(n);
        s_.f_hi.resize(n);
        s_.active.resize(n);
        for (std::uint32_t i = 0; i < n; ++i) {
            const EdgeCrossing& e = edges_[i];
            s_.f_lo[i] = e.v_in;
            s_.f_hi[i] = e.v_out;
            s_.s[i] = falsi(0.0, 1.0, e.v_in, e.v_out);
            s_.active[i] = i;
            roots_[i] = EdgeRoot{};
        }
        value_step();
        for (int step = 0; step < kBatchNewtonSteps && !s_.active.empty(); ++step) newton_step();
        for (std::uint32_t i : s_.active) {
            const EdgeCrossing& e = edges_[i];
            const int spent = roots_[i].evaluations;
            roots_[i] = refine_edge_root(field_, e.inside, e.outside, e.v_in, e.v_out, tolerance_.exact);
            roots_[i].evaluations += spent;
        }
    }

private:
    glm::dvec3 point(std::uint32_t i, double s) const {
        const EdgeCrossing& e = edges_[i];
        return e.inside + s * (e.outside - e.inside);
    }

    // The active edges' current points, as floats.
    void gather() {
        const std::size_t m = s_.active.size();
        s_.xs.resize(m);
        s_.ys.resize(m);
        s_.zs.resize(m);
        for (std::size_t k = 0; k < m; ++k) {
            const glm::dvec3 p = point(s_.active[k], s_.s[s_.active[k]]);
            s_.xs[k] = static_cast<float>(p.x);
            s_.ys[k] = static_cast<float>(p.y);
            s_.zs[k] = static_cast<float>(p.z);
        }
        s_.value.resize(m);
    }

    // Narrows the bracket of edge i with the value f at its current point.
    void narrow(std::uint32_t i, float f) {
        if (f < 0.0f) {
            s_.lo[i] = s_.s[i];
            s_.f_lo[i] = f;
        } else {   // NaN counts as outside, like the samples
            s_.hi[i] = s_.s[i];
            s_.f_hi[i] = f;
        }
    }

    // Values at the linear guesses, then a regula falsi step inside the narrowed
    // bracket: on a smooth field the guess's error is second order in the cell size,
    // and the step's error second order in that.
    void value_step() {
        gather();
        const std::size_t m = s_.active.size();
        field_.values(s_.xs.data(), s_.ys.data(), s_.zs.data(), s_.value.data(), m);
        for (std::size_t k = 0; k < m; ++k) {
            const std::uint32_t i = s_.active[k];
            narrow(i, s_.value[k]);
            s_.s[i] = falsi(s_.lo[i], s_.hi[i], s_.f_lo[i], s_.f_hi[i]);
            ++roots_[i].evaluations;
        }
    }

    // Values and gradients at the current points: an edge whose point is close
    // enough to the surface is done; the others take a Newton step, or bisect where
    // Newton would leave the bracket.
    void newton_step() {
        gather();
        const std::size_t m = s_.active.size();
        s_.gx.resize(m);
        s_.gy.resize(m);
        s_.gz.resize(m);
        field_.gradients(s_.xs.data(), s_.ys.data(), s_.zs.data(), m, s_.value.data(), s_.gx.data(),
                         s_.gy.data(), s_.gz.data());
        s_.next.clear();
        for (std::size_t k = 0; k < m; ++k) {
            const std::uint32_t i = s_.active[k];
            EdgeRoot& root = roots_[i];
            ++root.evaluations;
            const double f = s_.value[k];
            const glm::dvec3 g(s_.gx[k], s_.gy[k], s_.gz[k]);
            const double reach = std::max({std::fabs(s_.xs[k]), std::fabs(s_.ys[k]), std::fabs(s_.zs[k])});
            const double accept = std::max(tolerance_.batch, 2.0 * FLT_EPSILON * reach);
            if (std::fabs(f) <= accept * glm::length(g)) {
                root.s = s_.s[i];
                root.field = {f, g};
                continue;
            }
            narrow(i, s_.value[k]);
            const EdgeCrossing& e = edges_[i];
            const double newton = s_.s[i] - f / glm::dot(g, e.outside - e.inside);
            s_.s[i] = (std::isfinite(newton) && newton > s_.lo[i] && newton <= s_.hi[i])
                          ? newton
                          : 0.5 * (s_.lo[i] + s_.hi[i]);
            s_.next.push_back(i);
        }
        s_.active.swap(s_.next);
    }

    MeshField& field_;
    std::span<const EdgeCrossing> edges_;
    std::span<EdgeRoot> roots_;
    const RootTolerance& tolerance_;
    RootScratch& s_;
};

}  // namespace

void refine_edge_roots(MeshField& field, std::span<const EdgeCrossing> edges,
                       std::span<EdgeRoot> roots, const RootTolerance& tolerance,
                       RootScratch& scratch) {
    BatchRefiner(field, edges, roots, tolerance, scratch).run();
}

}  // namespace imp
