// The stencil test against a per-pixel model of GL 1.3 section 4.1.5: each triangle's
// coverage and depths come from drawing it alone (the rasterizer is tested elsewhere), and
// the model applies the stencil function, the three operations and the masks to every
// fragment in order.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "rastrum/render3d/pipeline.hpp"
#include "support/splitmix.hpp"

namespace {

using namespace rastrum;
using namespace rastrum::render3d;
using rastrum::test_support::Rng;

constexpr int kSide = 48;

RenderState window_state() {
  RenderState s;
  s.set_viewport_to(kSide, kSide);
  s.projection = *gl_ortho(0, kSide, 0, kSide, -1, 1);
  return s;
}

struct Tri {
  float v[9];  // x, y, z three times
};

Tri random_tri(Rng& rng) {
  Tri t;
  for (int k = 0; k < 3; ++k) {
    t.v[3 * k] = float(rng.uniform(-8, kSide + 8));
    t.v[3 * k + 1] = float(rng.uniform(-8, kSide + 8));
    t.v[3 * k + 2] = float(rng.uniform(-0.9, 0.9));
  }
  return t;
}

void draw(Renderer& r, Framebuffer& fb, const RenderState& s, const Tri& t) {
  VertexArrays a;
  a.count = 3;
  a.positions = {t.v, 3, 0};
  DrawCall call;
  call.mode = Primitive::triangles;
  call.count = 3;
  ASSERT_TRUE(r.draw(fb, s, a, call).ok());
  r.flush();
}

std::uint8_t apply(StencilOp op, std::uint8_t v, std::uint8_t ref) {
  switch (op) {
    case StencilOp::keep:
      return v;
    case StencilOp::zero:
      return 0;
    case StencilOp::replace:
      return ref;
    case StencilOp::incr:
      return std::uint8_t(std::min(255, v + 1));
    case StencilOp::decr:
      return std::uint8_t(std::max(0, v - 1));
    case StencilOp::invert:
      return std::uint8_t(255 - v);
    case StencilOp::incr_wrap:
      return std::uint8_t((v + 1) % 256);
    case StencilOp::decr_wrap:
      return std::uint8_t((v + 255) % 256);
  }
  return v;
}

bool passes(CompareFunc f, unsigned a, unsigned b) {
  switch (f) {
    case CompareFunc::never:
      return false;
    case CompareFunc::less:
      return a < b;
    case CompareFunc::equal:
      return a == b;
    case CompareFunc::lequal:
      return a <= b;
    case CompareFunc::greater:
      return a > b;
    case CompareFunc::notequal:
      return a != b;
    case CompareFunc::gequal:
      return a >= b;
    case CompareFunc::always:
      return true;
  }
  return false;
}

TEST(Stencil, EveryFragmentFollowsTheSpecification) {
  Rng rng{71};
  const StencilOp ops[] = {StencilOp::keep,      StencilOp::zero,     StencilOp::replace,
                           StencilOp::incr,      StencilOp::decr,     StencilOp::invert,
                           StencilOp::incr_wrap, StencilOp::decr_wrap};
  for (int trial = 0; trial < 150; ++trial) {
    const int threads = 1 + int(rng.below(5));
    Renderer renderer(threads), probe(1);
    Framebuffer fb = *Framebuffer::create(kSide, kSide);
    const std::uint8_t initial = std::uint8_t(rng.below(4) == 0 ? 255 : rng.below(4));
    fb.clear_stencil(initial);
    std::vector<std::uint8_t> model(std::size_t(kSide) * kSide, initial);
    std::vector<std::uint32_t> model_depth(std::size_t(kSide) * kSide, Framebuffer::kDepthMax);
    std::vector<Rgba8> model_color(std::size_t(kSide) * kSide, Rgba8{0, 0, 0, 0});
    fb.clear_color({0, 0, 0, 0});
    const bool depth_test = rng.below(2) == 0;
    for (int k = 0; k < 6; ++k) {
      RenderState s = window_state();
      s.depth_test = depth_test;
      s.depth_func = rng.below(2) ? CompareFunc::less : CompareFunc::gequal;
      StencilState& st = s.stencil;
      st.enabled = true;
      st.func = CompareFunc(rng.below(8));
      st.ref = int(rng.below(6)) - 1;  // -1 clamps to 0
      st.value_mask = std::uint8_t(rng.below(3) == 0 ? rng.next() : 0xFF);
      st.write_mask = std::uint8_t(rng.below(3) == 0 ? rng.next() : 0xFF);
      st.fail = ops[rng.below(8)];
      st.depth_fail = ops[rng.below(8)];
      st.depth_pass = ops[rng.below(8)];
      const Tri t = random_tri(rng);
      const Rgba8 color{std::uint8_t(rng.next()), std::uint8_t(rng.next()), 200, 255};
      s.current_color = to_float(color);
      // Coverage and depth of the triangle alone.
      Framebuffer alone = *Framebuffer::create(kSide, kSide);
      alone.clear_color({0, 0, 0, 0});
      RenderState a = window_state();
      a.depth_test = true;
      a.depth_func = CompareFunc::always;
      a.current_color = {1, 1, 1, 1};
      draw(probe, alone, a, t);
      draw(renderer, fb, s, t);
      const std::uint8_t ref = std::uint8_t(std::clamp(st.ref, 0, 255));
      for (std::size_t p = 0; p < model.size(); ++p) {
        if (alone.color().pixels()[p].a == 0) continue;  // not covered
        const std::uint8_t stored = model[p];
        const auto write = [&](StencilOp op) {
          const std::uint8_t next = apply(op, stored, ref);
          model[p] = std::uint8_t((stored & ~st.write_mask) | (next & st.write_mask));
        };
        if (!passes(st.func, ref & st.value_mask, stored & st.value_mask)) {
          write(st.fail);
          continue;
        }
        const std::uint32_t z = alone.depth()[p];
        if (depth_test && !passes(s.depth_func, z, model_depth[p])) {
          write(st.depth_fail);
          continue;
        }
        if (depth_test) model_depth[p] = z;
        write(st.depth_pass);
        model_color[p] = color;
      }
    }
    for (std::size_t p = 0; p < model.size(); ++p) {
      ASSERT_EQ(fb.stencil()[p], model[p]) << "trial " << trial << " pixel " << p;
      ASSERT_EQ(fb.color().pixels()[p], model_color[p]) << "trial " << trial << " pixel " << p;
    }
  }
}

TEST(Stencil, ClearsThroughTheWriteMaskInsideTheScissorBox) {
  Framebuffer fb = *Framebuffer::create(kSide, kSide);
  fb.clear_stencil(0xA5);
  RenderState s = window_state();
  s.stencil.write_mask = 0x0F;
  s.scissor = {true, 5, 7, 10, 3};
  ClearRequest r;
  r.stencil = true;
  r.stencil_value = 0x3C;
  for (int threads : {1, 2, 5}) {
    Framebuffer copy = fb;
    Renderer renderer(threads);
    renderer.clear(copy, s, r);
    renderer.flush();
    for (int j = 0; j < kSide; ++j)
      for (int i = 0; i < kSide; ++i) {
        const bool inside = i >= 5 && i < 15 && j >= 7 && j < 10;
        ASSERT_EQ(copy.stencil_at(i, j), inside ? 0xAC : 0xA5) << i << " " << j;
      }
  }
}

}  // namespace
