#include "source/suggest.hpp"

#include <algorithm>
#include <cctype>

namespace imp {

namespace {

thread_local std::size_t distances_computed = 0;

}  // namespace

std::size_t allowed_edits(std::size_t length) {
    // A third of the name's length (at least one edit) separates typos from other words.
    return std::max<std::size_t>(1, length / 3);
}

std::size_t edit_distance_count() { return distances_computed; }

std::size_t edit_distance(std::string_view a, std::string_view b) {
    ++distances_computed;
    // Optimal string alignment distance, three rolling rows.
    std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), current(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        current[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                current[j] = std::min(current[j], before[j - 2] + 1);
        }
        std::swap(before, previous);
        std::swap(previous, current);
    }
    return previous[b.size()];
}

std::optional<std::string> nearest_name(std::string_view name,
                                        const std::vector<std::string>& candidates) {
    if (name.size() > kMaxSuggestedLength) return std::nullopt;
    std::size_t allowed = allowed_edits(name.size());
    std::optional<std::string> best;
    std::size_t best_distance = allowed + 1;
    for (const std::string& candidate : candidates) {
        if (candidate == name) continue;
        // The distance is at least the difference in length.
        std::size_t gap = candidate.size() > name.size() ? candidate.size() - name.size() : name.size() - candidate.size();
        if (gap > allowed) continue;
        std::size_t d = edit_distance(name, candidate);
        // A different letter case alone is always a plausible slip.
        bool same_ignoring_case = name.size() == candidate.size() &&
            std::equal(name.begin(), name.end(), candidate.begin(), [](char x, char y) {
                return std::tolower(static_cast<unsigned char>(x)) ==
                       std::tolower(static_cast<unsigned char>(y));
            });
        if (same_ignoring_case) d = 1;
        // Replacing every character of a short name is not a typo: `k` is not `x`.
        else if (d >= name.size() || d >= candidate.size()) continue;
        if (d < best_distance || (d == best_distance && best && candidate < *best)) {
            best = candidate;
            best_distance = d;
        }
    }
    return best;
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates) {
    const auto near = nearest_name(name, candidates);
    return near ? "; did you mean `" + *near + "`?" : std::string();
}

}  // namespace imp
