#include "mesh/mesh_field.hpp"

#include <algorithm>
#include <limits>

namespace imp {

double box_field(const Bounds& box, glm::dvec3 p) {
    const glm::dvec3 d = glm::max(box.lo - p, p - box.hi);
    return std::max({d.x, d.y, d.z});
}

Interval box_field_range(const Bounds& box, glm::dvec3 lo, glm::dvec3 hi) {
    // Per axis, max(blo - p, p - bhi) is convex in p: its maximum over [lo, hi] is at
    // an end, its minimum at the slab's centre clamped into [lo, hi]. The maximum over
    // axes then lies between the largest minimum and the largest maximum.
    Interval r{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (int a = 0; a < 3; ++a) {
        auto slab = [&](double p) { return std::max(box.lo[a] - p, p - box.hi[a]); };
        const double centre = std::clamp(0.5 * (box.lo[a] + box.hi[a]), lo[a], hi[a]);
        r.lo = std::max(r.lo, slab(centre));
        r.hi = std::max(r.hi, std::max(slab(lo[a]), slab(hi[a])));
    }
    return r;
}

MeshField::MeshField(const Tape& tape, std::optional<Bounds> cap)
    : tape_(tape), cap_(cap) {}

void MeshField::values(const float* xs, const float* ys, const float* zs, float* out,
                       std::size_t n) {
    if (!batch_) batch_.emplace(tape_);
    batch_->eval(xs, ys, zs, n, out);
    if (!cap_) return;
    for (std::size_t i = 0; i < n; ++i) {
        const float b = static_cast<float>(box_field(*cap_, {xs[i], ys[i], zs[i]}));
        // NaN (undefined field) stays NaN, which reads as outside anyway.
        if (out[i] < b) out[i] = b;
    }
}

void MeshField::gradients(const float* xs, const float* ys, const float* zs, std::size_t n,
                          float* value, float* gx, float* gy, float* gz) {
    if (!batch_gradient_) batch_gradient_.emplace(tape_);
    batch_gradient_->eval(xs, ys, zs, n, value, gx, gy, gz);
    if (!cap_) return;
    // As gradient() below: the box's face takes over where its field is the larger.
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 p(xs[i], ys[i], zs[i]);
        const glm::dvec3 d = glm::max(cap_->lo - p, p - cap_->hi);
        int axis = 0;
        if (d.y > d[axis]) axis = 1;
        if (d.z > d[axis]) axis = 2;
        const float box = static_cast<float>(d[axis]);
        if (value[i] >= box || value[i] != value[i]) continue;
        value[i] = box;
        float* g[3] = {gx + i, gy + i, gz + i};
        for (int a = 0; a < 3; ++a) *g[a] = 0.0f;
        *g[axis] = (cap_->lo[axis] - p[axis] > p[axis] - cap_->hi[axis]) ? -1.0f : 1.0f;
    }
}

double MeshField::value(glm::dvec3 p) {
    if (!point_) point_.emplace(tape_);
    const double f = point_->eval(p);
    if (!cap_) return f;
    const double b = box_field(*cap_, p);
    return f < b ? b : f;   // NaN stays NaN
}

Gradient MeshField::gradient(glm::dvec3 p) {
    if (!gradient_) gradient_.emplace(tape_);
    Gradient g = gradient_->eval(p);
    if (!cap_) return g;
    const glm::dvec3 d = glm::max(cap_->lo - p, p - cap_->hi);
    int axis = 0;
    if (d.y > d[axis]) axis = 1;
    if (d.z > d[axis]) axis = 2;
    if (g.value >= d[axis] || g.value != g.value) return g;
    Gradient box;
    box.value = d[axis];
    box.grad[axis] = (cap_->lo[axis] - p[axis] > p[axis] - cap_->hi[axis]) ? -1.0 : 1.0;
    return box;
}

}  // namespace imp
