#pragma once
// sRGB colours in linear light, as glTF's COLOR_0 holds them: each component through
// srgb_to_linear (colormap.hpp) in double and rounded to float, bit for bit, in about
// half the time, and a fraction of it where components repeat. The transfer function's
// pow, three per vertex, is most of the cost of colouring a mesh.

#include <glm/glm.hpp>

namespace imp {

// static_cast<float>(srgb_to_linear(static_cast<double>(c))), for every float c.
float srgb_to_linear_float(float c);

glm::vec3 linear_light(glm::vec3 srgb);

}  // namespace imp
