// The programs' operator new (src/cli/large_allocations.cpp): large blocks come from
// huge-page mappings, small ones from malloc, and both free correctly.

#include <cstdint>
#include <memory>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "mesh/huge_pages.hpp"

namespace imp {
namespace {

bool on_huge_page(const void* at) {
    return reinterpret_cast<std::uintptr_t>(at) % kHugePageSize == 0;
}

TEST(LargeAllocations, LargeBlocksStartOnAHugePage) {
    std::vector<float> big(std::size_t{3} << 20);   // 12 MiB
    EXPECT_TRUE(on_huge_page(big.data()));
    EXPECT_EQ(big[0], 0.0f);
    EXPECT_EQ(big.back(), 0.0f);
    std::iota(big.begin(), big.end(), 0.0f);
    EXPECT_EQ(big[12345], 12345.0f);
}

TEST(LargeAllocations, SmallBlocksComeFromMalloc) {
    auto small = std::make_unique<char[]>(1000);
    small[999] = 'x';
    EXPECT_EQ(small[999], 'x');
    std::vector<int> few(100, 7);
    EXPECT_EQ(std::accumulate(few.begin(), few.end(), 0), 700);
}

TEST(LargeAllocations, GrowingVectorsKeepTheirContents) {
    // Crosses the 1 MiB line several times, each growth moving to a new mapping and
    // freeing the old one.
    std::vector<std::uint32_t> v;
    for (std::uint32_t i = 0; i < (std::uint32_t{1} << 22); ++i) v.push_back(i * 3u);
    EXPECT_TRUE(on_huge_page(v.data()));
    for (std::uint32_t i = 0; i < v.size(); i += 4099) ASSERT_EQ(v[i], i * 3u);
    v.clear();
    v.shrink_to_fit();
    EXPECT_EQ(v.capacity(), 0u);
}

TEST(LargeAllocations, ArraysAndManyBlocksFreeCleanly) {
    for (int round = 0; round < 50; ++round) {
        std::unique_ptr<double[]> a(new double[std::size_t{1} << 18]);   // 2 MiB exactly
        std::unique_ptr<double[]> b(new double[(std::size_t{1} << 17) + 1]);
        a[0] = round;
        b[(std::size_t{1} << 17)] = round;
        EXPECT_TRUE(on_huge_page(a.get()));
        EXPECT_TRUE(on_huge_page(b.get()));
        EXPECT_EQ(a[0] + b[std::size_t{1} << 17], 2.0 * round);
    }
}

TEST(HugePages, MappingsAreAlignedAndZeroed) {
    void* at = map_huge_pages(5000);
    EXPECT_TRUE(on_huge_page(at));
    EXPECT_EQ(static_cast<unsigned char*>(at)[4999], 0);
    unmap_huge_pages(at, 5000);
    EXPECT_EQ(huge_page_span(1), kHugePageSize);
    EXPECT_EQ(huge_page_span(kHugePageSize), kHugePageSize);
    EXPECT_EQ(huge_page_span(kHugePageSize + 1), 2 * kHugePageSize);
}

}  // namespace
}  // namespace imp
