#include "color/percentiles.hpp"

#include <algorithm>
#include <cmath>

#include "base/huge_pages.hpp"

namespace imp {

std::size_t count_finite(std::span<const double> values) {
    const auto finite = std::count_if(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
    return static_cast<std::size_t>(finite);
}

std::vector<double> finite_percentiles(std::span<const double> values, std::initializer_list<double> pcts,
                                       OrderBy by) {
    // A copy to select in (adding 0 makes -0 into 0), MBs for a fine mesh, written once.
    HugePageVector<double> finite;
    finite.reserve(values.size());
    for (double v : values)
        if (std::isfinite(v)) finite.push_back(by == OrderBy::magnitude ? std::abs(v) : v + 0.0);
    std::vector<double> out;
    if (finite.empty()) return out;
    const std::size_t n = finite.size();
    auto from = finite.begin();   // where to select: nothing before a selected rank is larger
    for (double pct : pcts) {
        const double x = std::clamp(pct, 0.0, 100.0) / 100.0 * static_cast<double>(n - 1);
        const auto i = static_cast<std::size_t>(std::floor(x));
        const auto at = finite.begin() + static_cast<std::ptrdiff_t>(i);
        if (at < from) from = finite.begin();
        std::nth_element(from, at, finite.end());
        from = at;
        if (i + 1 >= n) {
            out.push_back(*at);
        } else {
            const double next = *std::min_element(at + 1, finite.end());
            out.push_back(*at + (x - static_cast<double>(i)) * (next - *at));
        }
    }
    return out;
}

}  // namespace imp
