// The specialised depth-span kernels (raster3d_spans.cpp) against the per-pixel loop they
// replace: seeded random scenes of depth-tested triangles, flat and Gouraud, orthographic
// and perspective, GL_LESS and GL_LEQUAL, depth writes on and off, drawn both ways; colour
// and depth must agree bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "rastrum/render3d/pipeline.hpp"
#include "rastrum/render3d/transform3d.hpp"
#include "render3d/raster3d_spans_p.hpp"
#include "support/splitmix.hpp"

namespace {

namespace r3 = rastrum::render3d;
using rastrum::test_support::Rng;

struct Scene {
  std::vector<float> positions, colors;
  r3::RenderState state;
  int width = 150, height = 130;
};

Scene random_scene(std::uint64_t seed) {
  Rng rng{seed};
  Scene s;
  const int triangles = 40 + int(rng.below(80));
  for (int k = 0; k < 3 * triangles; ++k) {
    s.positions.insert(s.positions.end(),
                       {float(rng.uniform(-1.2, 1.2)), float(rng.uniform(-1.2, 1.2)),
                        float(rng.uniform(-3.5, -1.5)), 1.0f});
    s.colors.insert(s.colors.end(),
                    {float(rng.unit()), float(rng.unit()), float(rng.unit()), float(rng.unit())});
  }
  // A width of 150 leaves a last group of lanes that runs past the row's end; 136 is a
  // whole number of groups but not of tiles.
  s.width = seed % 2 == 0 ? 136 : 150;
  r3::RenderState& st = s.state;
  st.set_viewport_to(s.width, s.height);
  // Sometimes a scissor box whose edges cut groups of lanes: the pixels outside it but in
  // a group must come out unchanged.
  if (seed % 3 == 0) st.scissor = {true, 13, 7, 101, 97};
  st.depth_test = true;
  st.depth_func = rng.below(2) == 0 ? r3::CompareFunc::less : r3::CompareFunc::lequal;
  st.depth_mask = rng.below(4) != 0;
  st.shade_model = rng.below(2) == 0 ? r3::ShadeModel::flat : r3::ShadeModel::smooth;
  if (rng.below(2) == 0) {
    st.projection = *r3::gl_frustum(-0.6, 0.6, -0.5, 0.5, 1, 5);
  } else {
    st.projection = *r3::gl_ortho(-1.3, 1.3, -1.1, 1.1, 1, 5);
  }
  return s;
}

std::vector<std::uint8_t> draw(const Scene& s, int threads, bool kernels) {
  r3::detail::disable_depth_span_kernels(!kernels);
  auto fb = r3::Framebuffer::create(s.width, s.height);
  EXPECT_TRUE(fb.ok());
  fb->clear_color({0, 0, 0, 255});
  // A depth buffer with structure, so both depth functions meet equal values too.
  for (std::size_t k = 0; k < fb->depth().size(); ++k) {
    fb->depth()[k] = (k % 7 == 0)
                         ? r3::Framebuffer::kDepthMax
                         : std::uint32_t(k * 2654435761u >> 8) & r3::Framebuffer::kDepthMax;
  }
  r3::Renderer renderer(threads);
  r3::VertexArrays arrays;
  arrays.count = s.positions.size() / 4;
  arrays.positions = {s.positions.data(), 4, 0};
  arrays.colors = {s.colors.data(), 4, 0};
  r3::DrawCall call;
  call.mode = r3::Primitive::triangles;
  call.count = arrays.count;
  EXPECT_TRUE(renderer.draw(*fb, s.state, arrays, call).ok());
  // Draw the same triangles again: GL_LEQUAL passes where the first pass wrote.
  EXPECT_TRUE(renderer.draw(*fb, s.state, arrays, call).ok());
  r3::detail::disable_depth_span_kernels(false);
  std::vector<std::uint8_t> out;
  for (const rastrum::Rgba8 p : fb->color().pixels())
    out.insert(out.end(), {p.r, p.g, p.b, p.a});
  for (const std::uint32_t d : fb->depth()) {
    out.insert(out.end(), {std::uint8_t(d), std::uint8_t(d >> 8), std::uint8_t(d >> 16)});
  }
  return out;
}

// The first byte where two drawings differ, or -1.
long first_difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    if (a[k] != b[k]) return long(k);
  }
  return a.size() == b.size() ? -1 : long(std::min(a.size(), b.size()));
}

// Each instruction set's kernels that this processor runs (the widest is the one used).
TEST(DepthSpanKernels, DrawBitForBitWhatThePerPixelLoopDraws) {
  using r3::detail::SpanSimd;
  int checked = 0;
  for (const SpanSimd simd : {SpanSimd::generic, SpanSimd::avx2, SpanSimd::avx512}) {
    if (!r3::detail::depth_span_simd_supported(simd)) continue;
    ++checked;
    r3::detail::limit_depth_span_simd(simd);
    for (std::uint64_t seed = 1; seed <= 120; ++seed) {
      const Scene s = random_scene(seed);
      const auto reference = draw(s, 1, false);
      const auto fast = draw(s, 1, true);
      const long at = first_difference(fast, reference);
      ASSERT_EQ(at, -1) << "kernels " << int(simd) << ", seed " << seed << ": byte " << at << " is "
                        << int(fast[std::size_t(at)]) << ", the loop's "
                        << int(reference[std::size_t(at)]);
      if (seed % 20 == 0) {
        ASSERT_EQ(first_difference(draw(s, 3, true), reference), -1) << "seed " << seed;
      }
    }
  }
  r3::detail::limit_depth_span_simd(SpanSimd::avx512);
  EXPECT_GE(checked, 1);
}

TEST(DepthSpanKernels, AreChosenOnlyForTheCasesTheyCover) {
  r3::detail::FragmentState s;
  r3::detail::TriangleRecord t;
  s.depth_test = true;
  s.depth_write = true;
  s.depth_func = r3::CompareFunc::less;
  s.shade = r3::ShadeModel::flat;
  EXPECT_NE(r3::detail::depth_span_kernel(s, t), nullptr);
  s.depth_func = r3::CompareFunc::greater;
  EXPECT_EQ(r3::detail::depth_span_kernel(s, t), nullptr);
  s.depth_func = r3::CompareFunc::lequal;
  s.shade = r3::ShadeModel::smooth;
  t.plane_count = 4;
  EXPECT_NE(r3::detail::depth_span_kernel(s, t), nullptr);
  t.plane_count = 8;  // more than the colour
  EXPECT_EQ(r3::detail::depth_span_kernel(s, t), nullptr);
  t.plane_count = 4;
  s.secondary = true;
  EXPECT_EQ(r3::detail::depth_span_kernel(s, t), nullptr);
  s.secondary = false;
  s.shade = r3::ShadeModel::phong;
  EXPECT_EQ(r3::detail::depth_span_kernel(s, t), nullptr);
  s.shade = r3::ShadeModel::flat;
  s.general = true;
  EXPECT_EQ(r3::detail::depth_span_kernel(s, t), nullptr);
  s.general = false;
  s.depth_test = false;
  EXPECT_EQ(r3::detail::depth_span_kernel(s, t), nullptr);
}

}  // namespace
