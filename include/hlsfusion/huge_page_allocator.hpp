#pragma once
// An allocator for the few large, randomly accessed buffers (the TSDF volume): blocks of 2 MiB or
// more are 2 MiB-aligned and, on Linux, advised as transparent huge pages before first touch.
//
// Why: the volume is 64 MiB at 256^3 and 512 MiB at 512^3, laid out x-major, so a voxel's z
// neighbours lie resolution^2 * 4 bytes apart (256 KiB or 1 MiB): every step of integrate's z
// walk and most of the raycast's trilinear samples land on another 4 KiB page, and the data TLB
// (a few thousand entries) covers only a few MiB of 4 KiB pages. With 2 MiB pages a 64 MiB
// volume is 32 TLB entries. Linux's default THP mode ("madvise" on Debian) gives huge pages only
// to ranges that ask for them, and only to 2 MiB-aligned ones. Results do not change: only
// where the bytes live.
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace hf {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr size_t kHugePage = size_t{2} << 20;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(size_t n) {
    if (n > static_cast<size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const size_t bytes = n * sizeof(T);
    if (bytes < kHugePage) return static_cast<T*>(::operator new(bytes));
    // aligned_alloc wants a multiple of the alignment; the tail of the last page stays unused.
    const size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    // Advice only: a kernel without THP (or with it off) returns an error, and 4 KiB pages it is.
    (void)madvise(p, rounded, MADV_HUGEPAGE);
#endif
    return static_cast<T*>(p);
  }

  void deallocate(T* p, size_t n) noexcept {
    if (n * sizeof(T) < kHugePage) {
      ::operator delete(p);
    } else {
      std::free(p);
    }
  }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept {
    return false;
  }
};

}  // namespace hf
