// Depth-tested spans of a triangle on the plain path, specialised: the depth function
// (GL_LESS, GL_LEQUAL), depth writes on or off, flat or smooth (Gouraud, primary colour
// only) shading, with or without perspective. Each computes exactly the numbers of the
// per-pixel loop in raster3d.cpp (the same float expressions in the same order), in blocks
// that the compiler vectorises, so the pictures are bit for bit the same; tests compare the
// two.
#pragma once

#include <cstdint>

#include "render3d/raster3d_p.hpp"

namespace rastrum::render3d::detail {

// One row's span [i0, i1] of triangle `t` on row j.
struct DepthSpan {
  const TriangleRecord* t = nullptr;
  const float* planes = nullptr;
  float fy = 0;  // the row's centre minus the reference point
  std::int64_t i0 = 0, i1 = -1;
  // Pixels in the row. Kernels may read and write back unchanged the pixels of an aligned
  // group of lanes around the span, up to this end: the group stays in the span's tile,
  // which only one thread draws into (with one thread, the whole framebuffer is its own).
  std::int64_t width = 0;
  Rgba8* row = nullptr;
  std::uint32_t* zrow = nullptr;
};

using DepthSpanKernel = std::uint64_t (*)(const DepthSpan&);

// The kernel for a triangle drawn with `state`, or null when the per-pixel loop must draw
// it (another depth function, no depth test, secondary colour, Phong shading, ...).
DepthSpanKernel depth_span_kernel(const FragmentState& state, const TriangleRecord& t);

// Tests: switch the kernels off (true) to draw everything with the per-pixel loop.
void disable_depth_span_kernels(bool disabled);

// The instruction sets the kernels come in; the widest the processor has is used, up to
// the limit that tests set to check each against the per-pixel loop.
enum class SpanSimd { generic, avx2, avx512 };
bool depth_span_simd_supported(SpanSimd simd);
void limit_depth_span_simd(SpanSimd simd);

}  // namespace rastrum::render3d::detail
