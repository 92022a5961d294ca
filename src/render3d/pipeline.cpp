#include "rastrum/render3d/pipeline.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <string>
#include <thread>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "render3d/clip_p.hpp"
#include "render3d/raster3d_p.hpp"
#include "render3d/texture_spans_p.hpp"
#include "render3d/worker_pool_p.hpp"

namespace rastrum::render3d {

using detail::Chunk;
using detail::FragmentState;
using detail::PlaneMask;
using detail::TileGrid;
using detail::WindowVertex;

// ---------------------------------------------------------------------------------------
// Framebuffer, buffers, clip planes

Result<Framebuffer> Framebuffer::create(int width, int height) {
  Result<Image> color = Image::create(width, height, {0, 0, 0, 0});
  if (!color) return color.error();
  Framebuffer fb;
  fb.color_ = std::move(color.value());
  fb.depth_.assign(std::size_t(width) * std::size_t(height), kDepthMax);
  fb.stencil_.assign(std::size_t(width) * std::size_t(height), 0);
  return fb;
}

void Framebuffer::clear_stencil(std::uint8_t value) {
  std::fill(stencil_.begin(), stencil_.end(), value);
}

void Framebuffer::clear_depth(double d) {
  d = std::clamp(std::isnan(d) ? 1.0 : d, 0.0, 1.0);
  std::fill(depth_.begin(), depth_.end(), std::uint32_t(std::lround(d * kDepthMax)));
}

namespace {

// What one glClear writes: the box [x0, x1) x [y0, y1) (the scissor box within the buffer),
// and for each buffer whether it is written and with what.
struct ClearOp {
  std::int64_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool color = false, depth = false, stencil = false;
  std::uint32_t color_word = 0, color_mask = 0, depth_value = 0;
  std::uint8_t stencil_value = 0, stencil_mask = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1 || (!color && !depth && !stencil); }
};

ClearOp make_clear_op(const Framebuffer& target, const RenderState& state,
                      const ClearRequest& request) {
  ClearOp c;
  c.x1 = target.width();
  c.y1 = target.height();
  if (state.scissor.enabled) {
    const ScissorState& s = state.scissor;
    c.x0 = std::max<std::int64_t>(c.x0, s.x);
    c.y0 = std::max<std::int64_t>(c.y0, s.y);
    c.x1 = std::min<std::int64_t>(c.x1, std::int64_t(s.x) + std::max(0, s.width));
    c.y1 = std::min<std::int64_t>(c.y1, std::int64_t(s.y) + std::max(0, s.height));
  }
  c.color_mask = detail::color_write_mask(state.color_mask);
  c.color = request.color && c.color_mask != 0;
  c.depth = request.depth && state.depth_mask;
  c.stencil = request.stencil && state.stencil.write_mask != 0;
  c.stencil_value = request.stencil_value;
  c.stencil_mask = state.stencil.write_mask;
  const RgbaF& v = request.color_value;
  c.color_word = std::bit_cast<std::uint32_t>(
      Rgba8{detail::unorm8(v.r), detail::unorm8(v.g), detail::unorm8(v.b), detail::unorm8(v.a)});
  const double d =
      std::clamp(std::isnan(request.depth_value) ? 1.0 : request.depth_value, 0.0, 1.0);
  c.depth_value = std::uint32_t(std::lround(d * Framebuffer::kDepthMax));
  return c;
}

// Clears the part of `c` inside `box` (inclusive pixel bounds). Unless `keep_in_cache`,
// rows of whole aligned 16-byte groups take non-temporal stores.
void apply_clear(Framebuffer& target, const ClearOp& c, PixelRect box, bool keep_in_cache) {
  const std::int64_t x0 = std::max(c.x0, box.xmin), x1 = std::min(c.x1, box.xmax + 1);
  const std::int64_t y0 = std::max(c.y0, box.ymin), y1 = std::min(c.y1, box.ymax + 1);
  if (x0 >= x1 || y0 >= y1) return;
  const std::size_t width = std::size_t(target.width());
  auto* words = reinterpret_cast<std::uint32_t*>(target.color().pixels().data());
  if (keep_in_cache && x0 == 0 && x1 == std::int64_t(width) &&
      (!c.color || c.color_mask == 0xFFFFFFFFu)) {
    // Whole rows: one contiguous fill of each buffer.
    const std::size_t first = std::size_t(y0) * width, count = std::size_t(y1 - y0) * width;
    if (c.color) detail::fill_words(words + first, count, c.color_word);
    if (c.depth) detail::fill_words(target.depth().data() + first, count, c.depth_value);
    if (c.stencil && c.stencil_mask == 0xFF) {
      std::fill_n(target.stencil().data() + first, count, c.stencil_value);
    } else if (c.stencil) {
      std::uint8_t* st = target.stencil().data() + first;
      for (std::size_t k = 0; k < count; ++k)
        st[k] = std::uint8_t((st[k] & ~c.stencil_mask) | (c.stencil_value & c.stencil_mask));
    }
    return;
  }
  const auto fill = [&](std::uint32_t* row, std::uint32_t value) {
#if defined(__SSE2__)
    if (!keep_in_cache && (reinterpret_cast<std::uintptr_t>(row + x0) & 15) == 0 &&
        (x1 - x0) % 4 == 0) {
      const __m128i v = _mm_set1_epi32(std::int32_t(value));
      for (std::int64_t i = x0; i < x1; i += 4)
        _mm_stream_si128(reinterpret_cast<__m128i*>(row + i), v);
      return;
    }
#endif
    detail::fill_words(row + x0, std::size_t(x1 - x0), value);
  };
  for (std::int64_t j = y0; j < y1; ++j) {
    if (c.color) {
      std::uint32_t* row = words + std::size_t(j) * width;
      if (c.color_mask == 0xFFFFFFFFu) {
        fill(row, c.color_word);
      } else {
        for (std::int64_t i = x0; i < x1; ++i)
          row[i] = (row[i] & ~c.color_mask) | (c.color_word & c.color_mask);
      }
    }
    if (c.depth) fill(target.depth().data() + std::size_t(j) * width, c.depth_value);
    if (c.stencil) {
      std::uint8_t* row = target.stencil().data() + std::size_t(j) * width;
      for (std::int64_t i = x0; i < x1; ++i)
        row[i] = std::uint8_t((row[i] & ~c.stencil_mask) | (c.stencil_value & c.stencil_mask));
    }
  }
#if defined(__SSE2__)
  if (!keep_in_cache) _mm_sfence();  // streamed stores are ordered before the clear ends
#endif
}

}  // namespace

void clear_buffers(Framebuffer& target, const RenderState& state, const ClearRequest& request) {
  const ClearOp c = make_clear_op(target, state, request);
  if (c.empty()) return;
  apply_clear(target, c, target.color().bounds(), true);
}

namespace {

template <class T>
Status copy_array(const T* data, int size, std::size_t stride, std::size_t count,
                  std::vector<T>& out, const char* name, int min_size, int max_size) {
  if (data == nullptr) return {};
  if (size < min_size || size > max_size) {
    return make_error(std::string(name) + " array: " + std::to_string(size) +
                      " components per vertex, expected " + std::to_string(min_size) + " to " +
                      std::to_string(max_size));
  }
  const std::size_t step = stride == 0 ? std::size_t(size) * sizeof(T) : stride;
  out.resize(count * std::size_t(size));
  const auto* bytes = reinterpret_cast<const unsigned char*>(data);
  for (std::size_t v = 0; v < count; ++v) {
    std::memcpy(out.data() + v * std::size_t(size), bytes + v * step,
                std::size_t(size) * sizeof(T));
  }
  return {};
}

}  // namespace

Result<VertexBuffer> VertexBuffer::create(const VertexArrays& arrays) {
  VertexBuffer b;
  const std::size_t n = arrays.count;
  const VertexArrays& a = arrays;
  if (Status s = copy_array(a.positions.data, a.positions.size, a.positions.stride, n, b.positions_,
                            "position", 2, 4);
      !s)
    return s.error();
  if (Status s = copy_array(a.normals.data, a.normals.size, a.normals.stride, n, b.normals_,
                            "normal", 3, 3);
      !s)
    return s.error();
  if (Status s =
          copy_array(a.colors.data, a.colors.size, a.colors.stride, n, b.colors_, "colour", 3, 4);
      !s)
    return s.error();
  if (Status s = copy_array(a.colors8.data, a.colors8.size, a.colors8.stride, n, b.colors8_,
                            "colour", 3, 4);
      !s)
    return s.error();
  if (Status s = copy_array(a.texcoords.data, a.texcoords.size, a.texcoords.stride, n, b.texcoords_,
                            "texture coordinate", 1, 4);
      !s)
    return s.error();
  if (a.edge_flags != nullptr) {
    const std::size_t step = a.edge_flag_stride == 0 ? 1 : a.edge_flag_stride;
    b.edge_flags_.resize(n);
    for (std::size_t v = 0; v < n; ++v)
      b.edge_flags_[v] = a.edge_flags[v * step];
  }
  b.view_.count = n;
  auto view = [&](const std::vector<float>& v, const FloatArray& src) {
    return v.empty() && src.data == nullptr ? FloatArray{} : FloatArray{v.data(), src.size, 0};
  };
  b.view_.positions = view(b.positions_, a.positions);
  b.view_.normals = view(b.normals_, a.normals);
  b.view_.colors = view(b.colors_, a.colors);
  b.view_.texcoords = view(b.texcoords_, a.texcoords);
  if (a.colors8.data != nullptr) b.view_.colors8 = {b.colors8_.data(), a.colors8.size, 0};
  if (a.edge_flags != nullptr) b.view_.edge_flags = b.edge_flags_.data();
  return b;
}

