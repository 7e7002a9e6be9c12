// SPDX-License-Identifier: GPL-3.0-or-later
// The memory functions UMFPACK allocates through (structure/detail/sparse_lu_memory.h): a freed
// large block is reused, contents survive a growing realloc, calloc zeroes, the kept bytes stay
// within their budget, and two threads can allocate and free at once without mixing blocks.
#include "structure/detail/sparse_lu_memory.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <thread>
#include <vector>

namespace telltale::structure::detail {
namespace {

// Each test starts with nothing kept, whatever ran before it in this process.
class SparseLuMemory : public ::testing::Test {
 protected:
  void SetUp() override { sparse_lu_release_kept(); }
  void TearDown() override { sparse_lu_release_kept(); }
};

TEST_F(SparseLuMemory, AFreedLargeBlockIsReusedForTheNextRequestOfItsSize) {
  const std::size_t n = 3 * kKeptBlockMinBytes;
  void* a = sparse_lu_malloc(n);
  ASSERT_NE(a, nullptr);
  const std::size_t before = sparse_lu_kept_bytes();
  EXPECT_EQ(before, 0u);
  sparse_lu_free(a);
  EXPECT_EQ(sparse_lu_kept_bytes(), before + n);
  void* b = sparse_lu_malloc(n - 100);  // within the block's fill limit: the same block
  EXPECT_EQ(b, a);
  EXPECT_EQ(sparse_lu_kept_bytes(), before);
  // A request much smaller than every kept block does not take one (it would waste it).
  sparse_lu_free(b);
  void* small = sparse_lu_malloc(kKeptBlockMinBytes);
  EXPECT_NE(small, b);
  sparse_lu_free(small);
}

TEST_F(SparseLuMemory, SmallBlocksGoBackToTheCLibrary) {
  const std::size_t before = sparse_lu_kept_bytes();
  void* p = sparse_lu_malloc(4096);
  ASSERT_NE(p, nullptr);
  sparse_lu_free(p);
  EXPECT_EQ(sparse_lu_kept_bytes(), before);
}

TEST_F(SparseLuMemory, ReallocKeepsTheContentsAndCallocZeroes) {
  auto* p = static_cast<std::uint8_t*>(sparse_lu_calloc(1000, 8));
  ASSERT_NE(p, nullptr);
  for (int i = 0; i < 8000; ++i) ASSERT_EQ(p[i], 0) << i;
  for (int i = 0; i < 8000; ++i) p[i] = static_cast<std::uint8_t>(i * 7);
  auto* q = static_cast<std::uint8_t*>(sparse_lu_realloc(p, 5 * kKeptBlockMinBytes));
  ASSERT_NE(q, nullptr);
  for (int i = 0; i < 8000; ++i) ASSERT_EQ(q[i], static_cast<std::uint8_t>(i * 7)) << i;
  // Shrinking keeps the block (UMFPACK trims its workspace at the end of a factorisation).
  EXPECT_EQ(sparse_lu_realloc(q, 100), q);
  // A reused block is zeroed by calloc too, not handed over with the last user's contents.
  std::memset(q, 0xab, 5 * kKeptBlockMinBytes);
  sparse_lu_free(q);
  auto* z = static_cast<std::uint8_t*>(sparse_lu_calloc(5 * kKeptBlockMinBytes - 8, 1));
  ASSERT_NE(z, nullptr);
  for (std::size_t i = 0; i < 5 * kKeptBlockMinBytes - 8; i += 4099) ASSERT_EQ(z[i], 0) << i;
  sparse_lu_free(z);
}

TEST_F(SparseLuMemory, TheKeptBytesStayWithinTheirBudget) {
  const std::size_t n = kKeptBlocksMaxBytes / 4;
  std::vector<void*> blocks;
  for (int i = 0; i < 8; ++i) blocks.push_back(sparse_lu_malloc(n));
  for (void* b : blocks) sparse_lu_free(b);
  EXPECT_LE(sparse_lu_kept_bytes(), kKeptBlocksMaxBytes);
  EXPECT_GE(sparse_lu_kept_bytes(), 3 * n);  // most of them were kept (the rest freed)
}

TEST_F(SparseLuMemory, TwoThreadsNeverShareABlock) {
  auto work = [](std::uint8_t tag, bool* ok) {
    for (int round = 0; round < 200; ++round) {
      const std::size_t n = kKeptBlockMinBytes + static_cast<std::size_t>(round % 5) * 4096;
      auto* p = static_cast<std::uint8_t*>(sparse_lu_malloc(n));
      if (p == nullptr) {
        *ok = false;
        return;
      }
      std::memset(p, tag, n);
      std::this_thread::yield();
      for (std::size_t i = 0; i < n; i += 997)
        if (p[i] != tag) *ok = false;
      sparse_lu_free(p);
    }
  };
  bool ok1 = true, ok2 = true;
  std::thread t1(work, std::uint8_t{1}, &ok1), t2(work, std::uint8_t{2}, &ok2);
  t1.join();
  t2.join();
  EXPECT_TRUE(ok1);
  EXPECT_TRUE(ok2);
}

}  // namespace
}  // namespace telltale::structure::detail
