#include <algorithm>
#include <atomic>
#include <bit>

#include <immintrin.h>

#include "render3d/raster3d_spans_p.hpp"

namespace rastrum::render3d::detail {

namespace {

std::atomic<bool> g_disabled{false};

constexpr int kBlock = 64;

// The per-pixel loop's expressions (raster_triangle, shade_fragment, depth_value,
// to_unorm8), one block of pixels at a time.
template <CompareFunc kFunc, bool kWrite, bool kSmooth, bool kPerspective>
[[gnu::always_inline]] inline std::uint64_t span_kernel(const DepthSpan& a) {
  const TriangleRecord& t = *a.t;
  const float* p = a.planes;
  std::uint64_t written = 0;
  for (std::int64_t start = a.i0; start <= a.i1; start += kBlock) {
    const int m = int(std::min<std::int64_t>(kBlock, a.i1 - start + 1));
    std::uint32_t* zrow = a.zrow + start;
    std::uint32_t* crow = reinterpret_cast<std::uint32_t*>(a.row + start);
    alignas(64) std::uint32_t incoming[kBlock];
    alignas(64) std::uint32_t pass[kBlock];
    alignas(64) float fx[kBlock];
    // Coordinates stay below 2^24, so 32-bit integers convert exactly, like the loop's
    // 64-bit ones; std::min/max clamp as the loop's comparisons do (finite values); the
    // rounded depth fits 32-bit signed integers. All three keep the compiler's vector code.
    const auto first_pixel = std::int32_t(start);
    for (int k = 0; k < m; ++k)
      fx[k] = float(first_pixel + k) + 0.5f - t.ox;
    for (int k = 0; k < m; ++k) {
      float z = t.z0 + t.dzdx * fx[k] + t.dzdy * a.fy;
      z = std::min(std::max(z, 0.0f), 1.0f);
      incoming[k] =
          std::uint32_t(static_cast<std::int32_t>(double(z) * Framebuffer::kDepthMax + 0.5));
    }
    for (int k = 0; k < m; ++k) {
      const bool ok = kFunc == CompareFunc::less ? incoming[k] < zrow[k] : incoming[k] <= zrow[k];
      pass[k] = ok ? 0xFFFFFFFFu : 0u;
    }
    alignas(64) std::uint32_t color[kBlock];
    if constexpr (kSmooth) {
      const int first = kPerspective ? 1 : 0;
      alignas(64) float scale[kBlock];
      for (int k = 0; k < m; ++k) {
        scale[k] = kPerspective ? 1.0f / (p[0] + p[1] * fx[k] + p[2] * a.fy) : 1.0f;
      }
      alignas(64) std::uint32_t channel[4][kBlock];
      for (int c = 0; c < 4; ++c) {
        const float* q = p + 3 * (first + c);
        for (int k = 0; k < m; ++k) {
          float v = q[0] + q[1] * fx[k] + q[2] * a.fy;
          if constexpr (kPerspective) v *= scale[k];
          v = std::min(std::max(v, 0.0f), 1.0f);
          channel[c][k] = std::uint32_t(static_cast<std::int32_t>(v * 255.0f + 0.5f));
        }
      }
      // Rgba8 in memory order r, g, b, a: little-endian words.
      for (int k = 0; k < m; ++k) {
        color[k] = channel[0][k] | channel[1][k] << 8 | channel[2][k] << 16 | channel[3][k] << 24;
      }
    } else {
      const std::uint32_t flat = std::bit_cast<std::uint32_t>(t.flat);
      for (int k = 0; k < m; ++k)
        color[k] = flat;
    }
    std::uint32_t count = 0;
    for (int k = 0; k < m; ++k) {
      crow[k] = (color[k] & pass[k]) | (crow[k] & ~pass[k]);
      if constexpr (kWrite) zrow[k] = (incoming[k] & pass[k]) | (zrow[k] & ~pass[k]);
      count += pass[k] & 1u;
    }
    written += count;
  }
  return written;
}

template <CompareFunc kFunc, bool kWrite, bool kSmooth, bool kPerspective>
std::uint64_t span_generic(const DepthSpan& a) {
  return span_kernel<kFunc, kWrite, kSmooth, kPerspective>(a);
}
// Eight pixels at a time with AVX2, in groups that start at multiples of eight, so short
// spans (most of a detailed model's) need no scalar head or tail. A group never leaves the
// span's tile (tiles start at multiples of 64), and the tile's thread alone touches it
// (with one thread, the renderer draws over the whole framebuffer in order), so
// the lanes outside the span are read and written back unchanged with plain loads and
// stores: AVX2's masked stores are microcoded and slow on some processors (AMD's Zen 2
// and 3). Only a group that runs past the end of the row keeps masked loads and stores.
template <CompareFunc kFunc, bool kWrite, bool kSmooth, bool kPerspective>
[[gnu::target("avx2")]] std::uint64_t span_avx2(const DepthSpan& a) {
  const TriangleRecord& t = *a.t;
  const float* p = a.planes;
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256 half = _mm256_set1_ps(0.5f), ox = _mm256_set1_ps(t.ox);
  const __m256 z0 = _mm256_set1_ps(t.z0), dzdx = _mm256_set1_ps(t.dzdx);
  const __m256 zy = _mm256_set1_ps(t.dzdy * a.fy);  // the loop's t.dzdy * fy, the same product
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  const __m256d depth_max = _mm256_set1_pd(double(Framebuffer::kDepthMax));
  const __m256d half_d = _mm256_set1_pd(0.5);
  const __m256 c255 = _mm256_set1_ps(255.0f);
  const int first = kPerspective ? 1 : 0;
  __m256 cx[5], cy[5], c0[5];  // per plane: p0, p1 and the row's p2 * fy
  if constexpr (kSmooth) {
    for (int k = 0; k < 4 + first; ++k) {
      c0[k] = _mm256_set1_ps(p[3 * k]);
      cx[k] = _mm256_set1_ps(p[3 * k + 1]);
      cy[k] = _mm256_set1_ps(p[3 * k + 2] * a.fy);
    }
  }
  const __m256i flat = _mm256_set1_epi32(std::bit_cast<std::int32_t>(t.flat));
  auto* zrow = reinterpret_cast<int*>(a.zrow);
  auto* crow = reinterpret_cast<int*>(a.row);
  std::uint64_t written = 0;
  const std::int64_t last_whole = a.width - 8;  // the last group that fits in the row
  for (std::int64_t i = a.i0 & ~std::int64_t(7); i <= a.i1; i += 8) {
    const auto base = std::int32_t(i);
    const __m256i in_span =
        _mm256_and_si256(_mm256_cmpgt_epi32(lane, _mm256_set1_epi32(std::int32_t(a.i0 - i - 1))),
                         _mm256_cmpgt_epi32(_mm256_set1_epi32(std::int32_t(a.i1 - i + 1)), lane));
    const bool whole = i <= last_whole;
    const __m256 fx = _mm256_sub_ps(
        _mm256_add_ps(_mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(base), lane)), half),
        ox);
    __m256 z = _mm256_add_ps(_mm256_add_ps(z0, _mm256_mul_ps(dzdx, fx)), zy);
    z = _mm256_min_ps(_mm256_max_ps(z, zero), one);
    const __m128i lo = _mm256_cvttpd_epi32(_mm256_add_pd(
        _mm256_mul_pd(_mm256_cvtps_pd(_mm256_castps256_ps128(z)), depth_max), half_d));
    const __m128i hi = _mm256_cvttpd_epi32(_mm256_add_pd(
        _mm256_mul_pd(_mm256_cvtps_pd(_mm256_extractf128_ps(z, 1)), depth_max), half_d));
    const __m256i incoming = _mm256_set_m128i(hi, lo);
    const __m256i stored = whole ? _mm256_loadu_si256(reinterpret_cast<const __m256i*>(zrow + i))
                                 : _mm256_maskload_epi32(zrow + i, in_span);
    // Depths are below 2^24: signed comparisons order them as unsigned ones.
    __m256i pass =
        kFunc == CompareFunc::less
            ? _mm256_cmpgt_epi32(stored, incoming)
            : _mm256_xor_si256(_mm256_cmpgt_epi32(incoming, stored), _mm256_set1_epi32(-1));
    pass = _mm256_and_si256(pass, in_span);
    const int bits = _mm256_movemask_ps(_mm256_castsi256_ps(pass));
    if (bits == 0) continue;
    if constexpr (kWrite) {
      if (whole) {
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(zrow + i),
                            _mm256_blendv_epi8(stored, incoming, pass));
      } else {
        _mm256_maskstore_epi32(zrow + i, pass, incoming);
      }
    }
    __m256i color = flat;
    if constexpr (kSmooth) {
      __m256 scale = one;
      if constexpr (kPerspective) {
        scale = _mm256_div_ps(one,
                              _mm256_add_ps(_mm256_add_ps(c0[0], _mm256_mul_ps(cx[0], fx)), cy[0]));
      }
      __m256i packed = _mm256_setzero_si256();
      for (int c = 0; c < 4; ++c) {
        const int k = first + c;
        __m256 v = _mm256_add_ps(_mm256_add_ps(c0[k], _mm256_mul_ps(cx[k], fx)), cy[k]);
        if constexpr (kPerspective) v = _mm256_mul_ps(v, scale);
        v = _mm256_min_ps(_mm256_max_ps(v, zero), one);
        const __m256i byte = _mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(v, c255), half));
        packed = _mm256_or_si256(packed, _mm256_slli_epi32(byte, 8 * c));
      }
      color = packed;
    }
    if (whole) {
      auto* c = reinterpret_cast<__m256i*>(crow + i);
      _mm256_storeu_si256(c, _mm256_blendv_epi8(_mm256_loadu_si256(c), color, pass));
    } else {
      _mm256_maskstore_epi32(crow + i, pass, color);
    }
    written += std::uint64_t(__builtin_popcount(unsigned(bits)));
  }
  return written;
}

