#pragma once
// The memory a script holds — its tokens and syntax tree while it is read, then its
// string and vector values — counted as it is made and freed, and the budget it may
// not pass. A runaway script (a string doubled over and over, a literal of ten million
// items) stops with an error naming the place that asked for more, long before the
// system runs out of memory. Also the deepest nesting a vector may have, so that
// printing, comparing and freeing one never recurse without bound.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace imp {

inline constexpr std::size_t kDefaultMaxMemory = 2000000000;   // 2 GB
inline constexpr std::uint32_t kMaxVectorNesting = 10000;

// Something could not be made within a limit. It carries no place: the stage that
// caught it reports it where it was working.
class LimitExceeded : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Bytes counted as held now.
std::size_t memory_in_use();
// The budget; unlimited until a MemoryBudget sets one.
std::size_t memory_budget();

// Counts `bytes` more, or throws LimitExceeded (counting nothing) when that would
// pass the budget.
void charge_memory(std::size_t bytes);
void release_memory(std::size_t bytes);
// Throws LimitExceeded if `bytes` more would pass the budget (before making something
// large, so that it is never allocated).
void check_memory_room(std::size_t bytes);

// The heap storage a string holds besides itself (short strings live inside).
inline std::size_t heap_bytes(const std::string& s) { return s.capacity() > 15 ? s.capacity() + 1 : 0; }

// "1.5 GB", "512 MB", "300 kB", "12 bytes".
std::string format_bytes(double bytes);

// Bytes charged while it lives, released with it.
class MemoryCharge {
public:
    MemoryCharge() = default;
    ~MemoryCharge() { release_memory(bytes_); }
    MemoryCharge(MemoryCharge&& other) noexcept : bytes_(other.bytes_) { other.bytes_ = 0; }
    MemoryCharge& operator=(MemoryCharge&& other) noexcept {
        std::swap(bytes_, other.bytes_);
        return *this;
    }
    MemoryCharge(const MemoryCharge&) = delete;
    MemoryCharge& operator=(const MemoryCharge&) = delete;

    // Charges `bytes` more (or throws, charging nothing).
    void add(std::size_t bytes) {
        charge_memory(bytes);
        bytes_ += bytes;
    }
    std::size_t bytes() const { return bytes_; }

private:
    std::size_t bytes_ = 0;
};

// Sets the budget while it lives (the outermost run of an interpreter).
class MemoryBudget {
public:
    explicit MemoryBudget(std::size_t max_bytes);
    ~MemoryBudget();
    MemoryBudget(const MemoryBudget&) = delete;
    MemoryBudget& operator=(const MemoryBudget&) = delete;

private:
    std::size_t saved_;
};

}  // namespace imp