Status set_clip_plane(RenderState& state, int index, Vec4 plane, const Mat4& modelview) {
  if (index < 0 || index >= 6) {
    return make_error("clip plane " + std::to_string(index) + ": expected 0 to 5");
  }
  const std::optional<Mat4> inv = inverse(modelview);
  if (!inv) return make_error("clip plane: the modelview matrix is singular");
  // The plane is a row vector: p_eye = p_object M^-1.
  const Mat4& m = *inv;
  const double p[4] = {plane.x, plane.y, plane.z, plane.w};
  double out[4];
  for (int c = 0; c < 4; ++c) {
    out[c] = 0;
    for (int r = 0; r < 4; ++r)
      out[c] += p[r] * m.m[r][c];
  }
  state.clip_planes[std::size_t(index)] = Vec4{out[0], out[1], out[2], out[3]};
  return {};
}

// ---------------------------------------------------------------------------------------
// The renderer

namespace {

constexpr std::size_t kVertexBlock = 1024;
constexpr std::size_t kChunkPrimitives = 1024;
constexpr std::size_t kBatchChunks = 5;
// The queue holds at most this many primitives (two batches): more records than stay in
// cache between setup and rasterization slow a large draw down (measured on W1: batches of
// 5,120 were faster than 4,096 and 6,144).
constexpr std::size_t kMaxPendingPrimitives = 2 * kBatchChunks * kChunkPrimitives;

using V4f = float __attribute__((vector_size(16)));

// Floats per post-transform vertex and where each attribute sits.
struct Layout {
  int stride = 8;
  int front = 4;        // primary colour (phong: the unlit colour), then secondary
  int back = -1;        // two-sided lighting: back primary, then back secondary
  int varyings = 4;     // floats interpolated per facing
  int user_offset = 0;  // user clip distances
  int user_count = 0;
  int fog = -1;  // fog on: the vertex's fog coordinate or factor
  int tex = -1;  // textured: s, t, r, q at this offset in each facing's varyings
};

struct FloatMatrices {
  V4f mv[4], mvp[4];  // by columns
  float normal[9];
};

bool finite(const Mat4& m) {
  for (const auto& row : m.m)
    for (double v : row)
      if (!std::isfinite(v)) return false;
  return true;
}

// M v for a matrix stored by columns (four vectors): one multiply-add per column.
inline void mul4(const V4f* columns, const float* v, float* out) {
  const V4f r = columns[0] * v[0] + columns[1] * v[1] + columns[2] * v[2] + columns[3] * v[3];
  std::memcpy(out, &r, sizeof r);
}

// Nearest integer, ties to even, as the hardware's conversion does (std::lrint, inlined).
inline std::int32_t round_to_int(float v) {
#if defined(__SSE__)
  return _mm_cvt_ss2si(_mm_set_ss(v));
#else
  return std::int32_t(std::lrint(v));
#endif
}

template <class T>
const T* element(const T* data, int size, std::size_t stride, std::size_t v) {
  const std::size_t step = stride == 0 ? std::size_t(size) * sizeof(T) : stride;
  return reinterpret_cast<const T*>(reinterpret_cast<const unsigned char*>(data) + v * step);
}

// How many vertices a primitive of the mode takes, and how many primitives n vertices
// make.
std::size_t primitive_count(Primitive mode, std::size_t n) {
  switch (mode) {
    case Primitive::points:
      return n;
    case Primitive::lines:
      return n / 2;
    case Primitive::line_strip:
      return n >= 2 ? n - 1 : 0;
    case Primitive::line_loop:
      return n >= 2 ? n : 0;
    case Primitive::triangles:
      return n / 3;
    case Primitive::triangle_strip:
    case Primitive::triangle_fan:
      return n >= 3 ? n - 2 : 0;
    case Primitive::quads:
      return n / 4;
    case Primitive::quad_strip:
      return n >= 4 ? (n - 2) / 2 : 0;
    case Primitive::polygon:
      return n >= 3 ? 1 : 0;
  }
  return 0;
}

}  // namespace

struct Renderer::Impl {
  explicit Impl(int threads) : pool(threads) {}

  detail::WorkerPool pool;
  DrawStats stats;

  // Per draw.
  const RenderState* state = nullptr;
  const VertexArrays* arrays = nullptr;
  Layout layout;
  FloatMatrices mats{};
  float view_scale[3]{}, view_offset[3]{};
  PlaneMask planes = 0;
  std::array<Vec4, 6> user_planes{};
  FragmentState fragment;
  TileGrid grid;

  std::vector<float> vertices;  // layout.stride floats per vertex
  std::vector<WindowVertex> window;
  std::vector<PlaneMask> codes;
  std::vector<std::uint8_t> used;
  // Chunks [0, pending_chunks) hold the queued draws' records; the rest are spare.
  std::vector<Chunk> chunks;
  std::vector<std::uint64_t> counts;

  // The queue of set-up draws and clears waiting for `flush` (GL's order), all for one
  // target, and the tiles they touch.
  struct PendingOp {
    bool is_clear = false;
    FragmentState fragment;
    std::optional<LightingState> light;      // phong: the lighting the fragments use
    std::shared_ptr<const Texture> texture;  // textured: kept alive until the flush
    std::array<std::uint32_t, 32> stipple{};
    std::size_t chunk_begin = 0, chunk_end = 0;
    ClearOp clear;
  };
  bool deferred = false;
  std::vector<PendingOp> pending;
  std::size_t pending_chunks = 0, pending_primitives = 0;
  Framebuffer* pending_target = nullptr;
  TileGrid pending_grid;
  std::vector<std::uint32_t> tile_list;
  std::vector<std::uint8_t> tile_seen, tile_drawn;  // per tile: listed; a draw touches it

  void queue_for(Framebuffer& target);
  void list_tile(std::uint32_t tile);  // the flush visits it
  void mark_tiles(const std::vector<std::uint32_t>& touched);
  void flush();

  // Each worker's own; aligned so that two workers never share a cache line.
  struct alignas(64) Scratch {
    std::vector<float> polygon, clipped, clip_scratch;
    std::vector<WindowVertex> window;
    std::vector<const WindowVertex*> wp;
    std::vector<const float*> vp;
    std::vector<float> eye, normals, light_in, primary, secondary, back_primary, back_secondary;
    std::vector<std::uint8_t> flags, clipped_flags;
    std::vector<const float*> records;
  };
  std::vector<Scratch> scratch;

  Status validate(const Framebuffer& target, const RenderState& s, const VertexArrays& a,
                  const DrawCall& call) const;
  void prepare(Framebuffer& target, const RenderState& s);
  void transform_block(std::size_t begin, std::size_t end, Scratch& sc);
  template <int kPositionSize, int kColorKind>
  void transform_unlit(std::size_t begin, std::size_t end);
  [[gnu::always_inline]] inline WindowVertex to_window(const float* v) const;
  Rgba8 flat_color(const float* v, bool back) const;
  // Vertex v's texture coordinates (array or current value, glTexGen, the texture matrix)
  // into each facing's varyings of its record `out`.
  void texture_coordinates(std::size_t v, const float* object, const float* eye,
                           const float* normal, float* out) const;
  // Drawn by bands, what a band does with a polygon: leaves it (its vertices are clipped
  // by no plane and span no row of the band), draws it, or draws it and counts it when it
  // is culled (the band of the first row inside the bounds; band 0 for clipped polygons
  // and those whose rows miss the bounds).
  static constexpr int kOutsideBand = 0, kInBand = 1, kCountsCulled = 2;
  [[gnu::always_inline]] inline int band_verdict(const std::uint32_t* ids, int n,
                                                 const Chunk& chunk) const;
  // `verdict`: band_verdict's, when the caller has it.
  void triangle_or_polygon(const std::uint32_t* ids, int n, std::uint32_t provoking, Chunk& chunk,
                           Scratch& sc, DrawStats& st, const std::uint8_t* edge_flags = nullptr,
                           int verdict = -1);
  void unfilled_polygon(PolygonMode mode, const WindowVertex* const* wp, const float* const* rec,
                        const std::uint8_t* flags, int count, int offset, bool back, Rgba8 flat,
                        Chunk& chunk);
  // The segment a -> b clipped and in window coordinates (varyings pointing into `sc`
  // when clipped); false when nothing is left.
  bool window_segment(std::uint32_t a, std::uint32_t b, WindowVertex& wa, WindowVertex& wb,
                      float& fog_a, float& fog_b, Scratch& sc, bool& clipped) const;
  void line(std::uint32_t a, std::uint32_t b, std::uint32_t provoking, Chunk& chunk, Scratch& sc,
            DrawStats& st, std::uint32_t stipple_start = 0);
  void point(std::uint32_t a, Chunk& chunk, DrawStats& st);
};

Renderer::Renderer(int threads)
    : impl_(std::make_unique<Impl>(
          threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency())))) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
int Renderer::threads() const {
  return impl_->pool.threads();
}
const DrawStats& Renderer::last_stats() const {
  return impl_->stats;
}

