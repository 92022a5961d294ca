// The fixed-function 3D pipeline with OpenGL 1.x semantics (GL 1.5 specification,
// sections 2.10 to 2.14 and 3.3 to 3.5):
//
//   vertex arrays -> modelview (eye) -> lighting -> projection (clip) -> primitive assembly
//   -> homogeneous clipping (frustum and user planes) -> divide -> viewport (window)
//   -> culling -> rasterization in 64 x 64 tiles (depth test, shading) -> framebuffer
//
// Window coordinates are GL's: the origin is the bottom-left corner of the framebuffer,
// pixel (i, j) covers [i, i + 1) x [j, j + 1) and is sampled at its centre (i + 1/2,
// j + 1/2). The framebuffer's colour image stores row j at index j (bottom to top), so
// window and image coordinates are the same numbers.
//
// Results are bit-identical for any thread count: tiles are rasterized independently and
// each tile takes its primitives in submission order.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "rastrum/core/aligned_allocator.hpp"
#include "rastrum/core/color.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"
#include "rastrum/render3d/lighting.hpp"
#include "rastrum/render3d/texture.hpp"
#include "rastrum/render3d/transform3d.hpp"

namespace rastrum::render3d {

enum class Primitive {
  points,
  lines,
  line_strip,
  line_loop,
  triangles,
  triangle_strip,
  triangle_fan,
  quads,
  quad_strip,
  polygon
};

// flat and smooth are GL's; phong interpolates the eye-space normal and position and
// lights every fragment (beyond GL 1.x).
enum class ShadeModel { flat, smooth, phong };
enum class CompareFunc { never, less, equal, lequal, greater, notequal, gequal, always };
enum class FrontFace { ccw, cw };

// Per-fragment operations after the depth test (GL 1.5 section 4.1), in GL's order:
// scissor, alpha test, depth test, blending, logic op, colour mask. Fog (section 3.10)
// is applied to the fragment colour before them.
enum class BlendFactor {
  zero,
  one,
  src_color,
  one_minus_src_color,
  dst_color,
  one_minus_dst_color,
  src_alpha,
  one_minus_src_alpha,
  dst_alpha,
  one_minus_dst_alpha,
  constant_color,
  one_minus_constant_color,
  constant_alpha,
  one_minus_constant_alpha,
  src_alpha_saturate
};
enum class BlendEquation { add, subtract, reverse_subtract, min, max };
// glLogicOp's sixteen operations on the colour bits (s = source, d = destination).
enum class LogicOp {
  clear,          // 0
  and_op,         // s & d
  and_reverse,    // s & ~d
  copy,           // s
  and_inverted,   // ~s & d
  noop,           // d
  xor_op,         // s ^ d
  or_op,          // s | d
  nor,            // ~(s | d)
  equiv,          // ~(s ^ d)
  invert,         // ~d
  or_reverse,     // s | ~d
  copy_inverted,  // ~s
  or_inverted,    // ~s | d
  nand,           // ~(s & d)
  set             // all ones
};
enum class FogMode { linear, exp, exp2 };
// glStencilOp's operations (GL 1.4's wrapping ones included) on the 8-bit stencil value.
enum class StencilOp { keep, zero, replace, incr, decr, invert, incr_wrap, decr_wrap };
enum class PolygonMode { point, line, fill };

constexpr std::array<std::uint32_t, 32> make_full_stipple() {
  std::array<std::uint32_t, 32> rows{};
  for (auto& row : rows)
    row = 0xFFFFFFFFu;
  return rows;
}

struct BlendState {
  bool enabled = false;  // GL_BLEND
  BlendFactor src_rgb = BlendFactor::one, dst_rgb = BlendFactor::zero;
  BlendFactor src_alpha = BlendFactor::one, dst_alpha = BlendFactor::zero;
  BlendEquation equation_rgb = BlendEquation::add, equation_alpha = BlendEquation::add;
  RgbaF color{0, 0, 0, 0};  // glBlendColor, for the constant factors
};

struct FogState {
  bool enabled = false;  // GL_FOG
  FogMode mode = FogMode::exp;
  double density = 1, start = 0, end = 1;
  RgbaF color{0, 0, 0, 0};
  // The fog factor from the eye distance |z_eye| per vertex, interpolated (GL_FOG_HINT
  // GL_FASTEST or GL_DONT_CARE), or per fragment (GL_NICEST).
  bool per_fragment = false;
};

// The stencil test (GL 1.3 section 4.1.5): a fragment passes when (ref & value_mask)
// func (stored & value_mask); then one of the three operations updates the stored value
// through write_mask: `fail` when the stencil test fails, `depth_fail` when the depth test
// does, `depth_pass` when both pass (or the depth test is off).
struct StencilState {
  bool enabled = false;  // GL_STENCIL_TEST
  CompareFunc func = CompareFunc::always;
  int ref = 0;  // clamped to 0..255
  std::uint8_t value_mask = 0xFF, write_mask = 0xFF;
  StencilOp fail = StencilOp::keep, depth_fail = StencilOp::keep, depth_pass = StencilOp::keep;
};

struct ScissorState {
  bool enabled = false;  // GL_SCISSOR_TEST
  int x = 0, y = 0, width = 0, height = 0;
};

struct PolygonOffsetState {
  bool fill = false, line = false, point = false;  // GL_POLYGON_OFFSET_FILL / LINE / POINT
  double factor = 0, units = 0;                    // glPolygonOffset
};

// One attribute array in client memory: `size` floats per vertex, `stride` bytes between
// vertices (0: tightly packed). A null `data` means the attribute is not given and the
// current value of the state is used for every vertex.
struct FloatArray {
  const float* data = nullptr;
  int size = 0;
  std::size_t stride = 0;
};
// Normalised unsigned bytes (0..255 -> 0..1), as glColorPointer(GL_UNSIGNED_BYTE).
struct ByteArray {
  const std::uint8_t* data = nullptr;
  int size = 0;
  std::size_t stride = 0;
};

struct VertexArrays {
  std::size_t count = 0;  // vertices addressable by index
  FloatArray positions;   // size 2, 3 or 4 (z = 0, w = 1 filled in)
  FloatArray normals;     // size 3
  FloatArray colors;      // size 3 or 4 (a = 1 filled in)
  ByteArray colors8;      // alternatively, size 3 or 4
  FloatArray texcoords;   // size 1 to 4 (t = 0, r = 0, q = 1 filled in)
  // glEdgeFlagPointer: one byte per vertex, non-zero when the polygon edge that starts at
  // the vertex is a boundary edge (drawn in line mode, its vertex in point mode). Read for
  // independent triangles, quads and polygons; null: every edge is a boundary edge.
  const std::uint8_t* edge_flags = nullptr;
  std::size_t edge_flag_stride = 0;  // bytes between vertices (0: tightly packed)
};

// Vertex data copied once into storage the renderer owns (GL 1.5 buffer objects). It
// stays valid while the buffer lives; `arrays()` views it for draw calls.
class VertexBuffer {
 public:
  static Result<VertexBuffer> create(const VertexArrays& arrays);
  const VertexArrays& arrays() const { return view_; }

