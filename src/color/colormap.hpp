#pragma once
// Named colormaps, defined in sRGB like everyone's (matplotlib, ParaView, MATLAB), and
// the sRGB -> linear conversion that glTF's COLOR_0 needs.
//   jet       MATLAB's rainbow, by its piecewise-linear formula (the lab's)
//   hsv       full saturation and value, hue swept red -> magenta (the lab's)
//   viridis   matplotlib's perceptually uniform map, a 33-sample table
//   coolwarm  Moreland's diverging blue -> grey -> red map, a 33-sample table
//   gray      black -> white

#include <cstddef>
#include <string_view>

#include <glm/glm.hpp>

namespace imp {

enum class Colormap { jet, hsv, viridis, coolwarm, gray };

// "jet", "hsv", "viridis", "coolwarm", "gray" (also "grey"). Throws UserError naming
// the accepted names otherwise.
Colormap parse_colormap(std::string_view name);
std::string_view colormap_name(Colormap map);
// "jet, hsv, viridis, coolwarm, gray", for help texts.
std::string_view colormap_names();

// Whether the map is diverging (coolwarm): its middle stands for zero and its two ends
// for the two signs. The others are sequential: low to high.
bool is_diverging(Colormap map);

// The sRGB colour at t in [0, 1] (t outside is clamped; NaN reads as 0).
glm::dvec3 colormap_srgb(Colormap map, double t);
// out[k] = glm::vec3(colormap_srgb(map, t[k])) for k < n, with the map chosen once.
void colormap_srgb_floats(Colormap map, const double* t, std::size_t n, glm::vec3* out);

// The sRGB transfer function, inverted: an sRGB component in [0, 1] -> linear light.
double srgb_to_linear(double c);
glm::dvec3 srgb_to_linear(glm::dvec3 c);

}  // namespace imp
