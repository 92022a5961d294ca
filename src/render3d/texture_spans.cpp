// Textured spans eight pixels at a time (AVX2): the general path's arithmetic for the
// common textured draw, lane by lane in the same order, so every pixel comes out the same.
#include "render3d/texture_spans_p.hpp"

#include <atomic>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

namespace rastrum::render3d::detail {

namespace {
std::atomic<bool> scalar_only{false};
}  // namespace

void use_textured_span_kernel(bool on) {
  scalar_only = !on;
}

bool textured_span_suits(const FragmentState& s) {
  if (scalar_only || s.texture == nullptr || !s.sampler.is_direct()) return false;
  const Texture& t = s.sampler.texture();
  const TextureLevel& l = t.levels[std::size_t(t.base_level)];
  const auto pot = [](int n) { return (n & (n - 1)) == 0; };
  if ((t.wrap_s == TextureWrap::repeat && !pot(l.width)) ||
      (t.wrap_t == TextureWrap::repeat && !pot(l.height))) {
    return false;
  }
  const bool env = s.env_mode == TextureEnvMode::modulate || s.env_mode == TextureEnvMode::replace;
  return env && !s.fog.enabled && !s.ops.alpha_test && !s.stencil.enabled && !s.ops.blend &&
         !s.ops.logic && s.ops.write_mask == 0xFFFFFFFFu && s.polygon_stipple == nullptr &&
         !s.polygon_smooth && s.shade != ShadeModel::phong && !s.secondary;
}

#if defined(__x86_64__) && defined(__GNUC__)

namespace {

using V8f = __m256;
using V8i = __m256i;

// std::clamp(v, lo, hi) lane by lane, NaN kept as std::clamp keeps it.
[[gnu::target("avx2")]] inline V8f clamp8(V8f v, V8f lo, V8f hi) {
  V8f r = _mm256_blendv_ps(v, lo, _mm256_cmp_ps(v, lo, _CMP_LT_OQ));
  return _mm256_blendv_ps(r, hi, _mm256_cmp_ps(hi, r, _CMP_LT_OQ));
}

// floor_int: clamp to +-2^30, truncate, step down where truncation went up.
[[gnu::target("avx2")]] inline V8i floor8(V8f v) {
  v = clamp8(v, _mm256_set1_ps(-1073741824.0f), _mm256_set1_ps(1073741824.0f));
  const V8i i = _mm256_cvttps_epi32(v);
  const V8f back = _mm256_cvtepi32_ps(i);
  const V8i up = _mm256_castps_si256(_mm256_cmp_ps(back, v, _CMP_GT_OQ));
  return _mm256_add_epi32(i, up);  // up is -1 where true
}

struct Taps8 {
  V8i i0, i1;
  V8f a;
};

[[gnu::target("avx2")]] inline Taps8 linear_taps(TextureWrap wrap, V8f s, int n) {
  const V8f nf = _mm256_set1_ps(float(n)), half = _mm256_set1_ps(0.5f);
  V8f u;
  if (wrap == TextureWrap::repeat) {
    u = _mm256_sub_ps(_mm256_mul_ps(s, nf), half);
  } else {
    u = _mm256_sub_ps(_mm256_mul_ps(clamp8(s, _mm256_setzero_ps(), _mm256_set1_ps(1.0f)), nf),
                      half);
  }
  const V8i fl = floor8(u);
  Taps8 t;
  t.a = _mm256_sub_ps(u, _mm256_cvtepi32_ps(fl));
  const V8i one = _mm256_set1_epi32(1);
  if (wrap == TextureWrap::repeat) {
    const V8i mask = _mm256_set1_epi32(n - 1);  // n is a power of two
    t.i0 = _mm256_and_si256(fl, mask);
    t.i1 = _mm256_and_si256(_mm256_add_epi32(t.i0, one), mask);
  } else {
    const V8i hi = _mm256_set1_epi32(n - 1), zero = _mm256_setzero_si256();
    t.i0 = _mm256_min_epi32(_mm256_max_epi32(fl, zero), hi);
    t.i1 = _mm256_min_epi32(_mm256_max_epi32(_mm256_add_epi32(fl, one), zero), hi);
  }
  return t;
}

[[gnu::target("avx2")]] inline V8i nearest_index(TextureWrap wrap, V8f s, int n) {
  const V8f nf = _mm256_set1_ps(float(n));
  if (wrap == TextureWrap::repeat) {
    return _mm256_and_si256(floor8(_mm256_mul_ps(s, nf)), _mm256_set1_epi32(n - 1));
  }
  const V8i fl = floor8(_mm256_mul_ps(clamp8(s, _mm256_setzero_ps(), _mm256_set1_ps(1.0f)), nf));
  return _mm256_min_epi32(_mm256_max_epi32(fl, _mm256_setzero_si256()), _mm256_set1_epi32(n - 1));
}

struct Color8 {
  V8f r, g, b, a;
};

// Eight texels widened as kUnitOfByte widens them: each byte times kByteScale.
[[gnu::target("avx2")]] inline Color8 fetch8(const Rgba8* texels, V8i index, bool has_alpha) {
  const V8i w = _mm256_i32gather_epi32(reinterpret_cast<const int*>(texels), index, 4);
  const V8i byte = _mm256_set1_epi32(0xFF);
  const V8f k = _mm256_set1_ps(kByteScale);
  Color8 c;
  c.r = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_and_si256(w, byte)), k);
  c.g = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(w, 8), byte)), k);
  c.b = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(w, 16), byte)), k);
  c.a = has_alpha ? _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_srli_epi32(w, 24)), k)
                  : _mm256_set1_ps(1.0f);
  return c;
}

