#pragma once
// Internal to the order statistics: selection by radix over the keys of the finite
// values (finite_keys.hpp), a digit per read-only pass, for any distribution of values.

#include <cstddef>
#include <span>
#include <vector>

#include "export/order_statistics.hpp"

namespace imp {

// The value of each rank among the finite values (or their magnitudes), in ascending
// order. Every rank must be below their count.
std::vector<double> radix_select(std::span<const double> values, std::span<const std::size_t> ranks,
                                 OrderBy by = OrderBy::value);

}  // namespace imp
