#include "app/scene_extras.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "color/color_range.hpp"
#include "color/colormap.hpp"
#include "tape/evaluators.hpp"

namespace imp {

namespace {

// Gradient lines are drawn in the lab's blue.
constexpr glm::vec3 kGradientBlue{0.1f, 0.25f, 0.9f};
// Contour bands per unit of the colour range's half-width.
constexpr double kBandsPerHalfRange = 5.0;

}  // namespace

LinePart gradient_lines(const Tape& tape, const Mesh& mesh, int count, double scale) {
    LinePart part;
    part.name = "gradients";
    part.base_color = kGradientBlue;
    if (mesh.positions.empty() || count <= 0) return part;
    GradientEvaluator eval(tape);
    std::size_t n = mesh.positions.size();
    std::size_t take = std::min<std::size_t>(n, static_cast<std::size_t>(count));
    for (std::size_t i = 0; i < take; ++i) {
        // Spread the chosen vertices over the whole index range.
        const glm::vec3 p = mesh.positions[i * n / take];
        Gradient g = eval.eval(glm::dvec3(p));
        if (!std::isfinite(g.grad.x) || !std::isfinite(g.grad.y) || !std::isfinite(g.grad.z)) continue;
        glm::dvec3 tip = glm::dvec3(p) + 0.1 * scale * g.grad;
        part.positions.push_back(p);
        part.positions.push_back(glm::vec3(tip));
    }
    return part;
}

TrianglePart slice_plane(const Tape& tape, const Bounds& box, const SliceRequest& slice,
                         int cells) {
    const int a = slice.axis;
    const int u = (a + 1) % 3, v = (a + 2) % 3;   // the plane's two in-plane axes
    if (slice.value < box.lo[a] || slice.value > box.hi[a])
        throw std::invalid_argument(
            fmt::format("--slice {}={} is outside the meshing box ({} to {})", "xyz"[a],
                        slice.value, box.lo[a], box.hi[a]));
    const double du = box.hi[u] - box.lo[u], dv = box.hi[v] - box.lo[v];
    const double step = std::max(du, dv) / cells;
    const int nu = std::max(1, static_cast<int>(std::ceil(du / step)));
    const int nv = std::max(1, static_cast<int>(std::ceil(dv / step)));

    GradientEvaluator eval(tape);
    TrianglePart part;
    part.name = "slice";
    part.double_sided = true;
    std::vector<double> values;
    std::vector<double> distances;   // |f| / |grad f|: how far from the zero line
    glm::vec3 normal(0.0f);
    normal[a] = 1.0f;
    for (int j = 0; j <= nv; ++j) {
        for (int i = 0; i <= nu; ++i) {
            glm::dvec3 p;
            p[a] = slice.value;
            p[u] = box.lo[u] + du * i / nu;
            p[v] = box.lo[v] + dv * j / nv;
            part.mesh.positions.push_back(glm::vec3(p));
            part.mesh.normals.push_back(normal);
            Gradient g = eval.eval(p);
            values.push_back(g.value);
            double slope = glm::length(g.grad);
            distances.push_back(slope > 0.0 ? std::abs(g.value) / slope : std::abs(g.value));
        }
    }
    for (int j = 0; j < nv; ++j) {
        for (int i = 0; i < nu; ++i) {
            auto at = [&](int di, int dj) { return static_cast<std::uint32_t>((j + dj) * (nu + 1) + i + di); };
            part.mesh.indices.insert(part.mesh.indices.end(), {at(0, 0), at(1, 0), at(1, 1)});
            part.mesh.indices.insert(part.mesh.indices.end(), {at(0, 0), at(1, 1), at(0, 1)});
        }
    }

    // Field values are signed: a diverging map, whose automatic range is symmetric about 0.
    const ColorRange range = auto_range(values, Colormap::coolwarm);
    const double band = range.hi / kBandsPerHalfRange;
    const double zero_width = 0.75 * step;   // the zero line is about two samples wide
    part.colors.reserve(values.size());
    for (std::size_t k = 0; k < values.size(); ++k) {
        const double f = values[k];
        if (!std::isfinite(f)) {
            part.colors.push_back(glm::vec3(0.4f));
            continue;
        }
        glm::dvec3 c = colormap_srgb(Colormap::coolwarm, range_position(range, f));
        // Iso-contour bands: alternate bands slightly darker.
        if (static_cast<long long>(std::floor(f / band)) % 2 != 0) c *= 0.85;
        if (distances[k] < zero_width) c = glm::dvec3(0.0);
        part.colors.push_back(glm::vec3(c));
    }
    part.legend = ColorLegend{"field", Colormap::coolwarm, range, 0};
    return part;
}

}  // namespace imp
