#include "export/radix_select.hpp"

#include <algorithm>
#include <cstdint>

#include <tbb/combinable.h>

#include "export/finite_keys.hpp"

namespace imp {

namespace {

constexpr int kDigitBits = 11;                        // 2048 buckets: a histogram stays in cache
constexpr std::size_t kFewEnoughToCollect = 4096;

// One rank being looked for: the leading bits of its key found so far, and its rank
// among the finite values whose keys begin with them.
struct Search {
    std::uint64_t prefix = 0;
    std::size_t rank = 0;
    std::size_t size = 0;   // how many values begin with the prefix
};

// One pass: for each prefix, how many finite values have each next digit after it.
// The counts of prefix h are counts[h * buckets + digit].
struct DigitPass {
    std::uint64_t leading_mask;   // the bits the prefixes fix
    int shift;                    // where the digit starts
    std::size_t buckets;          // 2^(the digit's width)
};

std::vector<std::size_t> digit_counts(std::span<const double> values, OrderBy by,
                                      std::span<const std::uint64_t> prefixes, const DigitPass& pass) {
    const std::size_t size = prefixes.size() * pass.buckets;
    tbb::combinable<std::vector<std::size_t>> local([size] { return std::vector<std::size_t>(size, 0); });
    for_each_finite_key(values, by, local, [&](std::vector<std::size_t>& counts, std::uint64_t key) {
        const std::size_t digit = (key >> pass.shift) & (pass.buckets - 1);
        for (std::size_t h = 0; h < prefixes.size(); ++h) {
            if ((key & pass.leading_mask) == prefixes[h]) ++counts[h * pass.buckets + digit];
        }
    });
    std::vector<std::size_t> total(size, 0);
    local.combine_each([&total](const std::vector<std::size_t>& counts) {
        for (std::size_t k = 0; k < counts.size(); ++k) total[k] += counts[k];
    });
    return total;
}

// The keys of the finite values that begin with each prefix (the mask says how many
// bits they fix), in no particular order.
std::vector<std::vector<std::uint64_t>> keys_with_prefixes(std::span<const double> values, OrderBy by,
                                                           std::span<const std::uint64_t> prefixes,
                                                           std::uint64_t leading_mask) {
    using Found = std::vector<std::vector<std::uint64_t>>;
    tbb::combinable<Found> local([&prefixes] { return Found(prefixes.size()); });
    for_each_finite_key(values, by, local, [&](Found& found, std::uint64_t key) {
        for (std::size_t h = 0; h < prefixes.size(); ++h) {
            if ((key & leading_mask) == prefixes[h]) found[h].push_back(key);
        }
    });
    Found all(prefixes.size());
    local.combine_each([&all](const Found& found) {
        for (std::size_t h = 0; h < found.size(); ++h) all[h].insert(all[h].end(), found[h].begin(), found[h].end());
    });
    return all;
}

std::size_t index_of(std::span<const std::uint64_t> prefixes, std::uint64_t prefix) {
    return static_cast<std::size_t>(std::find(prefixes.begin(), prefixes.end(), prefix) - prefixes.begin());
}

std::vector<std::uint64_t> distinct_prefixes(std::span<const Search> searches) {
    std::vector<std::uint64_t> prefixes;
    for (const Search& s : searches) {
        if (index_of(prefixes, s.prefix) == prefixes.size()) prefixes.push_back(s.prefix);
    }
    return prefixes;
}

}  // namespace

std::vector<double> radix_select(std::span<const double> values, std::span<const std::size_t> ranks, OrderBy by) {
    std::vector<Search> searches;
    for (std::size_t rank : ranks) searches.push_back({0, rank});
    if (searches.empty()) return {};
    // Digit by digit from the top: each pass counts the next digit of the keys that
    // begin with a search's prefix, and the search goes on into the bucket that holds
    // its rank (searches with the same prefix share the counts). Once few values are
    // left in the searches' buckets, one more pass collects them, and each search
    // selects its rank among its own.
    int known = 0;
    while (known < 64) {
        const int width = std::min(kDigitBits, 64 - known);
        const DigitPass pass{known == 0 ? 0 : ~std::uint64_t{0} << (64 - known), 64 - known - width,
                             std::size_t{1} << width};
        const std::vector<std::uint64_t> prefixes = distinct_prefixes(searches);
        const std::vector<std::size_t> counts = digit_counts(values, by, prefixes, pass);
        for (Search& s : searches) {
            const std::size_t* count = counts.data() + index_of(prefixes, s.prefix) * pass.buckets;
            std::uint64_t digit = 0;
            while (s.rank >= count[digit]) s.rank -= count[digit++];   // the rank lies in some bucket
            s.prefix |= digit << pass.shift;
            s.size = count[digit];
        }
        known += width;
        std::size_t left = 0;
        for (const Search& s : searches) left += s.size;
        if (left <= kFewEnoughToCollect) break;
    }
    if (known < 64) {
        const std::vector<std::uint64_t> prefixes = distinct_prefixes(searches);
        std::vector<std::vector<std::uint64_t>> keys =
            keys_with_prefixes(values, by, prefixes, ~std::uint64_t{0} << (64 - known));
        for (Search& s : searches) {
            std::vector<std::uint64_t>& own = keys[index_of(prefixes, s.prefix)];
            const auto at = own.begin() + static_cast<std::ptrdiff_t>(s.rank);
            std::nth_element(own.begin(), at, own.end());
            s.prefix = *at;
        }
    }
    std::vector<double> out;
    out.reserve(searches.size());
    for (const Search& s : searches) out.push_back(value_of_key(s.prefix));
    return out;
}

}  // namespace imp
