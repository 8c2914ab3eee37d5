#include "export/color_range.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "export/export_error.hpp"

namespace imp {

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

std::optional<double> parse_number(std::string_view s) {
    s = trim(s);
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);   // from_chars refuses '+'
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
        return std::nullopt;
    }
    return v;
}

std::vector<double> sorted_finite(std::span<const double> values) {
    std::vector<double> out;
    out.reserve(values.size());
    for (double v : values) {
        if (std::isfinite(v)) out.push_back(v);
    }
    std::sort(out.begin(), out.end());
    return out;
}

double percentile_of_sorted(const std::vector<double>& sorted, double pct) {
    const double x = std::clamp(pct, 0.0, 100.0) / 100.0 * static_cast<double>(sorted.size() - 1);
    const auto i = static_cast<std::size_t>(std::floor(x));
    if (i + 1 >= sorted.size()) return sorted.back();
    return sorted[i] + (x - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

}  // namespace

RangeSpec parse_range(std::string_view text) {
    const std::string_view body = trim(text);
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
    const std::vector<double> sorted = sorted_finite(values);
    if (sorted.empty()) return std::nullopt;
    return percentile_of_sorted(sorted, pct);
}

namespace {

// What percentile_of_sorted(sorted_finite(values), pct) gives, with two selections
// instead of a sort (a mesh has millions of values). `finite` is reordered.
double percentile_by_selection(std::vector<double>& finite, double pct) {
    const double x = std::clamp(pct, 0.0, 100.0) / 100.0 * static_cast<double>(finite.size() - 1);
    const auto i = static_cast<std::size_t>(std::floor(x));
    const auto at = finite.begin() + static_cast<std::ptrdiff_t>(std::min(i, finite.size() - 1));
    std::nth_element(finite.begin(), at, finite.end());
    if (i + 1 >= finite.size()) return *at;
    const double next = *std::min_element(at + 1, finite.end());
    return *at + (x - static_cast<double>(i)) * (next - *at);
}

}  // namespace

ColorRange auto_range(std::span<const double> values) {
    std::vector<double> finite;
    finite.reserve(values.size());
    for (double v : values) {
        if (std::isfinite(v)) finite.push_back(v);
    }
    if (finite.empty()) return {-1.0, 1.0};
    double lo = percentile_by_selection(finite, 2.0);
    double hi = percentile_by_selection(finite, 98.0);
    const double m = std::max(std::abs(lo), std::abs(hi));
    // Equal up to rounding: there is no spread to show, only a sign.
    if (hi - lo <= 1e-9 * m) {
        return m > 0.0 ? ColorRange{-m, m} : ColorRange{-1.0, 1.0};
    }
    if (lo < 0.0 && hi > 0.0) return {-m, m};
    return {lo, hi};
}

ColorRange resolve_range(const RangeSpec& spec, std::span<const double> values) {
    return spec.fixed ? *spec.fixed : auto_range(values);
}

double range_position(const ColorRange& range, double v) {
    const double t = (v - range.lo) / (range.hi - range.lo);
    return t >= 0.0 ? std::min(t, 1.0) : 0.0;
}

}  // namespace imp