Status Renderer::Impl::validate(const Framebuffer& target, const RenderState& s,
                                const VertexArrays& a, const DrawCall& call) const {
  (void)target;
  if (a.positions.data == nullptr) return make_error("draw: no position array");
  if (a.positions.size < 2 || a.positions.size > 4) {
    return make_error("draw: position array of " + std::to_string(a.positions.size) +
                      " components, expected 2 to 4");
  }
  if (a.normals.data != nullptr && a.normals.size != 3) {
    return make_error("draw: normal array of " + std::to_string(a.normals.size) +
                      " components, expected 3");
  }
  if (a.colors.data != nullptr && (a.colors.size < 3 || a.colors.size > 4)) {
    return make_error("draw: colour array of " + std::to_string(a.colors.size) +
                      " components, expected 3 or 4");
  }
  if (a.texcoords.data != nullptr && (a.texcoords.size < 1 || a.texcoords.size > 4)) {
    return make_error("draw: texture coordinate array of " + std::to_string(a.texcoords.size) +
                      " components, expected 1 to 4");
  }
  if (a.colors8.data != nullptr && (a.colors8.size < 3 || a.colors8.size > 4)) {
    return make_error("draw: colour array of " + std::to_string(a.colors8.size) +
                      " components, expected 3 or 4");
  }
  const std::size_t available = call.indices.empty() ? a.count : call.indices.size();
  if (call.first > available || call.count > available - call.first) {
    return make_error("draw: vertices " + std::to_string(call.first) + " + " +
                      std::to_string(call.count) + " run past the " + std::to_string(available) +
                      (call.indices.empty() ? " vertices of the arrays" : " indices"));
  }
  const Viewport& v = s.viewport;
  constexpr double kMaxOffset = kMaxImageSide;
  if (!(v.width > 0 && v.height > 0 && v.width <= kMaxImageSide && v.height <= kMaxImageSide)) {
    return make_error("draw: viewport " + std::to_string(v.width) + " x " +
                      std::to_string(v.height) + " is empty or larger than " +
                      std::to_string(kMaxImageSide));
  }
  if (!(std::abs(v.x0) <= kMaxOffset && std::abs(v.y0) <= kMaxOffset)) {
    return make_error("draw: viewport origin outside [-16384, 16384]");
  }
  if (!finite(s.modelview) || !finite(s.projection)) {
    return make_error("draw: a matrix has a non-finite element");
  }
  if (!(std::isfinite(s.depth_range.near_value) && std::isfinite(s.depth_range.far_value))) {
    return make_error("draw: non-finite depth range");
  }
  if (!(s.point_size > 0 && s.point_size <= 1024) || !(s.line_width > 0 && s.line_width <= 1024)) {
    return make_error("draw: point size and line width must be in (0, 1024]");
  }
  if (s.lighting || s.shade_model == ShadeModel::phong) {
    if (Status st = check_lighting(s.light); !st) return st;
  }
  return {};
}

void Renderer::Impl::prepare(Framebuffer& target, const RenderState& s) {
  state = &s;
  const bool lit = s.lighting && s.shade_model != ShadeModel::phong;
  const bool phong = s.shade_model == ShadeModel::phong;
  Layout l;
  l.front = 4;
  if (phong) {
    l.varyings = 10;  // colour, eye position, eye normal
  } else {
    l.varyings = (lit && s.light.model.separate_specular) ? 8 : 4;
  }
  const bool textured = s.texture.texture != nullptr && texture_complete(*s.texture.texture);
  if (textured) {
    l.tex = l.varyings;
    l.varyings += 4;
  }
  int next = l.front + l.varyings;
  if (lit && s.light.model.two_side) {
    l.back = next;
    next += l.varyings;
  }
  l.user_offset = next;
  l.user_count = 0;
  planes = (1u << detail::kFrustumPlanes) - 1;
  for (const std::optional<Vec4>& p : s.clip_planes) {
    if (!p) continue;
    user_planes[std::size_t(l.user_count)] = *p;
    planes |= 1u << (detail::kFrustumPlanes + l.user_count);
    ++l.user_count;
  }
  l.stride = next + l.user_count;
  if (s.fog.enabled) l.fog = l.stride++;
  layout = l;

  const Mat4 mvp = s.projection * s.modelview;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      mats.mv[c][r] = float(s.modelview.m[r][c]);
      mats.mvp[c][r] = float(mvp.m[r][c]);
    }
  }
  // Normals: n_eye = n M^-1 (the inverse transpose of the upper 3x3), GL 1.5 section 2.11.3.
  std::optional<Mat4> inv = inverse(s.modelview);
  const Mat4 mi = inv ? *inv : Mat4::identity();
  double rescale = 1;
  if (s.rescale_normal) {
    const double len =
        std::sqrt(mi.m[2][0] * mi.m[2][0] + mi.m[2][1] * mi.m[2][1] + mi.m[2][2] * mi.m[2][2]);
    if (len > 0) rescale = 1 / len;
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      mats.normal[r * 3 + c] = float(mi.m[c][r] * rescale);

  const Viewport& v = s.viewport;
  const DepthRange& d = s.depth_range;
  const double n = std::clamp(d.near_value, 0.0, 1.0), f = std::clamp(d.far_value, 0.0, 1.0);
  view_scale[0] = float(v.width / 2);
  view_offset[0] = float(v.x0 + v.width / 2);
  view_scale[1] = float(v.height / 2);
  view_offset[1] = float(v.y0 + v.height / 2);
  view_scale[2] = float((f - n) / 2);
  view_offset[2] = float((f + n) / 2);

  fragment.target = &target;
  const PixelRect vp{std::int64_t(std::floor(v.x0)), std::int64_t(std::floor(v.y0)),
                     std::int64_t(std::ceil(v.x0 + v.width)) - 1,
                     std::int64_t(std::ceil(v.y0 + v.height)) - 1};
  const PixelRect fb = target.color().bounds();
  fragment.bounds = {std::max(vp.xmin, fb.xmin), std::max(vp.ymin, fb.ymin),
                     std::min(vp.xmax, fb.xmax), std::min(vp.ymax, fb.ymax)};
  fragment.depth_test = s.depth_test;
  fragment.depth_write = s.depth_test && s.depth_mask;
  fragment.depth_func = s.depth_func;
  fragment.shade = s.shade_model;
  fragment.secondary = !phong && lit && s.light.model.separate_specular;
  fragment.lighting = &s.light;
  if (s.scissor.enabled) {
    // The scissor test is a rectangle like the viewport's: both paths clip to it.
    const ScissorState& sc = s.scissor;
    const PixelRect box{sc.x, sc.y, std::int64_t(sc.x) + std::max(0, sc.width) - 1,
                        std::int64_t(sc.y) + std::max(0, sc.height) - 1};
    fragment.bounds = {
        std::max(fragment.bounds.xmin, box.xmin), std::max(fragment.bounds.ymin, box.ymin),
        std::min(fragment.bounds.xmax, box.xmax), std::min(fragment.bounds.ymax, box.ymax)};
  }
  fragment.ops = detail::make_fragment_ops(s);
  fragment.fog = detail::make_fog_params(s.fog);
  fragment.polygon_stipple = s.polygon_stipple_enabled ? s.polygon_stipple.data() : nullptr;
  fragment.line_stipple = s.line_stipple_enabled && s.line_stipple_pattern != 0xFFFF;
  fragment.line_stipple_factor = std::clamp(s.line_stipple_factor, 1, 256);
  fragment.line_stipple_pattern = s.line_stipple_pattern;
  fragment.offset_fill = s.polygon_offset.fill && s.depth_test;
  fragment.offset_factor = float(s.polygon_offset.factor);
  fragment.offset_units = float(s.polygon_offset.units);
  fragment.point_smooth = s.point_smooth;
  fragment.line_smooth = s.line_smooth;
  fragment.polygon_smooth = s.polygon_smooth;
  const detail::FragmentOps& o = fragment.ops;
  const bool unfilled =
      s.polygon_mode_front != PolygonMode::fill || s.polygon_mode_back != PolygonMode::fill;
  const bool offset =
      s.depth_test && (s.polygon_offset.fill || s.polygon_offset.line || s.polygon_offset.point);
  fragment.texture = nullptr;
  if (textured) {
    const Texture& t = *s.texture.texture;
    fragment.texture = &t;
    fragment.sampler = detail::TextureSampler(t);
    fragment.texture_base = texture_base(t);
    fragment.env_mode = s.texture.env_mode;
    const RgbaF& e = s.texture.env_color;
    fragment.env_color = {std::clamp(e.r, 0.0f, 1.0f), std::clamp(e.g, 0.0f, 1.0f),
                          std::clamp(e.b, 0.0f, 1.0f), std::clamp(e.a, 0.0f, 1.0f)};
    fragment.tex_varying = l.tex;
    const bool mipmapped =
        t.min_filter != TextureFilter::nearest && t.min_filter != TextureFilter::linear;
    fragment.tex_lod = mipmapped || t.min_filter != t.mag_filter;
    const TextureLevel& base = t.levels[std::size_t(t.base_level)];
    fragment.tex_width = float(base.width);
    fragment.tex_height = float(t.dimensions == 1 ? 1 : base.height);
  }
  fragment.stencil = s.stencil;
  fragment.stencil.ref = std::clamp(s.stencil.ref, 0, 255);
  fragment.general = textured || s.stencil.enabled || s.fog.enabled || o.alpha_test || o.blend ||
                     o.logic || o.write_mask != 0xFFFFFFFFu ||
                     fragment.polygon_stipple != nullptr || fragment.line_stipple || offset ||
                     unfilled || s.point_smooth || s.line_smooth || s.polygon_smooth;
  fragment.tex_span =
      textured && detail::textured_span_kernel_available() && detail::textured_span_suits(fragment);
  grid = detail::tile_grid(target.width(), target.height());
}

inline WindowVertex Renderer::Impl::to_window(const float* v) const {
  WindowVertex w;
  w.inv_w = 1.0f / v[3];
  const float xw = v[0] * w.inv_w * view_scale[0] + view_offset[0];
  const float yw = v[1] * w.inv_w * view_scale[1] + view_offset[1];
  w.x = round_to_int(xw * float(detail::kSubpixelOne));
  w.y = round_to_int(yw * float(detail::kSubpixelOne));
  w.z = std::clamp(v[2] * w.inv_w * view_scale[2] + view_offset[2], 0.0f, 1.0f);
  return w;
}