 private:
  std::vector<float> positions_, normals_, colors_, texcoords_;
  std::vector<std::uint8_t> colors8_, edge_flags_;
  VertexArrays view_;
};

// The state a draw call reads; the defaults are GL's initial state except the viewport,
// which must be set (`set_viewport_to` sets it to a framebuffer).
struct RenderState {
  Mat4 modelview = Mat4::identity();
  Mat4 projection = Mat4::identity();
  Viewport viewport;
  DepthRange depth_range;

  ShadeModel shade_model = ShadeModel::smooth;
  bool lighting = false;
  LightingState light;
  bool normalize = false;       // GL_NORMALIZE
  bool rescale_normal = false;  // GL_RESCALE_NORMAL

  bool depth_test = false;
  CompareFunc depth_func = CompareFunc::less;
  bool depth_mask = true;

  bool cull = false;  // GL_CULL_FACE
  Faces cull_faces = Faces::back;
  FrontFace front_face = FrontFace::ccw;

  // User clip planes in eye coordinates (glClipPlane stores the plane times the inverse of
  // the modelview in force: `set_clip_plane` does that). A point is kept where
  // plane . (x_e, y_e, z_e, w_e) >= 0.
  std::array<std::optional<Vec4>, 6> clip_planes;

  double point_size = 1;
  double line_width = 1;

