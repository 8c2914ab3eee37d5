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

namespace {

void require_one_per_vertex(std::size_t count, const char* what, const TrianglePart& part) {
    if (count != part.mesh.positions.size()) {
        throw UserError("cannot colour '" + part.name + "': " + std::to_string(count) + " " + what + " for " +
                        std::to_string(part.mesh.positions.size()) + " vertices");
    }
}

// The part coloured by `curvature` over the range the spec gives for `range_values`
// (which may view `curvature`'s own values: moving a vector keeps its buffer).
TrianglePart colored(TrianglePart part, HugePageVector<double> curvature, const SurfaceColoring& how,
                     std::span<const double> range_values) {
    ColorLegend legend;
    legend.quantity = std::string(color_by_name(how.by));
    legend.colormap = how.colormap;
    legend.range = resolve_range(how.range, range_values, how.colormap);
    legend.undefined_count = curvature.size() - count_finite(curvature);
    part.curvature = std::move(curvature);
    part.legend = std::move(legend);
    part.colors_from_curvature = true;
    return part;
}

TrianglePart uncoloured(Mesh mesh, std::string name) {
    TrianglePart part;
    part.name = std::move(name);
    part.mesh = std::move(mesh);
    return part;
}

}  // namespace

TrianglePart colored_surface(Mesh mesh, HugePageVector<double> curvature,
                             const SurfaceColoring& how, std::string name) {
    TrianglePart part = uncoloured(std::move(mesh), std::move(name));
    if (how.by == ColorBy::none) {
        part.base_color = kPlainGray;
        return part;
    }
    require_one_per_vertex(curvature.size(), "curvature values", part);
    const std::span<const double> values(curvature);
    return colored(std::move(part), std::move(curvature), how, values);
}

TrianglePart colored_surface_with_features(Mesh mesh, VertexCurvatures curvature, const SurfaceColoring& how,
                                           std::string name) {
    if (how.by == ColorBy::none) return colored_surface(std::move(mesh), HugePageVector<double>{}, how, std::move(name));
    TrianglePart part = uncoloured(std::move(mesh), std::move(name));
    require_one_per_vertex(curvature.values.size(), "curvature values", part);
    require_one_per_vertex(curvature.features.size(), "features", part);
    std::vector<double> smooth;
    bool marked = false;
    for (std::size_t v = 0; v < curvature.values.size(); ++v) {
        if (curvature.features[v] == SurfaceFeature::smooth) smooth.push_back(curvature.values[v]);
        else marked = true;
    }
    const std::span<const double> range_values =
        marked ? std::span<const double>(smooth) : std::span<const double>(curvature.values);
    part = colored(std::move(part), std::move(curvature.values), how, range_values);
    if (marked) part.features = std::move(curvature.features);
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
