#include "eval/list_builder.hpp"

#include <algorithm>
#include <limits>

namespace imp {

namespace {

constexpr std::size_t kFirstRoom = 8;

}  // namespace

ListBuilder::ListBuilder(std::size_t expected) { reserve(expected); }

void ListBuilder::reserve(std::size_t count) {
    if (count <= items_.capacity()) return;
    // A count whose bytes do not fit in a size_t asks for the most there is.
    constexpr std::size_t kMostItems = std::numeric_limits<std::size_t>::max() / sizeof(Value);
    const std::size_t bytes = count > kMostItems ? std::numeric_limits<std::size_t>::max() : count * sizeof(Value);
    const std::size_t more = bytes - items_.capacity() * sizeof(Value);
    charge_.add(more);
    items_.reserve(count);
}

void ListBuilder::push(Value item) {
    if (items_.size() == items_.capacity()) reserve(std::max(kFirstRoom, 2 * items_.capacity()));
    items_.push_back(std::move(item));
}

void ListBuilder::append(const std::vector<Value>& items) {
    if (items_.size() + items.size() > items_.capacity())
        reserve(std::max(items_.size() + items.size(), 2 * items_.capacity()));
    items_.insert(items_.end(), items.begin(), items.end());
}

Value ListBuilder::finish() {
    // The vector's payload charges its own storage; this charge ends first, so that
    // the same bytes are never counted twice.
    { MemoryCharge done = std::move(charge_); }
    return Value::vector(std::move(items_));
}

}  // namespace imp
