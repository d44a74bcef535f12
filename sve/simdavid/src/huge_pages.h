// An allocator for simDavid's large per-draw arrays (the post-T&L vertices
// of a draw: 15 MB for 65536 vertices). Blocks of 2 MiB and more are
// mapped on their own, 2 MiB aligned, with transparent huge pages asked
// for: a fresh 4 KiB page costs a fault on first touch, and on the virtual
// machines this runs on a fault costs microseconds (perf: a third of a
// 10-frame lit_mesh replay was page faults). Smaller blocks, and kernels
// without transparent huge pages, get ordinary memory.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <new>

namespace simdavid {

inline constexpr size_t kHugePage = size_t{2} << 20;

template <typename T>
struct HugePageAllocator {
  using value_type = T;

  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  T* allocate(size_t n) {
    if (n > SIZE_MAX / sizeof(T)) throw std::bad_array_new_length();
    const size_t bytes = n * sizeof(T);
    if (bytes < kHugePage) return static_cast<T*>(::operator new(bytes));
    // One huge page more than asked, then the unaligned head and the tail
    // beyond the rounded size are given back.
    const size_t mapped = rounded(bytes) + kHugePage;
    void* p = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    const uintptr_t base = reinterpret_cast<uintptr_t>(p);
    const uintptr_t aligned = (base + kHugePage - 1) & ~(kHugePage - 1);
    if (aligned > base) munmap(p, aligned - base);
    const uintptr_t end = aligned + rounded(bytes);
    if (base + mapped > end) munmap(reinterpret_cast<void*>(end), base + mapped - end);
#ifdef MADV_HUGEPAGE
    madvise(reinterpret_cast<void*>(aligned), rounded(bytes), MADV_HUGEPAGE);  // advice: ignored where unsupported
#endif
    return reinterpret_cast<T*>(aligned);
  }

  void deallocate(T* p, size_t n) {
    const size_t bytes = n * sizeof(T);
    if (bytes < kHugePage)
      ::operator delete(p);
    else
      munmap(p, rounded(bytes));
  }

  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }

 private:
  static size_t rounded(size_t bytes) { return (bytes + kHugePage - 1) & ~(kHugePage - 1); }
};

}  // namespace simdavid
