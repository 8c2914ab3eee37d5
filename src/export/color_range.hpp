#pragma once
// The range of values a colormap spans (--range auto|LO,HI).
//
// auto: clip at the 2nd and 98th percentiles of the defined values, so that the few
// vertices at a crease, where curvature blows up, do not wash out everything else. If
// the clipped range straddles 0 it is made symmetric, [-m, m] with m = max(|lo|, |hi|),
// so that 0 sits at the colormap's middle (the neutral grey of coolwarm). A degenerate
// range (all values equal, e.g. a sphere's H = 1/r) widens to [-|v|, |v|], which puts v
// at an end of the map, on the side of its sign; all zeros widen to [-1, 1].
// Undefined values (NaN or infinite) are ignored; with none defined the range is [-1, 1].

#include <algorithm>
#include <optional>
#include <span>
#include <string_view>

namespace imp {

struct ColorRange {
    double lo = -1.0;
    double hi = 1.0;
    bool operator==(const ColorRange&) const = default;
};

// Either automatic or a fixed range given by the user.
struct RangeSpec {
    std::optional<ColorRange> fixed;   // empty: auto
    static RangeSpec automatic() { return {}; }
    static RangeSpec exactly(double lo, double hi) { return {ColorRange{lo, hi}}; }
};

// "auto" or "LO,HI" (two finite numbers, LO < HI; spaces allowed around each).
// Throws ExportError explaining what was wrong.
RangeSpec parse_range(std::string_view text);

// The percentile (0..100) of the finite values, interpolating linearly between order
// statistics (numpy's default); nullopt when no value is finite.
std::optional<double> percentile(std::span<const double> values, double pct);

// The automatic range described above.
ColorRange auto_range(std::span<const double> values);

// The spec's fixed range, or the automatic one over `values`.
ColorRange resolve_range(const RangeSpec& spec, std::span<const double> values);

// Where v falls in the range, clamped to [0, 1]. Inline: colouring calls it per vertex.
inline double range_position(const ColorRange& range, double v) {
    const double t = (v - range.lo) / (range.hi - range.lo);
    return t >= 0.0 ? std::min(t, 1.0) : 0.0;
}

}  // namespace imp
