// Tests of the large-block allocator's block sizes and of its allocations.
#include "velocity/huge_alloc.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

using namespace rotorlab::velocity;

// Issue 19: a request just below 1 MiB was rounded to 1 MiB by the 64 KiB rule and then aligned
// to 2 MiB by the size test, so aligned_alloc got a size that is not a multiple of its alignment
// (AddressSanitizer: FastSummation.CoincidentAndSingleParticleCellsStayFinite).
TEST(HugeAlloc, EveryBlockSizeIsAMultipleOfItsAlignment) {
  const std::size_t mib = std::size_t(1) << 20, k64 = std::size_t(64) << 10;
  for (std::size_t b : {k64, k64 + 1, mib - k64, mib - 8, mib - 1, mib, mib + 1, 2 * mib - 1, 2 * mib,
                        2 * mib + 1, 3 * mib + 5, std::size_t(1) << 31}) {
    const BlockShape s = block_shape(b);
    EXPECT_GE(s.bytes, b) << b;
    EXPECT_EQ(s.bytes % s.alignment, 0u) << b;
    EXPECT_EQ(s.alignment, b >= mib ? 2 * mib : 64u) << b;
  }
  EXPECT_EQ(block_shape(mib - 8).bytes, mib);
  EXPECT_EQ(block_shape(mib - 8).alignment, 64u);
  EXPECT_THROW(block_shape(std::numeric_limits<std::size_t>::max() - 10), std::bad_alloc);
}

TEST(HugeAlloc, FreshAndCachedBlocksAreAligned) {
  const std::size_t mib = std::size_t(1) << 20;
  for (std::size_t b : {mib - 8, mib, 3 * mib}) {
    void* p = large_block_allocate(b);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % block_shape(b).alignment, 0u) << b;
    static_cast<char*>(p)[b - 1] = 1;  // the whole request is usable
    large_block_free(p, b);
    void* q = large_block_allocate(b);  // from the cache now: aligned as well
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(q) % block_shape(b).alignment, 0u) << b;
    large_block_free(q, b);
  }
}
