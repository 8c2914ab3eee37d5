#pragma once
// Internal to the writers: the scene's parts checked and converted to what files hold
// (float unit normals, float curvature without NaN). Each writer starts here, so bad
// input fails with a clear message before any file is touched.

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "export/scene.hpp"

namespace imp {

struct PreparedSurface {
    const TrianglePart* part = nullptr;
    std::vector<glm::vec3> normals;    // unit length in float, one per vertex
    std::vector<float> curvature;      // empty or one per vertex; undefined written as 0
};

// Throws ExportError ("surface 'surface': triangle 3 refers to vertex 12, but there
// are 10 vertices") for: no parts, an empty part, a non-finite position, an index out
// of range, attribute arrays of the wrong length.
std::vector<PreparedSurface> prepare_surfaces(const ExportScene& scene);
void check_lines(const ExportScene& scene);

// "imp 0.1.0"
std::string generator_name();

// The sRGB colour as 8-bit components, rounded.
glm::u8vec3 srgb8(glm::vec3 c);

}  // namespace imp