template <int kPositionSize, int kColorKind>
void Renderer::Impl::transform_unlit(std::size_t begin, std::size_t end) {
  // kPositionSize 2 or 3 (0: any, read at run time); kColorKind 0 the current colour,
  // 1 float colours, 2 byte colours (-1: any).
  const VertexArrays& a = *arrays;
  const int stride = layout.stride;
  const int front = layout.front;
  const RgbaF cc = state->current_color;
  const int ps = kPositionSize != 0 ? kPositionSize : a.positions.size;
  const int kind = kColorKind >= 0
                       ? kColorKind
                       : (a.colors.data != nullptr ? 1 : (a.colors8.data != nullptr ? 2 : 0));
  for (std::size_t v = begin; v < end; ++v) {
    if (!used.empty() && !used[v]) continue;
    float pos[4] = {0, 0, 0, 1};
    const float* p = element(a.positions.data, ps, a.positions.stride, v);
    for (int c = 0; c < ps; ++c)
      pos[c] = p[c];
    float* out = &vertices[v * std::size_t(stride)];
    mul4(mats.mvp, pos, out);
    float* color = out + front;
    if (kind == 1) {
      const float* c = element(a.colors.data, a.colors.size, a.colors.stride, v);
      color[3] = 1;
      for (int i = 0; i < a.colors.size; ++i)
        color[i] = std::clamp(c[i], 0.0f, 1.0f);
    } else if (kind == 2) {
      const std::uint8_t* c = element(a.colors8.data, a.colors8.size, a.colors8.stride, v);
      if (a.colors8.size == 4) {  // RGBA bytes, the usual case: a loop the compiler unrolls
        for (int i = 0; i < 4; ++i)
          color[i] = float(c[i]) * (1.0f / 255.0f);
      } else {
        color[3] = 1;
        for (int i = 0; i < a.colors8.size; ++i)
          color[i] = float(c[i]) * (1.0f / 255.0f);
      }
    } else {
      color[0] = std::clamp(cc.r, 0.0f, 1.0f);
      color[1] = std::clamp(cc.g, 0.0f, 1.0f);
      color[2] = std::clamp(cc.b, 0.0f, 1.0f);
      color[3] = std::clamp(cc.a, 0.0f, 1.0f);
    }
    // Only the view volume's planes here (user planes take the general path).
    const float x = out[0], y = out[1], z = out[2], w = out[3];
    const PlaneMask code = PlaneMask(!(w + x >= 0)) | PlaneMask(!(w - x >= 0)) << 1 |
                           PlaneMask(!(w + y >= 0)) << 2 | PlaneMask(!(w - y >= 0)) << 3 |
                           PlaneMask(!(w + z >= 0) || !(w > 0)) << 4 |
                           PlaneMask(!(w - z >= 0)) << 5;
    codes[v] = code;
    if (code == 0) window[v] = to_window(out);
  }
}

void Renderer::Impl::transform_block(std::size_t begin, std::size_t end, Scratch& sc) {
  const RenderState& s = *state;
  const VertexArrays& a = *arrays;
  const Layout& l = layout;
  const bool phong = s.shade_model == ShadeModel::phong;
  const bool lit = s.lighting && !phong;
  const bool textured = l.tex >= 0;
  bool sphere_map = false;
  for (const TexGenCoord& g : s.texture.texgen)
    sphere_map |= textured && g.enabled && g.mode == TexGenMode::sphere_map;
  const bool need_eye = lit || phong || l.user_count > 0 || l.fog >= 0 || textured;
  const bool need_normal = lit || phong || sphere_map;
  const bool use_color_material = s.light.color_material;
  if (!need_eye && !need_normal) {
    // Unlit, no user planes (flat or Gouraud colours as given): the branches on the
    // arrays' kinds are taken once per block, not per vertex.
    const int ps = a.positions.size;
    const int kind = a.colors.data != nullptr ? 1 : (a.colors8.data != nullptr ? 2 : 0);
    if (ps == 2 && kind == 2) {
      transform_unlit<2, 2>(begin, end);
    } else if (ps == 3 && kind == 0) {
      transform_unlit<3, 0>(begin, end);
    } else if (ps == 3 && kind == 1) {
      transform_unlit<3, 1>(begin, end);
    } else if (ps == 3 && kind == 2) {
      transform_unlit<3, 2>(begin, end);
    } else {
      transform_unlit<0, -1>(begin, end);
    }
    return;
  }
  const std::size_t n = end - begin;
  sc.eye.resize(n * 4);
  sc.normals.resize(n * 3);
  sc.light_in.resize(n * 4);
  const RgbaF cc = s.current_color;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t v = begin + k;
    if (!used.empty() && !used[v]) {
      // A vertex no index uses is still lit with its block (nothing reads the result):
      // give it a finite position so that it takes the cheap path.
      const float placeholder[4] = {0, 0, 0, 1};
      std::copy(placeholder, placeholder + 4, &sc.eye[k * 4]);
      sc.normals[k * 3] = 0;
      sc.normals[k * 3 + 1] = 0;
      sc.normals[k * 3 + 2] = 1;
      continue;
    }
    float pos[4] = {0, 0, 0, 1};
    const float* p = element(a.positions.data, a.positions.size, a.positions.stride, v);
    for (int c = 0; c < a.positions.size; ++c)
      pos[c] = p[c];
    float* out = &vertices[v * std::size_t(l.stride)];
    mul4(mats.mvp, pos, out);
    float color[4] = {cc.r, cc.g, cc.b, cc.a};
    if (a.colors.data != nullptr) {
      const float* c = element(a.colors.data, a.colors.size, a.colors.stride, v);
      for (int i = 0; i < a.colors.size; ++i)
        color[i] = c[i];
      if (a.colors.size == 3) color[3] = 1;
    } else if (a.colors8.data != nullptr) {
      const std::uint8_t* c = element(a.colors8.data, a.colors8.size, a.colors8.stride, v);
      for (int i = 0; i < a.colors8.size; ++i)
        color[i] = float(c[i]) * (1.0f / 255.0f);
      if (a.colors8.size == 3) color[3] = 1;
    }
    for (float& c : color)
      c = std::clamp(c, 0.0f, 1.0f);
    float* eye = &sc.eye[k * 4];
    if (need_eye) mul4(mats.mv, pos, eye);
    float* nrm = &sc.normals[k * 3];
    if (need_normal) {
      float in[3] = {float(s.current_normal.x), float(s.current_normal.y),
                     float(s.current_normal.z)};
      if (a.normals.data != nullptr) {
        const float* q = element(a.normals.data, 3, a.normals.stride, v);
        in[0] = q[0];
        in[1] = q[1];
        in[2] = q[2];
      }
      for (int r = 0; r < 3; ++r) {
        nrm[r] = mats.normal[r * 3] * in[0] + mats.normal[r * 3 + 1] * in[1] +
                 mats.normal[r * 3 + 2] * in[2];
      }
      if (s.normalize) {
        const float len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
        if (len > 0)
          for (int r = 0; r < 3; ++r)
            nrm[r] /= len;
      }
    }
    if (lit) {
      std::copy(color, color + 4, &sc.light_in[k * 4]);
    } else if (phong) {
      std::copy(color, color + 4, out + l.front);
      const float iw = eye[3] != 0 ? 1.0f / eye[3] : 1.0f;
      out[l.front + 4] = eye[0] * iw;
      out[l.front + 5] = eye[1] * iw;
      out[l.front + 6] = eye[2] * iw;
      std::copy(nrm, nrm + 3, out + l.front + 7);
    } else {
      std::copy(color, color + 4, out + l.front);
    }
    for (int u = 0; u < l.user_count; ++u) {
      const Vec4& pl = user_planes[std::size_t(u)];
      out[l.user_offset + u] = float(pl.x * eye[0] + pl.y * eye[1] + pl.z * eye[2] + pl.w * eye[3]);
    }
    if (textured) texture_coordinates(v, pos, eye, nrm, out);
    if (l.fog >= 0) {
      // GL's "eye plane absolute" fog coordinate, |z_eye|, as Mesa computes it.
      const float c = std::abs(eye[2]);
      out[l.fog] = fragment.fog.per_fragment ? c : detail::fog_factor(fragment.fog, c);
    }
  }
  if (lit) {
    sc.primary.resize(n * 4);
    const bool sep = s.light.model.separate_specular;
    sc.secondary.resize(sep ? n * 4 : 0);
    LightingBatch batch{
        sc.eye, sc.normals,
        use_color_material ? std::span<const float>(sc.light_in) : std::span<const float>{},
        sc.primary, sc.secondary};
    light_vertices(s.light, false, batch);
    for (std::size_t k = 0; k < n; ++k) {
      float* out = &vertices[(begin + k) * std::size_t(l.stride)];
      std::copy(&sc.primary[k * 4], &sc.primary[k * 4] + 4, out + l.front);
      if (sep) std::copy(&sc.secondary[k * 4], &sc.secondary[k * 4] + 4, out + l.front + 4);
    }
    if (l.back >= 0) {
      light_vertices(s.light, true, batch);
      for (std::size_t k = 0; k < n; ++k) {
        float* out = &vertices[(begin + k) * std::size_t(l.stride)];
        std::copy(&sc.primary[k * 4], &sc.primary[k * 4] + 4, out + l.back);
        if (sep) std::copy(&sc.secondary[k * 4], &sc.secondary[k * 4] + 4, out + l.back + 4);
      }
    }
  }
  for (std::size_t v = begin; v < end; ++v) {
    if (!used.empty() && !used[v]) continue;
    const float* out = &vertices[v * std::size_t(l.stride)];
    codes[v] = detail::outcode(out, planes, l.user_offset);
    if (codes[v] == 0) window[v] = to_window(out);
  }
}

