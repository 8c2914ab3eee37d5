#pragma once
// Memory mapped straight from the kernel in whole, aligned 2 MiB runs and marked for
// transparent huge pages. Where a fault on fresh memory is dear (a virtual machine
// pays for every one), a mesh's arrays of tens of MB cost more to fault in 4 KiB
// pages than to compute; in 2 MiB pages that cost all but vanishes. Where the kernel
// has no huge pages to give, the memory works the same in small pages.

#include <cstddef>
#include <limits>
#include <memory>
#include <memory_resource>
#include <new>
#include <utility>
#include <vector>

namespace imp {

inline constexpr std::size_t kHugePageSize = std::size_t{2} << 20;

// `bytes` rounded up to whole huge pages.
std::size_t huge_page_span(std::size_t bytes);

// A fresh, zeroed, huge-page-aligned mapping of huge_page_span(bytes) bytes. Throws
// std::bad_alloc when the kernel refuses.
void* map_huge_pages(std::size_t bytes);

// Returns a mapping from map_huge_pages with the same `bytes`.
void unmap_huge_pages(void* at, std::size_t bytes) noexcept;

// A bump allocator over huge-page mappings, freed all together when it goes. Unlike
// std::pmr::monotonic_buffer_resource it keeps no header inside its blocks (that
// header sits at a block's end, so every block would fault in its last huge page as
// well as its first), so memory it hands out is the only memory it touches. Blocks
// start at one huge page and double. Not thread-safe: one per thread.
class HugePageArena final : public std::pmr::memory_resource {
public:
    HugePageArena() = default;
    HugePageArena(const HugePageArena&) = delete;
    HugePageArena& operator=(const HugePageArena&) = delete;
    ~HugePageArena() override;

    // Unmaps every block at once: what the arena handed out is gone, and the memory goes
    // back to the kernel, whose next faults take it (cheaply, being recently used).
    void release() noexcept;

private:
    void* do_allocate(std::size_t bytes, std::size_t alignment) override;
    void do_deallocate(void*, std::size_t, std::size_t) override {}   // all goes at once
    bool do_is_equal(const std::pmr::memory_resource& other) const noexcept override { return this == &other; }

    std::vector<std::pair<void*, std::size_t>> blocks_;   // mappings and their sizes
    char* next_ = nullptr;                                  // free space in the newest block
    char* end_ = nullptr;
};

// A standard allocator for the few arrays of many MB that are filled once (a mesh's
// arrays, the curvature at its vertices, a file encoded in memory): blocks of
// kLargeBlock bytes or more are mapped in huge pages, smaller ones come from operator
// new. Under the sanitizers every block
// comes from operator new, so that they see it.
inline constexpr std::size_t kLargeBlock = std::size_t{1} << 20;

template <class T>
struct HugePageAllocator {
    using value_type = T;

    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        if (n > std::numeric_limits<std::size_t>::max() / sizeof(T)) throw std::bad_array_new_length();
        if (mapped(n)) return static_cast<T*>(map_huge_pages(n * sizeof(T)));
        return std::allocator<T>().allocate(n);
    }
    void deallocate(T* at, std::size_t n) noexcept {
        if (mapped(n)) unmap_huge_pages(at, n * sizeof(T));
        else std::allocator<T>().deallocate(at, n);
    }

    friend bool operator==(const HugePageAllocator&, const HugePageAllocator&) noexcept { return true; }

private:
    static bool mapped(std::size_t n) {
#ifdef IMP_SANITIZED
        (void)n;
        return false;
#else
        return n * sizeof(T) >= kLargeBlock;
#endif
    }
};

// A vector whose storage is mapped in huge pages once it reaches kLargeBlock bytes.
template <class T>
using HugePageVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace imp