  // Rasterization options (GL 1.5 sections 3.3 to 3.5).
  PolygonMode polygon_mode_front = PolygonMode::fill;  // glPolygonMode
  PolygonMode polygon_mode_back = PolygonMode::fill;
  PolygonOffsetState polygon_offset;
  // GL_POLYGON_STIPPLE: pixel (x, y) of a filled polygon is drawn only when bit (x mod 32)
  // (bit 0 the least significant) of row (y mod 32) is set; row 0 is the bottom row.
  bool polygon_stipple_enabled = false;
  std::array<std::uint32_t, 32> polygon_stipple = make_full_stipple();
  // GL_LINE_STIPPLE: fragment s of a line (counted along it from its first vertex,
  // restarting at each line of GL_LINES, kept along strips and loops, and along the edges
  // of a polygon in line mode) is drawn when bit (s / factor) mod 16 of the pattern is set.
  bool line_stipple_enabled = false;
  int line_stipple_factor = 1;  // 1..256
  std::uint16_t line_stipple_pattern = 0xFFFF;
  // GL_POINT_SMOOTH, GL_LINE_SMOOTH, GL_POLYGON_SMOOTH (GL 1.5 sections 3.3.1, 3.4.2,
  // 3.5.6, without multisampling): a smooth primitive makes a fragment for every pixel
  // square it meets and multiplies the fragment's alpha by the square's coverage, for
  // blending. Polygons and points (discs of the point's diameter) take the exact area;
  // lines take Mesa's one-pixel ramp across the band of the line's width.
  bool point_smooth = false, line_smooth = false, polygon_smooth = false;

  // Per-fragment operations.
  FogState fog;
  ScissorState scissor;
  bool alpha_test = false;  // GL_ALPHA_TEST
  CompareFunc alpha_func = CompareFunc::always;
  double alpha_ref = 0;  // clamped to [0, 1]
  StencilState stencil;
  BlendState blend;
  bool logic_op_enabled = false;  // GL_COLOR_LOGIC_OP
  LogicOp logic_op = LogicOp::copy;
  std::array<bool, 4> color_mask{true, true, true, true};  // glColorMask r, g, b, a

  RgbaF current_color{1, 1, 1, 1};
  Vec3d current_normal{0, 0, 1};
  Vec4 current_texcoord{0, 0, 0, 1};

  // Texturing (GL 1.3 section 3.8): texture coordinates from the arrays, the current
  // value or glTexGen, times the texture matrix, interpolated with perspective; the
  // texel's colour is combined with the fragment's by the environment before the
  // secondary colour is added and before fog.
  TextureUnitState texture;

  void set_viewport_to(int width, int height) { viewport = {0, 0, double(width), double(height)}; }
};

// glClipPlane: `plane` given in the object coordinates of `modelview`. Error when the
// modelview is singular or index is not 0..5.
Status set_clip_plane(RenderState& state, int index, Vec4 plane, const Mat4& modelview);

// Colour (RGBA8, window rows bottom to top) and a 24-bit depth buffer.
class Framebuffer {
 public:
  static constexpr int kDepthBits = 24;
  static constexpr std::uint32_t kDepthMax = (1u << kDepthBits) - 1;

  // Fails without allocating unless 1 <= width, height <= kMaxImageSide.
  static Result<Framebuffer> create(int width, int height);

  int width() const { return color_.width(); }
  int height() const { return color_.height(); }
  Image& color() { return color_; }
  const Image& color() const { return color_; }
  std::span<std::uint32_t> depth() { return depth_; }
  std::span<const std::uint32_t> depth() const { return depth_; }
  std::uint32_t depth_at(int i, int j) const {
    return depth_[std::size_t(j) * std::size_t(width()) + std::size_t(i)];
  }

  void clear_color(Rgba8 color) { color_.clear(color); }
  // glClearDepth(d), d clamped to [0, 1]: the buffer holds round(d * kDepthMax).
  void clear_depth(double d = 1.0);

