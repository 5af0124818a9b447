// velocity/huge_alloc.cpp — the large-block cache behind HugePageAllocator (see the header).
#include "velocity/huge_alloc.hpp"

#include <cstdlib>
#include <limits>
#include <mutex>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace rotorlab::velocity {

namespace {

constexpr std::size_t kHuge = std::size_t(2) << 20;
constexpr std::size_t kCacheBytes = std::size_t(3) << 30;  // 3 GiB of the machine's 24

struct Block {
  void* p;
  std::size_t bytes;  // rounded size
};

struct Cache {
  std::mutex mutex;
  std::vector<Block> free;
  std::size_t total = 0;
  ~Cache() {
    for (const Block& b : free) std::free(b.p);
  }
};

Cache& cache() {
  static Cache c;
  return c;
}

std::size_t rounded(std::size_t bytes) { return block_shape(bytes).bytes; }

}  // namespace

BlockShape block_shape(std::size_t bytes) {
  const bool huge = bytes >= (std::size_t(1) << 20);
  const std::size_t unit = huge ? kHuge : (std::size_t(64) << 10);
  if (bytes > std::numeric_limits<std::size_t>::max() - unit) throw std::bad_alloc();
  return {(bytes + unit - 1) / unit * unit, huge ? kHuge : std::size_t(64)};
}

void* large_block_allocate(std::size_t bytes) {
  const BlockShape shape = block_shape(bytes);
  const std::size_t size = shape.bytes;
  {
    Cache& c = cache();
    const std::lock_guard<std::mutex> lock(c.mutex);
    std::size_t best = c.free.size();
    for (std::size_t i = 0; i < c.free.size(); ++i)
      if (c.free[i].bytes >= size && c.free[i].bytes <= 2 * size &&
          (best == c.free.size() || c.free[i].bytes < c.free[best].bytes))
        best = i;
    if (best < c.free.size()) {
      void* p = c.free[best].p;
      c.total -= c.free[best].bytes;
      c.free.erase(c.free.begin() + static_cast<std::ptrdiff_t>(best));
      return p;
    }
  }
  void* p = std::aligned_alloc(shape.alignment, size);
  if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (shape.alignment == kHuge) madvise(p, size, MADV_HUGEPAGE);
#endif
  return p;
}

void large_block_free(void* p, std::size_t bytes) noexcept {
  if (p == nullptr) return;
  const std::size_t size = rounded(bytes);
  Cache& c = cache();
  const std::lock_guard<std::mutex> lock(c.mutex);
  // Oldest blocks leave first when the cache is full.
  while (!c.free.empty() && c.total + size > kCacheBytes) {
    std::free(c.free.front().p);
    c.total -= c.free.front().bytes;
    c.free.erase(c.free.begin());
  }
  if (size > kCacheBytes) {
    std::free(p);
    return;
  }
  try {
    c.free.push_back({p, size});
    c.total += size;
  } catch (...) {
    std::free(p);
  }
}

}  // namespace rotorlab::velocity
