#include <algorithm>
#include <cstdint>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#include "render3d/raster3d_p.hpp"

namespace rastrum::render3d::detail {

namespace {

void fill_generic(std::uint32_t* words, std::size_t count, std::uint32_t value) {
  std::fill_n(words, count, value);
}

#if defined(__x86_64__) && defined(__GNUC__)
// Whole 64-byte stores from the first aligned line on: measured about twice as fast as the
// compiler's 16-byte loop on a buffer that stays in cache.
[[gnu::target("avx512f")]] void fill_avx512(std::uint32_t* words, std::size_t count,
                                            std::uint32_t value) {
  const __m512i v = _mm512_set1_epi32(std::int32_t(value));
  const std::size_t misaligned = (reinterpret_cast<std::uintptr_t>(words) & 63) / 4;
  std::size_t k = 0;
  if (misaligned != 0) {
    const std::size_t head = std::min(count, 16 - misaligned);
    _mm512_mask_storeu_epi32(words, __mmask16((1u << head) - 1), v);
    k = head;
  }
  for (; k + 16 <= count; k += 16)
    _mm512_store_si512(words + k, v);
  if (k < count) _mm512_mask_storeu_epi32(words + k, __mmask16((1u << (count - k)) - 1), v);
}

// The same with 32-byte stores, for processors without AVX-512.
[[gnu::target("avx2")]] void fill_avx2(std::uint32_t* words, std::size_t count,
                                       std::uint32_t value) {
  const __m256i v = _mm256_set1_epi32(std::int32_t(value));
  std::size_t k = 0;
  while (k < count && (reinterpret_cast<std::uintptr_t>(words + k) & 31) != 0)
    words[k++] = value;
  for (; k + 8 <= count; k += 8)
    _mm256_store_si256(reinterpret_cast<__m256i*>(words + k), v);
  for (; k < count; ++k)
    words[k] = value;
}
#endif

using Fill = void (*)(std::uint32_t*, std::size_t, std::uint32_t);

Fill pick_fill() {
#if defined(__x86_64__) && defined(__GNUC__)
  if (__builtin_cpu_supports("avx512f")) return fill_avx512;
  if (__builtin_cpu_supports("avx2")) return fill_avx2;
#endif
  return fill_generic;
}

}  // namespace

void fill_words(std::uint32_t* words, std::size_t count, std::uint32_t value) {
  static const Fill fill = pick_fill();
  fill(words, count, value);
}

}  // namespace rastrum::render3d::detail