  // An 8-bit stencil buffer, rows bottom to top like the others.
  static constexpr int kStencilBits = 8;
  std::span<std::uint8_t> stencil() { return stencil_; }
  std::span<const std::uint8_t> stencil() const { return stencil_; }
  std::uint8_t stencil_at(int i, int j) const {
    return stencil_[std::size_t(j) * std::size_t(width()) + std::size_t(i)];
  }
  void clear_stencil(std::uint8_t value = 0);

 private:
  Image color_;
  std::vector<std::uint32_t, CacheAlignedAllocator<std::uint32_t>> depth_;
  std::vector<std::uint8_t, CacheAlignedAllocator<std::uint8_t>> stencil_;
};

// glClear: the colour, depth and stencil buffers, inside the scissor box when the scissor
// test is on, through the colour mask, the depth mask and the stencil write mask of
// `state`.
struct ClearRequest {
  bool color = false, depth = false;
  RgbaF color_value{0, 0, 0, 0};  // glClearColor, clamped to [0, 1]
  double depth_value = 1;         // glClearDepth, clamped to [0, 1]
  bool stencil = false;
  std::uint8_t stencil_value = 0;  // glClearStencil, its low 8 bits
};
void clear_buffers(Framebuffer& target, const RenderState& state, const ClearRequest& request);

// A draw call: glDrawArrays (no indices: vertices first .. first + count - 1) or
// glDrawElements (indices into the arrays; first and count select a range of them).
struct DrawCall {
  Primitive mode = Primitive::triangles;
  std::size_t first = 0;
  std::size_t count = 0;
  std::span<const std::uint32_t> indices;
};

// What a draw call did, for tests and for reporting the post-transform cache's effect.
struct DrawStats {
  std::uint64_t vertices_transformed = 0;  // each index transformed and lit once per draw
  std::uint64_t primitives = 0;            // points, lines or triangles assembled
  std::uint64_t clipped = 0;               // primitives that needed clipping
  std::uint64_t culled = 0;                // culled by facing or zero area
  std::uint64_t triangles_rasterized = 0;  // triangles after clipping that hold a pixel centre
                                           // or may (their box is not tiny)
  std::uint64_t fragments = 0;             // fragments that passed every test and were written
};

class Renderer {
 public:
  // threads = 0: one per hardware thread.
  explicit Renderer(int threads = 0);
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  int threads() const;

  // Runs the whole pipeline for one draw call and returns once its fragments are in the
  // framebuffer (deferred: once they are set up and queued). Errors (nothing drawn): an
  // index or a vertex range outside the arrays, a missing position array, an empty
  // viewport, invalid lighting state, a non-finite matrix.
  Status draw(Framebuffer& target, const RenderState& state, const VertexArrays& arrays,
              const DrawCall& call);
  // clear_buffers, in order with the draws (queued when deferred).
  void clear(Framebuffer& target, const RenderState& state, const ClearRequest& request);

  // Deferred rendering (off by default): draws and clears are set up at once, with copies
  // of all they need from their state and arrays, and queued; flush() then rasterizes the
  // queue tile by tile, each tile taking every queued operation in order while its colour
  // and depth stay in cache, in one parallel pass instead of one per draw. The pixels
  // are the same as without deferral. The target must stay alive and untouched until the
  // flush; a draw or clear for another target, or a queue grown past its bound, flushes
  // first. Turning deferral off flushes. Only renderers of two threads or more queue, and
  // of two to four threads only independent triangles straight from the arrays (their
  // vertices are transformed batch by batch, by the thread that sets them up). The other
  // draws flush the queue and are drawn at once, deferred or not, which is faster still:
  // one thread draws each batch of primitives over the whole target as soon as the batch
  // is set up (the records are then in cache and no primitive is visited once per tile it
  // meets); two to four threads each set up every primitive and draw what falls in their
  // own band of rows of tiles, so that nothing but the transformed vertices passes from
  // one thread to another.
  void set_deferred(bool on);
  bool deferred() const;
  void flush();

  // The last draw's counts; `fragments` counts what the rasterization that the call ran
  // wrote (when deferred, a flush counts the queued draws' fragments).
  const DrawStats& last_stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rastrum::render3d
