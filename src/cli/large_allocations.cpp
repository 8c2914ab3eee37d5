// The program's operator new: blocks of 1 MiB or more (a mesh's arrays, the export's
// buffers) are mapped in huge pages (mesh/huge_pages.hpp) instead of coming from
// malloc, which would fault them in 4 KiB at a time; smaller ones go to malloc as
// usual. Linked into the programs only, so libraries and tests keep the standard one.

#include <cstdlib>
#include <cstdint>
#include <mutex>
#include <new>
#include <unordered_map>

#include "mesh/huge_pages.hpp"

namespace {

constexpr std::size_t kLargeBlock = std::size_t{1} << 20;

// The mapped blocks and their sizes. Never destroyed: static destructors may still
// free blocks after it would be.
struct LargeBlocks {
    std::mutex mutex;
    std::unordered_map<void*, std::size_t> sizes;
};

LargeBlocks& large_blocks() {
    static LargeBlocks* blocks = new LargeBlocks;
    return *blocks;
}

void* allocate(std::size_t bytes) {
    if (bytes >= kLargeBlock) {
        void* at = imp::map_huge_pages(bytes);
        LargeBlocks& blocks = large_blocks();
        try {
            std::lock_guard lock(blocks.mutex);
            blocks.sizes.emplace(at, bytes);
        } catch (...) {
            imp::unmap_huge_pages(at, bytes);
            throw;
        }
        return at;
    }
    for (;;) {
        if (void* at = std::malloc(bytes == 0 ? 1 : bytes)) return at;
        std::new_handler handler = std::get_new_handler();
        if (!handler) throw std::bad_alloc();
        handler();
    }
}

void release(void* at) noexcept {
    if (!at) return;
    // Mapped blocks start on a huge page; malloc's blocks hardly ever do, and the
    // table tells the few that do apart.
    if ((reinterpret_cast<std::uintptr_t>(at) & (imp::kHugePageSize - 1)) == 0) {
        LargeBlocks& blocks = large_blocks();
        std::size_t bytes = 0;
        {
            std::lock_guard lock(blocks.mutex);
            auto found = blocks.sizes.find(at);
            if (found != blocks.sizes.end()) {
                bytes = found->second;
                blocks.sizes.erase(found);
            }
        }
        if (bytes > 0) {
            imp::unmap_huge_pages(at, bytes);
            return;
        }
    }
    std::free(at);
}

}  // namespace

void* operator new(std::size_t bytes) { return allocate(bytes); }
void* operator new[](std::size_t bytes) { return allocate(bytes); }
void operator delete(void* at) noexcept { release(at); }
void operator delete[](void* at) noexcept { release(at); }
void operator delete(void* at, std::size_t) noexcept { release(at); }
void operator delete[](void* at, std::size_t) noexcept { release(at); }
