#include "export/prepared.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "export/export_error.hpp"

#ifndef IMP_VERSION
#define IMP_VERSION "unknown"
#endif

namespace imp {

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& name, const std::string& why) {
    throw ExportError(what + " '" + name + "': " + why);
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Area-weighted face normals summed at each vertex: the fallback where the mesh's own
// normal is missing or degenerate.
std::vector<glm::dvec3> face_normal_sums(const Mesh& mesh) {
    std::vector<glm::dvec3> sums(mesh.positions.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t i = mesh.indices[t], j = mesh.indices[t + 1], k = mesh.indices[t + 2];
        const glm::dvec3 a(mesh.positions[i]), b(mesh.positions[j]), c(mesh.positions[k]);
        const glm::dvec3 n = glm::cross(b - a, c - a);
        sums[i] += n;
        sums[j] += n;
        sums[k] += n;
    }
    return sums;
}

// Normalised in float, so the stored floats themselves have unit length.
std::optional<glm::vec3> unit_in_float(glm::dvec3 n) {
    const double len = glm::length(n);
    if (!(len > 0.0) || !std::isfinite(len)) return std::nullopt;
    glm::vec3 u(n / len);
    u /= std::sqrt(glm::dot(u, u));
    return u;
}

std::vector<glm::vec3> unit_normals(const Mesh& mesh) {
    // On all cores; a NaN marks the vertices whose own normal is missing or degenerate,
    // which then take the faces' normals.
    const glm::vec3 unset(std::numeric_limits<float>::quiet_NaN());
    std::vector<glm::vec3> out(mesh.positions.size());
    std::atomic<bool> any_unset{false};
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out.size(), 16384),
                      [&](const tbb::blocked_range<std::size_t>& block) {
                          bool unset_here = false;
                          for (std::size_t v = block.begin(); v != block.end(); ++v) {
                              std::optional<glm::vec3> n;
                              if (v < mesh.normals.size() && finite(mesh.normals[v])) {
                                  n = unit_in_float(glm::dvec3(mesh.normals[v]));
                              }
                              out[v] = n.value_or(unset);
                              unset_here = unset_here || !n;
                          }
                          if (unset_here) any_unset = true;
                      });
    if (any_unset) {
        const std::vector<glm::dvec3> fallback = face_normal_sums(mesh);
        for (std::size_t v = 0; v < out.size(); ++v) {
            if (out[v].x == out[v].x) continue;
            out[v] = unit_in_float(fallback[v]).value_or(glm::vec3(0.0f, 0.0f, 1.0f));   // an isolated vertex
        }
    }
    return out;
}

float curvature_to_float(double v) {
    if (!std::isfinite(v)) return 0.0f;
    constexpr double kMax = std::numeric_limits<float>::max();
    return static_cast<float>(std::clamp(v, -kMax, kMax));
}

}  // namespace

std::vector<PreparedSurface> prepare_surfaces(const ExportScene& scene) {
    if (scene.surfaces.empty() && scene.lines.empty()) {
        throw ExportError("nothing to export: the scene has no parts");
    }
    std::vector<PreparedSurface> out;
    for (const TrianglePart& part : scene.surfaces) {
        const Mesh& mesh = part.mesh;
        const std::size_t n = mesh.positions.size();
        const std::string& name = part.name;
        if (mesh.indices.empty()) fail("surface", name, "the mesh has no triangles (the shape's surface is empty)");
        if (mesh.indices.size() % 3 != 0) {
            fail("surface", name, std::to_string(mesh.indices.size()) + " indices is not a whole number of triangles");
        }
        for (std::size_t v = 0; v < n; ++v) {
            if (!finite(mesh.positions[v])) fail("surface", name, "vertex " + std::to_string(v) + " has a non-finite position");
        }
        for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
            if (mesh.indices[i] >= n) {
                fail("surface", name, "triangle " + std::to_string(i / 3) + " refers to vertex " +
                     std::to_string(mesh.indices[i]) + ", but there are " + std::to_string(n) + " vertices");
            }
        }
        if (!mesh.normals.empty() && mesh.normals.size() != n) {
            fail("surface", name, std::to_string(mesh.normals.size()) + " normals for " + std::to_string(n) + " vertices");
        }
        if (!part.colors.empty() && part.colors.size() != n) {
            fail("surface", name, std::to_string(part.colors.size()) + " colours for " + std::to_string(n) + " vertices");
        }
        for (std::size_t v = 0; v < part.colors.size(); ++v) {
            if (!finite(part.colors[v])) fail("surface", name, "the colour of vertex " + std::to_string(v) + " is not finite");
        }
        if (!part.curvature.empty() && part.curvature.size() != n) {
            fail("surface", name, std::to_string(part.curvature.size()) + " curvature values for " + std::to_string(n) + " vertices");
        }
        PreparedSurface prepared;
        prepared.part = &part;
        prepared.normals = unit_normals(mesh);
        prepared.curvature.reserve(part.curvature.size());
        for (double v : part.curvature) prepared.curvature.push_back(curvature_to_float(v));
        out.push_back(std::move(prepared));
    }
    return out;
}

void check_lines(const ExportScene& scene) {
    for (const LinePart& part : scene.lines) {
        const std::size_t n = part.positions.size();
        if (n == 0) fail("lines", part.name, "there are no segments");
        if (n % 2 != 0) fail("lines", part.name, std::to_string(n) + " positions do not make whole segments (2 each)");
        for (std::size_t v = 0; v < n; ++v) {
            if (!finite(part.positions[v])) fail("lines", part.name, "position " + std::to_string(v) + " is not finite");
        }
        if (!part.colors.empty() && part.colors.size() != n) {
            fail("lines", part.name, std::to_string(part.colors.size()) + " colours for " + std::to_string(n) + " positions");
        }
        for (std::size_t v = 0; v < part.colors.size(); ++v) {
            if (!finite(part.colors[v])) fail("lines", part.name, "the colour of position " + std::to_string(v) + " is not finite");
        }
    }
}

std::string generator_name() { return std::string("imp ") + IMP_VERSION; }

glm::u8vec3 srgb8(glm::vec3 c) {
    const auto byte = [](float x) {
        return static_cast<std::uint8_t>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f));
    };
    return {byte(c.r), byte(c.g), byte(c.b)};
}

}  // namespace imp
