#pragma once
// Grid keys (edge_key, cell_key) -> values, by open addressing in one allocation (a
// node-based map would allocate per entry). Many threads may add at once, and look up
// once the adding is done. A slot keeps its key and value side by side, so that a
// probe costs one cache line. The weld's table comes from its numbering's huge pages:
// from the heap, its 4 KiB pages faulted in one by one were a third of the weld's time.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory_resource>
#include <optional>
#include <vector>

namespace imp {

template <class Value>
class KeyTable {
public:
    KeyTable(std::size_t expected, std::pmr::memory_resource& memory)
        : slots_(capacity_for(expected), &memory), mask_(slots_.size() - 1) {}

    // False, keeping the value it has, if the key is there already.
    bool add(std::uint64_t key, const Value& value) {
        const std::uint64_t stored = key + 1;
        for (std::size_t at = slot(key);; at = (at + 1) & mask_) {
            std::uint64_t seen = kEmpty;
            if (slots_[at].key.compare_exchange_strong(seen, stored, std::memory_order_relaxed)) {
                slots_[at].value = value;
                return true;
            }
            if (seen == stored) return false;
        }
    }

    std::optional<Value> find(std::uint64_t key) const {
        const std::uint64_t stored = key + 1;
        for (std::size_t at = slot(key);; at = (at + 1) & mask_) {
            const std::uint64_t seen = slots_[at].key.load(std::memory_order_relaxed);
            if (seen == stored) return slots_[at].value;
            if (seen == kEmpty) return std::nullopt;
        }
    }

    // Null where absent; valid until the table is added to.
    const Value* get(std::uint64_t key) const {
        const std::uint64_t stored = key + 1;
        for (std::size_t at = slot(key);; at = (at + 1) & mask_) {
            const std::uint64_t seen = slots_[at].key.load(std::memory_order_relaxed);
            if (seen == stored) return &slots_[at].value;
            if (seen == kEmpty) return nullptr;
        }
    }

private:
    // Keys are stored plus one, so that a zeroed slot is empty (grid keys take 62 bits).
    static constexpr std::uint64_t kEmpty = 0;
    struct Slot {
        std::atomic<std::uint64_t> key{kEmpty};
        Value value{};
    };
    static std::size_t capacity_for(std::size_t expected) {
        std::size_t capacity = 16;
        while (capacity < 2 * expected) capacity *= 2;
        return capacity;
    }
    std::size_t slot(std::uint64_t key) const {
        return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 20) & mask_;
    }
    std::pmr::vector<Slot> slots_;   // every slot empty
    std::size_t mask_;
};

}  // namespace imp