[[gnu::target("avx2")]] inline V8f mix8(V8f a, V8f b, V8f w) {
  return _mm256_add_ps(a, _mm256_mul_ps(_mm256_sub_ps(b, a), w));
}
[[gnu::target("avx2")]] inline Color8 mix8(const Color8& a, const Color8& b, V8f w) {
  return {mix8(a.r, b.r, w), mix8(a.g, b.g, w), mix8(a.b, b.b, w), mix8(a.a, b.a, w)};
}

// A plane p[0] + p[1] fx + p[2] fy, in the scalar code's order.
[[gnu::target("avx2")]] inline V8f plane8(const float* p, V8f fx, float fy) {
  return _mm256_add_ps(_mm256_add_ps(_mm256_set1_ps(p[0]), _mm256_mul_ps(_mm256_set1_ps(p[1]), fx)),
                       _mm256_set1_ps(p[2] * fy));
}

// unorm8 of a value already in [0, 1] (clamping again changes nothing): v * 255 + 0.5
// truncated.
[[gnu::target("avx2")]] inline V8i unorm8x8(V8f v) {
  return _mm256_cvttps_epi32(
      _mm256_add_ps(_mm256_mul_ps(v, _mm256_set1_ps(255.0f)), _mm256_set1_ps(0.5f)));
}

// depth_value: clamp to [0, 1], double(z) * kDepthMax + 0.5 truncated.
[[gnu::target("avx2")]] inline V8i depth8(V8f z) {
  z = clamp8(z, _mm256_setzero_ps(), _mm256_set1_ps(1.0f));
  const __m256d max = _mm256_set1_pd(double(Framebuffer::kDepthMax)), half = _mm256_set1_pd(0.5);
  const __m128i lo = _mm256_cvttpd_epi32(
      _mm256_add_pd(_mm256_mul_pd(_mm256_cvtps_pd(_mm256_castps256_ps128(z)), max), half));
  const __m128i hi = _mm256_cvttpd_epi32(
      _mm256_add_pd(_mm256_mul_pd(_mm256_cvtps_pd(_mm256_extractf128_ps(z, 1)), max), half));
  return _mm256_inserti128_si256(_mm256_castsi128_si256(lo), hi, 1);
}

// Lanes where incoming passes against stored (both below 2^24, so signed compares do).
[[gnu::target("avx2")]] inline V8i depth_passes(CompareFunc f, V8i in, V8i st) {
  const V8i ones = _mm256_set1_epi32(-1);
  const V8i gt = _mm256_cmpgt_epi32(in, st), lt = _mm256_cmpgt_epi32(st, in);
  const V8i eq = _mm256_cmpeq_epi32(in, st);
  switch (f) {
    case CompareFunc::never:
      return _mm256_setzero_si256();
    case CompareFunc::less:
      return lt;
    case CompareFunc::equal:
      return eq;
    case CompareFunc::lequal:
      return _mm256_or_si256(lt, eq);
    case CompareFunc::greater:
      return gt;
    case CompareFunc::notequal:
      return _mm256_xor_si256(eq, ones);
    case CompareFunc::gequal:
      return _mm256_or_si256(gt, eq);
    case CompareFunc::always:
      return ones;
  }
  return ones;
}

}  // namespace

