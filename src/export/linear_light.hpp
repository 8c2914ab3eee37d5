#pragma once
// sRGB colours in linear light, as glTF's COLOR_0 holds them: each component through
// srgb_to_linear (colormap.hpp) in double and rounded to float, bit for bit, in about
// half the time, and a fraction of it where components repeat. The transfer function's
// pow, three per vertex, is most of the cost of colouring a mesh.

#include <cstddef>

#include <glm/glm.hpp>

namespace imp {

// static_cast<float>(srgb_to_linear(static_cast<double>(c))), for every float c.
float srgb_to_linear_float(float c);

glm::vec3 linear_light(glm::vec3 srgb);

// out[i] = srgb_to_linear_float(in[i]) for i < n, four at a time in AVX2 lanes where
// the CPU has them (allow_avx2 false forces the portable path, for tests): a few times
// cheaper per component than one by one. in and out may be the same.
void srgb_to_linear_floats(const float* in, float* out, std::size_t n, bool allow_avx2 = true);

}  // namespace imp
