#include "export/order_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_reduce.h>

#include "export/finite_keys.hpp"
#include "export/radix_select.hpp"

namespace imp {

namespace {

constexpr std::size_t kGrain = std::size_t{1} << 15;        // values per counting task
constexpr std::size_t kSampleSize = 4096;
constexpr std::size_t kMostInside = std::size_t{1} << 16;  // per thread, per bracket

// The sorted keys of up to kSampleSize finite values spread evenly over the array.
std::vector<std::uint64_t> sample_keys(std::span<const double> values, OrderBy by) {
    std::vector<std::uint64_t> keys;
    const std::size_t step = std::max<std::size_t>(1, values.size() / kSampleSize);
    for (std::size_t i = 0; i < values.size(); i += step) {
        if (std::isfinite(values[i])) keys.push_back(order_key(values[i], by));
    }
    std::sort(keys.begin(), keys.end());
    return keys;
}

// Keys from lo to hi, which the sample says hold a rank, and, once counted, the finite
// values below, at and between them.
struct Bracket {
    std::uint64_t lo = 0, hi = 0;
    std::size_t below = 0, at_lo = 0, at_hi = 0;
    std::vector<std::uint64_t> inside;   // the keys strictly between lo and hi
    bool overflowed = false;             // too many inside to collect
};

// Where the sample puts the keys near rank `rank` of `finite`: the sample keys some
// standard deviations of the sample's rank either side of its expected rank.
Bracket bracket_for(std::size_t rank, std::size_t finite, std::span<const std::uint64_t> sample) {
    const double m = static_cast<double>(sample.size());
    const double q = (static_cast<double>(rank) + 0.5) / static_cast<double>(finite);
    const double at = q * m;
    const double width = 6.0 * std::sqrt(m * q * (1.0 - q)) + 4.0;
    Bracket b;
    b.lo = at - width < 0.0 ? 0 : sample[static_cast<std::size_t>(at - width)];
    b.hi = at + width >= m ? ~std::uint64_t{0} : sample[static_cast<std::size_t>(at + width)];
    return b;
}

// One pass that counts the finite values against every bracket and collects those
// inside (until there are too many).
void count_against(std::span<const double> values, OrderBy by, std::vector<Bracket>& brackets) {
    struct Tally {
        std::size_t below = 0, at_lo = 0, at_hi = 0;
        std::vector<std::uint64_t> inside;
        bool overflowed = false;
    };
    using Tallies = std::vector<Tally>;
    tbb::combinable<Tallies> local([&brackets] { return Tallies(brackets.size()); });
    for_each_finite_key(values, by, local, [&brackets](Tallies& tallies, std::uint64_t key) {
        for (std::size_t k = 0; k < brackets.size(); ++k) {
            const Bracket& b = brackets[k];
            Tally& t = tallies[k];
            if (key < b.lo) {
                ++t.below;
            } else if (key == b.lo) {
                ++t.at_lo;
            } else if (key == b.hi) {
                ++t.at_hi;
            } else if (key < b.hi && !t.overflowed) {
                t.overflowed = t.inside.size() == kMostInside;
                if (!t.overflowed) t.inside.push_back(key);
            }
        }
    });
    local.combine_each([&brackets](const Tallies& tallies) {
        for (std::size_t k = 0; k < brackets.size(); ++k) {
            Bracket& b = brackets[k];
            const Tally& t = tallies[k];
            b.below += t.below;
            b.at_lo += t.at_lo;
            b.at_hi += t.at_hi;
            b.overflowed = b.overflowed || t.overflowed;
            b.inside.insert(b.inside.end(), t.inside.begin(), t.inside.end());
        }
    });
}

// The key of the rank if its bracket holds it.
std::optional<std::uint64_t> select_in(Bracket& b, std::size_t rank) {
    if (b.overflowed || rank < b.below) return std::nullopt;
    rank -= b.below;
    if (rank < b.at_lo) return b.lo;
    rank -= b.at_lo;
    if (rank < b.inside.size()) {
        const auto at = b.inside.begin() + static_cast<std::ptrdiff_t>(rank);
        std::nth_element(b.inside.begin(), at, b.inside.end());
        return *at;
    }
    rank -= b.inside.size();
    if (rank < b.at_hi) return b.hi;
    return std::nullopt;
}

}  // namespace

std::size_t count_finite(std::span<const double> values) {
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, values.size(), kGrain), std::size_t{0},
        [&](const tbb::blocked_range<std::size_t>& block, std::size_t n) {
            for (std::size_t i = block.begin(); i != block.end(); ++i) n += std::isfinite(values[i]) ? 1 : 0;
            return n;
        },
        std::plus<>());
}

std::vector<double> finite_order_statistics(std::span<const double> values,
                                            std::span<const std::size_t> ranks, OrderBy by) {
    return finite_order_statistics(values, count_finite(values), ranks, by);
}

std::vector<double> finite_order_statistics(std::span<const double> values, std::size_t finite,
                                            std::span<const std::size_t> ranks, OrderBy by) {
    for (std::size_t rank : ranks) {
        if (rank >= finite) {
            throw std::out_of_range("order statistic " + std::to_string(rank) + " of " + std::to_string(finite) +
                                    " finite values");
        }
    }
    // A sample brackets each rank between two keys; one pass counts the values below
    // and at them and collects the few between, among which the rank is selected. A
    // rank that falls outside its bracket (an unlucky or unevenly ordered sample) goes
    // to the radix selection, which is exact for any values but needs more passes.
    const std::vector<std::uint64_t> sample = sample_keys(values, by);
    std::vector<Bracket> brackets;
    std::vector<std::size_t> bracket_of;
    for (std::size_t rank : ranks) {
        Bracket b = bracket_for(rank, finite, sample);
        const auto same = std::find_if(brackets.begin(), brackets.end(),
                                       [&b](const Bracket& o) { return o.lo == b.lo && o.hi == b.hi; });
        bracket_of.push_back(static_cast<std::size_t>(same - brackets.begin()));
        if (same == brackets.end()) brackets.push_back(std::move(b));
    }
    count_against(values, by, brackets);

    std::vector<double> out(ranks.size());
    std::vector<std::size_t> missed, missed_at;
    for (std::size_t k = 0; k < ranks.size(); ++k) {
        if (const auto key = select_in(brackets[bracket_of[k]], ranks[k])) {
            out[k] = value_of_key(*key);
        } else {
            missed.push_back(ranks[k]);
            missed_at.push_back(k);
        }
    }
    const std::vector<double> found = radix_select(values, missed, by);
    for (std::size_t k = 0; k < missed.size(); ++k) out[missed_at[k]] = found[k];
    return out;
}

}  // namespace imp
