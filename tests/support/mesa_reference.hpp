// Mesa's software OpenGL (OSMesa) driven from rastrum's pipeline state: the reference
// renderer that tests compare render3d with, and the benchmarks' anchor.
//
// MesaRenderer issues the GL 1.x calls that a RenderState, VertexArrays and DrawCall stand
// for, into an off-screen RGBA8 colour buffer with a 24-bit depth buffer. rastrum stores
// light positions, spot directions and clip planes in eye coordinates already, so they are
// given to GL under an identity modelview (GL transforms them by the modelview in force),
// and the real modelview is loaded after them.
//
// The driver is chosen by Mesa from the environment when the first context of the process
// is made: llvmpipe by default, GALLIUM_DRIVER=softpipe for softpipe; LP_NUM_THREADS sets
// llvmpipe's rasterizer threads. One process therefore holds one configuration.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "rastrum/core/color.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/render3d/pipeline.hpp"

namespace rastrum::test_support {

// Vertex arrays (and optionally indices) copied once into GL buffer objects
// (GL_STATIC_DRAW). Made by MesaRenderer::upload; valid while that renderer lives.
class MesaBuffers {
 public:
  std::size_t count() const { return layout_.count; }
  std::size_t index_count() const { return index_count_; }

 private:
  friend class MesaRenderer;
  // The arrays' layout with pointers replaced by offsets into each attribute's buffer.
  render3d::VertexArrays layout_;
  unsigned positions_ = 0, normals_ = 0, colors_ = 0, colors8_ = 0, texcoords_ = 0;
  unsigned indices_ = 0;
  std::size_t index_count_ = 0;
};

class MesaRenderer {
 public:
  // An OSMesa context with a width x height RGBA8 buffer and 24-bit depth; error when
  // the size is out of range or Mesa refuses the context.
  static Result<MesaRenderer> create(int width, int height);

  MesaRenderer(MesaRenderer&&) noexcept;
  MesaRenderer& operator=(MesaRenderer&&) noexcept;
  ~MesaRenderer();

  int width() const;
  int height() const;
  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)" or "softpipe".
  std::string renderer_name() const;

  // glClearColor + glClearDepth + glClear of both buffers (whatever the depth mask).
  void clear(Rgba8 color, double depth = 1.0);
  // glClear under the state's scissor test, colour mask and depth mask (set_state first).
  void clear_buffers(const render3d::RenderState& state, const render3d::ClearRequest& request);

  // set_state, then submit.
  Status draw(const render3d::RenderState& state, const render3d::VertexArrays& arrays,
              const render3d::DrawCall& call);
  // The same from buffer objects; call.indices must be empty: the buffers' indices are
  // used when they hold some (call.first and call.count select a range of them), else the
  // call draws vertices first .. first + count - 1.
  Status draw(const render3d::RenderState& state, const MesaBuffers& buffers,
              const render3d::DrawCall& call);

  // The GL state of a RenderState. Errors for what GL 1.x cannot express: phong shading,
  // the reflection-vector specular model, a viewport with non-integer bounds, and for
  // values GL refuses (reported by glGetError).
  Status set_state(const render3d::RenderState& state);
  // The client arrays and the draw call alone, under the state set last.
  Status submit(const render3d::VertexArrays& arrays, const render3d::DrawCall& call);
  Status submit(const MesaBuffers& buffers, const render3d::DrawCall& call);
  // glFinish.
  void finish();

  // GL 1.5 buffer objects holding a copy of the arrays (and of `indices` when given).
  Result<MesaBuffers> upload(const render3d::VertexArrays& arrays,
                             std::span<const std::uint32_t> indices = {});
  // Deletes the buffer objects (the value is left empty).
  void release(MesaBuffers& buffers);

  // glReadPixels: rows bottom to top, as rastrum's Image and Framebuffer store them.
  Image read_color();
  // The depth buffer as 24-bit values (0 .. 2^24 - 1), rows bottom to top.
  std::vector<std::uint32_t> read_depth();

 private:
  struct Impl;
  explicit MesaRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace rastrum::test_support
