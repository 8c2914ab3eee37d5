#include "export/surface_colors.hpp"

#include <limits>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "base/user_error.hpp"
#include "color/percentiles.hpp"

namespace imp {

std::vector<glm::vec3> colors_for(std::span<const double> values, Colormap map,
                                  const ColorRange& range) {
    // On all cores: a mesh has millions of vertices, and each colour is independent.
    std::vector<glm::vec3> out(values.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, values.size(), 16384),
                      [&](const tbb::blocked_range<std::size_t>& block) {
                          for (std::size_t i = block.begin(); i != block.end(); ++i) {
                              out[i] = value_srgb(map, range, values[i]);
                          }
                      });
    return out;
}

TrianglePart colored_surface(Mesh mesh, HugePageVector<double> curvature,
                             const SurfaceColoring& how, std::string name) {
    TrianglePart part;
    part.name = std::move(name);
    part.mesh = std::move(mesh);
    if (how.by == ColorBy::none) {
        part.base_color = kPlainGray;
        return part;
    }
    if (curvature.size() != part.mesh.positions.size()) {
        throw UserError("cannot colour '" + part.name + "': " + std::to_string(curvature.size()) +
                          " curvature values for " + std::to_string(part.mesh.positions.size()) +
                          " vertices");
    }
    const ColorRange range = resolve_range(how.range, curvature, how.colormap);
    ColorLegend legend;
    legend.quantity = std::string(color_by_name(how.by));
    legend.colormap = how.colormap;
    legend.range = range;
    legend.undefined_count = curvature.size() - count_finite(curvature);
    part.curvature = std::move(curvature);
    part.legend = std::move(legend);
    part.colors_from_curvature = true;
    return part;
}

HugePageVector<double> curvature_values(std::span<const std::optional<double>> values) {
    HugePageVector<double> out;
    out.reserve(values.size());
    for (const auto& v : values) out.push_back(v ? *v : std::numeric_limits<double>::quiet_NaN());
    return out;
}

HugePageVector<double> curvature_values(std::span<const float> values) {
    return HugePageVector<double>(values.begin(), values.end());
}

}  // namespace imp
