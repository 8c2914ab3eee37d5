#pragma once
// Internal to the writers: the scene's parts checked, and what files hold made from
// them vertex by vertex as it is written (float unit normals, colours, float curvature
// without NaN), so that writing a mesh copies none of its arrays. Each writer starts
// here, so bad input fails with a clear message before any file is touched.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "export/scene.hpp"
#include "export/unit_normals.hpp"
#include "export/vertex_colors.hpp"

namespace imp {

// How many of a surface's vertices lie on creases or are singular (query/creases.hpp).
struct FeatureCounts {
    std::size_t edge = 0, corner = 0, singular = 0;
    std::size_t total() const { return edge + corner + singular; }
};

struct PreparedSurface {
    const TrianglePart* part = nullptr;
    UnitNormals normals;    // unit length in float, one per vertex
    VertexColors colors;    // empty: no vertex colours

    bool has_curvature() const { return !part->curvature.empty(); }
    // How many vertices lie on creases or are singular: where any do, files mark each
    // vertex's feature, and count them beside the legend.
    FeatureCounts features;
    bool has_features() const { return features.total() > 0; }
    // Vertex v's feature as files hold it: its SurfaceFeature number, as a float.
    float feature(std::size_t v) const { return static_cast<float>(part->features[v]); }
    // Vertex v's curvature as files hold it: float, undefined written as 0.
    float curvature(std::size_t v) const;
    // The least and the greatest of those, over all vertices (on all cores).
    std::pair<float, float> curvature_bounds() const;
};

// Throws UserError ("surface 'surface': triangle 3 refers to vertex 12, but there
// are 10 vertices") for: no parts, an empty part, a non-finite position, an index out
// of range, attribute arrays of the wrong length (features: one per vertex or none),
// colours from curvature without a legend or beside stored colours.
std::vector<PreparedSurface> prepare_surfaces(const ExportScene& scene);
void check_lines(const ExportScene& scene);

// The least and the greatest of value(0), ..., value(n - 1), component by component (T
// a float or a glm vector), on all cores; {+inf, -inf} when n is 0.
template <typename T, typename Value>
std::pair<T, T> bounds_of(std::size_t n, const Value& value) {
    using Bounds = std::pair<T, T>;
    const float inf = std::numeric_limits<float>::infinity();
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n, 16384), Bounds{T(inf), T(-inf)},
        [&value](const tbb::blocked_range<std::size_t>& block, Bounds b) {
            for (std::size_t i = block.begin(); i != block.end(); ++i) {
                const T x = value(i);
                b = {glm::min(b.first, x), glm::max(b.second, x)};
            }
            return b;
        },
        [](const Bounds& a, const Bounds& b) { return Bounds{glm::min(a.first, b.first), glm::max(a.second, b.second)}; });
}

// A curvature value as files hold it: float (clamped to its range), 0 where undefined.
// Inline: writers call it per vertex.
inline float curvature_to_float(double v) {
    if (!std::isfinite(v)) return 0.0f;
    constexpr double kMax = std::numeric_limits<float>::max();
    return static_cast<float>(std::clamp(v, -kMax, kMax));
}

// "imp 0.1.0"
std::string generator_name();

// The sRGB colour as 8-bit components, rounded.
glm::u8vec3 srgb8(glm::vec3 c);

}  // namespace imp
