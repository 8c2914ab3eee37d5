// Wavefront OBJ: per surface part an "o" group of "v x y z" (with "r g b" in sRGB,
// the common vertex-colour extension, when the part is coloured), "vn" and
// "f a//a b//b c//c" (1-based, shared across parts). Numbers are written in the
// shortest form that reads back to the same float. OBJ has no place for curvature, so
// the legend goes in a comment; lines are not written.

#include <iterator>

#include <fmt/format.h>

#include "export/encoders.hpp"
#include "base/user_error.hpp"
#include "export/prepared.hpp"

namespace imp {

EncodedBytes encode_obj(const ExportScene& scene) {
    const std::vector<PreparedSurface> surfaces = prepare_surfaces(scene);
    if (surfaces.empty()) throw UserError("nothing to export: OBJ holds triangle surfaces only");

    EncodedBytes out;
    auto sink = std::back_inserter(out);
    fmt::format_to(sink, "# {}\n", generator_name());
    std::size_t first_vertex = 1;
    for (const PreparedSurface& s : surfaces) {
        const TrianglePart& part = *s.part;
        const Mesh& mesh = part.mesh;
        if (part.legend) {
            fmt::format_to(sink, "# colour: {} curvature, colormap {}, range [{}, {}], {} undefined vertices in grey\n",
                           part.legend->quantity, colormap_name(part.legend->colormap),
                           part.legend->range.lo, part.legend->range.hi, part.legend->undefined_count);
        }
        fmt::format_to(sink, "o {}\n", part.name.empty() ? "surface" : part.name);
        for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
            const glm::vec3 p = mesh.positions[v];
            if (s.colors.empty()) {
                fmt::format_to(sink, "v {} {} {}\n", p.x, p.y, p.z);
            } else {
                const glm::vec3 c = s.colors.srgb(v);
                fmt::format_to(sink, "v {} {} {} {} {} {}\n", p.x, p.y, p.z, c.r, c.g, c.b);
            }
        }
        for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
            const glm::vec3 n = s.normals[v];
            fmt::format_to(sink, "vn {} {} {}\n", n.x, n.y, n.z);
        }
        for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
            const std::size_t a = first_vertex + mesh.indices[t];
            const std::size_t b = first_vertex + mesh.indices[t + 1];
            const std::size_t c = first_vertex + mesh.indices[t + 2];
            fmt::format_to(sink, "f {}//{} {}//{} {}//{}\n", a, a, b, b, c, c);
        }
        first_vertex += mesh.positions.size();
    }
    return out;
}

}  // namespace imp
