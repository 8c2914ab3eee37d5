#pragma once
// Memory mapped straight from the kernel in whole, aligned 2 MiB runs and marked for
// transparent huge pages. Where a fault on fresh memory is dear (a virtual machine
// pays for every one), a mesh's arrays of tens of MB cost more to fault in 4 KiB
// pages than to compute; in 2 MiB pages that cost all but vanishes. Where the kernel
// has no huge pages to give, the memory works the same in small pages.

#include <cstddef>
#include <memory_resource>

namespace imp {

inline constexpr std::size_t kHugePageSize = std::size_t{2} << 20;

// `bytes` rounded up to whole huge pages.
std::size_t huge_page_span(std::size_t bytes);

// A fresh, zeroed, huge-page-aligned mapping of huge_page_span(bytes) bytes. Throws
// std::bad_alloc when the kernel refuses.
void* map_huge_pages(std::size_t bytes);

// Returns a mapping from map_huge_pages with the same `bytes`.
void unmap_huge_pages(void* at, std::size_t bytes) noexcept;

// A memory resource over map_huge_pages, one mapping per allocation: the upstream of
// arenas whose blocks are large (alignments up to a huge page are honoured).
std::pmr::memory_resource* huge_page_resource() noexcept;

}  // namespace imp
