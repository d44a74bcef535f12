// simDavid's large arrays (huge_pages.h): large blocks come mapped,
// zeroed and 2 MiB aligned (where transparent huge pages can back them),
// small ones of the allocator from the heap, and a vector on it grows, copies and frees like any other
// (ASan and the leak checker watch these tests too).
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

#include "huge_pages.h"

namespace simdavid::testing {
namespace {

TEST(HugePageAllocator, BlocksOfTwoMiBAndMoreAreTwoMiBAlignedAndWritableToTheEnd) {
  HugePageAllocator<uint64_t> a;
  for (const size_t bytes : {kHugePage, kHugePage + 8, 5 * kHugePage - 8}) {
    const size_t n = bytes / sizeof(uint64_t);
    uint64_t* p = a.allocate(n);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(p) % kHugePage, 0u) << bytes << " bytes";
    p[0] = 1;
    p[n - 1] = 2;
    EXPECT_EQ(p[0] + p[n - 1], 3u);
    a.deallocate(p, n);
  }
}

TEST(HugePageAllocator, SmallBlocksComeFromTheHeap) {
  HugePageAllocator<double> a;
  double* p = a.allocate(16);
  p[15] = 0.5;
  EXPECT_EQ(p[15], 0.5);
  a.deallocate(p, 16);
}

TEST(HugePageAllocator, AVectorGrowsAcrossTheThresholdKeepingItsElements) {
  std::vector<uint32_t, HugePageAllocator<uint32_t>> v(1000);
  std::iota(v.begin(), v.end(), 0u);
  v.resize(3 * kHugePage / sizeof(uint32_t));  // from the heap to a mapping
  for (uint32_t i = 0; i < 1000; ++i) ASSERT_EQ(v[i], i);
  EXPECT_EQ(v.back(), 0u);
  std::vector<uint32_t, HugePageAllocator<uint32_t>> copy = v;
  EXPECT_EQ(copy, v);
  v.clear();
  v.shrink_to_fit();  // the mapping is given back, the copy keeps its own
  EXPECT_EQ(copy[999], 999u);
}

TEST(MapHuge, GivesZeroedMemoryEvenForLessThanAHugePage) {
  for (const size_t bytes : {size_t{1}, size_t{4096}, 3 * kHugePage}) {
    auto* p = static_cast<uint8_t*>(map_huge(bytes));
    EXPECT_EQ(reinterpret_cast<uintptr_t>(p) % kHugePage, 0u);
    EXPECT_EQ(p[0], 0);
    EXPECT_EQ(p[bytes - 1], 0);
    p[bytes - 1] = 7;
    unmap_huge(p, bytes);
  }
}

TEST(HugePageAllocator, AnImpossibleSizeIsRefused) {
  HugePageAllocator<uint64_t> a;
  EXPECT_THROW(static_cast<void>(a.allocate(SIZE_MAX / 4)), std::bad_array_new_length);
}

}  // namespace
}  // namespace simdavid::testing
