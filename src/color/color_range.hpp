#pragma once
// The range of values a colormap spans (--range auto|LO,HI).
//
// auto, over the defined values (NaN and infinities are left out):
//   - lo and hi are the 2nd and 98th percentiles, so that the few vertices at a crease,
//     where curvature blows up, do not wash out everything else.
//   - Values that agree to kSameValue relative are one value: when hi - lo is at most
//     kSameValue * max(|lo|, |hi|), the data is the one value v (lo or hi, whichever is
//     larger in magnitude), and float noise around it must not spread over the map.
//     A diverging map gets [-|v|, |v|], which shows v at the end of its sign; a
//     sequential one gets [0, v] or [v, 0], which shows it at the end of its sign too
//     (a sphere is coolwarm's red, jet's dark red). v = 0 gets [-1, 1]: the middle.
//   - Otherwise a diverging map (coolwarm) gets [-m, m], centred on zero, with m the
//     98th percentile of |value| (at least max(|lo|, |hi|)): a convex surface is red,
//     a saddle blue, a plane grey. A sequential map gets [lo, hi].
// With no defined values the range is [-1, 1].

#include <algorithm>
#include <optional>
#include <span>
#include <string_view>

#include "color/colormap.hpp"

namespace imp {

struct ColorRange {
    double lo = -1.0;
    double hi = 1.0;
    bool operator==(const ColorRange&) const = default;
};

// Relative agreement below which values are one value (noise, not variation).
inline constexpr double kSameValue = 1e-5;

// Either automatic or a fixed range given by the user.
struct RangeSpec {
    std::optional<ColorRange> fixed;   // empty: auto
    static RangeSpec automatic() { return {}; }
    static RangeSpec exactly(double lo, double hi) { return {ColorRange{lo, hi}}; }
};

// "auto" or "LO,HI" (two finite numbers, LO < HI; spaces allowed around each).
// Throws UserError explaining what was wrong.
RangeSpec parse_range(std::string_view text);

// The percentile (0..100) of the finite values, interpolating linearly between order
// statistics (numpy's default); nullopt when no value is finite.
std::optional<double> percentile(std::span<const double> values, double pct);

// The automatic range described above, for values shown on `map`.
ColorRange auto_range(std::span<const double> values, Colormap map);

// The spec's fixed range as it is, or the automatic one over `values` for `map`.
ColorRange resolve_range(const RangeSpec& spec, std::span<const double> values, Colormap map);

// Where v falls in the range, clamped to [0, 1]. Inline: colouring calls it per vertex.
inline double range_position(const ColorRange& range, double v) {
    const double t = (v - range.lo) / (range.hi - range.lo);
    return t >= 0.0 ? std::min(t, 1.0) : 0.0;
}

}  // namespace imp
