// HugePageAllocator (base/huge_pages.hpp): arrays of kLargeBlock bytes or more are
// mapped in huge pages, smaller ones come from operator new, and both free correctly
// as vectors grow and go.

#include <cstdint>
#include <limits>
#include <new>
#include <numeric>

#include <gtest/gtest.h>

#include "base/huge_pages.hpp"

namespace imp {
namespace {

bool on_huge_page(const void* at) { return reinterpret_cast<std::uintptr_t>(at) % kHugePageSize == 0; }

#ifdef IMP_SANITIZED
constexpr bool kMapped = false;   // the sanitizers see every block from operator new
#else
constexpr bool kMapped = true;
#endif

TEST(HugePageAllocator, LargeArraysStartOnAHugePage) {
    HugePageVector<float> big(std::size_t{3} << 20);   // 12 MiB
    EXPECT_EQ(on_huge_page(big.data()), kMapped);
    EXPECT_EQ(big[0], 0.0f);
    EXPECT_EQ(big.back(), 0.0f);
    std::iota(big.begin(), big.end(), 0.0f);
    EXPECT_EQ(big[12345], 12345.0f);
}

TEST(HugePageAllocator, SmallArraysComeFromOperatorNew) {
    HugePageVector<int> few(100, 7);
    EXPECT_FALSE(on_huge_page(few.data()));
    EXPECT_EQ(std::accumulate(few.begin(), few.end(), 0), 700);
}

TEST(HugePageAllocator, GrowingVectorsKeepTheirContents) {
    // Crosses kLargeBlock, each growth past it moving to a new mapping and freeing the
    // old one (the block before it from operator new).
    HugePageVector<std::uint32_t> v;
    for (std::uint32_t i = 0; i < (std::uint32_t{1} << 22); ++i) v.push_back(i * 3u);
    EXPECT_EQ(on_huge_page(v.data()), kMapped);
    for (std::uint32_t i = 0; i < v.size(); i += 4099) ASSERT_EQ(v[i], i * 3u);
    v.clear();
    v.shrink_to_fit();
    EXPECT_EQ(v.capacity(), 0u);
}

TEST(HugePageAllocator, ManyArraysFreeCleanly) {
    for (int round = 0; round < 50; ++round) {
        HugePageVector<double> a(std::size_t{1} << 18);               // 2 MiB exactly
        HugePageVector<double> b((std::size_t{1} << 17) + 1);         // just over 1 MiB
        HugePageVector<double> c(kLargeBlock / sizeof(double) - 1);   // just under
        a[0] = round;
        b.back() = round;
        EXPECT_EQ(on_huge_page(a.data()), kMapped);
        EXPECT_EQ(on_huge_page(b.data()), kMapped);
        EXPECT_FALSE(on_huge_page(c.data()));
        EXPECT_EQ(a[0] + b.back(), 2.0 * round);
    }
}

TEST(HugePageAllocator, RefusesAnArrayPastTheAddressSpace) {
    HugePageAllocator<double> allocator;
    EXPECT_THROW((void)allocator.allocate(std::numeric_limits<std::size_t>::max() / 4), std::bad_array_new_length);
}

}  // namespace
}  // namespace imp