// Sixteen pixels at a time with AVX-512: the same expressions as span_avx2, with the
// span's end and the depth test as mask registers, whose masked stores cost no more than
// plain ones (AVX2's masked stores are slow on some processors).
// GCC 12 warns inside its own AVX-512 headers (their undefined-vector placeholders).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
template <CompareFunc kFunc, bool kWrite, bool kSmooth, bool kPerspective>
[[gnu::target("avx512f,avx512vl,avx512dq")]] std::uint64_t span_avx512(const DepthSpan& a) {
  const TriangleRecord& t = *a.t;
  const float* p = a.planes;
  const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512 half = _mm512_set1_ps(0.5f), ox = _mm512_set1_ps(t.ox);
  const __m512 z0 = _mm512_set1_ps(t.z0), dzdx = _mm512_set1_ps(t.dzdx);
  const __m512 zy = _mm512_set1_ps(t.dzdy * a.fy);
  const __m512 zero = _mm512_setzero_ps(), one = _mm512_set1_ps(1.0f);
  const __m512d depth_max = _mm512_set1_pd(double(Framebuffer::kDepthMax));
  const __m512d half_d = _mm512_set1_pd(0.5);
  const __m512 c255 = _mm512_set1_ps(255.0f);
  const int first = kPerspective ? 1 : 0;
  __m512 cx[5], cy[5], c0[5];
  if constexpr (kSmooth) {
    for (int k = 0; k < 4 + first; ++k) {
      c0[k] = _mm512_set1_ps(p[3 * k]);
      cx[k] = _mm512_set1_ps(p[3 * k + 1]);
      cy[k] = _mm512_set1_ps(p[3 * k + 2] * a.fy);
    }
  }
  const __m512i flat = _mm512_set1_epi32(std::bit_cast<std::int32_t>(t.flat));
  std::uint32_t* zrow = a.zrow;
  auto* crow = reinterpret_cast<std::uint32_t*>(a.row);
  std::uint64_t written = 0;
  for (std::int64_t i = a.i0; i <= a.i1; i += 16) {
    const std::int64_t left = a.i1 - i + 1;
    const __mmask16 in_span = left >= 16 ? __mmask16(0xFFFF) : __mmask16((1u << left) - 1);
    const __m512 fx = _mm512_sub_ps(
        _mm512_add_ps(
            _mm512_cvtepi32_ps(_mm512_add_epi32(_mm512_set1_epi32(std::int32_t(i)), lane)), half),
        ox);
    __m512 z = _mm512_add_ps(_mm512_add_ps(z0, _mm512_mul_ps(dzdx, fx)), zy);
    z = _mm512_min_ps(_mm512_max_ps(z, zero), one);
    const __m256i lo = _mm512_cvttpd_epi32(_mm512_add_pd(
        _mm512_mul_pd(_mm512_cvtps_pd(_mm512_castps512_ps256(z)), depth_max), half_d));
    const __m256i hi = _mm512_cvttpd_epi32(_mm512_add_pd(
        _mm512_mul_pd(_mm512_cvtps_pd(_mm512_extractf32x8_ps(z, 1)), depth_max), half_d));
    const __m512i incoming = _mm512_inserti64x4(_mm512_castsi256_si512(lo), hi, 1);
    const __m512i stored = _mm512_maskz_loadu_epi32(in_span, zrow + i);
    // Depths are below 2^24: signed comparisons order them as unsigned ones.
    const __mmask16 pass = kFunc == CompareFunc::less
                               ? _mm512_mask_cmpgt_epi32_mask(in_span, stored, incoming)
                               : _mm512_mask_cmple_epi32_mask(in_span, incoming, stored);
    if (pass == 0) continue;
    if constexpr (kWrite) _mm512_mask_storeu_epi32(zrow + i, pass, incoming);
    __m512i color = flat;
    if constexpr (kSmooth) {
      __m512 scale = one;
      if constexpr (kPerspective) {
        scale = _mm512_div_ps(one,
                              _mm512_add_ps(_mm512_add_ps(c0[0], _mm512_mul_ps(cx[0], fx)), cy[0]));
      }
      __m512i packed = _mm512_setzero_si512();
      for (int c = 0; c < 4; ++c) {
        const int k = first + c;
        __m512 v = _mm512_add_ps(_mm512_add_ps(c0[k], _mm512_mul_ps(cx[k], fx)), cy[k]);
        if constexpr (kPerspective) v = _mm512_mul_ps(v, scale);
        v = _mm512_min_ps(_mm512_max_ps(v, zero), one);
        const __m512i byte = _mm512_cvttps_epi32(_mm512_add_ps(_mm512_mul_ps(v, c255), half));
        packed = _mm512_or_si512(packed, _mm512_slli_epi32(byte, unsigned(8 * c)));
      }
      color = packed;
    }
    _mm512_mask_storeu_epi32(crow + i, pass, color);
    written += std::uint64_t(__builtin_popcount(unsigned(pass)));
  }
  return written;
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

std::atomic<SpanSimd> g_simd_limit{SpanSimd::avx512};

template <CompareFunc kFunc, bool kWrite, bool kSmooth, bool kPerspective>
DepthSpanKernel pick() {
  const SpanSimd limit = g_simd_limit.load(std::memory_order_relaxed);
  if (limit >= SpanSimd::avx512 && depth_span_simd_supported(SpanSimd::avx512))
    return span_avx512<kFunc, kWrite, kSmooth, kPerspective>;
  if (limit >= SpanSimd::avx2 && depth_span_simd_supported(SpanSimd::avx2))
    return span_avx2<kFunc, kWrite, kSmooth, kPerspective>;
  return span_generic<kFunc, kWrite, kSmooth, kPerspective>;
}

template <CompareFunc kFunc, bool kWrite>
DepthSpanKernel pick_shading(bool smooth, bool perspective) {
  if (!smooth) return pick<kFunc, kWrite, false, false>();
  return perspective ? pick<kFunc, kWrite, true, true>() : pick<kFunc, kWrite, true, false>();
}

}  // namespace

