#pragma once
// What the exporters write: a scene of named parts. Each part becomes one glTF node
// with one mesh and one primitive, so later additions (gradient vectors as LINES, a
// slice plane coloured by the field value) slot in beside the surface.
//
// Colours are sRGB in [0, 1]; the glTF writer converts them to linear for COLOR_0. A
// surface coloured by its curvature stores no colours: the writers make each vertex's
// colour from its value as they write it (export/vertex_colors.hpp).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "color/color_range.hpp"
#include "color/colormap.hpp"
#include "base/huge_pages.hpp"
#include "mesh/mesh.hpp"
#include "query/surface_feature.hpp"

namespace imp {

// How a part's colours map back to numbers, so a viewer can draw a legend.
struct ColorLegend {
    std::string quantity;               // "mean", "gauss", "kmax", "kmin"; later "field"
    Colormap colormap = Colormap::coolwarm;
    ColorRange range;
    std::size_t undefined_count = 0;    // vertices without a value, drawn grey
};

// A TRIANGLES primitive.
struct TrianglePart {
    std::string name = "surface";
    Mesh mesh;
    std::vector<glm::vec3> colors;      // sRGB per vertex; empty: none stored
    // The raw value per vertex, written as _CURVATURE; empty: none. NaN or infinite
    // means undefined and is written as 0 (the colour, grey, tells the two apart).
    HugePageVector<double> curvature;
    // Where each vertex lies, written as _FEATURE where any is not smooth; empty: all
    // are smooth.
    HugePageVector<SurfaceFeature> features;
    std::optional<ColorLegend> legend;
    // Colour each vertex by its curvature through the legend's colormap and range
    // (grey where undefined) instead of by stored colours; needs the legend and a
    // value per vertex, and no stored colours.
    bool colors_from_curvature = false;
    glm::vec3 base_color{1.0f};         // sRGB; multiplies the vertex colours
    bool double_sided = false;
};

// A LINES primitive: segments as pairs of consecutive positions.
struct LinePart {
    std::string name = "lines";
    std::vector<glm::vec3> positions;   // 2 per segment
    std::vector<glm::vec3> colors;      // sRGB per position; empty: no COLOR_0
    std::optional<ColorLegend> legend;
    glm::vec3 base_color{1.0f};         // sRGB
};

struct ExportScene {
    std::string name = "imp";           // the glTF scene's name
    std::vector<TrianglePart> surfaces; // the first is the main surface: its legend
                                        // goes into the asset's extras
    std::vector<LinePart> lines;
    bool unlit = false;                 // KHR_materials_unlit on every material
    // .glb only: quantized attributes (KHR_mesh_quantization) in meshoptimizer's
    // codecs (EXT_meshopt_compression); curvature stays float.
    bool compress = false;
};

}  // namespace imp
