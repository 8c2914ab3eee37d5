#include "query/creases.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace imp {

namespace {

struct Side {
    Curvatures curvatures;
    double sharpness;
    glm::dvec3 normal;
};

// The sides among the jets: defined, curved on a radius beyond the tolerance and, for
// a mesh, resolved.
std::vector<Side> sides_of(const std::vector<Jet>& jets, double tolerance, double cell) {
    std::vector<Side> sides;
    for (const Jet& jet : jets) {
        const auto c = curvatures_from_jet(jet);
        if (!c) continue;
        const double sharp = sharpness(*c);
        if (!(sharp * tolerance < 1.0) || (cell > 0.0 && unresolved(*c, cell))) continue;
        sides.push_back({*c, sharp, glm::normalize(jet.grad)});
    }
    return sides;
}

double angle_between(glm::dvec3 a, glm::dvec3 b) { return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)); }

// How many normals the sides have, counting those within kCreaseAngle as one.
std::size_t distinct_normals(const std::vector<Side>& sides) {
    std::vector<glm::dvec3> normals;
    for (const Side& s : sides) {
        const bool known = std::any_of(normals.begin(), normals.end(),
                                       [&](glm::dvec3 n) { return angle_between(n, s.normal) <= kCreaseAngle; });
        if (!known) normals.push_back(s.normal);
    }
    return normals.size();
}

}  // namespace

double crease_tolerance(glm::dvec3 p, double cell) {
    const glm::dvec3 a = glm::abs(p);
    return kCreaseTolerance * std::max({a.x, a.y, a.z, cell});
}

double sharpness(const Curvatures& c) { return std::max(std::fabs(c.k1), std::fabs(c.k2)); }

bool unresolved(const Curvatures& c, double cell) { return sharpness(c) * cell > kResolvedCurvature; }

bool surely_resolved(const Jet& jet, double cell) {
    // In squares: no square root per vertex.
    double frobenius2 = 0.0;
    for (int c = 0; c < 3; ++c) frobenius2 += glm::dot(jet.hess[c], jet.hess[c]);
    const double limit = kResolvedCurvature / cell;
    return frobenius2 <= limit * limit * glm::dot(jet.grad, jet.grad);
}

Curvatures resolved(const Curvatures& c, double cell) {
    if (!unresolved(c, cell)) return c;
    const double s = kResolvedCurvature / (cell * sharpness(c));
    Curvatures r = c;
    r.mean *= s;
    r.k1 *= s;
    r.k2 *= s;
    r.gauss *= s * s;
    return r;
}

Curvatures flattened(const Curvatures& c, double cell) {
    const double flat = kFlatCurvature / cell;
    if (!(std::fabs(c.k1) < flat && std::fabs(c.k2) < flat)) return c;
    Curvatures f = c;
    f.mean = f.gauss = f.k1 = f.k2 = 0.0;
    return f;
}

bool may_be_flat(double value, CurvatureKind kind, double cell) {
    const double flat = kFlatCurvature / cell;
    return std::fabs(value) < (kind == CurvatureKind::gauss ? flat * flat : flat);
}

bool may_lie_on_crease(BranchJetEvaluator& eval, glm::dvec3 p, double cell) {
    const auto gradients = eval.side_gradients(p, crease_tolerance(p, cell));
    if (!gradients) return true;
    // Sides without a normal are no sides (sides_of); the rest agree with the first.
    std::optional<glm::dvec3> first;
    for (const glm::dvec3& g : *gradients) {
        const double length = glm::length(g);
        if (!(length > 0.0) || !std::isfinite(length)) continue;
        const glm::dvec3 normal = glm::normalize(g);
        if (!first) first = normal;
        else if (!(angle_between(*first, normal) <= kCreaseAngle / 2.0)) return true;
    }
    return false;
}

std::optional<Crease> crease_after(BranchJetEvaluator& eval, glm::dvec3 p, double cell) {
    if (eval.ties().empty()) return std::nullopt;
    const std::vector<Side> sides = sides_of(eval.branch_jets(), crease_tolerance(p, cell), cell);
    const std::size_t normals = distinct_normals(sides);
    if (normals < 2) return std::nullopt;
    const Side* sharpest = &sides.front();
    for (const Side& s : sides)
        if (s.sharpness > sharpest->sharpness) sharpest = &s;
    Crease crease;
    crease.feature = normals == 2 ? SurfaceFeature::edge : SurfaceFeature::corner;
    crease.sharpest = sharpest->curvatures;
    crease.sharpest.feature = crease.feature;
    return crease;
}

}  // namespace imp
