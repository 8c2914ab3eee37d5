#pragma once
// The memory that string and vector values hold, counted as they are made and freed,
// and the budget they may not pass. A runaway script (a string doubled over and over)
// stops with an error naming the expression that asked for more, long before the
// system runs out of memory. Also the deepest nesting a vector may have, so that
// printing, comparing and freeing one never recurse without bound.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace imp {

inline constexpr std::size_t kDefaultMaxMemory = 2000000000;   // 2 GB
inline constexpr std::uint32_t kMaxVectorNesting = 10000;

// A value could not be made within a limit. It carries no place: the interpreter
// reports it at the expression being evaluated.
class LimitExceeded : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Bytes held by the string and vector values alive now.
std::size_t value_bytes_in_use();
// The budget; unlimited until a ValueBudget sets one.
std::size_t value_byte_budget();

// Counts `bytes` more, or throws LimitExceeded (counting nothing) when that would
// pass the budget.
void charge_value_bytes(std::size_t bytes);
void release_value_bytes(std::size_t bytes);
// Throws LimitExceeded if `bytes` more would pass the budget (before making a large
// value, so that it is never allocated).
void check_value_room(std::size_t bytes);

// "1.5 GB", "512 MB", "300 kB", "12 bytes".
std::string format_bytes(double bytes);

// Sets the budget while it lives (the outermost run of an interpreter).
class ValueBudget {
public:
    explicit ValueBudget(std::size_t max_bytes);
    ~ValueBudget();
    ValueBudget(const ValueBudget&) = delete;
    ValueBudget& operator=(const ValueBudget&) = delete;

private:
    std::size_t saved_;
};

}  // namespace imp
