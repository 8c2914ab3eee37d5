#include "export/color_range.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include "base/text.hpp"
#include "export/export_error.hpp"
#include "export/order_statistics.hpp"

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

// The percentiles (0..100) of the `finite` finite values (or of their magnitudes),
// interpolating linearly between order statistics (numpy's default): pct falls at
// x = pct / 100 (finite - 1), between the order statistics floor(x) and the next. All
// of them come from one selection.
std::vector<double> finite_percentiles(std::span<const double> values, std::size_t finite,
                                       std::initializer_list<double> pcts, OrderBy by = OrderBy::value) {
    std::vector<double> xs;
    std::vector<std::size_t> ranks;
    for (double pct : pcts) {
        const double x = std::clamp(pct, 0.0, 100.0) / 100.0 * static_cast<double>(finite - 1);
        const auto i = static_cast<std::size_t>(std::floor(x));
        xs.push_back(x);
        ranks.push_back(i);
        ranks.push_back(std::min(i + 1, finite - 1));
    }
    const std::vector<double> stats = finite_order_statistics(values, finite, ranks, by);
    std::vector<double> out;
    for (std::size_t k = 0; k < xs.size(); ++k) {
        const std::size_t i = ranks[2 * k];
        const double at = stats[2 * k], next = stats[2 * k + 1];
        out.push_back(i + 1 >= finite ? at : at + (xs[k] - static_cast<double>(i)) * (next - at));
    }
    return out;
}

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
    const auto fail = [&](const std::string& why) -> ExportError {
        return ExportError("invalid range '" + std::string(text) + "': " + why);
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
    const std::size_t finite = count_finite(values);
    if (finite == 0) return std::nullopt;
    return finite_percentiles(values, finite, {pct}).front();
}

ColorRange auto_range(std::span<const double> values, Colormap map) {
    const std::size_t finite = count_finite(values);
    if (finite == 0) return {-1.0, 1.0};
    const std::vector<double> clip = finite_percentiles(values, finite, {kLowPercentile, kHighPercentile});
    const double lo = clip[0], hi = clip[1];
    const double larger = std::max(std::abs(lo), std::abs(hi));
    if (hi - lo <= kSameValue * larger) return one_value_range(std::abs(hi) >= std::abs(lo) ? hi : lo, map);
    if (!is_diverging(map)) return {lo, hi};
    const double m = std::max(finite_percentiles(values, finite, {kHighPercentile}, OrderBy::magnitude)[0], larger);
    return {-m, m};
}

ColorRange resolve_range(const RangeSpec& spec, std::span<const double> values, Colormap map) {
    return spec.fixed ? *spec.fixed : auto_range(values, map);
}

}  // namespace imp
