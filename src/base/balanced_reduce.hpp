#pragma once
// Combining many values with a binary operation as a balanced tree: ((a b) (c d)),
// not (((a b) c) d). A union of a thousand shapes is then a field about ten
// operations deep, not a thousand, and a sum of numbers rounds less.

#include <cstddef>
#include <span>

namespace imp {

// `combine` over `items`, which must not be empty, pairing neighbours.
template <class T, class Combine>
T reduce_balanced(std::span<const T> items, const Combine& combine) {
    if (items.size() == 1) return items.front();
    const std::size_t half = items.size() / 2;
    return combine(reduce_balanced(items.first(half), combine), reduce_balanced(items.subspan(half), combine));
}

}  // namespace imp