void Renderer::Impl::texture_coordinates(std::size_t v, const float* object, const float* eye,
                                         const float* normal, float* out) const {
  const TextureUnitState& tu = state->texture;
  const VertexArrays& a = *arrays;
  double tc[4] = {state->current_texcoord.x, state->current_texcoord.y, state->current_texcoord.z,
                  state->current_texcoord.w};
  if (a.texcoords.data != nullptr) {
    const float* t = element(a.texcoords.data, a.texcoords.size, a.texcoords.stride, v);
    tc[1] = 0;
    tc[2] = 0;
    tc[3] = 1;
    for (int k = 0; k < a.texcoords.size; ++k)
      tc[k] = t[k];
  }
  // Sphere mapping (GL 1.3 section 2.10.4): the eye-space reflection of the unit vector
  // towards the vertex about the normal.
  double sphere[2] = {0, 0};
  bool sphere_done = false;
  for (int k = 0; k < 4; ++k) {
    const TexGenCoord& g = tu.texgen[std::size_t(k)];
    if (!g.enabled) continue;
    switch (g.mode) {
      case TexGenMode::object_linear:
        tc[k] = g.object_plane.x * object[0] + g.object_plane.y * object[1] +
                g.object_plane.z * object[2] + g.object_plane.w * object[3];
        break;
      case TexGenMode::eye_linear:
        tc[k] = g.eye_plane.x * eye[0] + g.eye_plane.y * eye[1] + g.eye_plane.z * eye[2] +
                g.eye_plane.w * eye[3];
        break;
      case TexGenMode::sphere_map:
        if (k > 1) break;  // only s and t (GL_INVALID_ENUM for r and q at glTexGen)
        if (!sphere_done) {
          double ux = eye[0], uy = eye[1], uz = eye[2];
          const double len = std::sqrt(ux * ux + uy * uy + uz * uz);
          if (len > 0) {
            ux /= len;
            uy /= len;
            uz /= len;
          }
          const double nu = normal[0] * ux + normal[1] * uy + normal[2] * uz;
          const double rx = ux - 2 * normal[0] * nu, ry = uy - 2 * normal[1] * nu,
                       rz = uz - 2 * normal[2] * nu;
          const double m = 2 * std::sqrt(rx * rx + ry * ry + (rz + 1) * (rz + 1));
          sphere[0] = m > 0 ? rx / m + 0.5 : 0.5;
          sphere[1] = m > 0 ? ry / m + 0.5 : 0.5;
          sphere_done = true;
        }
        tc[k] = sphere[k];
        break;
    }
  }
  const Mat4& m = tu.matrix;
  float result[4];
  for (int r = 0; r < 4; ++r) {
    result[r] =
        float(m.m[r][0] * tc[0] + m.m[r][1] * tc[1] + m.m[r][2] * tc[2] + m.m[r][3] * tc[3]);
  }
  std::copy(result, result + 4, out + layout.front + layout.tex);
  if (layout.back >= 0) std::copy(result, result + 4, out + layout.back + layout.tex);
}

Rgba8 Renderer::Impl::flat_color(const float* v, bool back) const {
  const int at = (back && layout.back >= 0) ? layout.back : layout.front;
  const float* c = v + at;
  if (fragment.secondary) {
    return {detail::to_unorm8(c[0] + c[4]), detail::to_unorm8(c[1] + c[5]),
            detail::to_unorm8(c[2] + c[6]), detail::to_unorm8(c[3])};
  }
  return {detail::to_unorm8(c[0]), detail::to_unorm8(c[1]), detail::to_unorm8(c[2]),
          detail::to_unorm8(c[3])};
}

int Renderer::Impl::band_verdict(const std::uint32_t* ids, int n, const Chunk& chunk) const {
  if (chunk.bands == 1) return kCountsCulled;
  PlaneMask any = 0;
  std::int32_t y0 = INT32_MAX, y1 = INT32_MIN;
  for (int k = 0; k < n; ++k) {
    any |= codes[ids[k]];
    y0 = std::min(y0, window[ids[k]].y);
    y1 = std::max(y1, window[ids[k]].y);
  }
  // Clipped: every band goes on and band 0 counts (clipping can only shrink the rows).
  if (any != 0) return chunk.band == 0 ? kCountsCulled : kInBand;
  const std::int64_t row0 =
      std::max(fragment.bounds.ymin, std::int64_t(y0 >> detail::kSubpixelBits));
  const std::int64_t row1 =
      std::min(fragment.bounds.ymax, std::int64_t(y1 >> detail::kSubpixelBits));
  if (row0 > row1) return chunk.band == 0 ? kCountsCulled : kOutsideBand;
  if (!detail::band_meets(chunk, row0, row1)) return kOutsideBand;
  return detail::band_holds(chunk, row0) ? kCountsCulled : kInBand;
}

void Renderer::Impl::triangle_or_polygon(const std::uint32_t* ids, int n, std::uint32_t provoking,
                                         Chunk& chunk, Scratch& sc, DrawStats& st,
                                         const std::uint8_t* edge_flags, int verdict) {
  const RenderState& s = *state;
  const int stride = layout.stride;
  ++st.primitives;
  PlaneMask all = ~PlaneMask(0), any = 0;
  for (int k = 0; k < n; ++k) {
    all &= codes[ids[k]];
    any |= codes[ids[k]];
  }
  if (all != 0) {
    ++st.clipped;
    return;
  }
  const float* verts = nullptr;  // clipped vertex records, when clipping happened
  int count = n;
  // Vertex pointers: on the stack for triangles and quads (plus what clipping adds), in
  // the worker's scratch for larger polygons.
  constexpr int kLocal = 4 + detail::kFrustumPlanes + detail::kMaxUserPlanes;
  const int capacity = n + detail::kFrustumPlanes + detail::kMaxUserPlanes;
  const WindowVertex* local_wp[kLocal];
  const float* local_vp[kLocal];
  if (capacity > kLocal) {
    sc.wp.resize(std::size_t(capacity));
    sc.vp.resize(std::size_t(capacity));
  }
  const WindowVertex** wp = capacity > kLocal ? sc.wp.data() : local_wp;
  if (verdict < 0) verdict = band_verdict(ids, n, chunk);
  if (verdict == kOutsideBand) return;
  const bool counts_culled = verdict == kCountsCulled;
  if (any == 0) {
    for (int k = 0; k < n; ++k)
      wp[k] = &window[ids[k]];
  } else {
    ++st.clipped;
    sc.polygon.resize(std::size_t(n) * std::size_t(stride));
    for (int k = 0; k < n; ++k) {
      std::copy_n(&vertices[std::size_t(ids[k]) * std::size_t(stride)], stride,
                  &sc.polygon[std::size_t(k) * std::size_t(stride)]);
    }
    if (edge_flags != nullptr || fragment.general) {
      sc.flags.assign(std::size_t(n), 1);
      if (edge_flags != nullptr) std::copy(edge_flags, edge_flags + n, sc.flags.begin());
      count = detail::clip_polygon_with_flags(sc.polygon.data(), n, stride, any, layout.user_offset,
                                              sc.flags.data(), sc.clipped, sc.clip_scratch,
                                              sc.clipped_flags);
      edge_flags = sc.clipped_flags.data();
    } else {
      count = detail::clip_polygon(sc.polygon.data(), n, stride, any, layout.user_offset,
                                   sc.clipped, sc.clip_scratch);
    }
    if (count < 3) return;
    verts = sc.clipped.data();
    sc.window.resize(std::size_t(count));
    for (int k = 0; k < count; ++k) {
      const float* v = verts + std::size_t(k) * std::size_t(stride);
      if (!(v[3] > 0)) return;  // only the degenerate w = 0 corner can get here
      sc.window[std::size_t(k)] = to_window(v);
      wp[k] = &sc.window[std::size_t(k)];
    }
  }
  // Facing from the signed area in window coordinates (GL 1.5 section 2.14.1).
  std::int64_t area2 = 0;
  if (count == 3) {
    area2 = (std::int64_t(wp[1]->x) - wp[0]->x) * (std::int64_t(wp[2]->y) - wp[0]->y) -
            (std::int64_t(wp[2]->x) - wp[0]->x) * (std::int64_t(wp[1]->y) - wp[0]->y);
  } else {
    for (int k = 0; k < count; ++k) {
      const WindowVertex& p = *wp[k];
      const WindowVertex& q = *wp[k + 1 == count ? 0 : k + 1];
      area2 += std::int64_t(p.x) * q.y - std::int64_t(q.x) * p.y;
    }
  }
  if (area2 == 0) {
    st.culled += counts_culled ? 1 : 0;
    return;
  }
  const bool ccw = area2 > 0;
  const bool front = ccw == (s.front_face == FrontFace::ccw);
  if (s.cull && (s.cull_faces == Faces::front_and_back || (s.cull_faces == Faces::back && !front) ||
                 (s.cull_faces == Faces::front && front))) {
    st.culled += counts_culled ? 1 : 0;
    return;
  }
  const bool back = !front;
  const int offset = (back && layout.back >= 0) ? layout.back : layout.front;
  const float* prov = &vertices[std::size_t(provoking) * std::size_t(stride)];
  const Rgba8 flat = fragment.shade == ShadeModel::flat ? flat_color(prov, back) : Rgba8{};
  const float** vp = capacity > kLocal ? sc.vp.data() : local_vp;
  for (int k = 0; k < count; ++k) {
    vp[k] = (verts != nullptr ? verts + std::size_t(k) * std::size_t(stride)
                              : &vertices[std::size_t(ids[k]) * std::size_t(stride)]) +
            offset;
  }
  const int varyings = fragment.shade == ShadeModel::flat && layout.tex < 0 ? 0 : layout.varyings;
  if (!fragment.general) {
    for (int k = 1; k + 1 < count; ++k) {
      st.triangles_rasterized +=
          detail::setup_triangle(fragment, grid, *wp[0], *wp[k], *wp[k + 1], vp[0], vp[k],
                                 vp[k + 1], varyings, back, flat, chunk)
              ? 1
              : 0;
    }
    return;
  }
  sc.records.resize(std::size_t(count));
  for (int k = 0; k < count; ++k) {
    sc.records[std::size_t(k)] = vp[k] - offset;
  }
  const PolygonMode mode = front ? s.polygon_mode_front : s.polygon_mode_back;
  if (mode != PolygonMode::fill) {
    unfilled_polygon(mode, wp, sc.records.data(), edge_flags, count, offset, back, flat, chunk);
    return;
  }
  for (int k = 1; k + 1 < count; ++k) {
    float fog[3] = {0, 0, 0};
    if (layout.fog >= 0) {
      fog[0] = sc.records[0][layout.fog];
      fog[1] = sc.records[std::size_t(k)][layout.fog];
      fog[2] = sc.records[std::size_t(k) + 1][layout.fog];
    }
    st.triangles_rasterized +=
        detail::setup_triangle(fragment, grid, *wp[0], *wp[k], *wp[k + 1], vp[0], vp[k], vp[k + 1],
                               varyings, back, flat, chunk, layout.fog >= 0 ? fog : nullptr)
            ? 1
            : 0;
  }
}

