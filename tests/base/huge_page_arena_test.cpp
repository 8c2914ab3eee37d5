// The mesher's per-thread arena (base/huge_pages.hpp): bump allocation over huge-page
// blocks that start at one huge page and double, honouring alignment, never moving what
// it handed out.

#include <cstdint>
#include <cstring>
#include <memory_resource>
#include <vector>

#include <gtest/gtest.h>

#include "base/huge_pages.hpp"

namespace imp {
namespace {

std::uintptr_t address(const void* at) { return reinterpret_cast<std::uintptr_t>(at); }

TEST(HugePageArena, SmallAllocationsShareTheFirstHugePage) {
    HugePageArena arena;
    void* first = arena.allocate(100, 8);
    EXPECT_EQ(address(first) % kHugePageSize, 0u);   // a fresh block starts on a huge page
    void* second = arena.allocate(100, 8);
    EXPECT_EQ(address(second), address(first) + 104);   // bumped, rounded up to the alignment
    void* aligned = arena.allocate(1, 64);
    EXPECT_EQ(address(aligned) % 64, 0u);
    EXPECT_LT(address(aligned) - address(first), kHugePageSize);
}

TEST(HugePageArena, BlocksDoubleAndLargeRequestsGetTheirOwn) {
    HugePageArena arena;
    // Filling the first block (one huge page) exactly, then one byte more, starts a
    // second of two huge pages.
    char* a = static_cast<char*>(arena.allocate(kHugePageSize, 1));
    char* b = static_cast<char*>(arena.allocate(1, 1));
    EXPECT_EQ(address(b) % kHugePageSize, 0u);
    char* c = static_cast<char*>(arena.allocate(2 * kHugePageSize - 1, 1));
    EXPECT_EQ(c, b + 1);   // the second block held 2 huge pages
    // A request larger than doubling gives gets a block of its own size.
    const std::size_t big = 9 * kHugePageSize + 5;
    char* d = static_cast<char*>(arena.allocate(big, 16));
    EXPECT_EQ(address(d) % kHugePageSize, 0u);
    // All of it is writable, zeroed memory, and writes stay where they were put.
    EXPECT_EQ(a[kHugePageSize - 1], 0);
    EXPECT_EQ(d[big - 1], 0);
    std::memset(a, 1, kHugePageSize);
    std::memset(c, 2, 2 * kHugePageSize - 1);
    std::memset(d, 3, big);
    EXPECT_EQ(a[0] + a[kHugePageSize - 1] + c[0] + d[big - 1], 1 + 1 + 2 + 3);
}

TEST(HugePageArena, BacksPolymorphicVectors) {
    HugePageArena arena;
    std::pmr::vector<std::uint32_t> values(&arena);
    for (std::uint32_t i = 0; i < 1'000'000; ++i) values.push_back(i);   // grows through several blocks
    std::uint64_t sum = 0;
    for (std::uint32_t v : values) sum += v;
    EXPECT_EQ(sum, std::uint64_t{999'999} * 1'000'000 / 2);
}

TEST(HugePageArena, ReleaseGivesBackEverythingAndStartsAgain) {
    HugePageArena arena;
    char* first = static_cast<char*>(arena.allocate(3 * kHugePageSize, 8));
    std::memset(first, 7, 3 * kHugePageSize);
    arena.release();
    // A fresh block, zeroed, at the start of a huge page; the arena works as new.
    char* again = static_cast<char*>(arena.allocate(100, 8));
    EXPECT_EQ(address(again) % kHugePageSize, 0u);
    EXPECT_EQ(again[0], 0);
    EXPECT_EQ(static_cast<char*>(arena.allocate(100, 8)), again + 104);
    arena.release();
    arena.release();   // twice is harmless
}

TEST(HugePageArena, RefusesAlignmentsPastAHugePage) {
    HugePageArena arena;
    EXPECT_THROW(static_cast<void>(arena.allocate(8, 2 * kHugePageSize)), std::bad_alloc);
}

}  // namespace
}  // namespace imp
