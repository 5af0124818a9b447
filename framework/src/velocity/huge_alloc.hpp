// velocity/huge_alloc.hpp — an allocator for the FMM's large arrays: huge pages and block reuse (private).
//
// The FMM allocates tens to hundreds of MB per build (multipoles, sorted sources) and per evaluation
// (velocities). Fresh memory is expensive on virtual machines: measured here, the kernel zero-fills new
// pages at about 1.2 GB/s, and 4 KiB faults made 56 ms of a 150 ms build at N = 1e5. So:
//  - blocks of at least 64 KiB go through a cache (below); those of at least 1 MiB are aligned to
//    2 MiB and advised MADV_HUGEPAGE (Linux), so that they fault in 2 MiB pages;
//  - freed blocks of at least 64 KiB are kept in a process-wide cache (at most kCacheBytes in all) and handed out
//    again to requests of 50–100 % of their size, so that a time-stepping solver that rebuilds its
//    FMM every step with similar sizes reuses warm memory instead of faulting it in again;
//  - smaller blocks use operator new, aligned to 64 bytes (one cache line, one AVX-512 vector) so that
//    SIMD rows never straddle lines.
// resize() without a value default-initialises: trivial types (coordinates, multipoles, indices) are
// left unwritten, as every user fills what it sized (the serial value-initialisation had been ~3 ms of
// a 140 ms build + evaluation at N = 1e5: 35 MB of memset on one thread). resize(n, v), assign and
// the fill constructor still write their value.
#pragma once
#include <rotorlab/export.hpp>

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace rotorlab::velocity {

/// Size and alignment of the block that serves a request of `bytes` (at least 64 KiB): from 1 MiB
/// up, a multiple of 2 MiB aligned to 2 MiB; below, a multiple of 64 KiB aligned to 64 bytes. The
/// size is always a multiple of the alignment, as aligned_alloc requires. Throws std::bad_alloc
/// when the rounded size does not fit size_t.
struct BlockShape {
  std::size_t bytes, alignment;
};
ROTORLAB_API BlockShape block_shape(std::size_t bytes);
/// Large-block allocation with huge pages and the reuse cache (thread-safe).
ROTORLAB_API void* large_block_allocate(std::size_t bytes);
ROTORLAB_API void large_block_free(void* p, std::size_t bytes) noexcept;

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kThreshold = std::size_t(64) << 10;
  HugePageAllocator() noexcept = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kThreshold) return static_cast<T*>(::operator new(bytes, std::align_val_t(64)));
    return static_cast<T*>(large_block_allocate(bytes));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kThreshold)
      ::operator delete(p, std::align_val_t(64));
    else
      large_block_free(p, bytes);
  }
  /// Default-initialisation for resize(n) (no zeroing of trivial types).
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept { return false; }
};

template <class T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace rotorlab::velocity
