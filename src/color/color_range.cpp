#include "color/color_range.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "base/text.hpp"
#include "base/user_error.hpp"
#include "color/percentiles.hpp"

namespace imp {

namespace {

std::optional<double> parse_number(std::string_view s) {
    s = trim(s, kBlanks);
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);   // from_chars refuses '+'
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
        return std::nullopt;
    }
    return v;
}

constexpr double kLowPercentile = 2.0;
constexpr double kHighPercentile = 98.0;

// The range for data that is the one value v (see the header).
ColorRange one_value_range(double v, Colormap map) {
    if (v == 0.0) return {-1.0, 1.0};
    if (is_diverging(map)) return {-std::abs(v), std::abs(v)};
    return v > 0.0 ? ColorRange{0.0, v} : ColorRange{v, 0.0};
}

}  // namespace

RangeSpec parse_range(std::string_view text) {
    const std::string_view body = trim(text, kBlanks);
    if (body == "auto") return RangeSpec::automatic();
    const auto fail = [&](const std::string& why) -> UserError {
        return UserError("invalid range '" + std::string(text) + "': " + why);
    };
    const auto comma = body.find(',');
    if (comma == std::string_view::npos || body.find(',', comma + 1) != std::string_view::npos) {
        throw fail("expected auto or LO,HI (two numbers, e.g. -1,1)");
    }
    const auto lo = parse_number(body.substr(0, comma));
    const auto hi = parse_number(body.substr(comma + 1));
    if (!lo) throw fail("LO is not a finite number");
    if (!hi) throw fail("HI is not a finite number");
    if (!(*lo < *hi)) throw fail("LO must be less than HI");
    return RangeSpec::exactly(*lo, *hi);
}

std::optional<double> percentile(std::span<const double> values, double pct) {
    const std::vector<double> p = finite_percentiles(values, {pct});
    if (p.empty()) return std::nullopt;
    return p.front();
}

ColorRange auto_range(std::span<const double> values, Colormap map) {
    const std::vector<double> clip = finite_percentiles(values, {kLowPercentile, kHighPercentile});
    if (clip.empty()) return {-1.0, 1.0};
    const double lo = clip[0], hi = clip[1];
    const double larger = std::max(std::abs(lo), std::abs(hi));
    if (hi - lo <= kSameValue * larger) return one_value_range(std::abs(hi) >= std::abs(lo) ? hi : lo, map);
    if (!is_diverging(map)) return {lo, hi};
    const double m = std::max(finite_percentiles(values, {kHighPercentile}, OrderBy::magnitude)[0], larger);
    return {-m, m};
}

ColorRange resolve_range(const RangeSpec& spec, std::span<const double> values, Colormap map) {
    return spec.fixed ? *spec.fixed : auto_range(values, map);
}

}  // namespace imp