DepthSpanKernel depth_span_kernel(const FragmentState& s, const TriangleRecord& t) {
  if (g_disabled.load(std::memory_order_relaxed)) return nullptr;
  if (!s.depth_test || s.general || s.secondary) return nullptr;
  if (s.depth_func != CompareFunc::less && s.depth_func != CompareFunc::lequal) return nullptr;
  bool smooth = false;
  if (s.shade == ShadeModel::smooth) {
    // Colour planes only: r, g, b, a (after the plane of 1/w with perspective).
    if (t.plane_count != (t.perspective ? 5 : 4)) return nullptr;
    smooth = true;
  } else if (s.shade != ShadeModel::flat) {
    return nullptr;
  }
  // A flat triangle's kernel ignores perspective: only depth, linear in window space.
  const bool persp = smooth && t.perspective;
  if (s.depth_func == CompareFunc::less) {
    return s.depth_write ? pick_shading<CompareFunc::less, true>(smooth, persp)
                         : pick_shading<CompareFunc::less, false>(smooth, persp);
  }
  return s.depth_write ? pick_shading<CompareFunc::lequal, true>(smooth, persp)
                       : pick_shading<CompareFunc::lequal, false>(smooth, persp);
}

void disable_depth_span_kernels(bool disabled) {
  g_disabled.store(disabled, std::memory_order_relaxed);
}

bool depth_span_simd_supported(SpanSimd simd) {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  static const bool avx512 = __builtin_cpu_supports("avx512f") &&
                             __builtin_cpu_supports("avx512vl") &&
                             __builtin_cpu_supports("avx512dq");
  switch (simd) {
    case SpanSimd::avx512:
      return avx512;
    case SpanSimd::avx2:
      return avx2;
    case SpanSimd::generic:
      return true;
  }
  return false;
}

void limit_depth_span_simd(SpanSimd simd) {
  g_simd_limit.store(simd, std::memory_order_relaxed);
}

}  // namespace rastrum::render3d::detail
