// Prints the exporter's colormaps and sRGB decoding at many points, one sample a line,
//   map NAME T R G B      (colormap_srgb)
//   linear C L            (srgb_to_linear)
// with full double precision, so that the viewer's test can hold its JavaScript
// colormaps to the C++ ones sample for sample.

#include <cstdio>
#include <string_view>

#include "export/colormap.hpp"

int main() {
    using imp::Colormap;
    constexpr int kSteps = 1024;
    for (Colormap map : {Colormap::jet, Colormap::hsv, Colormap::viridis, Colormap::coolwarm, Colormap::gray}) {
        const std::string_view name = imp::colormap_name(map);
        // Evenly spaced points, plus each map's own knots (t = k / 32) and both ends.
        for (int k = 0; k <= kSteps; ++k) {
            const double t = static_cast<double>(k) / kSteps + (k % 7 == 3 ? 1e-4 : 0.0);
            const glm::dvec3 c = imp::colormap_srgb(map, t);
            std::printf("map %.*s %.17g %.17g %.17g %.17g\n", static_cast<int>(name.size()), name.data(), t, c.r, c.g,
                        c.b);
        }
    }
    for (int k = 0; k <= 255; ++k) {
        const double c = k / 255.0;
        std::printf("linear %.17g %.17g\n", c, imp::srgb_to_linear(c));
    }
    return 0;
}
