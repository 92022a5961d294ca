#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <utility>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "render3d/coverage_p.hpp"
#include "render3d/raster3d_p.hpp"
#include "render3d/raster3d_spans_p.hpp"
#include "render3d/texture_spans_p.hpp"

namespace rastrum::render3d::detail {

namespace {

constexpr std::int64_t kSmallBox = 64;

void bin(const TileGrid& grid, PixelRect box, std::uint32_t entry, Chunk& chunk) {
  if (chunk.in_order) {
    if (chunk.bins[0].empty()) chunk.touched.push_back(0);
    chunk.bins[0].push_back(entry);
    return;
  }
  // Boxes are inside the framebuffer (non-negative), so shifts divide by the tile size.
  static_assert(kTileSize == 64);
  const int tx0 = int(box.xmin >> 6), tx1 = int(box.xmax >> 6);
  const int ty0 = int(box.ymin >> 6), ty1 = int(box.ymax >> 6);
  for (int ty = ty0; ty <= ty1; ++ty) {
    for (int tx = tx0; tx <= tx1; ++tx) {
      const int tile = ty * grid.columns + tx;
      std::vector<std::uint32_t>& b = chunk.bins[std::size_t(tile)];
      if (b.empty()) chunk.touched.push_back(std::uint32_t(tile));
      b.push_back(entry);
    }
  }
}

PixelRect intersect(PixelRect a, PixelRect b) {
  return {std::max(a.xmin, b.xmin), std::max(a.ymin, b.ymin), std::min(a.xmax, b.xmax),
          std::min(a.ymax, b.ymax)};
}

// Plane f(px, py) = f0 + dfdx (px - ox) + dfdy (py - oy) through three values.
struct PlaneSetup {
  float x1, y1, x2, y2, inv_det;
  void fit(float f0, float f1, float f2, float* out) const {
    const float d1 = f1 - f0, d2 = f2 - f0;
    out[0] = f0;
    out[1] = (d1 * y2 - d2 * y1) * inv_det;
    out[2] = (d2 * x1 - d1 * x2) * inv_det;
  }
};

std::uint32_t depth_value(float z) {
  z = z < 0 ? 0 : (z > 1 ? 1 : z);
  // Nearest (z >= 0 here, so truncating z * max + 1/2 rounds; a plain conversion).
  return static_cast<std::uint32_t>(double(z) * Framebuffer::kDepthMax + 0.5);
}

// Depth test and write for one fragment; true when the fragment survives.
inline bool depth_stage(const FragmentState& s, std::uint32_t* depth, float z) {
  if (!s.depth_test) return true;
  const std::uint32_t incoming = depth_value(z);
  if (!compare(s.depth_func, incoming, *depth)) return false;
  if (s.depth_write) *depth = incoming;
  return true;
}

Rgba8 lit_fragment(const FragmentState& s, const float* v, bool back) {
  // v: colour (4), eye position (3), eye normal (3), already perspective-corrected.
  Vec3d n{v[7], v[8], v[9]};
  const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  if (len > 0) n = {n.x / len, n.y / len, n.z / len};
  const bool two_side = s.lighting->model.two_side;
  const LitColor c = light_vertex(*s.lighting, Vec4{v[4], v[5], v[6], 1.0}, n,
                                  RgbaF{v[0], v[1], v[2], v[3]}, back && two_side);
  return {to_unorm8(c.primary.r + c.secondary.r), to_unorm8(c.primary.g + c.secondary.g),
          to_unorm8(c.primary.b + c.secondary.b), to_unorm8(c.primary.a)};
}

template <class V, int kLanes>
[[gnu::always_inline]] inline std::uint64_t fill_small_body(const SmallFill& job) {
  V lane{};
  for (int k = 0; k < kLanes; ++k)
    lane[k] = k;
  V f[3], step[3];
  for (int k = 0; k < 3; ++k) {
    f[k] = job.f[k] + job.a[k] * lane;
    step[k] = V{} + kLanes * job.a[k];
  }
  const V color = V{} + std::int32_t(job.color);
  V outside_count{};
  std::uint32_t* row = job.row;
  for (int j = 0; j < job.rows; ++j, row += job.stride) {
    V g0 = f[0], g1 = f[1], g2 = f[2];
    for (int g = 0; g < job.groups; ++g) {
      const V outside = (g0 | g1 | g2) >> 31;  // all ones where outside
      V old;
      std::memcpy(&old, row + kLanes * g, sizeof old);
      const V out = (old & outside) | (color & ~outside);
      std::memcpy(row + kLanes * g, &out, sizeof out);
      outside_count += outside;
      g0 += step[0];
      g1 += step[1];
      g2 += step[2];
    }
    for (int k = 0; k < 3; ++k)
      f[k] += job.b[k];
  }
  std::int64_t written = std::int64_t(job.rows) * job.groups * kLanes;
  for (int k = 0; k < kLanes; ++k)
    written += outside_count[k];
  return std::uint64_t(written);
}

using V8i = std::int32_t __attribute__((vector_size(32)));
using V16i = std::int32_t __attribute__((vector_size(64)));

#if defined(__x86_64__) && defined(__GNUC__)
// AVX-512 stores only the covered lanes, under a mask: masked stores cost what plain ones
// do here, and a row whose group holds no covered pixel is neither read nor written.
[[gnu::target("avx512f")]] std::uint64_t fill_small_avx512(const SmallFill& job) {
  const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  __m512i f[3], step[3], down[3];
  for (int k = 0; k < 3; ++k) {
    f[k] = _mm512_add_epi32(_mm512_set1_epi32(job.f[k]),
                            _mm512_mullo_epi32(_mm512_set1_epi32(job.a[k]), lane));
    step[k] = _mm512_set1_epi32(16 * job.a[k]);
    down[k] = _mm512_set1_epi32(job.b[k]);
  }
  const __m512i color = _mm512_set1_epi32(std::int32_t(job.color));
  const int rows = job.rows, groups = job.groups;
  const std::size_t stride = job.stride;
  std::uint32_t* row = job.row;
  std::uint64_t written = 0;
  for (int j = 0; j < rows; ++j, row += stride) {
    __m512i g0 = f[0], g1 = f[1], g2 = f[2];
    for (int g = 0; g < groups; ++g) {
      const __m512i any = _mm512_or_si512(_mm512_or_si512(g0, g1), g2);
      const __mmask16 inside = _mm512_cmpge_epi32_mask(any, _mm512_setzero_si512());
      _mm512_mask_storeu_epi32(row + 16 * g, inside, color);
      written += std::uint64_t(std::popcount(unsigned(inside)));
      g0 = _mm512_add_epi32(g0, step[0]);
      g1 = _mm512_add_epi32(g1, step[1]);
      g2 = _mm512_add_epi32(g2, step[2]);
    }
    for (int k = 0; k < 3; ++k)
      f[k] = _mm512_add_epi32(f[k], down[k]);
  }
  return written;
}
[[gnu::target("avx2")]] std::uint64_t fill_small_avx2(const SmallFill& job) {
  return fill_small_body<V8i, 8>(job);
}
#endif
std::uint64_t fill_small_generic(const SmallFill& job) {
  return fill_small_body<V8i, 8>(job);
}

}  // namespace

std::vector<SmallFiller> small_fillers() {
  std::vector<SmallFiller> all;
#if defined(__x86_64__) && defined(__GNUC__)
  if (__builtin_cpu_supports("avx512f")) all.push_back({fill_small_avx512, 16});
  if (__builtin_cpu_supports("avx2")) all.push_back({fill_small_avx2, 8});
#endif
  all.push_back({fill_small_generic, 8});
  return all;
}

namespace {

// Room for the attributes a fragment interpolates (Phong's are the most: colour, eye
// position and normal, ten values).
constexpr int kMaxVaryings = 16;

// The attributes at (fx, fy) from their planes (divided by w, with the plane of 1/w
// first, when perspective): n planes give n values, or n - 1 with perspective.
inline void interpolate_planes(const float* planes, int n, bool perspective, float fx, float fy,
                               float (&values)[kMaxVaryings]) {
  int first = 0;
  float scale = 1;
  if (perspective) {
    scale = 1.0f / (planes[0] + planes[1] * fx + planes[2] * fy);
    first = 1;
  }
  for (int k = first; k < n; ++k) {
    const float* p = planes + 3 * k;
    values[k - first] = (p[0] + p[1] * fx + p[2] * fy) * scale;
  }
}

// The colour of a smooth or Phong fragment at (fx, fy) from the reference point: the
// planes of the attributes (divided by w, with the plane of 1/w first, when perspective).
// The one evaluation both the tile rasterizer and setup's one-pixel path use.
inline Rgba8 shade_fragment(const FragmentState& s, const float* planes, int n, bool perspective,
                            bool back_facing, float fx, float fy) {
  float values[kMaxVaryings];
  interpolate_planes(planes, n, perspective, fx, fy, values);
  if (s.shade == ShadeModel::phong) return lit_fragment(s, values, back_facing);
  if (s.secondary) {
    return {to_unorm8(values[0] + values[4]), to_unorm8(values[1] + values[5]),
            to_unorm8(values[2] + values[6]), to_unorm8(values[3])};
  }
  return {to_unorm8(values[0]), to_unorm8(values[1]), to_unorm8(values[2]), to_unorm8(values[3])};
}

std::uint64_t raster_triangle(const FragmentState& s, const Chunk& chunk, const TriangleRecord& t,
                              PixelRect clip) {
  Image& image = s.target->color();
  std::uint32_t* depth = s.target->depth().data();
  const std::size_t width = std::size_t(image.width());
  Rgba8* pixels = image.pixels().data();
  const TriangleEdges e = triangle_edges(t.x, t.y);
  const PixelRect r = intersect(t.box, clip);
  std::uint64_t written = 0;
  const float* planes = chunk.pool.data() + t.planes;
  const int n = t.plane_count;

  const std::uint32_t flat_word = std::bit_cast<std::uint32_t>(t.flat);
  auto* words = reinterpret_cast<std::uint32_t*>(pixels);
  const bool fill_only = s.shade == ShadeModel::flat && !s.depth_test;
  // Small triangles (box at most kSmallBox pixels a side) are tested pixel by pixel in
  // 32-bit integers: a coordinate difference is then at most 2^14 + 2^8 fixed-point units,
  // so an edge function at a centre in the box is below 2^30. The loops carry no branch on
  // coverage, so the compiler vectorises them.
  if (fill_only && t.box.xmax - t.box.xmin < kSmallBox && t.box.ymax - t.box.ymin < kSmallBox) {
    if (r.empty()) return 0;
    // A group of 8 or 16 pixels at a time (AVX2 or AVX-512) from a multiple of the group:
    // the extra pixels stay inside the tile (tiles start at multiples of 64), which no
    // other thread draws into, and fail the edge test because they are outside the
    // triangle's box, so writing them back unchanged is safe. Only a viewport or clip edge
    // inside the group needs the pixel-exact loop below.
    static const SmallFiller filler = small_fillers().front();
    const std::int64_t group = filler.lanes;
    const std::int64_t lo = r.xmin & ~(group - 1), hi = r.xmax | (group - 1);
    if (lo >= s.bounds.xmin && hi <= s.bounds.xmax && lo >= clip.xmin && hi <= clip.xmax) {
      SmallFill job;
      for (int k = 0; k < 3; ++k) {
        job.f[k] = std::int32_t(e.a[k] * lo + e.b[k] * r.ymin + e.c[k]);
        job.a[k] = std::int32_t(e.a[k]);
        job.b[k] = std::int32_t(e.b[k]);
      }
      job.row = words + std::size_t(r.ymin) * width + std::size_t(lo);
      job.stride = width;
      job.groups = int((hi - lo + 1) / group);
      job.rows = int(r.ymax - r.ymin + 1);
      job.color = flat_word;
      return filler.fill(job);
    }
    const std::int64_t n = r.xmax - r.xmin + 1;
    for (std::int64_t j = r.ymin; j <= r.ymax; ++j) {
      std::int32_t f[3], a[3];
      for (int k = 0; k < 3; ++k) {
        f[k] = std::int32_t(e.a[k] * r.xmin + e.b[k] * j + e.c[k]);
        a[k] = std::int32_t(e.a[k]);
      }
      std::uint32_t* row = words + std::size_t(j) * width + std::size_t(r.xmin);
      std::uint32_t count = 0;
      for (std::int32_t i = 0; i < std::int32_t(n); ++i) {
        const std::int32_t inside = (f[0] + a[0] * i) | (f[1] + a[1] * i) | (f[2] + a[2] * i);
        const std::uint32_t outside = std::uint32_t(inside >> 31);  // all ones when outside
        row[i] = (row[i] & outside) | (flat_word & ~outside);
        count += 1u + outside;
      }
      written += count;
    }
    return written;
  }
  if (fill_only) {
    edge_spans(e, r.ymin, r.ymax, r.xmin, r.xmax,
               [&](std::int64_t j, std::int64_t i0, std::int64_t i1) {
                 std::fill_n(words + std::size_t(j) * width + std::size_t(i0),
                             std::size_t(i1 - i0 + 1), flat_word);
                 written += std::uint64_t(i1 - i0 + 1);
               });
    return written;
  }
  // Depth-tested flat and Gouraud triangles: the specialised kernels, bit for bit the loop
  // below.
  if (const DepthSpanKernel kernel = depth_span_kernel(s, t)) {
    DepthSpan span;
    span.t = &t;
    span.planes = planes;
    span.width = std::int64_t(width);
    edge_spans(e, r.ymin, r.ymax, r.xmin, r.xmax,
               [&](std::int64_t j, std::int64_t i0, std::int64_t i1) {
                 span.fy = float(j) + 0.5f - t.oy;
                 span.i0 = i0;
                 span.i1 = i1;
                 span.row = pixels + std::size_t(j) * width;
                 span.zrow = depth + std::size_t(j) * width;
                 written += kernel(span);
               });
    return written;
  }
  edge_spans(e, r.ymin, r.ymax, r.xmin, r.xmax,
             [&](std::int64_t j, std::int64_t i0, std::int64_t i1) {
               const float fy = float(j) + 0.5f - t.oy;
               Rgba8* row = pixels + std::size_t(j) * width;
               std::uint32_t* zrow = depth + std::size_t(j) * width;
               for (std::int64_t i = i0; i <= i1; ++i) {
                 const float fx = float(i) + 0.5f - t.ox;
                 const float z = t.z0 + t.dzdx * fx + t.dzdy * fy;
                 if (!depth_stage(s, zrow + i, z)) continue;
                 ++written;
                 if (s.shade == ShadeModel::flat) {
                   row[i] = t.flat;
                   continue;
                 }
                 row[i] = shade_fragment(s, planes, n, t.perspective, t.back_facing, fx, fy);
               }
             });
  return written;
}

std::uint64_t raster_line(const FragmentState& s, const Chunk& chunk, const LineRecord& l,
                          PixelRect clip) {
  Image& image = s.target->color();
  std::uint32_t* depth = s.target->depth().data();
  const std::size_t width = std::size_t(image.width());
  const std::int64_t dx = std::int64_t(l.xb) - l.xa, dy = std::int64_t(l.yb) - l.ya;
  const bool x_major = std::abs(dx) >= std::abs(dy);
  const double len2 = double(dx) * double(dx) + double(dy) * double(dy);
  const float* attr = chunk.pool.data() + l.attributes;
  const int w = l.width;
  constexpr int below = 0;  // setup moved the segment to the run's lowest fragment
  std::uint64_t written = 0;
  // The width-1 fragments may sit up to `below` pixels outside the tile and still widen
  // into it.
  PixelRect wide = clip;
  if (x_major) {
    wide.ymin -= w - 1 - below;
    wide.ymax += below;
  } else {
    wide.xmin -= w - 1 - below;
    wide.xmax += below;
  }
  line_fragments(l.xa, l.ya, l.xb, l.yb, wide, [&](std::int64_t i, std::int64_t j) {
    // t of the fragment centre projected on the segment (GL 1.5 section 3.4.1).
    const double px = double(i * kSubpixelOne + kSubpixelHalf) - l.xa;
    const double py = double(j * kSubpixelOne + kSubpixelHalf) - l.ya;
    const float t = float(std::clamp((px * dx + py * dy) / len2, 0.0, 1.0));
    const float z = l.za + t * (l.zb - l.za);
    Rgba8 color = l.flat;
    if (!l.flat_shaded) {
      const float qa = (1 - t) * l.inv_wa, qb = t * l.inv_wb;
      const float inv = 1.0f / (qa + qb);
      float c[8];
      for (int k = 0; k < l.count; ++k)
        c[k] = (qa * attr[k] + qb * attr[l.count + k]) * inv;
      if (s.secondary) {
        color = {to_unorm8(c[0] + c[4]), to_unorm8(c[1] + c[5]), to_unorm8(c[2] + c[6]),
                 to_unorm8(c[3])};
      } else {
        color = {to_unorm8(c[0]), to_unorm8(c[1]), to_unorm8(c[2]), to_unorm8(c[3])};
      }
    }
    for (int k = 0; k < w; ++k) {
      const std::int64_t fi = x_major ? i : i - below + k;
      const std::int64_t fj = x_major ? j - below + k : j;
      if (!clip.contains(fi, fj) || !s.bounds.contains(fi, fj)) continue;
      const std::size_t at = std::size_t(fj) * width + std::size_t(fi);
      if (!depth_stage(s, depth + at, z)) continue;
      image.pixels()[at] = color;
      ++written;
    }
  });
  return written;
}

std::uint64_t raster_fragment(const FragmentState& s, const FragmentRecord& f, PixelRect clip) {
  if (!clip.contains(f.x, f.y)) return 0;
  Image& image = s.target->color();
  const std::size_t at = std::size_t(f.y) * std::size_t(image.width()) + f.x;
  if (s.depth_test) {
    std::uint32_t& depth = s.target->depth().data()[at];
    if (!compare(s.depth_func, f.depth, depth)) return 0;
    if (s.depth_write) depth = f.depth;
  }
  image.pixels()[at] = f.color;
  return 1;
}

std::uint64_t raster_point(const FragmentState& s, const PointRecord& p, PixelRect clip) {
  Image& image = s.target->color();
  std::uint32_t* depth = s.target->depth().data();
  const std::size_t width = std::size_t(image.width());
  const PixelRect r = intersect(p.square, clip);
  std::uint64_t written = 0;
  for (std::int64_t j = r.ymin; j <= r.ymax; ++j) {
    for (std::int64_t i = r.xmin; i <= r.xmax; ++i) {
      const std::size_t at = std::size_t(j) * width + std::size_t(i);
      if (!depth_stage(s, depth + at, p.z)) continue;
      image.pixels()[at] = p.color;
      ++written;
    }
  }
  return written;
}

// ---------------------------------------------------------------------------------------
// The general path: every fragment goes through fog, coverage, the alpha test, the depth
// test, blending or the logic op and the colour mask.

// Float colour of a smooth or Phong fragment (the general path's shade_fragment).
inline void shade_values(const FragmentState& s, const float* planes, int n, bool perspective,
                         bool back_facing, float fx, float fy, float (&out)[4]) {
  float values[kMaxVaryings];
  interpolate_planes(planes, n, perspective, fx, fy, values);
  if (s.shade == ShadeModel::phong) {
    const Rgba8 c = lit_fragment(s, values, back_facing);
    out[0] = c.r / 255.0f;
    out[1] = c.g / 255.0f;
    out[2] = c.b / 255.0f;
    out[3] = c.a / 255.0f;
    return;
  }
  // Textured, the secondary colour is added after the texture environment.
  const bool sum = s.secondary && s.texture == nullptr;
  for (int k = 0; k < 4; ++k)
    out[k] = values[k] + (sum && k < 3 ? values[4 + k] : 0.0f);
}

// The texture coordinates (s / q, t / q) at (fx, fy) from the planes of s, t and q (all
// divided by w with perspective: the divisions cancel).
inline void texcoords_at(const FragmentState& s, const float* planes, bool perspective, float fx,
                         float fy, float& u, float& v) {
  const float* p = planes + 3 * (s.tex_varying + (perspective ? 1 : 0));
  const float sv = p[0] + p[1] * fx + p[2] * fy;
  const float tv = p[3] + p[4] * fx + p[5] * fy;
  const float qv = p[9] + p[10] * fx + p[11] * fy;
  u = sv / qv;
  v = tv / qv;
}

// GL's level of detail from the texture coordinates' derivatives in window space (GL 1.3
// section 3.8.8), scaled to the base level's texels.
inline float level_of_detail(const FragmentState& s, float dsdx, float dtdx, float dsdy,
                             float dtdy) {
  const float ux = dsdx * s.tex_width, vx = dtdx * s.tex_height;
  const float uy = dsdy * s.tex_width, vy = dtdy * s.tex_height;
  const float rho = std::max(std::sqrt(ux * ux + vx * vx), std::sqrt(uy * uy + vy * vy));
  return std::log2(rho);
}

// The texture environment applied to colour c with the texel at (u, v); then the
// secondary colour (`secondary`, or null) is added.
inline void texture_stage(const FragmentState& s, float u, float v, float lambda, float (&c)[4],
                          const float* secondary) {
  const Texel4 f{std::clamp(c[0], 0.0f, 1.0f), std::clamp(c[1], 0.0f, 1.0f),
                 std::clamp(c[2], 0.0f, 1.0f), std::clamp(c[3], 0.0f, 1.0f)};
  const Texel4 texel = s.sampler.sample(u, v, lambda);
  const Texel4 out = combine_env(s.env_mode, s.texture_base, f, texel, s.env_color);
  c[0] = out.r;
  c[1] = out.g;
  c[2] = out.b;
  c[3] = out.a;
  if (secondary != nullptr) {
    for (int k = 0; k < 3; ++k)
      c[k] += secondary[k];
  }
}

// Texturing a triangle's fragment at pixel (i, j): the level of detail is the one of its
// 2 x 2 quad, from differences across the quad, as GPUs and llvmpipe take it.
inline void texture_triangle_fragment(const FragmentState& s, const float* planes, int n,
                                      bool perspective, float ox, float oy, std::int64_t i,
                                      std::int64_t j, float (&c)[4]) {
  const float fx = float(i) + 0.5f - ox, fy = float(j) + 0.5f - oy;
  float u, v;
  texcoords_at(s, planes, perspective, fx, fy, u, v);
  float lambda = -1000;
  if (s.tex_lod) {
    const float qx = float(i & ~std::int64_t(1)) + 0.5f - ox;
    const float qy = float(j & ~std::int64_t(1)) + 0.5f - oy;
    float u00, v00, u10, v10, u01, v01;
    texcoords_at(s, planes, perspective, qx, qy, u00, v00);
    texcoords_at(s, planes, perspective, qx + 1, qy, u10, v10);
    texcoords_at(s, planes, perspective, qx, qy + 1, u01, v01);
    lambda = level_of_detail(s, u10 - u00, v10 - v00, u01 - u00, v01 - v00);
  }
  float secondary[3];
  const bool sum = s.secondary;
  if (sum) {
    float values[kMaxVaryings];
    interpolate_planes(planes, n, perspective, fx, fy, values);
    std::copy(values + 4, values + 7, secondary);
  }
  texture_stage(s, u, v, lambda, c, sum ? secondary : nullptr);
}

inline void to_floats(Rgba8 c, float (&out)[4]) {
  out[0] = c.r / 255.0f;
  out[1] = c.g / 255.0f;
  out[2] = c.b / 255.0f;
  out[3] = c.a / 255.0f;
}

inline std::uint8_t stencil_result(StencilOp op, std::uint8_t v, std::uint8_t ref) {
  switch (op) {
    case StencilOp::keep:
      return v;
    case StencilOp::zero:
      return 0;
    case StencilOp::replace:
      return ref;
    case StencilOp::incr:
      return v == 255 ? v : std::uint8_t(v + 1);
    case StencilOp::decr:
      return v == 0 ? v : std::uint8_t(v - 1);
    case StencilOp::invert:
      return std::uint8_t(~v);
    case StencilOp::incr_wrap:
      return std::uint8_t(v + 1);
    case StencilOp::decr_wrap:
      return std::uint8_t(v - 1);
  }
  return v;
}

// The stencil operation `op` on the stored value, through the write mask.
inline void stencil_update(const StencilState& st, StencilOp op, std::uint8_t* stored) {
  const std::uint8_t next = stencil_result(op, *stored, std::uint8_t(st.ref));
  *stored = std::uint8_t((*stored & ~st.write_mask) | (next & st.write_mask));
}

// The stencil and depth tests for one fragment in GL's order; true when it survives.
inline bool stencil_depth_stage(const FragmentState& s, std::size_t at, float z) {
  const StencilState& st = s.stencil;
  std::uint8_t* stored = s.target->stencil().data() + at;
  const std::uint32_t m = st.value_mask;
  if (!compare(st.func, std::uint32_t(st.ref) & m, std::uint32_t(*stored) & m)) {
    stencil_update(st, st.fail, stored);
    return false;
  }
  if (s.depth_test) {
    std::uint32_t* depth = s.target->depth().data() + at;
    const std::uint32_t incoming = depth_value(z);
    if (!compare(s.depth_func, incoming, *depth)) {
      stencil_update(st, st.depth_fail, stored);
      return false;
    }
    if (s.depth_write) *depth = incoming;
  }
  stencil_update(st, st.depth_pass, stored);
  return true;
}

// One fragment of the general path at buffer index `at`; true when it was written.
inline bool general_fragment(const FragmentState& s, std::size_t at, float z, float (&c)[4],
                             float fog, float coverage) {
  if (s.fog.enabled) {
    const float f = s.fog.per_fragment ? fog_factor(s.fog, fog) : std::clamp(fog, 0.0f, 1.0f);
    for (int k = 0; k < 3; ++k)
      c[k] = f * std::clamp(c[k], 0.0f, 1.0f) + (1 - f) * s.fog.color[k];
  }
  c[3] = std::clamp(c[3], 0.0f, 1.0f) * coverage;
  if (s.ops.alpha_test && !compare(s.ops.alpha_func, c[3], s.ops.alpha_ref)) return false;
  if (s.stencil.enabled) {
    if (!stencil_depth_stage(s, at, z)) return false;
  } else if (!depth_stage(s, s.target->depth().data() + at, z)) {
    return false;
  }
  const std::uint32_t src = std::uint32_t(unorm8(c[0])) | std::uint32_t(unorm8(c[1])) << 8 |
                            std::uint32_t(unorm8(c[2])) << 16 | std::uint32_t(unorm8(c[3])) << 24;
  auto* words = reinterpret_cast<std::uint32_t*>(s.target->color().pixels().data());
  words[at] = combine_word(s.ops, src, words[at]);
  return true;
}

// Fraction of the pixel centred at (px, py) inside a disc or a band, from the signed
// distance d of its centre to the boundary (positive inside): a one-pixel ramp.
inline float edge_coverage(float d) {
  return std::clamp(d + 0.5f, 0.0f, 1.0f);
}

std::uint64_t raster_triangle_general(const FragmentState& s, const Chunk& chunk,
                                      const TriangleRecord& t, PixelRect clip) {
  const std::size_t width = std::size_t(s.target->width());
  const PixelRect r = intersect(t.box, clip);
  std::uint64_t written = 0;
  const float* planes = chunk.pool.data() + t.planes;
  const float* fog = chunk.pool.data() + t.fog_planes;
  const int n = t.plane_count;
  float flat[4];
  to_floats(t.flat, flat);
  // The pixels i0..i1 of row j, each with the alpha factor coverage(i, j).
  const auto row = [&](std::int64_t j, std::int64_t i0, std::int64_t i1, auto&& coverage) {
    const float fy = float(j) + 0.5f - t.oy;
    const std::uint32_t stipple =
        s.polygon_stipple != nullptr ? s.polygon_stipple[j & 31] : 0xFFFFFFFFu;
    for (std::int64_t i = i0; i <= i1; ++i) {
      if (!(stipple >> (i & 31) & 1u)) continue;
      const float covered = coverage(i, j);
      if (covered <= 0) continue;
      const float fx = float(i) + 0.5f - t.ox;
      const float z = t.z0 + t.dzdx * fx + t.dzdy * fy;
      float c[4] = {flat[0], flat[1], flat[2], flat[3]};
      if (s.shade != ShadeModel::flat && n > 0) {
        shade_values(s, planes, n, t.perspective, t.back_facing, fx, fy, c);
      }
      if (s.texture != nullptr) {
        texture_triangle_fragment(s, planes, n, t.perspective, t.ox, t.oy, i, j, c);
      }
      float f = 0;
      if (t.has_fog) {
        f = (fog[3] + fog[4] * fx + fog[5] * fy) / (fog[0] + fog[1] * fx + fog[2] * fy);
      }
      const std::size_t at = std::size_t(j) * width + std::size_t(i);
      if (general_fragment(s, at, z, c, f, covered)) ++written;
    }
  };
  if (s.tex_span) {
    edge_spans(triangle_edges(t.x, t.y), r.ymin, r.ymax, r.xmin, r.xmax,
               [&](std::int64_t j, std::int64_t i0, std::int64_t i1) {
                 written += textured_span_avx2(s, t, planes, j, i0, i1);
               });
    return written;
  }
  if (!s.polygon_smooth) {
    const auto whole = [](std::int64_t, std::int64_t) { return 1.0f; };
    edge_spans(triangle_edges(t.x, t.y), r.ymin, r.ymax, r.xmin, r.xmax,
               [&](std::int64_t j, std::int64_t i0, std::int64_t i1) { row(j, i0, i1, whole); });
    return written;
  }
  // GL_POLYGON_SMOOTH: a fragment for every pixel square the triangle meets (the box holds
  // them all), its alpha times the area covered. Depth and colour are taken at the pixel
  // centre, inside the triangle or not, as GL 1.5 section 3.5.6 allows.
  const auto area = [&](std::int64_t i, std::int64_t j) {
    return float(triangle_pixel_coverage(t.x, t.y, i, j, kSubpixelOne));
  };
  for (std::int64_t j = r.ymin; j <= r.ymax; ++j)
    row(j, r.xmin, r.xmax, area);
  return written;
}

bool line_stipple_passes(const FragmentState& s, std::uint32_t counter) {
  return (s.line_stipple_pattern >> ((counter / std::uint32_t(s.line_stipple_factor)) % 16)) & 1u;
}

std::uint64_t raster_line_general(const FragmentState& s, const Chunk& chunk, const LineRecord& l,
                                  PixelRect clip) {
  const std::size_t width = std::size_t(s.target->width());
  const std::int64_t dx = std::int64_t(l.xb) - l.xa, dy = std::int64_t(l.yb) - l.ya;
  const bool x_major = std::abs(dx) >= std::abs(dy);
  const double len2 = double(dx) * double(dx) + double(dy) * double(dy);
  const float* attr = chunk.pool.data() + l.attributes;
  const int w = l.width;
  constexpr int below = 0;
  // The stipple counter advances once per pixel along the major axis: the fragment at
  // parameter u takes count floor(u * length) (Mesa's stipple stage cuts the segment
  // there).
  const double steps = double(x_major ? std::abs(dx) : std::abs(dy)) / kSubpixelOne;
  std::uint64_t written = 0;
  // Textured: the level of detail from the change of the texture coordinates per pixel
  // along the major axis (they do not change across the line).
  float tex_lambda = -1000;
  if (s.texture != nullptr && s.tex_lod && l.count > 0 && steps > 0) {
    const float* ta = attr + s.tex_varying;
    const float* tb = attr + l.count + s.tex_varying;
    const float ds = float((tb[0] / tb[3] - ta[0] / ta[3]) / steps);
    const float dt = float((tb[1] / tb[3] - ta[1] / ta[3]) / steps);
    tex_lambda = level_of_detail(s, ds, dt, 0, 0);
  }
  PixelRect wide = clip;
  if (x_major) {
    wide.ymin -= w - 1 - below;
    wide.ymax += below;
  } else {
    wide.xmin -= w - 1 - below;
    wide.xmax += below;
  }
  auto fragment = [&](std::int64_t i, std::int64_t j) {
    const double px = double(i * kSubpixelOne + kSubpixelHalf) - l.xa;
    const double py = double(j * kSubpixelOne + kSubpixelHalf) - l.ya;
    const float t = float(std::clamp((px * dx + py * dy) / len2, 0.0, 1.0));
    const float z = l.za + t * (l.zb - l.za);
    const float qa = (1 - t) * l.inv_wa, qb = t * l.inv_wb;
    const float inv = 1.0f / (qa + qb);
    float base[4];
    to_floats(l.flat, base);
    float vals[kMaxVaryings];
    for (int k = 0; k < l.count; ++k)
      vals[k] = (qa * attr[k] + qb * attr[l.count + k]) * inv;
    if (!l.flat_shaded) {
      const bool sum = s.secondary && s.texture == nullptr;
      for (int k = 0; k < 4; ++k)
        base[k] = vals[k] + (sum && k < 3 ? vals[4 + k] : 0.0f);
    }
    if (s.texture != nullptr) {
      const float* tc = vals + s.tex_varying;
      texture_stage(s, tc[0] / tc[3], tc[1] / tc[3], tex_lambda, base,
                    s.secondary && !l.flat_shaded ? vals + 4 : nullptr);
    }
    const float fog = (qa * l.fog_a + qb * l.fog_b) * inv;
    for (int k = 0; k < w; ++k) {
      const std::int64_t fi = x_major ? i : i - below + k;
      const std::int64_t fj = x_major ? j - below + k : j;
      if (!clip.contains(fi, fj) || !s.bounds.contains(fi, fj)) continue;
      float coverage = 1;
      if (s.line_smooth) {
        // Distance of the pixel centre to the segment's axis against half the width, and
        // past the ends.
        const double ax = double(l.axis[2]) - l.axis[0], ay = double(l.axis[3]) - l.axis[1];
        const double axis_len = std::sqrt(ax * ax + ay * ay);
        const double qx = double(fi * kSubpixelOne + kSubpixelHalf) - l.axis[0];
        const double qy = double(fj * kSubpixelOne + kSubpixelHalf) - l.axis[1];
        const double along = (qx * ax + qy * ay) / axis_len;
        const double across = std::abs(qx * ay - qy * ax) / axis_len;
        const double half = l.smooth_width / 2 * kSubpixelOne;
        const float side = float((half - across) / kSubpixelOne);
        const float ends = float(std::min(along, axis_len - along) / kSubpixelOne);
        coverage = edge_coverage(side) * edge_coverage(ends);
        if (coverage <= 0) continue;
      }
      float c[4] = {base[0], base[1], base[2], base[3]};
      const std::size_t at = std::size_t(fj) * width + std::size_t(fi);
      if (general_fragment(s, at, z, c, fog, coverage)) ++written;
    }
  };
  if (!s.line_stipple) {
    line_fragments(l.xa, l.ya, l.xb, l.yb, wide, fragment);
    return written;
  }
  // Stippled: the runs of set pattern bits become pieces of the segment, each rasterized
  // as a segment of its own, as Mesa's stipple stage does: count k covers the parameters
  // [k / length, (k + 1) / length), one count per pixel of the major axis.
  const int counts = int(std::ceil(steps));
  auto piece = [&](int from, int to) {
    const double t0 = from / steps, t1 = std::min(1.0, to / steps);
    const auto at = [&](std::int32_t a, std::int32_t b, double t) {
      return std::int32_t(std::lround(a + t * (double(b) - a)));
    };
    line_fragments(at(l.xa, l.xb, t0), at(l.ya, l.yb, t0), at(l.xa, l.xb, t1), at(l.ya, l.yb, t1),
                   wide, fragment);
  };
  int run = -1;
  for (int k = 0; k < counts; ++k) {
    const bool on = line_stipple_passes(s, l.stipple_start + std::uint32_t(k));
    if (on && run < 0) run = k;
    if (!on && run >= 0) {
      piece(run, k);
      run = -1;
    }
  }
  if (run >= 0) piece(run, counts);
  return written;
}

std::uint64_t raster_point_general(const FragmentState& s, const PointRecord& p, PixelRect clip) {
  const std::size_t width = std::size_t(s.target->width());
  const PixelRect r = intersect(p.square, clip);
  std::uint64_t written = 0;
  float base[4];
  to_floats(p.color, base);
  for (std::int64_t j = r.ymin; j <= r.ymax; ++j) {
    for (std::int64_t i = r.xmin; i <= r.xmax; ++i) {
      float coverage = 1;
      if (p.radius > 0) {
        // A smooth point is a disc: alpha times the area of the pixel square inside it.
        coverage = float(disc_pixel_coverage(p.cx, p.cy, p.radius, i, j));
        if (coverage <= 0) continue;
      }
      float c[4] = {base[0], base[1], base[2], base[3]};
      if (s.texture != nullptr) texture_stage(s, p.tex_s, p.tex_t, -1000, c, nullptr);
      const std::size_t at = std::size_t(j) * width + std::size_t(i);
      if (general_fragment(s, at, p.z, c, p.fog, coverage)) ++written;
    }
  }
  return written;
}
}  // namespace

bool setup_triangle(const FragmentState& state, const TileGrid& grid, const WindowVertex& a,
                    const WindowVertex& b, const WindowVertex& c, const float* va, const float* vb,
                    const float* vc, int varying_count, bool back_facing, Rgba8 flat, Chunk& chunk,
                    const float* fog) {
  const std::int64_t area2 = (std::int64_t(b.x) - a.x) * (std::int64_t(c.y) - a.y) -
                             (std::int64_t(c.x) - a.x) * (std::int64_t(b.y) - a.y);
  if (area2 == 0) return false;
  const WindowVertex* v[3] = {&a, &b, &c};
  const float* var[3] = {va, vb, vc};
  if (area2 < 0) {
    std::swap(v[1], v[2]);
    std::swap(var[1], var[2]);
  }
  TriangleRecord t;
  for (int k = 0; k < 3; ++k) {
    t.x[std::size_t(k)] = v[k]->x;
    t.y[std::size_t(k)] = v[k]->y;
  }
  const PixelRect box{first_centre(std::min({t.x[0], t.x[1], t.x[2]})),
                      first_centre(std::min({t.y[0], t.y[1], t.y[2]})),
                      last_centre(std::max({t.x[0], t.x[1], t.x[2]})),
                      last_centre(std::max({t.y[0], t.y[1], t.y[2]}))};
  t.box = intersect(box, state.bounds);
  if (state.polygon_smooth) {
    // Every pixel square the triangle meets, whether or not it holds a centre.
    const PixelRect touched{floor_div(std::min({t.x[0], t.x[1], t.x[2]}), kSubpixelOne),
                            floor_div(std::min({t.y[0], t.y[1], t.y[2]}), kSubpixelOne),
                            floor_div(std::max({t.x[0], t.x[1], t.x[2]}), kSubpixelOne),
                            floor_div(std::max({t.y[0], t.y[1], t.y[2]}), kSubpixelOne)};
    t.box = intersect(touched, state.bounds);
  }
  if (t.box.empty()) return false;
  // Drawn by bands: a triangle outside this chunk's band is another thread's, and the band
  // of its first row counts it.
  if (!band_meets(chunk, t.box.ymin, t.box.ymax)) return false;
  const bool counted = band_holds(chunk, t.box.ymin);
  // Most triangles of a finely tessellated mesh are about a pixel big: one whose box holds
  // at most four pixels is finished here. Those of its pixels whose centres are inside
  // (often none) become one-pixel fragments carrying depth and colour, computed from the
  // same planes and by the same expressions the tile rasterizer would use.
  std::int64_t tiny[4][2];
  int tiny_count = -1;
  if (!state.general && (t.box.xmax - t.box.xmin + 1) * (t.box.ymax - t.box.ymin + 1) <= 4) {
    // Each of the (at most four) centres in the box, in rows from the bottom: written to
    // the next slot whether inside or not, the slot kept only when inside, so that which
    // centres are inside (unpredictable on a fine mesh) costs no branch.
    // Drawn by bands, only the centres in the band's rows are kept, though any centre
    // inside decides what the triangle counts for.
    tiny_count = 0;
    std::int64_t inside = 0;
    const TriangleEdges e = triangle_edges(t.x, t.y);
    for (std::int64_t j = t.box.ymin; j <= t.box.ymax; ++j) {
      const std::int64_t held = band_holds(chunk, j) ? 1 : 0;
      for (std::int64_t i = t.box.xmin; i <= t.box.xmax; ++i) {
        const std::int64_t f0 = e.a[0] * i + e.b[0] * j + e.c[0];
        const std::int64_t f1 = e.a[1] * i + e.b[1] * j + e.c[1];
        const std::int64_t f2 = e.a[2] * i + e.b[2] * j + e.c[2];
        const std::int64_t in = (f0 | f1 | f2) >= 0 ? 1 : 0;
        tiny[tiny_count][0] = i;
        tiny[tiny_count][1] = j;
        inside |= in;
        tiny_count += int(in & held);
      }
    }
    if (inside == 0) return false;
    if (tiny_count == 0) return counted;
  }
  t.back_facing = back_facing;
  t.flat = flat;
  constexpr float kToPixels = 1.0f / kSubpixelOne;
  t.ox = float(t.x[0]) * kToPixels;
  t.oy = float(t.y[0]) * kToPixels;
  // Flat shading passes varyings only when textured (the texture coordinates).
  const bool needs_planes = state.depth_test || varying_count > 0;
  if (!needs_planes && tiny_count < 0 &&
      !(state.general && fog != nullptr)) {  // flat without depth: coverage is all there is
    const std::uint32_t index = std::uint32_t(chunk.triangles.size());
    chunk.triangles.push_back(t);
    bin(grid, t.box, kTriangleRecord << 30 | index, chunk);
    return counted;
  }
  PlaneSetup plane;
  plane.x1 = float(t.x[1] - t.x[0]) * kToPixels;
  plane.y1 = float(t.y[1] - t.y[0]) * kToPixels;
  plane.x2 = float(t.x[2] - t.x[0]) * kToPixels;
  plane.y2 = float(t.y[2] - t.y[0]) * kToPixels;
  plane.inv_det = float(kSubpixelOne) * float(kSubpixelOne) / float(std::abs(area2));
  if (state.depth_test) {
    float zp[3];
    plane.fit(v[0]->z, v[1]->z, v[2]->z, zp);
    t.z0 = zp[0];
    t.dzdx = zp[1];
    t.dzdy = zp[2];
    if (state.offset_fill) {
      // GL 1.5 section 3.5.5: factor times the larger depth slope plus units times the
      // minimum resolvable difference, constant over the polygon.
      t.z0 += state.offset_factor * std::max(std::abs(t.dzdx), std::abs(t.dzdy)) +
              state.offset_units * kDepthUnit;
    }
  }
  // The depth of each centre kept, in the depth buffer's units. Drawn in order, a pixel's
  // stored depth only moves, until the draw ends, the way that makes the test harder to
  // pass (GL_LESS, GL_LEQUAL: it falls; GL_GREATER, GL_GEQUAL: it rises; GL_EQUAL: it
  // stays): a centre that fails the test now fails it when its record is rasterized, and
  // is dropped before it is shaded. The band's thread alone writes its rows, so the read
  // races with nothing.
  std::uint32_t tiny_depth[4] = {0, 0, 0, 0};
  if (tiny_count > 0 && state.depth_test) {
    const bool drop = chunk.in_order && state.depth_func != CompareFunc::notequal &&
                      state.depth_func != CompareFunc::always;
    const std::uint32_t* depth = state.target->depth().data();
    const std::size_t width = std::size_t(state.target->width());
    int kept = 0;
    for (int k = 0; k < tiny_count; ++k) {
      const float fx = float(tiny[k][0]) + 0.5f - t.ox;
      const float fy = float(tiny[k][1]) + 0.5f - t.oy;
      const std::uint32_t z = depth_value(t.z0 + t.dzdx * fx + t.dzdy * fy);
      if (drop && !compare(state.depth_func, z,
                           depth[std::size_t(tiny[k][1]) * width + std::size_t(tiny[k][0])])) {
        continue;
      }
      tiny[kept][0] = tiny[k][0];
      tiny[kept][1] = tiny[k][1];
      tiny_depth[kept] = z;
      ++kept;
    }
    if (kept == 0) return counted;
    tiny_count = kept;
  }
  t.planes = std::uint32_t(chunk.pool.size());
  // A triangle finished here needs its planes only until its fragments are shaded.
  float tiny_planes[3 * (kMaxVaryings + 1)];  // and the plane of 1/w
  if (varying_count > 0) {
    t.perspective = !(v[0]->inv_w == v[1]->inv_w && v[1]->inv_w == v[2]->inv_w);
    t.plane_count = std::uint8_t(varying_count + (t.perspective ? 1 : 0));
    float* out = tiny_planes;
    if (tiny_count < 0) {
      chunk.pool.resize(chunk.pool.size() + 3 * std::size_t(t.plane_count));
      out = chunk.pool.data() + t.planes;
    }
    if (t.perspective) {
      plane.fit(v[0]->inv_w, v[1]->inv_w, v[2]->inv_w, out);
      out += 3;
      for (int k = 0; k < varying_count; ++k, out += 3) {
        plane.fit(var[0][k] * v[0]->inv_w, var[1][k] * v[1]->inv_w, var[2][k] * v[2]->inv_w, out);
      }
    } else {
      for (int k = 0; k < varying_count; ++k, out += 3) {
        plane.fit(var[0][k], var[1][k], var[2][k], out);
      }
    }
  }
  if (state.general && fog != nullptr) {
    // The fog values in the order of the vertices (counter-clockwise).
    const float fog_values[3] = {fog[0], area2 < 0 ? fog[2] : fog[1], area2 < 0 ? fog[1] : fog[2]};
    t.has_fog = true;
    t.fog_planes = std::uint32_t(chunk.pool.size());
    chunk.pool.resize(chunk.pool.size() + 6);
    float* out = chunk.pool.data() + t.fog_planes;
    plane.fit(v[0]->inv_w, v[1]->inv_w, v[2]->inv_w, out);
    plane.fit(fog_values[0] * v[0]->inv_w, fog_values[1] * v[1]->inv_w, fog_values[2] * v[2]->inv_w,
              out + 3);
  }
  if (tiny_count > 0) {
    const float* planes = tiny_planes;
    for (int k = 0; k < tiny_count; ++k) {
      const float fx = float(tiny[k][0]) + 0.5f - t.ox;
      const float fy = float(tiny[k][1]) + 0.5f - t.oy;
      FragmentRecord f;
      f.x = std::uint16_t(tiny[k][0]);
      f.y = std::uint16_t(tiny[k][1]);
      f.depth = tiny_depth[k];
      f.color =
          state.shade == ShadeModel::flat
              ? t.flat
              : shade_fragment(state, planes, t.plane_count, t.perspective, t.back_facing, fx, fy);
      const std::uint32_t index = std::uint32_t(chunk.fragments.size());
      chunk.fragments.push_back(f);
      bin(grid, {tiny[k][0], tiny[k][1], tiny[k][0], tiny[k][1]}, kFragmentRecord << 30 | index,
          chunk);
    }
    return counted;
  }
  const std::uint32_t index = std::uint32_t(chunk.triangles.size());
  chunk.triangles.push_back(t);
  bin(grid, t.box, kTriangleRecord << 30 | index, chunk);
  return counted;
}

void setup_line(const FragmentState& state, const TileGrid& grid, const WindowVertex& a,
                const WindowVertex& b, int varying_count, double width, bool flat_shaded,
                Rgba8 flat, Chunk& chunk, const LineExtras& extras) {
  if (a.x == b.x && a.y == b.y) return;
  LineRecord l;
  l.xa = a.x;
  l.ya = a.y;
  l.xb = b.x;
  l.yb = b.y;
  l.za = a.z;
  l.zb = b.z;
  l.inv_wa = a.inv_w;
  l.inv_wb = b.inv_w;
  l.width = std::max(1, int(std::lround(width)));
  l.flat_shaded = flat_shaded || varying_count == 0;
  l.flat = flat;
  l.fog_a = extras.fog_a;
  l.fog_b = extras.fog_b;
  l.stipple_start = extras.stipple_start;
  if (state.line_smooth) {
    // The band of the given width with a half-pixel ramp on each side and past each end,
    // as Mesa's antialiased lines cover: the fragments come from the segment lengthened
    // by a pixel at both ends and widened by two.
    l.smooth_width = float(std::max(width, 1.0));
    l.width = int(std::ceil(width)) + 2;
    l.axis[0] = a.x;
    l.axis[1] = a.y;
    l.axis[2] = b.x;
    l.axis[3] = b.y;
    const double ddx = double(b.x) - a.x, ddy = double(b.y) - a.y;
    const double len = std::sqrt(ddx * ddx + ddy * ddy);
    const auto ext_x = std::int32_t(std::lround(ddx / len * kSubpixelOne));
    const auto ext_y = std::int32_t(std::lround(ddy / len * kSubpixelOne));
    l.xa -= ext_x;
    l.ya -= ext_y;
    l.xb += ext_x;
    l.yb += ext_y;
  }
  if (l.width > 1) {
    // GL 1.5 section 3.4.2: a wide line is the width-1 segment moved down (x-major) or
    // left (y-major) by (w - 1) / 2, each fragment growing into a run of w upward or
    // rightward.
    const std::int32_t shift = (l.width - 1) * kSubpixelHalf;
    if (std::abs(std::int64_t(b.x) - a.x) >= std::abs(std::int64_t(b.y) - a.y)) {
      l.ya -= shift;
      l.yb -= shift;
    } else {
      l.xa -= shift;
      l.xb -= shift;
    }
  }
  const std::int64_t grow = l.width;  // wide lines spread up to width pixels sideways
  PixelRect box{floor_div(std::min(a.x, b.x), kSubpixelOne) - grow,
                floor_div(std::min(a.y, b.y), kSubpixelOne) - grow,
                floor_div(std::max(a.x, b.x), kSubpixelOne) + grow,
                floor_div(std::max(a.y, b.y), kSubpixelOne) + grow};
  l.box = intersect(box, state.bounds);
  if (l.box.empty() || !band_meets(chunk, l.box.ymin, l.box.ymax)) return;
  l.attributes = std::uint32_t(chunk.pool.size());
  if (varying_count > 0) {  // flat and textured: the texture coordinates
    l.count = std::uint8_t(varying_count);
    chunk.pool.insert(chunk.pool.end(), a.varyings, a.varyings + varying_count);
    chunk.pool.insert(chunk.pool.end(), b.varyings, b.varyings + varying_count);
  }
  const std::uint32_t index = std::uint32_t(chunk.lines.size());
  chunk.lines.push_back(l);
  bin(grid, l.box, kLineRecord << 30 | index, chunk);
}

void setup_point(const FragmentState& state, const TileGrid& grid, float x, float y, float z,
                 double size, Rgba8 color, Chunk& chunk, float fog, const float* texcoord) {
  // GL 1.5 section 3.3: an odd size centres the square on the pixel holding the point, an
  // even size on the nearest pixel corner.
  const std::int64_t w = std::max<std::int64_t>(1, std::llround(size));
  std::int64_t i0, j0;
  if (w % 2 == 1) {
    i0 = std::int64_t(std::floor(x)) - (w - 1) / 2;
    j0 = std::int64_t(std::floor(y)) - (w - 1) / 2;
  } else {
    i0 = std::int64_t(std::floor(x + 0.5f)) - w / 2;
    j0 = std::int64_t(std::floor(y + 0.5f)) - w / 2;
  }
  PointRecord p;
  p.square = intersect({i0, j0, i0 + w - 1, j0 + w - 1}, state.bounds);
  if (state.point_smooth) {
    // A disc of the given diameter centred on the point (GL 1.5 section 3.3.1), over the
    // pixel squares its bounding square meets.
    p.cx = x;
    p.cy = y;
    p.radius = float(std::max(size, 1.0) / 2);
    const PixelRect box{
        std::int64_t(std::floor(x - p.radius)), std::int64_t(std::floor(y - p.radius)),
        std::int64_t(std::floor(x + p.radius)), std::int64_t(std::floor(y + p.radius))};
    p.square = intersect(box, state.bounds);
  }
  if (p.square.empty() || !band_meets(chunk, p.square.ymin, p.square.ymax)) return;
  p.fog = fog;
  p.z = z;
  p.color = color;
  if (texcoord != nullptr) {
    p.tex_s = texcoord[0] / texcoord[3];
    p.tex_t = texcoord[1] / texcoord[3];
  }
  const std::uint32_t index = std::uint32_t(chunk.points.size());
  chunk.points.push_back(p);
  bin(grid, p.square, kPointRecord << 30 | index, chunk);
}

namespace {

inline std::uint64_t raster_entry(const FragmentState& state, const Chunk& chunk,
                                  std::uint32_t entry, PixelRect clip) {
  const std::uint32_t index = entry_index(entry);
  if (state.general) {
    switch (entry >> 30) {
      case kTriangleRecord:
        return raster_triangle_general(state, chunk, chunk.triangles[index], clip);
      case kLineRecord:
        return raster_line_general(state, chunk, chunk.lines[index], clip);
      default:  // points (setup makes fragment records on the plain path only)
        return raster_point_general(state, chunk.points[index], clip);
    }
  }
  switch (entry >> 30) {
    case kTriangleRecord:
      return raster_triangle(state, chunk, chunk.triangles[index], clip);
    case kLineRecord:
      return raster_line(state, chunk, chunk.lines[index], clip);
    case kPointRecord:
      return raster_point(state, chunk.points[index], clip);
    default:
      return raster_fragment(state, chunk.fragments[index], clip);
  }
}

std::uint64_t raster_entries(const FragmentState& state, const Chunk& chunk,
                             const std::vector<std::uint32_t>& entries, PixelRect clip) {
  std::uint64_t written = 0;
  for (std::uint32_t entry : entries)
    written += raster_entry(state, chunk, entry, clip);
  return written;
}

// The rows a record's pixels lie in.
std::pair<std::int64_t, std::int64_t> entry_rows(const Chunk& chunk, std::uint32_t entry) {
  const std::uint32_t index = entry_index(entry);
  switch (entry >> 30) {
    case kTriangleRecord:
      return {chunk.triangles[index].box.ymin, chunk.triangles[index].box.ymax};
    case kLineRecord:
      return {chunk.lines[index].box.ymin, chunk.lines[index].box.ymax};
    case kPointRecord:
      return {chunk.points[index].square.ymin, chunk.points[index].square.ymax};
    default:
      return {chunk.fragments[index].y, chunk.fragments[index].y};
  }
}

}  // namespace

std::uint64_t raster_tile(const FragmentState& state, const TileGrid& grid, const Chunk& chunk,
                          int tile) {
  return raster_entries(state, chunk, chunk.bins[std::size_t(tile)],
                        intersect(tile_rect(grid, tile), state.bounds));
}

std::uint64_t raster_in_order(const FragmentState& state, const Chunk& chunk) {
  if (chunk.bands == 1) return raster_entries(state, chunk, chunk.bins[0], state.bounds);
  // Each record inside each tile row of the band it meets (most meet one: setup keeps
  // only those that meet the band, and fragment records only in it).
  std::uint64_t written = 0;
  const int step = chunk.bands * kBandRows;
  for (std::uint32_t entry : chunk.bins[0]) {
    if (entry >> 30 == kFragmentRecord) {  // made only in the band's rows
      written += raster_fragment(state, chunk.fragments[entry_index(entry)], state.bounds);
      continue;
    }
    const auto [y0, y1] = entry_rows(chunk, entry);
    std::int64_t top = (y0 >> kBandShift) * kBandRows;
    while (chunk.band_of_row[std::size_t(top >> kBandShift)] != chunk.band)
      top += kBandRows;
    for (; top <= y1; top += step) {
      PixelRect clip = state.bounds;
      clip.ymin = std::max(clip.ymin, top);
      clip.ymax = std::min(clip.ymax, top + kBandRows - 1);
      written += raster_entry(state, chunk, entry, clip);
    }
  }
  return written;
}

}  // namespace rastrum::render3d::detail
