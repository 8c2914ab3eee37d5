#pragma once
// Colouring a surface by a per-vertex curvature: values -> range -> colormap -> sRGB.
// Undefined values (NaN or infinite; the field's gradient vanishes there) get
// kUndefinedGray; --color none gives a plain kPlainGray material and no vertex data.
// The colours themselves are made by the writers as they write (vertex_colors.hpp).

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "color/color_by.hpp"
#include "color/color_range.hpp"
#include "color/colormap.hpp"
#include "color/vertex_curvature.hpp"
#include "export/scene.hpp"
#include "export/vertex_colors.hpp"
#include "mesh/mesh.hpp"

namespace imp {

inline constexpr glm::vec3 kPlainGray{0.7f};   // sRGB

struct SurfaceColoring {
    ColorBy by = ColorBy::mean;
    Colormap colormap = Colormap::coolwarm;
    RangeSpec range = RangeSpec::automatic();
};

// The sRGB colour of each value (value_srgb), as a whole array: for a part that stores
// its colours.
std::vector<glm::vec3> colors_for(std::span<const double> values, Colormap map,
                                  const ColorRange& range);

// A surface part ready to export, coloured by `curvature` (colors_from_curvature: no
// colours are stored), with the legend of the range resolved over it. `curvature` has
// one value per vertex (NaN for undefined) unless how.by is none, when it is ignored.
// Throws UserError when the counts disagree.
TrianglePart colored_surface(Mesh mesh, HugePageVector<double> curvature,
                             const SurfaceColoring& how, std::string name = "surface");

// The same from values with where each vertex lies (vertex_curvature.hpp): the
// automatic range is chosen over the smooth vertices alone, so that a crease's sharper
// side or a singular vertex's bound does not set the colours of the rest, and the part
// keeps every vertex's feature for files to mark and count.
// Throws UserError when the counts disagree.
TrianglePart colored_surface_with_features(Mesh mesh, VertexCurvatures curvature, const SurfaceColoring& how,
                                           std::string name = "surface");

// Curvature as it may come from a query: optional (nullopt = undefined) or float.
HugePageVector<double> curvature_values(std::span<const std::optional<double>> values);
HugePageVector<double> curvature_values(std::span<const float> values);

}  // namespace imp
