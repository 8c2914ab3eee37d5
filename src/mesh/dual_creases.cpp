// Mesh edges between two cells that each see one face of a crease cut across it: they
// flip to join the crease's corners along it.

#include <algorithm>
#include <cmath>

#include "mesh/dual_brick.hpp"
#include "mesh/mesh.hpp"

namespace imp {

namespace {

// An edge whose middle lies this far off the surface (in cells) cuts a crease, and the
// crease's two corners across it, whose middle lies within this share of that, are
// joined instead.
constexpr double kCreaseCut = 0.01;
constexpr double kCreaseOn = 0.1;

}  // namespace

// Where a crease passes two cells side by side that each see one of its faces, the
// edge between their vertices crosses it, and the two triangles on that edge, whose
// third corners lie on the crease, cut it. The edge flips to join those two corners
// where its middle lies off the surface and theirs on it, the new triangles are no
// slivers and fold nowhere, and no triangle joins them already.
void BrickDual::sharpen_creases() {
    std::vector<std::uint32_t>& t = scratch_.triangles;
    auto on_crease = [&](std::uint32_t v) {
        return v >= crossings_ && scratch_.feature_normals[v - crossings_] != glm::vec3(0.0f);
    };
    auto position = [&](std::uint32_t v) { return glm::dvec3(piece_.vertices[v].position); };
    // The sides of triangles opposite a corner on a crease, by their two ends.
    using Side = DualScratch::Side;
    std::vector<Side>& sides = scratch_.sides;
    sides.clear();
    for (std::size_t i = 0; i < t.size(); i += 3)
        for (std::size_t k = 0; k < 3; ++k) {
            if (!on_crease(t[i + k])) continue;
            const std::uint32_t a = t[i + (k + 1) % 3], b = t[i + (k + 2) % 3];
            sides.push_back({std::uint64_t(std::min(a, b)) << 32 | std::max(a, b), static_cast<std::uint32_t>(i + k)});
        }
    if (sides.size() < 2) return;
    std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
        return x.key != y.key ? x.key < y.key : x.corner < y.corner;
    });
    auto off_surface = [&](glm::dvec3 p) {
        const Gradient at = field_.gradient(p);
        ++piece_.refine_evaluations;
        const double g = glm::length(at.grad);
        return g > 0.0 ? std::fabs(at.value) / g : INFINITY;
    };
    auto sliver_or_fold = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        const BrickVertex &va = piece_.vertices[a], &vb = piece_.vertices[b], &vc = piece_.vertices[c];
        return triangle_quality(position(a), position(b), position(c)) < kSliverQuality ||
               faces_against_normals(va.position, vb.position, vc.position, va.normal, vb.normal, vc.normal);
    };
    std::vector<std::uint8_t>& flipped = scratch_.flipped;
    flipped.assign(t.size() / 3, 0);
    for (std::size_t s = 0; s + 1 < sides.size(); ++s) {
        if (sides[s].key != sides[s + 1].key || (s + 2 < sides.size() && sides[s + 2].key == sides[s].key)) continue;
        const std::uint32_t c1 = sides[s].corner, c2 = sides[s + 1].corner;
        const std::size_t t1 = c1 / 3, t2 = c2 / 3;
        if (t1 == t2 || flipped[t1] || flipped[t2]) continue;
        const std::uint32_t e1 = t[c1], e2 = t[c2];
        const std::uint32_t a = t[3 * t1 + (c1 % 3 + 1) % 3], b = t[3 * t1 + (c1 % 3 + 2) % 3];
        // The other triangle runs b to a, with e2 its third corner.
        if (e1 == e2 || t[3 * t2 + (c2 % 3 + 1) % 3] != b) continue;
        const double across = off_surface(0.5 * (position(a) + position(b)));
        if (!(across > kCreaseCut * grid_.cell)) continue;
        if (!(off_surface(0.5 * (position(e1) + position(e2))) <= kCreaseOn * across)) continue;
        if (sliver_or_fold(e1, a, e2) || sliver_or_fold(e1, e2, b) || any_triangle_joins(t, e1, e2)) continue;
        t[3 * t1] = e1, t[3 * t1 + 1] = a, t[3 * t1 + 2] = e2;
        t[3 * t2] = e1, t[3 * t2 + 1] = e2, t[3 * t2 + 2] = b;
        flipped[t1] = flipped[t2] = 1;
    }
}

}  // namespace imp
