#include "export/vertex_colors.hpp"

#include <cmath>

namespace imp {

glm::vec3 value_srgb(Colormap map, const ColorRange& range, double v) {
    return std::isfinite(v) ? glm::vec3(colormap_srgb(map, range_position(range, v))) : kUndefinedGray;
}

VertexColors::VertexColors(const TrianglePart& part) {
    if (part.colors_from_curvature && part.legend) {
        values_ = part.curvature;
        map_ = part.legend->colormap;
        range_ = part.legend->range;
    } else {
        stored_ = part.colors;
    }
}

glm::vec3 VertexColors::srgb(std::size_t v) const {
    return values_.empty() ? stored_[v] : value_srgb(map_, range_, values_[v]);
}

}  // namespace imp
