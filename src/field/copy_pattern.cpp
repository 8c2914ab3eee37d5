#include "field/copy_pattern.hpp"

#include <cmath>
#include <numbers>

#include "field/transforms.hpp"

namespace imp {

namespace {

// A rotation and translation: orthonormal linear part with determinant +1, to
// rounding.
bool is_rigid(const glm::dmat4& m) {
    const glm::dmat3 l(m);
    const glm::dmat3 gram = glm::transpose(l) * l;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (std::fabs(gram[c][r] - (c == r ? 1.0 : 0.0)) > 1e-12) return false;
    return glm::determinant(l) > 0.0;
}

}  // namespace

bool CopyPattern::first_cell_holds(glm::dvec3 world, double world_margin) const {
    const glm::dvec3 p(to_cell_frame * glm::dvec4(world, 1.0));
    // The frame is the world's under a similarity: distances scale by one factor.
    const double margin = world_margin * std::cbrt(std::fabs(glm::determinant(glm::dmat3(to_cell_frame))));
    if (cell == Cell::box) {
        for (int i = 0; i < 3; ++i)
            if (!(p[i] > box.lo[i] + margin && p[i] < box.hi[i] - margin)) return false;
        return true;
    }
    const double r = std::hypot(p.x, p.y);
    if (!(r > margin)) return false;
    // The distance to the nearer side plane of the wedge, for a point within its angle.
    const double off = std::fabs(std::remainder(std::atan2(p.y, p.x) - mid, 2.0 * std::numbers::pi));
    return off < half_angle && r * std::sin(half_angle - off) > margin;
}

const CopyPattern* copies_apart(const Shape& s) {
    return s.copies && s.copies->whole == s.node && s.copies->first.graph == s.graph ? s.copies.get() : nullptr;
}

std::shared_ptr<const CopyPattern> moved_pattern(const CopyPattern& pattern, const glm::dmat4& m,
                                                 NodeId moved_whole) {
    const glm::dmat4 inverse = glm::inverse(m);
    auto out = std::make_shared<CopyPattern>(pattern);
    out->whole = moved_whole;
    out->first = transform_shape(pattern.first, m, pattern.first.kind);
    // The first placement stays the identity exactly: the first copy is meshed as it is.
    for (std::size_t k = 1; k < out->placements.size(); ++k) {
        glm::dmat4& placement = out->placements[k];
        placement = m * placement * inverse;
        if (!is_rigid(placement)) return nullptr;
    }
    out->to_cell_frame = pattern.to_cell_frame * inverse;
    return out;
}

}  // namespace imp
