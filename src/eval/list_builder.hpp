#pragma once
// A vector value built one item at a time (comprehensions, range, map, `++`). Its
// storage is counted against the memory budget as it grows, before it is allocated,
// so that `range(1e12)` or a huge comprehension stops with the budget's error instead
// of exhausting memory.

#include <cstddef>
#include <vector>

#include "base/memory_budget.hpp"
#include "eval/value.hpp"

namespace imp {

class ListBuilder {
public:
    // Room for `expected` items, charged now (throws LimitExceeded past the budget).
    explicit ListBuilder(std::size_t expected = 0);

    void push(Value item);
    void append(const std::vector<Value>& items);
    std::size_t size() const { return items_.size(); }
    // The vector value; the builder is empty afterwards.
    Value finish();

private:
    void reserve(std::size_t count);

    std::vector<Value> items_;
    MemoryCharge charge_;   // the storage of items_, until the value takes it over
};

}  // namespace imp
