#include "mesh/refine.hpp"

#include <cmath>

namespace imp {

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
        root = {s, g, step + 1};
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

}  // namespace imp
