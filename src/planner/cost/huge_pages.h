#pragma once
/// Memory for large buffers that are filled once right after allocation (the split sums' FFT
/// buffers): aligned to 2 MB and advised for transparent huge pages, so that first touch faults
/// once per 2 MB instead of once per 4 kB page. On this project's machines (virtual, THP on
/// request) the small-page faults were most of a 125,000-threat field's grid time (683 ms of
/// threat sums, 166 ms with huge pages). Small buffers take the ordinary allocator's path.
/// Not for buffers read at random afterwards: the sums' interpolation grid on huge pages made
/// the edge costs a quarter slower (measured, and not kept).
#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>

namespace uav::planner {

/// `bytes` of memory, at least 64-byte aligned (FFTW's SIMD needs 16); free it with std::free.
inline void* hugePageAlloc(size_t bytes) {
  constexpr size_t kHuge = size_t{2} << 20;
  const size_t align = bytes >= 2 * kHuge ? kHuge : 64;
  void* p = nullptr;
  if (posix_memalign(&p, align, bytes == 0 ? 1 : bytes) != 0 || p == nullptr)
    throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  if (align == kHuge) madvise(p, bytes - bytes % kHuge, MADV_HUGEPAGE);  // advice: may be ignored
#endif
  return p;
}

}  // namespace uav::planner