void Renderer::Impl::unfilled_polygon(PolygonMode mode, const WindowVertex* const* wp,
                                      const float* const* rec, const std::uint8_t* flags, int count,
                                      int offset, bool back, Rgba8 flat, Chunk& chunk) {
  const RenderState& s = *state;
  // The polygon's depth offset (GL 1.5 section 3.5.5) from the slope of its largest fan
  // triangle, in window depth per pixel.
  float z_offset = 0;
  const bool offset_on = mode == PolygonMode::line ? s.polygon_offset.line : s.polygon_offset.point;
  if (offset_on && s.depth_test) {
    double best = 0, dzdx = 0, dzdy = 0;
    for (int k = 1; k + 1 < count; ++k) {
      const double x1 = double(wp[k]->x - wp[0]->x) / detail::kSubpixelOne;
      const double y1 = double(wp[k]->y - wp[0]->y) / detail::kSubpixelOne;
      const double x2 = double(wp[k + 1]->x - wp[0]->x) / detail::kSubpixelOne;
      const double y2 = double(wp[k + 1]->y - wp[0]->y) / detail::kSubpixelOne;
      const double det = x1 * y2 - x2 * y1;
      if (std::abs(det) <= best) continue;
      best = std::abs(det);
      const double z1 = double(wp[k]->z) - wp[0]->z, z2 = double(wp[k + 1]->z) - wp[0]->z;
      dzdx = (z1 * y2 - z2 * y1) / det;
      dzdy = (z2 * x1 - z1 * x2) / det;
    }
    z_offset = float(s.polygon_offset.factor * std::max(std::abs(dzdx), std::abs(dzdy)) +
                     s.polygon_offset.units * detail::kDepthUnit);
  }
  const bool flat_shaded = fragment.shade == ShadeModel::flat;
  const int fog = layout.fog;
  auto vertex_color = [&](const float* c) -> Rgba8 {
    if (flat_shaded) return flat;
    const bool sum = fragment.secondary;
    return {detail::to_unorm8(c[0] + (sum ? c[4] : 0.0f)),
            detail::to_unorm8(c[1] + (sum ? c[5] : 0.0f)),
            detail::to_unorm8(c[2] + (sum ? c[6] : 0.0f)), detail::to_unorm8(c[3])};
  };
  (void)back;
  // The line stipple counter starts at the polygon and runs on along its edges, taken
  // from the closing edge on, in the order Mesa's unfilled stage draws them.
  std::uint32_t stipple = 0;
  for (int step = 0; step < count; ++step) {
    const int k = step == 0 ? count - 1 : step - 1;
    if (flags != nullptr && flags[k] == 0) continue;  // not the start of a boundary edge
    const int next = k + 1 == count ? 0 : k + 1;
    if (mode == PolygonMode::point) {
      constexpr float kToPixels = 1.0f / detail::kSubpixelOne;
      detail::setup_point(fragment, grid, float(wp[k]->x) * kToPixels, float(wp[k]->y) * kToPixels,
                          std::clamp(wp[k]->z + z_offset, 0.0f, 1.0f), s.point_size,
                          vertex_color(rec[k] + offset), chunk, fog >= 0 ? rec[k][fog] : 0.0f,
                          layout.tex >= 0 ? rec[k] + offset + layout.tex : nullptr);
      continue;
    }
    WindowVertex a = *wp[k], b = *wp[next];
    a.z += z_offset;
    b.z += z_offset;
    a.varyings = rec[k] + offset;
    b.varyings = rec[next] + offset;
    detail::LineExtras extras;
    if (fog >= 0) {
      extras.fog_a = rec[k][fog];
      extras.fog_b = rec[next][fog];
    }
    extras.stipple_start = stipple;
    stipple += std::uint32_t(std::ceil(
        double(std::max(std::abs(std::int64_t(b.x) - a.x), std::abs(std::int64_t(b.y) - a.y))) /
        detail::kSubpixelOne));
    const int varyings =
        fragment.shade == ShadeModel::phong && layout.tex < 0 ? 4 : layout.varyings;
    detail::setup_line(fragment, grid, a, b, flat_shaded && layout.tex < 0 ? 0 : varyings,
                       s.line_width, flat_shaded, flat, chunk, extras);
  }
}

bool Renderer::Impl::window_segment(std::uint32_t a, std::uint32_t b, WindowVertex& wa,
                                    WindowVertex& wb, float& fog_a, float& fog_b, Scratch& sc,
                                    bool& clipped) const {
  const int stride = layout.stride;
  const PlaneMask ca = codes[a], cb = codes[b];
  clipped = (ca | cb) != 0;
  if ((ca & cb) != 0) return false;
  const float* va = &vertices[std::size_t(a) * std::size_t(stride)];
  const float* vb = &vertices[std::size_t(b) * std::size_t(stride)];
  if (!clipped) {
    wa = window[a];
    wb = window[b];
  } else {
    float t0, t1;
    if (!detail::clip_segment(va, vb, ca | cb, layout.user_offset, t0, t1)) return false;
    sc.polygon.resize(2 * std::size_t(stride));
    float* na = sc.polygon.data();
    float* nb = na + stride;
    for (int k = 0; k < stride; ++k) {
      na[k] = va[k] + t0 * (vb[k] - va[k]);
      nb[k] = va[k] + t1 * (vb[k] - va[k]);
    }
    if (!(na[3] > 0 && nb[3] > 0)) return false;
    wa = to_window(na);
    wb = to_window(nb);
    va = na;
    vb = nb;
  }
  wa.varyings = va + layout.front;
  wb.varyings = vb + layout.front;
  fog_a = layout.fog >= 0 ? va[layout.fog] : 0.0f;
  fog_b = layout.fog >= 0 ? vb[layout.fog] : 0.0f;
  return true;
}

void Renderer::Impl::line(std::uint32_t a, std::uint32_t b, std::uint32_t provoking, Chunk& chunk,
                          Scratch& sc, DrawStats& st, std::uint32_t stipple_start) {
  const int stride = layout.stride;
  ++st.primitives;
  WindowVertex wa, wb;
  detail::LineExtras extras;
  extras.stipple_start = stipple_start;
  bool clipped = false;
  const bool kept = window_segment(a, b, wa, wb, extras.fog_a, extras.fog_b, sc, clipped);
  if (clipped) ++st.clipped;
  if (!kept) return;
  const bool flat = fragment.shade == ShadeModel::flat;
  const Rgba8 color =
      flat ? flat_color(&vertices[std::size_t(provoking) * std::size_t(stride)], false) : Rgba8{};
  const int varyings = fragment.shade == ShadeModel::phong && layout.tex < 0 ? 4 : layout.varyings;
  detail::setup_line(fragment, grid, wa, wb, flat && layout.tex < 0 ? 0 : varyings,
                     state->line_width, flat, color, chunk, extras);
}

void Renderer::Impl::point(std::uint32_t a, Chunk& chunk, DrawStats& st) {
  ++st.primitives;
  if (codes[a] != 0) {
    ++st.clipped;
    return;
  }
  const WindowVertex& w = window[a];
  const float* v = &vertices[std::size_t(a) * std::size_t(layout.stride)];
  constexpr float kToPixels = 1.0f / detail::kSubpixelOne;
  detail::setup_point(fragment, grid, float(w.x) * kToPixels, float(w.y) * kToPixels, w.z,
                      state->point_size, flat_color(v, false), chunk,
                      layout.fog >= 0 ? v[layout.fog] : 0.0f,
                      layout.tex >= 0 ? v + layout.front + layout.tex : nullptr);
}

void Renderer::Impl::queue_for(Framebuffer& target) {
  const TileGrid g = detail::tile_grid(target.width(), target.height());
  if (pending_target != &target || pending_grid.columns != g.columns ||
      pending_grid.rows != g.rows) {
    flush();
    pending_target = &target;
    pending_grid = g;
  }
  tile_seen.resize(std::size_t(g.count()));
  tile_drawn.resize(std::size_t(g.count()));
}

void Renderer::Impl::list_tile(std::uint32_t t) {
  if (!tile_seen[t]) {
    tile_seen[t] = 1;
    tile_list.push_back(t);
  }
}

void Renderer::Impl::mark_tiles(const std::vector<std::uint32_t>& touched) {
  for (std::uint32_t t : touched) {
    tile_drawn[t] = 1;
    list_tile(t);
  }
}

