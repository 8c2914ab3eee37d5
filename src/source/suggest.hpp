#pragma once
// "did you mean ...?": the known name nearest to a misspelt one.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace imp {

// Longer names get no suggestion: nobody misspells a name that long, and the edit
// distance to each candidate would cost the product of the lengths.
inline constexpr std::size_t kMaxSuggestedLength = 64;

// The most edits that still make `length` characters a plausible typo of a candidate.
std::size_t allowed_edits(std::size_t length);

// Edit distance counting insertions, deletions, substitutions and swaps of two
// neighbouring characters as one edit each.
std::size_t edit_distance(std::string_view a, std::string_view b);

// How many times edit_distance has run on this thread (tests check that suggestions
// stay within a bounded number of comparisons).
std::size_t edit_distance_count();

// The candidate closest to `name`, if it is close enough to be a plausible typo.
std::optional<std::string> nearest_name(std::string_view name,
                                        const std::vector<std::string>& candidates);

// "; did you mean `x`?" for the nearest candidate, or "" when none is close.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace imp