namespace {

// The span for one filter, texel base and environment (constants, so the loop has no
// branches on them).
template <bool linear, bool rgba, bool replace>
[[gnu::target("avx2")]] std::uint64_t textured_span(const FragmentState& s, const TriangleRecord& t,
                                                    const float* planes, std::int64_t j,
                                                    std::int64_t i0, std::int64_t i1) {
  const Texture& tex = s.sampler.texture();
  const TextureLevel& level = tex.levels[std::size_t(tex.base_level)];
  const int w = level.width, h = level.height;
  const std::size_t width = std::size_t(s.target->width());
  auto* words =
      reinterpret_cast<std::uint32_t*>(s.target->color().pixels().data()) + std::size_t(j) * width;
  std::uint32_t* depth = s.target->depth().data() + std::size_t(j) * width;
  const float fy = float(j) + 0.5f - t.oy;
  const bool persp = t.perspective;
  const bool smooth = s.shade != ShadeModel::flat && t.plane_count > 0;
  const float* tp = planes + 3 * (s.tex_varying + (persp ? 1 : 0));
  const float* cp = planes + 3 * (persp ? 1 : 0);
  const V8i lane_i = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const V8f zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  const V8f flat_r = _mm256_set1_ps(t.flat.r / 255.0f), flat_g = _mm256_set1_ps(t.flat.g / 255.0f),
            flat_b = _mm256_set1_ps(t.flat.b / 255.0f), flat_a = _mm256_set1_ps(t.flat.a / 255.0f);
  const V8i row_w = _mm256_set1_epi32(w);
  // A colour that does not vary over the span (flat, or smooth without perspective with
  // level planes, as under a constant glColor) is taken and clamped once: p0 + 0 fx + 0 fy
  // is p0 up to the sign of a zero.
  const bool level_planes = smooth && !persp && cp[1] == 0 && cp[2] == 0 && cp[4] == 0 &&
                            cp[5] == 0 && cp[7] == 0 && cp[8] == 0 && cp[10] == 0 && cp[11] == 0;
  const bool varying = smooth && !level_planes;
  Color8 fixed{flat_r, flat_g, flat_b, flat_a};
  if (level_planes) {
    fixed = {_mm256_set1_ps(cp[0]), _mm256_set1_ps(cp[3]), _mm256_set1_ps(cp[6]),
             _mm256_set1_ps(cp[9])};
  }
  fixed = {clamp8(fixed.r, zero, one), clamp8(fixed.g, zero, one), clamp8(fixed.b, zero, one),
           clamp8(fixed.a, zero, one)};
  std::uint64_t written = 0;
  for (std::int64_t i = i0; i <= i1; i += 8) {
    const int count = int(std::min<std::int64_t>(8, i1 - i + 1));
    const V8i active = _mm256_cmpgt_epi32(_mm256_set1_epi32(count), lane_i);
    // fx = float(i) + 0.5 - ox per lane, as the scalar loop computes it.
    const V8f fx = _mm256_sub_ps(
        _mm256_add_ps(_mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(int(i)), lane_i)),
                      _mm256_set1_ps(0.5f)),
        _mm256_set1_ps(t.ox));
    Color8 f = fixed;
    if (varying) {
      // The general path adds 0 to each (its secondary colour, absent here): that changes
      // only the sign of a zero, which the clamp below and the bytes do not see.
      V8f scale = one;
      if (persp) scale = _mm256_div_ps(one, plane8(planes, fx, fy));
      f.r = _mm256_mul_ps(plane8(cp, fx, fy), scale);
      f.g = _mm256_mul_ps(plane8(cp + 3, fx, fy), scale);
      f.b = _mm256_mul_ps(plane8(cp + 6, fx, fy), scale);
      f.a = _mm256_mul_ps(plane8(cp + 9, fx, fy), scale);
    }
    const V8f q = plane8(tp + 9, fx, fy);
    const V8f u = _mm256_div_ps(plane8(tp, fx, fy), q);
    const V8f v = _mm256_div_ps(plane8(tp + 3, fx, fy), q);
    Color8 texel;
    if (linear) {
      const Taps8 x = linear_taps(tex.wrap_s, u, w), y = linear_taps(tex.wrap_t, v, h);
      const V8i r0 = _mm256_mullo_epi32(y.i0, row_w), r1 = _mm256_mullo_epi32(y.i1, row_w);
      const Color8 bottom =
          mix8(fetch8(level.texels.data(), _mm256_add_epi32(r0, x.i0), rgba),
               fetch8(level.texels.data(), _mm256_add_epi32(r0, x.i1), rgba), x.a);
      const Color8 top = mix8(fetch8(level.texels.data(), _mm256_add_epi32(r1, x.i0), rgba),
                              fetch8(level.texels.data(), _mm256_add_epi32(r1, x.i1), rgba), x.a);
      texel = mix8(bottom, top, y.a);
    } else {
      const V8i xi = nearest_index(tex.wrap_s, u, w), yi = nearest_index(tex.wrap_t, v, h);
      texel =
          fetch8(level.texels.data(), _mm256_add_epi32(_mm256_mullo_epi32(yi, row_w), xi), rgba);
    }
    // The environment on the clamped fragment colour.
    if (varying) {
      f = {clamp8(f.r, zero, one), clamp8(f.g, zero, one), clamp8(f.b, zero, one),
           clamp8(f.a, zero, one)};
    }
    Color8 out;
    if (replace) {
      out = {texel.r, texel.g, texel.b, rgba ? texel.a : f.a};
    } else {
      out = {_mm256_mul_ps(f.r, texel.r), _mm256_mul_ps(f.g, texel.g), _mm256_mul_ps(f.b, texel.b),
             rgba ? _mm256_mul_ps(f.a, texel.a) : f.a};
    }
    // The general path clamps `out` to [0, 1] again; products and blends of values in [0, 1]
    // leave it by an ulp at most, which the conversion to bytes below rounds away alike.
    // Coverage 1 and no alpha test: alpha is clamped and kept.
    V8i keep = active;
    if (s.depth_test) {
      const V8f z = _mm256_add_ps(
          _mm256_add_ps(_mm256_set1_ps(t.z0), _mm256_mul_ps(_mm256_set1_ps(t.dzdx), fx)),
          _mm256_set1_ps(t.dzdy * fy));
      const V8i incoming = depth8(z);
      V8i stored = _mm256_maskload_epi32(reinterpret_cast<const int*>(depth + i), active);
      keep = _mm256_and_si256(keep, depth_passes(s.depth_func, incoming, stored));
      if (s.depth_write) {
        _mm256_maskstore_epi32(reinterpret_cast<int*>(depth + i), keep, incoming);
      }
    }
    const V8i word =
        _mm256_or_si256(_mm256_or_si256(unorm8x8(out.r), _mm256_slli_epi32(unorm8x8(out.g), 8)),
                        _mm256_or_si256(_mm256_slli_epi32(unorm8x8(out.b), 16),
                                        _mm256_slli_epi32(unorm8x8(out.a), 24)));
    _mm256_maskstore_epi32(reinterpret_cast<int*>(words + i), keep, word);
    written +=
        unsigned(__builtin_popcount(unsigned(_mm256_movemask_ps(_mm256_castsi256_ps(keep)))));
  }
  return written;
}

}  // namespace

