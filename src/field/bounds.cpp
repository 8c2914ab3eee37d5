#include "field/shape.hpp"

#include <algorithm>
#include <cmath>

namespace imp {

Bounds Bounds::nothing() {
    const double inf = std::numeric_limits<double>::infinity();
    return {glm::dvec3(inf), glm::dvec3(-inf)};
}

bool Bounds::is_bounded() const {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(lo[i]) || !std::isfinite(hi[i])) return false;
    return true;
}

bool Bounds::is_empty() const {
    return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z;
}

std::string Bounds::open_axes() const {
    static const char* names[] = {"x", "y", "z"};
    std::string out;
    auto add = [&](std::string s) { out += out.empty() ? s : ", " + s; };
    for (int i = 0; i < 3; ++i) {
        bool open_lo = !std::isfinite(lo[i]), open_hi = !std::isfinite(hi[i]);
        if (open_lo && open_hi) add(names[i]);
        else if (open_lo) add(std::string("-") + names[i]);
        else if (open_hi) add(std::string("+") + names[i]);
    }
    return out;
}

Bounds Bounds::united(const Bounds& o) const {
    if (is_empty()) return o;
    if (o.is_empty()) return *this;
    return {glm::min(lo, o.lo), glm::max(hi, o.hi)};
}

Bounds Bounds::intersected(const Bounds& o) const {
    return {glm::max(lo, o.lo), glm::min(hi, o.hi)};
}

Bounds Bounds::padded(double d) const {
    if (is_empty()) return *this;
    return {lo - glm::dvec3(d), hi + glm::dvec3(d)};
}

Bounds grown_bounds(const Bounds& box, double growth, double reach) {
    if (reach <= 0.0) return box;
    // An empty box says nothing about where f comes close to zero, so an outward
    // move could put the surface anywhere.
    if (!(growth > 0.0) || box.is_empty()) return Bounds::everything();
    return box.padded(reach / growth);
}

}  // namespace imp
