#pragma once
// Order statistics of a large array without copying or reordering it: a sample narrows
// each rank down to a few values, which one read-only pass on all cores counts and
// collects (radix selection takes over where the sample misleads). The colour range's
// percentiles come from here, over a mesh's millions of curvature values, where a
// sorted copy would be a whole array of fresh memory, and sorting it slow.

#include <cstddef>
#include <span>
#include <vector>

namespace imp {

// How many of the values are finite.
std::size_t count_finite(std::span<const double> values);

// What is ordered: the values themselves, or their magnitudes |v|.
enum class OrderBy { value, magnitude };

// For each 0-based rank, the value of that rank among the finite values (or their
// magnitudes) in ascending order: what std::nth_element would put there in a copy of
// them (-0 reads as 0). Throws std::out_of_range unless every rank is below
// count_finite(values).
std::vector<double> finite_order_statistics(std::span<const double> values,
                                            std::span<const std::size_t> ranks,
                                            OrderBy by = OrderBy::value);
// The same, given count_finite(values).
std::vector<double> finite_order_statistics(std::span<const double> values, std::size_t finite,
                                            std::span<const std::size_t> ranks,
                                            OrderBy by = OrderBy::value);

}  // namespace imp