[[gnu::target("avx2")]] std::uint64_t textured_span_avx2(const FragmentState& s,
                                                         const TriangleRecord& t,
                                                         const float* planes, std::int64_t j,
                                                         std::int64_t i0, std::int64_t i1) {
  const Texture& tex = s.sampler.texture();
  const bool linear = tex.mag_filter == TextureFilter::linear;
  const bool rgba = tex.levels[std::size_t(tex.base_level)].base == TextureBase::rgba;
  const bool replace = s.env_mode == TextureEnvMode::replace;
  const int key = (linear ? 4 : 0) | (rgba ? 2 : 0) | (replace ? 1 : 0);
  switch (key) {
    case 0:
      return textured_span<false, false, false>(s, t, planes, j, i0, i1);
    case 1:
      return textured_span<false, false, true>(s, t, planes, j, i0, i1);
    case 2:
      return textured_span<false, true, false>(s, t, planes, j, i0, i1);
    case 3:
      return textured_span<false, true, true>(s, t, planes, j, i0, i1);
    case 4:
      return textured_span<true, false, false>(s, t, planes, j, i0, i1);
    case 5:
      return textured_span<true, false, true>(s, t, planes, j, i0, i1);
    case 6:
      return textured_span<true, true, false>(s, t, planes, j, i0, i1);
    default:
      return textured_span<true, true, true>(s, t, planes, j, i0, i1);
  }
}

bool textured_span_kernel_available() {
  return __builtin_cpu_supports("avx2");
}

#else

std::uint64_t textured_span_avx2(const FragmentState&, const TriangleRecord&, const float*,
                                 std::int64_t, std::int64_t, std::int64_t) {
  return 0;
}

bool textured_span_kernel_available() {
  return false;
}

#endif

}  // namespace rastrum::render3d::detail
