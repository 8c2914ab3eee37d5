#include "export/prepared.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "base/user_error.hpp"

#ifndef IMP_VERSION
#define IMP_VERSION "unknown"
#endif

namespace imp {

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& name, const std::string& why) {
    throw UserError(what + " '" + name + "': " + why);
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The first i in [0, n) where ok(i) fails, looked for on all cores: a mesh has millions
// of positions and indices to check before anything is written.
template <typename Ok>
std::optional<std::size_t> first_failing(std::size_t n, const Ok& ok) {
    const std::size_t none = n;
    const std::size_t first = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n, 16384), none,
        [&](const tbb::blocked_range<std::size_t>& block, std::size_t found) {
            // Blocks past one already failing cannot give the first.
            for (std::size_t i = block.begin(); i != block.end() && i < found; ++i) {
                if (!ok(i)) return i;
            }
            return found;
        },
        [](std::size_t a, std::size_t b) { return std::min(a, b); });
    if (first == none) return std::nullopt;
    return first;
}

FeatureCounts count_features(std::span<const SurfaceFeature> features) {
    FeatureCounts counts;
    for (SurfaceFeature f : features) {
        counts.edge += f == SurfaceFeature::edge;
        counts.corner += f == SurfaceFeature::corner;
        counts.singular += f == SurfaceFeature::singular;
    }
    return counts;
}

}  // namespace

float PreparedSurface::curvature(std::size_t v) const { return curvature_to_float(part->curvature[v]); }

std::pair<float, float> PreparedSurface::curvature_bounds() const {
    return bounds_of<float>(part->curvature.size(), [this](std::size_t v) { return curvature(v); });
}

std::vector<PreparedSurface> prepare_surfaces(const ExportScene& scene) {
    if (scene.surfaces.empty() && scene.lines.empty()) {
        throw UserError("nothing to export: the scene has no parts");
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
        if (const auto v = first_failing(n, [&](std::size_t v) { return finite(mesh.positions[v]); })) {
            fail("surface", name, "vertex " + std::to_string(*v) + " has a non-finite position");
        }
        if (const auto i = first_failing(mesh.indices.size(), [&](std::size_t i) { return mesh.indices[i] < n; })) {
            fail("surface", name, "triangle " + std::to_string(*i / 3) + " refers to vertex " +
                 std::to_string(mesh.indices[*i]) + ", but there are " + std::to_string(n) + " vertices");
        }
        if (!mesh.normals.empty() && mesh.normals.size() != n) {
            fail("surface", name, std::to_string(mesh.normals.size()) + " normals for " + std::to_string(n) + " vertices");
        }
        if (!part.colors.empty() && part.colors.size() != n) {
            fail("surface", name, std::to_string(part.colors.size()) + " colours for " + std::to_string(n) + " vertices");
        }
        if (const auto v = first_failing(part.colors.size(), [&](std::size_t v) { return finite(part.colors[v]); })) {
            fail("surface", name, "the colour of vertex " + std::to_string(*v) + " is not finite");
        }
        if ((!part.curvature.empty() || part.colors_from_curvature) && part.curvature.size() != n) {
            fail("surface", name, std::to_string(part.curvature.size()) + " curvature values for " + std::to_string(n) + " vertices");
        }
        if (part.colors_from_curvature && !part.legend) {
            fail("surface", name, "colours from curvature need a legend (its colormap and range)");
        }
        if (part.colors_from_curvature && !part.colors.empty()) {
            fail("surface", name, "has stored colours as well as colours from curvature");
        }
        if (!part.features.empty() && part.features.size() != n) {
            fail("surface", name, std::to_string(part.features.size()) + " features for " + std::to_string(n) + " vertices");
        }
        out.push_back(PreparedSurface{&part, UnitNormals(mesh), VertexColors(part), count_features(part.features)});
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
