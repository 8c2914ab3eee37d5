#pragma once
// Percentiles of the finite values of an array, for the colour range.

#include <cstddef>
#include <initializer_list>
#include <span>
#include <vector>

namespace imp {

// How many of the values are finite.
std::size_t count_finite(std::span<const double> values);

// What is ordered: the values themselves, or their magnitudes |v|.
enum class OrderBy { value, magnitude };

// The percentiles (0..100, clamped) of the finite values (or of their magnitudes),
// interpolating linearly between order statistics (numpy's default): pct falls at
// x = pct / 100 (finite - 1), between the order statistics floor(x) and the next.
// -0 counts as 0. Empty where no value is finite. Selected in a copy of the values,
// fastest with the percentiles in ascending order.
std::vector<double> finite_percentiles(std::span<const double> values, std::initializer_list<double> pcts,
                                       OrderBy by = OrderBy::value);

}  // namespace imp
