#include "rastrum/core/aligned_allocator.hpp"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace rastrum {

namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;

std::align_val_t alignment_for(std::size_t bytes) {
  return std::align_val_t(bytes >= kHugePage ? kHugePage : kCacheLine);
}

}  // namespace

void* allocate_buffer(std::size_t bytes) {
  void* p = ::operator new(bytes, alignment_for(bytes));
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // Advice only: where the kernel has no transparent huge pages, the call fails and the
  // buffer keeps small pages.
  if (bytes >= kHugePage) madvise(p, bytes / kHugePage * kHugePage, MADV_HUGEPAGE);
#endif
  return p;
}

void free_buffer(void* p, std::size_t bytes) noexcept {
  ::operator delete(p, alignment_for(bytes));
}

}  // namespace rastrum