namespace {

// Adds a part of a draw's counts (all but the vertices transformed, counted once).
void add_counts(DrawStats& to, const DrawStats& from) {
  to.primitives += from.primitives;
  to.clipped += from.clipped;
  to.culled += from.culled;
  to.triangles_rasterized += from.triangles_rasterized;
  to.fragments += from.fragments;
}

// Empties a chunk for reuse, keeping its buffers.
void reset_chunk(detail::Chunk& chunk) {
  for (std::uint32_t t : chunk.touched)
    chunk.bins[t].clear();
  chunk.touched.clear();
  chunk.triangles.clear();
  chunk.lines.clear();
  chunk.points.clear();
  chunk.fragments.clear();
  chunk.pool.clear();
}

}  // namespace

void Renderer::Impl::flush() {
  if (pending.empty()) return;
  // The fragment states point at the copies the operations hold.
  for (PendingOp& op : pending) {
    if (op.is_clear) continue;
    if (op.light) op.fragment.lighting = &*op.light;
    if (op.fragment.polygon_stipple != nullptr) op.fragment.polygon_stipple = op.stipple.data();
  }
  Framebuffer& target = *pending_target;
  const TileGrid g = pending_grid;
  counts.assign(tile_list.size(), 0);
  // Each tile takes every operation in order, so its colour and depth stay in cache from
  // the clear through the last draw; which worker runs a tile does not change its bytes.
  const int threads = pool.threads();
  const auto owner = [&](std::size_t k) {
    return detail::tile_owner(g, int(tile_list[k]), threads);
  };
  pool.run_owned(tile_list.size(), owner, [&](std::size_t k, int) {
    const int tile = int(tile_list[k]);
    const PixelRect r = detail::tile_rect(g, tile);
    std::uint64_t written = 0;
    // A clear of a tile that a draw then touches stays in cache for it; one of a tile no
    // draw touches streams past the cache.
    const bool keep_in_cache = tile_drawn[std::size_t(tile)] != 0;
    for (const PendingOp& op : pending) {
      if (op.is_clear) {
        apply_clear(target, op.clear, r, keep_in_cache);
        continue;
      }
      for (std::size_t c = op.chunk_begin; c < op.chunk_end; ++c)
        written += detail::raster_tile(op.fragment, g, chunks[c], tile);
    }
    counts[k] = written;
  });
  for (std::uint64_t w : counts)
    stats.fragments += w;
  for (std::uint32_t t : tile_list) {
    tile_seen[t] = 0;
    tile_drawn[t] = 0;
  }
  tile_list.clear();
  for (std::size_t c = 0; c < pending_chunks; ++c)
    reset_chunk(chunks[c]);
  pending.clear();
  pending_chunks = 0;
  pending_primitives = 0;
}

void Renderer::set_deferred(bool on) {
  if (!on) impl_->flush();
  impl_->deferred = on;
}

bool Renderer::deferred() const {
  return impl_->deferred;
}

void Renderer::flush() {
  impl_->flush();
}

void Renderer::clear(Framebuffer& target, const RenderState& state, const ClearRequest& request) {
  Impl& m = *impl_;
  if (!m.deferred || m.pending.empty() || m.pending_target != &target) {
    // Nothing queued before it: clearing at once streams the whole buffer with the
    // fastest stores. (Measured: a clear queued and done tile by tile, in cache for the
    // draws that follow, is slower, for every line is read in before it is overwritten.)
    m.flush();
    if (state.scissor.enabled || m.pool.threads() == 1) {
      clear_buffers(target, state, request);
      return;
    }
    // The whole buffer, each row of tiles by the thread that owns it, so that the draws to
    // come find it in that thread's cache.
    const ClearOp c = make_clear_op(target, state, request);
    if (c.empty()) return;
    const TileGrid g = detail::tile_grid(target.width(), target.height());
    const int threads = m.pool.threads();
    m.pool.run_owned(
        std::size_t(g.rows),
        [&](std::size_t row) { return detail::tile_owner(g, int(row) * g.columns, threads); },
        [&](std::size_t row, int) {
          const auto y0 = std::int64_t(row) * detail::kTileSize;
          apply_clear(target, c, {0, y0, target.width() - 1, y0 + detail::kTileSize - 1}, true);
        });
    return;
  }
  const ClearOp c = make_clear_op(target, state, request);
  if (c.empty()) return;
  m.queue_for(target);
  Impl::PendingOp op;
  op.is_clear = true;
  op.clear = c;
  m.pending.push_back(std::move(op));
  // Every tile the clear meets is visited by the flush.
  const TileGrid& g = m.pending_grid;
  for (std::int64_t ty = c.y0 / detail::kTileSize; ty <= (c.y1 - 1) / detail::kTileSize; ++ty) {
    for (std::int64_t tx = c.x0 / detail::kTileSize; tx <= (c.x1 - 1) / detail::kTileSize; ++tx)
      m.list_tile(std::uint32_t(ty * g.columns + tx));
  }
}

