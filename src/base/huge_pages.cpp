#include "base/huge_pages.hpp"

#include <algorithm>
#include <cstdint>
#include <new>

#include <sys/mman.h>

namespace imp {

std::size_t huge_page_span(std::size_t bytes) {
    return (std::max<std::size_t>(bytes, 1) + kHugePageSize - 1) / kHugePageSize * kHugePageSize;
}

void* map_huge_pages(std::size_t bytes) {
    if (bytes > SIZE_MAX - 2 * kHugePageSize) throw std::bad_alloc();
    const std::size_t span = huge_page_span(bytes);
    // mmap aligns to 4 KiB only: map one huge page more and trim both ends.
    void* raw = ::mmap(nullptr, span + kHugePageSize, PROT_READ | PROT_WRITE,
                       MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const auto start = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t aligned = (start + kHugePageSize - 1) & ~(kHugePageSize - 1);
    if (aligned > start) ::munmap(raw, aligned - start);
    const std::uintptr_t tail = aligned + span;
    const std::uintptr_t end = start + span + kHugePageSize;
    if (end > tail) ::munmap(reinterpret_cast<void*>(tail), end - tail);
    void* at = reinterpret_cast<void*>(aligned);
    // Only advice: without huge pages the mapping still works.
    ::madvise(at, span, MADV_HUGEPAGE);
    return at;
}

void unmap_huge_pages(void* at, std::size_t bytes) noexcept {
    if (at) ::munmap(at, huge_page_span(bytes));
}

HugePageArena::~HugePageArena() { release(); }

void HugePageArena::release() noexcept {
    for (const auto& [at, bytes] : blocks_) unmap_huge_pages(at, bytes);
    blocks_.clear();
    next_ = end_ = nullptr;
}

void* HugePageArena::do_allocate(std::size_t bytes, std::size_t alignment) {
    if (alignment > kHugePageSize) throw std::bad_alloc();
    const auto fits = [&] {
        const auto at = reinterpret_cast<std::uintptr_t>(next_);
        const std::uintptr_t aligned = (at + alignment - 1) & ~(std::uintptr_t{alignment} - 1);
        return next_ && aligned <= reinterpret_cast<std::uintptr_t>(end_) &&
               bytes <= reinterpret_cast<std::uintptr_t>(end_) - aligned;
    };
    if (!fits()) {
        const std::size_t previous = blocks_.empty() ? kHugePageSize / 2 : blocks_.back().second;
        const std::size_t size = huge_page_span(std::max(bytes, 2 * previous));
        blocks_.reserve(blocks_.size() + 1);   // so that a mapping is never left unrecorded
        void* block = map_huge_pages(size);
        blocks_.emplace_back(block, size);
        next_ = static_cast<char*>(block);
        end_ = next_ + size;
    }
    const auto at = reinterpret_cast<std::uintptr_t>(next_);
    char* aligned = next_ + (((at + alignment - 1) & ~(std::uintptr_t{alignment} - 1)) - at);
    next_ = aligned + bytes;
    return aligned;
}

}  // namespace imp
