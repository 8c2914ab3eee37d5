#include "export/vertex_colors.hpp"

#include <algorithm>
#include <array>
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

void VertexColors::linear(std::size_t first, std::size_t n, glm::vec3* out) const {
    if (values_.empty()) {
        for (std::size_t k = 0; k < n; ++k) out[k] = stored_[first + k];
    } else {
        // value_srgb for each, in runs: positions, the map's colours, then the gray of
        // undefined values.
        constexpr std::size_t kRun = 256;
        std::array<double, kRun> t;
        for (std::size_t start = 0; start < n; start += kRun) {
            const std::size_t m = std::min(kRun, n - start);
            const double* v = values_.data() + first + start;
            for (std::size_t k = 0; k < m; ++k) t[k] = range_position(range_, v[k]);
            colormap_srgb_floats(map_, t.data(), m, out + start);
            for (std::size_t k = 0; k < m; ++k) {
                if (!std::isfinite(v[k])) out[start + k] = kUndefinedGray;
            }
        }
    }
    for (std::size_t k = 0; k < n; ++k) out[k] = linear_light(out[k]);
}

}  // namespace imp