Status Renderer::draw(Framebuffer& target, const RenderState& state, const VertexArrays& arrays,
                      const DrawCall& call) {
  Impl& m = *impl_;
  m.stats = {};
  if (Status s = m.validate(target, state, arrays, call); !s) return s;
  m.arrays = &arrays;
  m.prepare(target, state);
  const std::size_t n = call.count;
  const std::size_t primitives = primitive_count(call.mode, n);
  if (primitives == 0) return {};
  const bool indexed = !call.indices.empty();
  auto id = [&](std::size_t k) -> std::uint32_t {
    return indexed ? call.indices[call.first + k] : std::uint32_t(call.first + k);
  };
  if (!indexed && call.first + n > std::size_t(UINT32_MAX)) {
    return make_error("draw: more than 2^32 vertices");
  }

  // Vertex stage: every vertex the call uses, once (the post-transform cache: an index
  // shared by several primitives is transformed and lit once per draw).
  std::size_t lo = indexed ? SIZE_MAX : call.first, hi = indexed ? 0 : call.first + n;
  m.used.clear();
  if (indexed) {
    // Which vertices the indices use, in parallel: each task marks its slice of the
    // indices (relaxed atomic stores of the same value) and keeps its own range.
    m.used.assign(arrays.count, 0);
    constexpr std::size_t kIndexSlice = 1 << 16;
    const std::size_t slices = (n + kIndexSlice - 1) / kIndexSlice;
    std::vector<std::pair<std::size_t, std::size_t>> ranges(slices, {SIZE_MAX, 0});
    std::atomic<bool> bad{false};
    m.pool.run(slices, [&](std::size_t task, int) {
      const std::size_t k0 = task * kIndexSlice, k1 = std::min(n, k0 + kIndexSlice);
      std::size_t low = SIZE_MAX, high = 0;
      for (std::size_t k = k0; k < k1; ++k) {
        const std::uint32_t v = id(k);
        if (v >= arrays.count) {
          bad.store(true, std::memory_order_relaxed);
          return;
        }
        std::atomic_ref<std::uint8_t>(m.used[v]).store(1, std::memory_order_relaxed);
        low = std::min<std::size_t>(low, v);
        high = std::max<std::size_t>(high, std::size_t(v) + 1);
      }
      ranges[task] = {low, high};
    });
    if (bad.load()) {
      std::uint32_t top = 0;
      for (std::size_t k = 0; k < n; ++k)
        top = std::max(top, id(k));
      return make_error("draw: index " + std::to_string(top) + " is past the " +
                        std::to_string(arrays.count) + " vertices of the arrays");
    }
    for (const auto& [low, high] : ranges) {
      lo = std::min(lo, low);
      hi = std::max(hi, high);
    }
  }
  m.vertices.resize(hi * std::size_t(m.layout.stride));
  m.window.resize(hi);
  m.codes.resize(hi);
  if (m.scratch.size() < std::size_t(m.pool.threads()))
    m.scratch.resize(std::size_t(m.pool.threads()));
  // Independent triangles from the arrays in order: each chunk of primitives transforms
  // its own vertices just before setting them up, so they are still in the cache (measured
  // on W1: the whole draw's transformed vertices, 15 MB, left it before setup read them).
  const bool chunk_vertices = !indexed && call.mode == Primitive::triangles;
  if (!chunk_vertices) {
    const std::size_t blocks = (hi - lo + kVertexBlock - 1) / kVertexBlock;
    m.pool.run(blocks, [&](std::size_t b, int worker) {
      const std::size_t begin = lo + b * kVertexBlock;
      m.transform_block(begin, std::min(hi, begin + kVertexBlock), m.scratch[std::size_t(worker)]);
    });
  }
  if (indexed) {
    std::uint64_t count = 0;
    for (std::size_t v = lo; v < hi; ++v)
      count += m.used[v];
    m.stats.vertices_transformed = count;
  } else {
    // Triangles transformed chunk by chunk leave out a last incomplete triangle's vertices.
    m.stats.vertices_transformed = chunk_vertices ? 3 * primitives : n;
  }

  // Primitive stage and rasterization, batch by batch: chunks of primitives are set up in
  // parallel, then tiles are rasterized in parallel, each taking the chunks in order.
  const std::size_t total_chunks = (primitives + kChunkPrimitives - 1) / kChunkPrimitives;
  std::vector<DrawStats> chunk_stats(std::min(total_chunks, kBatchChunks));
  m.queue_for(target);
  // The line stipple counter runs on along strips and loops: each segment starts where the
  // one before it ended, one count per pixel along its major axis (as Mesa counts).
  std::vector<std::uint32_t> stipple_starts;
  const bool strip = call.mode == Primitive::line_strip || call.mode == Primitive::line_loop;
  if (m.fragment.line_stipple && strip) {
    stipple_starts.resize(primitives);
    std::uint32_t counter = 0;
    for (std::size_t p = 0; p < primitives; ++p) {
      stipple_starts[p] = counter;
      WindowVertex wa, wb;
      float fa, fb;
      bool clipped;
      const std::uint32_t b = p + 1 < n ? id(p + 1) : id(0);
      if (!m.window_segment(id(p), b, wa, wb, fa, fb, m.scratch[0], clipped)) continue;
      const double major = double(std::max(std::abs(std::int64_t(wb.x) - wa.x),
                                           std::abs(std::int64_t(wb.y) - wa.y))) /
                           detail::kSubpixelOne;
      counter += std::uint32_t(std::ceil(major));
    }
  }
  auto stipple_start = [&](std::size_t p) -> std::uint32_t {
    return stipple_starts.empty() ? 0 : stipple_starts[p];
  };
  // Edge flags of independent triangles, quads and polygons (strips and fans draw every
  // edge).
  const std::uint8_t* const edge_flags = arrays.edge_flags;
  auto edge_flag = [&](std::uint32_t v) -> std::uint8_t {
    const std::size_t step = arrays.edge_flag_stride == 0 ? 1 : arrays.edge_flag_stride;
    return edge_flags[std::size_t(v) * step] != 0 ? 1 : 0;
  };
  // Assembles primitives [p0, p1) and sets them up into `chunk`.
  auto assemble = [&](std::size_t p0, std::size_t p1, Chunk& chunk, Impl::Scratch& sc,
                      DrawStats& st) {
    std::uint32_t ids[4];
    std::uint8_t flags[4];
    for (std::size_t p = p0; p < p1; ++p) {
      switch (call.mode) {
        case Primitive::points:
          m.point(id(p), chunk, st);
          break;
        case Primitive::lines:
          m.line(id(2 * p), id(2 * p + 1), id(2 * p + 1), chunk, sc, st);
          break;
        case Primitive::line_strip:
          m.line(id(p), id(p + 1), id(p + 1), chunk, sc, st, stipple_start(p));
          break;
        case Primitive::line_loop:
          if (p + 1 < n) {
            m.line(id(p), id(p + 1), id(p + 1), chunk, sc, st, stipple_start(p));
          } else {
            m.line(id(p), id(0), id(0), chunk, sc, st, stipple_start(p));
          }
          break;
        case Primitive::triangles: {
          ids[0] = id(3 * p);
          ids[1] = id(3 * p + 1);
          ids[2] = id(3 * p + 2);
          // Another band's triangle is left here, without a call.
          const int verdict = m.band_verdict(ids, 3, chunk);
          if (verdict == Impl::kOutsideBand) {
            ++st.primitives;
            break;
          }
          if (edge_flags != nullptr) {
            for (int k = 0; k < 3; ++k)
              flags[k] = edge_flag(ids[k]);
          }
          m.triangle_or_polygon(ids, 3, ids[2], chunk, sc, st,
                                edge_flags != nullptr ? flags : nullptr, verdict);
          break;
        }
        case Primitive::triangle_strip:
          // Odd triangles swap their first two vertices to keep the strip's orientation.
          ids[0] = id(p % 2 == 0 ? p : p + 1);
          ids[1] = id(p % 2 == 0 ? p + 1 : p);
          ids[2] = id(p + 2);
          m.triangle_or_polygon(ids, 3, ids[2], chunk, sc, st);
          break;
        case Primitive::triangle_fan:
          ids[0] = id(0);
          ids[1] = id(p + 1);
          ids[2] = id(p + 2);
          m.triangle_or_polygon(ids, 3, ids[2], chunk, sc, st);
          break;
        case Primitive::quads:
          for (int k = 0; k < 4; ++k) {
            ids[k] = id(4 * p + std::size_t(k));
            if (edge_flags != nullptr) flags[k] = edge_flag(ids[k]);
          }
          m.triangle_or_polygon(ids, 4, ids[3], chunk, sc, st,
                                edge_flags != nullptr ? flags : nullptr);
          break;
        case Primitive::quad_strip:
          ids[0] = id(2 * p);
          ids[1] = id(2 * p + 1);
          ids[2] = id(2 * p + 3);
          ids[3] = id(2 * p + 2);
          m.triangle_or_polygon(ids, 4, ids[2], chunk, sc, st);
          break;
        case Primitive::polygon: {
          std::vector<std::uint32_t> all(n);
          std::vector<std::uint8_t> all_flags(edge_flags != nullptr ? n : 0);
          for (std::size_t k = 0; k < n; ++k) {
            all[k] = id(k);
            if (edge_flags != nullptr) all_flags[k] = edge_flag(all[k]);
          }
          m.triangle_or_polygon(all.data(), int(n), all[0], chunk, sc, st,
                                edge_flags != nullptr ? all_flags.data() : nullptr);
          break;
        }
      }
    }
  };
  const int threads = m.pool.threads();
  // Several threads draw an indexed draw (or any other whose vertices are all transformed
  // above) by bands of rows: each thread assembles and sets up every primitive, keeps what
  // meets its band and rasterizes it at once, in order. Nothing passes between the threads
  // but the transformed vertices, read once (measured on a VM whose vCPUs pass a cache line
  // back and forth in 400 ns: records set up by one thread and rasterized by the other
  // made each thread's work take twice its one-thread time).
  if (threads > 1 && threads <= detail::kMaxBands && !chunk_vertices) {
    m.flush();
    if (m.chunks.size() < std::size_t(threads)) m.chunks.resize(std::size_t(threads));
    std::vector<DrawStats> band_stats(static_cast<std::size_t>(threads));
    m.pool.run_owned(
        std::size_t(threads), [](std::size_t band) { return int(band); },
        [&](std::size_t band, int worker) {
          Chunk& chunk = m.chunks[band];
          chunk.in_order = true;
          chunk.bins.resize(1);
          if (chunk.band != int(band) || chunk.bands != threads) chunk.set_band(int(band), threads);
          Impl::Scratch& sc = m.scratch[std::size_t(worker)];
          DrawStats st;
          for (std::size_t p0 = 0; p0 < primitives; p0 += kChunkPrimitives) {
            assemble(p0, std::min(primitives, p0 + kChunkPrimitives), chunk, sc, st);
            st.fragments += detail::raster_in_order(m.fragment, chunk);
            reset_chunk(chunk);
          }
          band_stats[band] = st;
        });
    // Every primitive reaches band 0, which counts it and the clipped ones; culled and
    // rasterized triangles and fragments are each counted by one band.
    for (std::size_t band = 1; band < band_stats.size(); ++band) {
      band_stats[band].primitives = 0;
      band_stats[band].clipped = 0;
    }
    for (const DrawStats& st : band_stats)
      add_counts(m.stats, st);
    return {};
  }
  // One thread draws each chunk as soon as it is set up, over the whole framebuffer: no
  // tile order to keep, so no binning and no second visit of a triangle that crosses a
  // tile's edge, and the chunk's records are still in the cache.
  const bool in_order = threads == 1;
  if (in_order) m.flush();
  for (std::size_t first_chunk = 0; first_chunk < total_chunks; first_chunk += kBatchChunks) {
    const std::size_t batch = std::min(kBatchChunks, total_chunks - first_chunk);
    const std::size_t batch_primitives =
        std::min(primitives, (first_chunk + batch) * kChunkPrimitives) -
        first_chunk * kChunkPrimitives;
    if (!in_order) {
      if (m.pending_primitives + batch_primitives > kMaxPendingPrimitives) m.flush();
      m.pending_primitives += batch_primitives;
    }
    const std::size_t base = in_order ? 0 : m.pending_chunks;
    if (m.chunks.size() < base + batch) m.chunks.resize(base + batch);
    for (std::size_t c = base; c < base + batch; ++c) {
      m.chunks[c].in_order = in_order;
      if (m.chunks[c].bands != 1) m.chunks[c].set_band(0, 1);
      m.chunks[c].bins.resize(in_order ? 1 : std::size_t(m.grid.count()));
    }
    m.pool.run(batch, [&](std::size_t c, int worker) {
      Chunk& chunk = m.chunks[base + c];
      Impl::Scratch& sc = m.scratch[std::size_t(worker)];
      DrawStats st;  // local: one write to the shared array at the end, no false sharing
      const std::size_t p0 = (first_chunk + c) * kChunkPrimitives;
      const std::size_t p1 = std::min(primitives, p0 + kChunkPrimitives);
      if (chunk_vertices) m.transform_block(call.first + 3 * p0, call.first + 3 * p1, sc);
      assemble(p0, p1, chunk, sc, st);
      if (in_order) {
        st.fragments = detail::raster_in_order(m.fragment, chunk);
        reset_chunk(chunk);
      }
      add_counts(chunk_stats[c], st);
    });
    if (in_order) continue;
    // Queue the batch's chunks as one operation with the draw's fragment state.
    Impl::PendingOp op;
    op.fragment = m.fragment;
    if (m.fragment.shade == ShadeModel::phong) op.light = state.light;
    if (m.fragment.texture != nullptr) op.texture = state.texture.texture;
    if (m.fragment.polygon_stipple != nullptr) {
      std::copy_n(m.fragment.polygon_stipple, 32, op.stipple.begin());
    }
    op.chunk_begin = base;
    op.chunk_end = base + batch;
    m.pending.push_back(std::move(op));
    m.pending_chunks = base + batch;
    for (std::size_t c = base; c < base + batch; ++c)
      m.mark_tiles(m.chunks[c].touched);
  }
  if (!m.deferred) m.flush();
  for (const DrawStats& st : chunk_stats)
    add_counts(m.stats, st);
  return {};
}

}  // namespace rastrum::render3d
