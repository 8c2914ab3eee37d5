// Binary STL: an 80-byte header, a triangle count, then per triangle a face normal,
// three vertices and a zero attribute word. STL has no shared vertices, colours or
// curvature; every surface part is written, lines are not.

#include <cmath>

#include "export/encoders.hpp"
#include "base/user_error.hpp"
#include "export/little_endian.hpp"
#include "export/prepared.hpp"

namespace imp {

namespace {

// The triangle's own normal; for a degenerate triangle the mean of its vertex normals.
glm::vec3 face_normal(const PreparedSurface& s, std::uint32_t i, std::uint32_t j, std::uint32_t k) {
    const auto& p = s.part->mesh.positions;
    glm::dvec3 n = glm::cross(glm::dvec3(p[j]) - glm::dvec3(p[i]), glm::dvec3(p[k]) - glm::dvec3(p[i]));
    if (!(glm::length(n) > 0.0)) n = glm::dvec3(s.normals[i]) + glm::dvec3(s.normals[j]) + glm::dvec3(s.normals[k]);
    const double len = glm::length(n);
    return len > 0.0 ? glm::vec3(n / len) : glm::vec3(0.0f);
}

void put_vec3(EncodedBytes& out, glm::vec3 v) {
    put_f32(out, v.x);
    put_f32(out, v.y);
    put_f32(out, v.z);
}

}  // namespace

EncodedBytes encode_stl(const ExportScene& scene) {
    const std::vector<PreparedSurface> surfaces = prepare_surfaces(scene);
    std::uint64_t triangles = 0;
    for (const PreparedSurface& s : surfaces) triangles += s.part->mesh.triangle_count();
    if (triangles == 0) throw UserError("nothing to export: STL holds triangle surfaces only");
    if (triangles > 0xffffffffu) throw UserError("too many triangles for STL");

    EncodedBytes out;
    out.reserve(84 + 50 * triangles);
    // Binary STL headers must not begin with "solid", or readers take them for ASCII.
    std::string header = generator_name() + " binary STL";
    header.resize(80, ' ');
    out += header;
    put_u32(out, static_cast<std::uint32_t>(triangles));
    for (const PreparedSurface& s : surfaces) {
        const Mesh& mesh = s.part->mesh;
        for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
            const std::uint32_t i = mesh.indices[t], j = mesh.indices[t + 1], k = mesh.indices[t + 2];
            put_vec3(out, face_normal(s, i, j, k));
            put_vec3(out, mesh.positions[i]);
            put_vec3(out, mesh.positions[j]);
            put_vec3(out, mesh.positions[k]);
            put_u16(out, 0);
        }
    }
    return out;
}

}  // namespace imp
