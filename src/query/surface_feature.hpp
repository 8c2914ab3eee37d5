#pragma once
// What kind of surface point a curvature belongs to (query/creases.hpp decides): a
// smooth one; one on an edge, where two surfaces meet at an angle; a corner, where
// three or more do; or, at mesh vertices only, a singular one, whose curvature the mesh
// cannot resolve (a cone's apex). The numbers are those files store (_FEATURE).

#include <cstdint>
#include <string_view>

namespace imp {

enum class SurfaceFeature : std::uint8_t { smooth = 0, edge = 1, corner = 2, singular = 3 };

inline constexpr std::string_view feature_name(SurfaceFeature f) {
    switch (f) {
    case SurfaceFeature::edge: return "edge";
    case SurfaceFeature::corner: return "corner";
    case SurfaceFeature::singular: return "singular";
    case SurfaceFeature::smooth: break;
    }
    return "smooth";
}

}  // namespace imp
