#pragma once
// Internal to the order statistics: finite doubles as unsigned keys in the same order,
// so that selecting among them can go by bits (radix) and compare integers, and a walk
// over the keys of an array's finite values on all cores.

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include "export/order_statistics.hpp"

namespace imp {

inline constexpr std::uint64_t kOrderSignBit = std::uint64_t{1} << 63;

// Negative values with every bit flipped, the others with the sign bit set. -0 is made
// +0 first, as the two are equal. Every finite key lies strictly between 0 and ~0.
inline std::uint64_t order_key(double v) {
    const auto bits = std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v);
    return (bits & kOrderSignBit) != 0 ? ~bits : bits | kOrderSignBit;
}

inline double value_of_key(std::uint64_t key) {
    return std::bit_cast<double>((key & kOrderSignBit) != 0 ? key & ~kOrderSignBit : ~key);
}

// The key of v, or of |v| when ordering by magnitude.
inline std::uint64_t order_key(double v, OrderBy by) {
    return order_key(by == OrderBy::magnitude ? std::abs(v) : v);
}

// Calls visit(mine, key) with the key (ordered by `by`) of every finite value, on all
// cores, where `mine` is the calling thread's own state in `local`.
template <typename Local, typename Visit>
void for_each_finite_key(std::span<const double> values, OrderBy by, tbb::combinable<Local>& local,
                         const Visit& visit) {
    constexpr std::size_t kGrain = std::size_t{1} << 15;   // values per task
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, values.size(), kGrain),
                      [&](const tbb::blocked_range<std::size_t>& block) {
                          Local& mine = local.local();
                          for (std::size_t i = block.begin(); i != block.end(); ++i) {
                              if (std::isfinite(values[i])) visit(mine, order_key(values[i], by));
                          }
                      });
}

}  // namespace imp
