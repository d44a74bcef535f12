// Memory for simDavid's large arrays (graphics memory, a draw's post-T&L
// vertices: 15 MB for 65536 vertices, its index order): mapped on its own,
// 2 MiB aligned, with transparent huge pages asked for. A fresh 4 KiB page
// costs a fault on first touch, and on the virtual machines this runs on a
// fault costs microseconds (perf: a third of a 10-frame lit_mesh replay was
// page faults). Blocks under 2 MiB, and kernels without transparent huge
// pages, get ordinary memory.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <new>

namespace simdavid {

inline constexpr size_t kHugePage = size_t{2} << 20;

// `bytes` (> 0) of fresh zeroed memory on a mapping of its own, 2 MiB
// aligned, huge pages asked for; throws std::bad_alloc. Pages are only
// backed when first touched.
inline void* map_huge(size_t bytes) {
  const size_t size = (bytes + kHugePage - 1) & ~(kHugePage - 1);
  if (size < bytes) throw std::bad_alloc();
  // One huge page more than asked, then the unaligned head and the tail
  // beyond `size` are given back.
  const size_t mapped = size + kHugePage;
  void* p = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  const uintptr_t base = reinterpret_cast<uintptr_t>(p);
  const uintptr_t aligned = (base + kHugePage - 1) & ~(kHugePage - 1);
  if (aligned > base) munmap(p, aligned - base);
  const uintptr_t end = aligned + size;
  if (base + mapped > end) munmap(reinterpret_cast<void*>(end), base + mapped - end);
#ifdef MADV_HUGEPAGE
  madvise(reinterpret_cast<void*>(aligned), size, MADV_HUGEPAGE);  // advice: ignored where unsupported
#endif
  return reinterpret_cast<void*>(aligned);
}

// Gives back what map_huge(bytes) returned.
inline void unmap_huge(void* p, size_t bytes) { munmap(p, (bytes + kHugePage - 1) & ~(kHugePage - 1)); }

template <typename T>
struct HugePageAllocator {
  using value_type = T;

  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  T* allocate(size_t n) {
    if (n > SIZE_MAX / sizeof(T)) throw std::bad_array_new_length();
    const size_t bytes = n * sizeof(T);
    return static_cast<T*>(bytes < kHugePage ? ::operator new(bytes) : map_huge(bytes));
  }

  void deallocate(T* p, size_t n) {
    const size_t bytes = n * sizeof(T);
    if (bytes < kHugePage)
      ::operator delete(p);
    else
      unmap_huge(p, bytes);
  }

  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

}  // namespace simdavid
