#pragma once
// The colour of each vertex of a surface part: the colour stored with it, or, for a part
// coloured by its curvature (TrianglePart::colors_from_curvature), the legend's
// colormap at the vertex's value. Made one vertex at a time when a writer asks for it,
// so a coloured mesh of millions of vertices never holds a whole array of colours,
// neither in sRGB nor in the linear light glTF's COLOR_0 wants.

#include <cstddef>
#include <span>

#include <glm/glm.hpp>

#include "color/color_range.hpp"
#include "color/colormap.hpp"
#include "color/linear_light.hpp"
#include "export/scene.hpp"

namespace imp {

inline constexpr glm::vec3 kUndefinedGray{0.4f};   // sRGB; darker than coolwarm's middle

// The sRGB colour of value v on `map` over `range`; kUndefinedGray where v is NaN or
// infinite (undefined).
glm::vec3 value_srgb(Colormap map, const ColorRange& range, double v);

class VertexColors {
public:
    // Reads the part's colours or curvature and legend, which must outlive this and
    // agree with its vertex count (prepare_surfaces checks that).
    explicit VertexColors(const TrianglePart& part);

    bool empty() const { return stored_.empty() && values_.empty(); }   // no vertex colours
    glm::vec3 srgb(std::size_t v) const;
    glm::vec3 linear(std::size_t v) const { return linear_light(srgb(v)); }
    // out[k] = linear(first + k) for k < n.
    void linear(std::size_t first, std::size_t n, glm::vec3* out) const;

private:
    std::span<const glm::vec3> stored_;
    std::span<const double> values_;   // coloured by curvature: through map_ over range_
    Colormap map_ = Colormap::coolwarm;
    ColorRange range_;
};

}  // namespace imp
