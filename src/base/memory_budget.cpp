#include "base/memory_budget.hpp"

#include <atomic>
#include <limits>

#include <fmt/format.h>

namespace imp {

namespace {

std::atomic<std::size_t> in_use{0};
std::atomic<std::size_t> budget{std::numeric_limits<std::size_t>::max()};

[[noreturn]] void over_budget(std::size_t wanted) {
    throw LimitExceeded(fmt::format(
        "out of memory budget: the script holds {} and asks for {} more, past the limit of {} "
        "(raise it with --max-memory or IMP_MAX_MEMORY)",
        format_bytes(static_cast<double>(in_use.load(std::memory_order_relaxed))),
        format_bytes(static_cast<double>(wanted)),
        format_bytes(static_cast<double>(budget.load(std::memory_order_relaxed)))));
}

}  // namespace

std::size_t memory_in_use() { return in_use.load(std::memory_order_relaxed); }

std::size_t memory_budget() { return budget.load(std::memory_order_relaxed); }

void check_memory_room(std::size_t bytes) {
    std::size_t limit = budget.load(std::memory_order_relaxed);
    std::size_t used = in_use.load(std::memory_order_relaxed);
    if (bytes > limit || used > limit - bytes) over_budget(bytes);
}

void charge_memory(std::size_t bytes) {
    std::size_t limit = budget.load(std::memory_order_relaxed);
    std::size_t used = in_use.fetch_add(bytes, std::memory_order_relaxed);
    if (bytes > limit || used > limit - bytes) {
        in_use.fetch_sub(bytes, std::memory_order_relaxed);
        over_budget(bytes);
    }
}

void release_memory(std::size_t bytes) { in_use.fetch_sub(bytes, std::memory_order_relaxed); }

std::string format_bytes(double bytes) {
    if (bytes >= 1e15) return fmt::format("{:.3g} PB", bytes / 1e15);
    if (bytes >= 1e12) return fmt::format("{:.3g} TB", bytes / 1e12);
    if (bytes >= 1e9) return fmt::format("{:.3g} GB", bytes / 1e9);
    if (bytes >= 1e6) return fmt::format("{:.3g} MB", bytes / 1e6);
    if (bytes >= 1e3) return fmt::format("{:.3g} kB", bytes / 1e3);
    return fmt::format("{} bytes", bytes);
}

MemoryBudget::MemoryBudget(std::size_t max_bytes) : saved_(budget.exchange(max_bytes)) {}

MemoryBudget::~MemoryBudget() { budget.store(saved_); }

}  // namespace imp
