// A std::allocator that aligns every allocation to a cache line, for buffers that
// several threads write in disjoint parts (images, depth buffers): with 64-byte alignment,
// parts that start at multiples of 64 bytes never share a cache line.
#pragma once

#include <cstddef>
#include <new>

namespace rastrum {

inline constexpr std::size_t kCacheLine = 64;

// Storage for a buffer of `bytes`, aligned to a cache line. Buffers of a huge page (2 MiB)
// or more are aligned to one and offered to the kernel as transparent huge pages, where
// it has them: a 1024 x 1024 framebuffer's rows then need two TLB entries, not 2,048,
// which matters most under virtualisation, where each TLB miss walks two page tables.
// `free_buffer` takes the same size back.
void* allocate_buffer(std::size_t bytes);
void free_buffer(void* p, std::size_t bytes) noexcept;

template <class T>
struct CacheAlignedAllocator {
  using value_type = T;
  CacheAlignedAllocator() = default;
  template <class U>
  constexpr CacheAlignedAllocator(const CacheAlignedAllocator<U>&) noexcept {}  // NOLINT
  T* allocate(std::size_t n) { return static_cast<T*>(allocate_buffer(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { free_buffer(p, n * sizeof(T)); }
  template <class U>
  friend constexpr bool operator==(CacheAlignedAllocator, CacheAlignedAllocator<U>) {
    return true;
  }
};

}  // namespace rastrum
