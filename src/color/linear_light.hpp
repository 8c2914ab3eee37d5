#pragma once
// sRGB colours in linear light, as glTF's COLOR_0 holds them: srgb_to_linear
// (colormap.hpp) from a table, a few times cheaper than its pow, three per vertex.

#include <glm/glm.hpp>

namespace imp {

// srgb_to_linear(c) in float, linear between a table of it at 4096 steps over [0, 1]:
// within 1e-7 of the double conversion (an 8-bit step is 4e-3), and that conversion
// itself at 0, at 1 and outside (0, 1).
float srgb_to_linear_float(float c);

glm::vec3 linear_light(glm::vec3 srgb);

}  // namespace imp
