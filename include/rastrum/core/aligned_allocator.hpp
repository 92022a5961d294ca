// A std::allocator that aligns every allocation to a cache line, for buffers that
// several threads write in disjoint parts (images, depth buffers): with 64-byte alignment,
// parts that start at multiples of 64 bytes never share a cache line.
#pragma once

#include <cstddef>
#include <new>

namespace rastrum {

inline constexpr std::size_t kCacheLine = 64;

template <class T>
struct CacheAlignedAllocator {
  using value_type = T;
  CacheAlignedAllocator() = default;
  template <class U>
  constexpr CacheAlignedAllocator(const CacheAlignedAllocator<U>&) noexcept {}  // NOLINT
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(kCacheLine)));
  }
  void deallocate(T* p, std::size_t) noexcept {
    ::operator delete(p, std::align_val_t(kCacheLine));
  }
  template <class U>
  friend constexpr bool operator==(CacheAlignedAllocator, CacheAlignedAllocator<U>) {
    return true;
  }
};

}  // namespace rastrum
