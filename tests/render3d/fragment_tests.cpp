// render3d's per-fragment operations and rasterization options: closed forms (logic ops on
// every byte pair against their truth tables, blend equations, scissor boxes, stipple
// patterns, fog factors, polygon offset) and seeded random scenes against Mesa llvmpipe
// (one rasterizer thread), reported as the pixels differing by more than 1 and more than
// 8 levels.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "rastrum/render3d/pipeline.hpp"
#include "rastrum/render3d/transform3d.hpp"
#include "render3d/clip_p.hpp"
#include "render3d/fragment_ops_p.hpp"
#include "support/mesa_reference.hpp"
#include "support/splitmix.hpp"

namespace rastrum::render3d {
namespace {

using test_support::MesaRenderer;
using test_support::Rng;

constexpr int kSide = 96;
constexpr Rgba8 kWhite{255, 255, 255, 255};

template <class T>
T must(Result<T> r) {
  EXPECT_TRUE(r.ok());
  return std::move(r).value();
}

int channel_difference(Rgba8 a, Rgba8 b) {
  return std::max(
      {std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b), std::abs(a.a - b.a)});
}

struct Difference {
  std::uint64_t over1 = 0, over8 = 0, total = 0;
  std::string text() const {
    char buf[128];
    std::snprintf(buf, sizeof buf, ">1 level: %llu, >8 levels: %llu of %llu pixels",
                  static_cast<unsigned long long>(over1), static_cast<unsigned long long>(over8),
                  static_cast<unsigned long long>(total));
    return buf;
  }
};

Difference compare(const Image& a, const Image& b) {
  Difference d;
  for (int j = 0; j < a.height(); ++j) {
    for (int i = 0; i < a.width(); ++i) {
      const int c = channel_difference(a.at(i, j), b.at(i, j));
      d.over1 += c > 1;
      d.over8 += c > 8;
      ++d.total;
    }
  }
  return d;
}

// Window coordinates: ortho(0, w, 0, h) under a w x h viewport.
RenderState window_state(int w = kSide, int h = kSide) {
  RenderState s;
  s.set_viewport_to(w, h);
  s.projection = must(gl_ortho(0, w, 0, h, -1, 1));
  return s;
}

// Vertices with RGBA float colours, drawn as one call.
struct Scene {
  std::vector<float> positions, colors;
  std::vector<std::uint8_t> edge_flags;
  Primitive mode = Primitive::triangles;
  int position_size = 3;

  void add(double x, double y, double z, RgbaF c) {
    positions.insert(positions.end(), {float(x), float(y), float(z)});
    colors.insert(colors.end(), {c.r, c.g, c.b, c.a});
  }
  VertexArrays arrays() const {
    VertexArrays a;
    a.count = positions.size() / 3;
    a.positions = {positions.data(), 3, 0};
    a.colors = {colors.data(), 4, 0};
    if (!edge_flags.empty()) a.edge_flags = edge_flags.data();
    return a;
  }
  DrawCall call() const { return {mode, 0, positions.size() / 3, {}}; }
};

RgbaF random_color(Rng& rng) {
  return {float(rng.unit()), float(rng.unit()), float(rng.unit()), float(rng.unit())};
}

// Random triangles in window coordinates (z in (-1, 1) of the ortho volume).
Scene random_triangles(Rng& rng, int count, int side = kSide) {
  Scene s;
  for (int t = 0; t < count; ++t) {
    const double cx = rng.uniform(0, side), cy = rng.uniform(0, side);
    const double r = rng.uniform(4, side / 3.0);
    for (int k = 0; k < 3; ++k) {
      s.add(cx + rng.uniform(-r, r), cy + rng.uniform(-r, r), rng.uniform(-0.9, 0.9),
            random_color(rng));
    }
  }
  return s;
}

// A background that is not uniform, so that blending and logic ops see varied
// destinations: a smooth quad over the whole window, drawn by both renderers.
Scene backdrop() {
  Scene s;
  s.mode = Primitive::quads;
  s.add(0, 0, 0.95, {0.9f, 0.1f, 0.3f, 0.2f});
  s.add(kSide, 0, 0.95, {0.2f, 0.8f, 0.1f, 0.9f});
  s.add(kSide, kSide, 0.95, {0.1f, 0.3f, 0.9f, 0.6f});
  s.add(0, kSide, 0.95, {0.7f, 0.7f, 0.2f, 0.4f});
  return s;
}

struct Frames {
  Image rastrum, mesa;
};

// The backdrop (plain state, depth test off), then `scene` under `state`, in both.
Frames render_both(const RenderState& state, const Scene& scene, int threads = 2,
                   bool with_backdrop = true) {
  Framebuffer fb = must(Framebuffer::create(kSide, kSide));
  fb.clear_color({0, 0, 0, 255});
  fb.clear_depth(1.0);
  auto gl = must(MesaRenderer::create(kSide, kSide));
  gl.clear({0, 0, 0, 255});
  Renderer renderer(threads);
  if (with_backdrop) {
    const RenderState plain = window_state();
    const Scene back = backdrop();
    EXPECT_TRUE(renderer.draw(fb, plain, back.arrays(), back.call()).ok());
    EXPECT_TRUE(gl.draw(plain, back.arrays(), back.call()).ok());
  }
  EXPECT_TRUE(renderer.draw(fb, state, scene.arrays(), scene.call()).ok());
  const Status st = gl.draw(state, scene.arrays(), scene.call());
  EXPECT_TRUE(st.ok()) << (st.ok() ? "" : st.error().message);
  return {fb.color(), gl.read_color()};
}

void report(const char* what, const Difference& d) {
  std::printf("rastrum vs llvmpipe, %s: %s\n", what, d.text().c_str());
  ::testing::Test::RecordProperty(std::string(what) + "_over1", std::to_string(d.over1));
  ::testing::Test::RecordProperty(std::string(what) + "_over8", std::to_string(d.over8));
}

// ---------------------------------------------------------------------------------------
// Closed forms.

TEST(LogicOps, EveryOpOnEveryBytePairFollowsItsTruthTable) {
  // GL numbers the sixteen ops by their truth tables: bit (3 - (2 s + d)) of the op's
  // number is the result for source bit s and destination bit d.
  for (int op = 0; op < 16; ++op) {
    std::array<std::uint8_t, 65536> expected{};
    for (int s = 0; s < 256; ++s) {
      for (int d = 0; d < 256; ++d) {
        std::uint8_t r = 0;
        for (int bit = 0; bit < 8; ++bit) {
          const int sb = s >> bit & 1, db = d >> bit & 1;
          r |= std::uint8_t(((op >> (3 - (2 * sb + db))) & 1) << bit);
        }
        expected[std::size_t(s * 256 + d)] = r;
      }
    }
    for (int s = 0; s < 256; ++s) {
      for (int d = 0; d < 256; ++d) {
        // Every channel of the word at once: replicate the bytes.
        const std::uint32_t sw = std::uint32_t(s) * 0x01010101u,
                            dw = std::uint32_t(d) * 0x01010101u;
        const std::uint32_t got = detail::logic_op_word(LogicOp(op), sw, dw);
        ASSERT_EQ(got, std::uint32_t(expected[std::size_t(s * 256 + d)]) * 0x01010101u)
            << "op " << op << " s " << s << " d " << d;
      }
    }
  }
}

TEST(Blending, ProductsRoundToTheNearestLevel) {
  for (std::uint32_t a = 0; a < 256; ++a) {
    for (std::uint32_t b = 0; b < 256; ++b) {
      // a b / 255 is never a half (2 a b is even, 255 (2k + 1) odd): round is exact.
      ASSERT_EQ(detail::mul_unorm8(a, b), (2 * a * b + 255) / 510) << a << " " << b;
    }
  }
}

TEST(Blending, EquationsOnKnownColours) {
  detail::FragmentOps o;
  o.blend = true;
  const std::uint32_t src = 200u | 100u << 8 | 50u << 16 | 128u << 24;
  const std::uint32_t dst = 10u | 20u << 8 | 250u << 16 | 40u << 24;
  auto word = [](int r, int g, int b, int a) {
    return std::uint32_t(r) | std::uint32_t(g) << 8 | std::uint32_t(b) << 16 |
           std::uint32_t(a) << 24;
  };
  o.src_rgb = o.src_alpha = BlendFactor::src_alpha;
  o.dst_rgb = o.dst_alpha = BlendFactor::one_minus_src_alpha;
  // round(200 * 128 / 255) + round(10 * 127 / 255) = 100 + 5, and so on.
  EXPECT_EQ(detail::combine_word(o, src, dst), word(105, 60, 150, 84));
  o.equation_rgb = o.equation_alpha = BlendEquation::subtract;
  EXPECT_EQ(detail::combine_word(o, src, dst), word(95, 40, 0, 44));
  o.equation_rgb = o.equation_alpha = BlendEquation::reverse_subtract;
  EXPECT_EQ(detail::combine_word(o, src, dst), word(0, 0, 100, 0));
  o.equation_rgb = o.equation_alpha = BlendEquation::min;
  EXPECT_EQ(detail::combine_word(o, src, dst), word(10, 20, 50, 40));
  o.equation_rgb = o.equation_alpha = BlendEquation::max;
  EXPECT_EQ(detail::combine_word(o, src, dst), word(200, 100, 250, 128));
  // SRC_ALPHA_SATURATE: min(As, 1 - Ad) = min(128, 215) for colour, 1 for alpha.
  o.equation_rgb = o.equation_alpha = BlendEquation::add;
  o.src_rgb = o.src_alpha = BlendFactor::src_alpha_saturate;
  o.dst_rgb = o.dst_alpha = BlendFactor::zero;
  EXPECT_EQ(detail::combine_word(o, src, dst), word(100, 50, 25, 128));
  // Constant colour and alpha.
  o.constant[0] = 255;
  o.constant[1] = 0;
  o.constant[2] = 51;
  o.constant[3] = 102;
  o.src_rgb = BlendFactor::constant_color;
  o.src_alpha = BlendFactor::constant_alpha;
  o.dst_rgb = BlendFactor::one_minus_constant_color;
  o.dst_alpha = BlendFactor::one_minus_constant_alpha;
  EXPECT_EQ(detail::combine_word(o, src, dst), word(200, 20, 210, 75));
  // The colour mask keeps the destination's masked channels.
  o.write_mask = detail::color_write_mask({true, false, true, false});
  EXPECT_EQ(detail::combine_word(o, src, dst), word(200, 20, 210, 40));
}

// A quad covering the whole window in one colour.
Scene full_quad(RgbaF color, double z = 0) {
  Scene s;
  s.mode = Primitive::quads;
  s.add(0, 0, z, color);
  s.add(kSide, 0, z, color);
  s.add(kSide, kSide, z, color);
  s.add(0, kSide, z, color);
  return s;
}

std::uint64_t count_color(const Image& image, Rgba8 c) {
  std::uint64_t n = 0;
  for (Rgba8 p : image.pixels())
    n += p == c;
  return n;
}

TEST(Scissor, DrawsAndClearsOnlyInsideTheBox) {
  Rng rng{11};
  for (int trial = 0; trial < 200; ++trial) {
    RenderState s = window_state();
    s.scissor.enabled = true;
    s.scissor.x = int(rng.below(140)) - 20;
    s.scissor.y = int(rng.below(140)) - 20;
    s.scissor.width = int(rng.below(120));
    s.scissor.height = int(rng.below(120));
    const std::int64_t w = std::max<std::int64_t>(
        0, std::min(kSide, s.scissor.x + s.scissor.width) - std::max(0, s.scissor.x));
    const std::int64_t h = std::max<std::int64_t>(
        0, std::min(kSide, s.scissor.y + s.scissor.height) - std::max(0, s.scissor.y));
    Framebuffer fb = must(Framebuffer::create(kSide, kSide));
    fb.clear_color({0, 0, 0, 0});
    Renderer renderer(2);
    const Scene q = full_quad({1, 1, 1, 1});
    ASSERT_TRUE(renderer.draw(fb, s, q.arrays(), q.call()).ok());
    EXPECT_EQ(count_color(fb.color(), {255, 255, 255, 255}), std::uint64_t(w * h));
    ClearRequest clear;
    clear.color = true;
    clear.color_value = {0, 1, 0, 1};
    clear_buffers(fb, s, clear);
    EXPECT_EQ(count_color(fb.color(), {0, 255, 0, 255}), std::uint64_t(w * h));
    EXPECT_EQ(count_color(fb.color(), {0, 0, 0, 0}), std::uint64_t(kSide * kSide - w * h));
  }
}

TEST(ClearBuffers, HonoursTheColourAndDepthMasksAndMatchesMesa) {
  auto gl = must(MesaRenderer::create(kSide, kSide));
  Rng rng{5};
  for (int trial = 0; trial < 32; ++trial) {
    RenderState s = window_state();
    for (bool& m : s.color_mask)
      m = rng.below(2) == 1;
    s.depth_mask = rng.below(2) == 1;
    s.scissor.enabled = rng.below(2) == 1;
    s.scissor = {s.scissor.enabled, int(rng.below(64)), int(rng.below(64)), int(rng.below(64)),
                 int(rng.below(64))};
    ClearRequest r;
    r.color = rng.below(4) != 0;
    r.depth = rng.below(4) != 0;
    r.color_value = random_color(rng);
    r.depth_value = rng.unit();
    Framebuffer fb = must(Framebuffer::create(kSide, kSide));
    fb.clear_color({10, 20, 30, 40});
    fb.clear_depth(0.5);
    gl.clear({10, 20, 30, 40}, 0.5);
    clear_buffers(fb, s, r);
    gl.clear_buffers(s, r);
    const Image mesa = gl.read_color();
    EXPECT_EQ(compare(mesa, fb.color()).over1, 0u) << "trial " << trial;
    const std::vector<std::uint32_t> depth = gl.read_depth();
    std::uint64_t depth_off = 0;
    for (std::size_t k = 0; k < depth.size(); ++k)
      depth_off += std::abs(std::int64_t(depth[k]) - std::int64_t(fb.depth()[k])) > 1;
    EXPECT_EQ(depth_off, 0u) << "trial " << trial;
    // Same colour bytes exactly: clears round like Mesa.
    EXPECT_EQ(
        compare(mesa, fb.color()).over1 + (mesa.pixels()[0] == fb.color().pixels()[0] ? 0 : 1), 0u);
  }
}

TEST(PolygonStipple, DrawsExactlyTheSetBits) {
  RenderState s = window_state();
  Rng rng{3};
  s.polygon_stipple_enabled = true;
  for (auto& row : s.polygon_stipple)
    row = std::uint32_t(rng.next());
  Framebuffer fb = must(Framebuffer::create(kSide, kSide));
  fb.clear_color({0, 0, 0, 0});
  Renderer renderer(3);
  const Scene q = full_quad({1, 1, 1, 1});
  ASSERT_TRUE(renderer.draw(fb, s, q.arrays(), q.call()).ok());
  for (int j = 0; j < kSide; ++j) {
    for (int i = 0; i < kSide; ++i) {
      const bool set = s.polygon_stipple[std::size_t(j % 32)] >> (i % 32) & 1u;
      ASSERT_EQ(fb.color().at(i, j) == kWhite, set) << i << " " << j;
    }
  }
}

TEST(LineStipple, HorizontalLineFollowsThePatternAndFactor) {
  for (int factor : {1, 2, 3, 7}) {
    RenderState s = window_state();
    s.line_stipple_enabled = true;
    s.line_stipple_factor = factor;
    s.line_stipple_pattern = 0x0F35;
    Scene line;
    line.mode = Primitive::line_strip;
    // Two segments along row 10: the counter runs on from the first into the second.
    line.add(0, 10.5, 0, {1, 1, 1, 1});
    line.add(37, 10.5, 0, {1, 1, 1, 1});
    line.add(kSide, 10.5, 0, {1, 1, 1, 1});
    Framebuffer fb = must(Framebuffer::create(kSide, kSide));
    fb.clear_color({0, 0, 0, 0});
    Renderer renderer(2);
    ASSERT_TRUE(renderer.draw(fb, s, line.arrays(), line.call()).ok());
    for (int i = 0; i < kSide; ++i) {
      const bool set = s.line_stipple_pattern >> ((i / factor) % 16) & 1u;
      EXPECT_EQ(fb.color().at(i, 10) == kWhite, set) << "factor " << factor << " x " << i;
    }
  }
}

TEST(AlphaTest, EachFunctionKeepsTheFragmentsItShould) {
  const float alphas[] = {0.1f, 0.5f, 0.9f};
  for (int f = 0; f < 8; ++f) {
    for (float a : alphas) {
      RenderState s = window_state();
      s.alpha_test = true;
      s.alpha_func = CompareFunc(f);
      s.alpha_ref = 0.5;
      Framebuffer fb = must(Framebuffer::create(8, 8));
      fb.clear_color({0, 0, 0, 0});
      s.set_viewport_to(kSide, kSide);
      Renderer renderer(1);
      const Scene q = full_quad({1, 1, 1, a});
      ASSERT_TRUE(renderer.draw(fb, s, q.arrays(), q.call()).ok());
      const bool pass = detail::compare(CompareFunc(f), a, 0.5f);
      EXPECT_EQ(fb.color().at(3, 3).r == 255, pass) << "func " << f << " alpha " << a;
    }
  }
}

TEST(Fog, FactorsAtAKnownEyeDistance) {
  // An ortho projection with the quad at z_eye = -d: every fragment has fog coordinate d.
  for (FogMode mode : {FogMode::linear, FogMode::exp, FogMode::exp2}) {
    for (bool per_fragment : {false, true}) {
      RenderState s;
      s.set_viewport_to(8, 8);
      s.projection = must(gl_ortho(0, 8, 0, 8, 0, 10));
      s.fog = {true, mode, 0.35, 1, 6, {0.2f, 0.4f, 0.6f, 1}, per_fragment};
      const double d = 3.0;
      const double f = std::clamp(mode == FogMode::linear ? (6 - d) / 5
                                  : mode == FogMode::exp  ? std::exp(-0.35 * d)
                                                          : std::exp(-0.35 * d * 0.35 * d),
                                  0.0, 1.0);
      Scene q;
      q.mode = Primitive::quads;
      const RgbaF c{0.9f, 0.1f, 0.5f, 1};
      q.add(0, 0, -d, c);
      q.add(8, 0, -d, c);
      q.add(8, 8, -d, c);
      q.add(0, 8, -d, c);
      Framebuffer fb = must(Framebuffer::create(8, 8));
      Renderer renderer(1);
      ASSERT_TRUE(renderer.draw(fb, s, q.arrays(), q.call()).ok());
      const Rgba8 got = fb.color().at(4, 4);
      const double expected[3] = {f * 0.9 + (1 - f) * 0.2, f * 0.1 + (1 - f) * 0.4,
                                  f * 0.5 + (1 - f) * 0.6};
      EXPECT_NEAR(got.r, expected[0] * 255, 0.6);
      EXPECT_NEAR(got.g, expected[1] * 255, 0.6);
      EXPECT_NEAR(got.b, expected[2] * 255, 0.6);
      EXPECT_EQ(got.a, 255);
    }
  }
}

TEST(PolygonOffset, UnitsMoveTheDepthByTheMinimumResolvableDifference) {
  RenderState s = window_state();
  s.depth_test = true;
  s.depth_func = CompareFunc::always;
  s.polygon_offset.fill = true;
  s.polygon_offset.units = 40;
  const Scene q = full_quad({1, 1, 1, 1}, 0.0);  // window depth 0.5
  Framebuffer fb = must(Framebuffer::create(kSide, kSide));
  Renderer renderer(2);
  ASSERT_TRUE(renderer.draw(fb, s, q.arrays(), q.call()).ok());
  const std::int64_t base = std::llround(0.5 * Framebuffer::kDepthMax);
  EXPECT_NEAR(double(fb.depth_at(10, 10)), double(base + 40), 1.0);
  // A sloped quad: factor times the larger slope.
  s.polygon_offset.units = 0;
  s.polygon_offset.factor = 2;
  Scene sloped;
  sloped.mode = Primitive::quads;
  sloped.add(0, 0, -0.5, {1, 1, 1, 1});
  sloped.add(kSide, 0, 0.5, {1, 1, 1, 1});
  sloped.add(kSide, kSide, 0.5, {1, 1, 1, 1});
  sloped.add(0, kSide, -0.5, {1, 1, 1, 1});
  ASSERT_TRUE(renderer.draw(fb, s, sloped.arrays(), sloped.call()).ok());
  // Window depth runs 0.75 .. 0.25 over kSide pixels (ortho negates z): slope 0.5 / kSide.
  const double z = 0.75 - 0.5 * (10.5 / kSide) + 2 * 0.5 / kSide;
  EXPECT_NEAR(double(fb.depth_at(10, 10)), z * Framebuffer::kDepthMax, 64.0);
}

TEST(PolygonMode, LineModeDrawsTheBoundaryEdgesOnly) {
  RenderState s = window_state();
  s.polygon_mode_front = s.polygon_mode_back = PolygonMode::line;
  Scene q;
  q.mode = Primitive::quads;
  q.add(10.5, 10.5, 0, {1, 1, 1, 1});
  q.add(60.5, 10.5, 0, {1, 1, 1, 1});
  q.add(60.5, 50.5, 0, {1, 1, 1, 1});
  q.add(10.5, 50.5, 0, {1, 1, 1, 1});
  Framebuffer fb = must(Framebuffer::create(kSide, kSide));
  fb.clear_color({0, 0, 0, 0});
  Renderer renderer(2);
  ASSERT_TRUE(renderer.draw(fb, s, q.arrays(), q.call()).ok());
  const Rgba8 white{255, 255, 255, 255};
  EXPECT_EQ(fb.color().at(30, 10), white);  // bottom edge
  EXPECT_EQ(fb.color().at(60, 30), white);  // right edge
  EXPECT_NE(fb.color().at(30, 30), white);  // inside: no fill, no diagonal
  EXPECT_NE(fb.color().at(35, 30), white);
  // The top edge (from vertex 2) flagged as not a boundary edge.
  q.edge_flags = {1, 1, 0, 1};
  fb.clear_color({0, 0, 0, 0});
  ASSERT_TRUE(renderer.draw(fb, s, q.arrays(), q.call()).ok());
  EXPECT_NE(fb.color().at(30, 50), white);
  EXPECT_EQ(fb.color().at(10, 30), white);
  // Point mode: the four corners only.
  s.polygon_mode_front = s.polygon_mode_back = PolygonMode::point;
  q.edge_flags.clear();
  fb.clear_color({0, 0, 0, 0});
  ASSERT_TRUE(renderer.draw(fb, s, q.arrays(), q.call()).ok());
  EXPECT_EQ(count_color(fb.color(), white), 4u);
  EXPECT_EQ(fb.color().at(60, 50), white);
}

TEST(EdgeFlags, ClippingKeepsClippedEdgesAndDropsTheEdgesItAdds) {
  // A triangle with its apex past x = w: clipping against that plane cuts edges 0 -> 1
  // and 1 -> 2 and adds an edge along the plane.
  const float tri[3][4] = {{-0.5f, -0.5f, 0, 1}, {2.0f, 0.0f, 0, 1}, {-0.5f, 0.5f, 0, 1}};
  std::vector<float> in(&tri[0][0], &tri[0][0] + 12), out, scratch;
  std::vector<std::uint8_t> flags_out;
  const std::uint8_t flags[3] = {1, 0, 1};
  const int n =
      detail::clip_polygon_with_flags(in.data(), 3, 4, 1u << 1, 0, flags, out, scratch, flags_out);
  ASSERT_EQ(n, 4);
  // Vertex 0, the cut of 0 -> 1 (then the new edge along the plane), the cut of 1 -> 2
  // (the rest of that edge, flag 0), vertex 2 (its closing edge, flag 1).
  EXPECT_EQ(flags_out[0], 1);
  EXPECT_EQ(flags_out[1], 0);
  EXPECT_EQ(flags_out[2], 0);
  EXPECT_EQ(flags_out[3], 1);
  // The vertices are clip_polygon's, bit for bit, on random polygons and planes.
  Rng rng{77};
  for (int trial = 0; trial < 2000; ++trial) {
    const int count = 3 + int(rng.below(4));
    std::vector<float> poly;
    std::vector<std::uint8_t> f;
    for (int k = 0; k < count; ++k) {
      for (int c = 0; c < 3; ++c)
        poly.push_back(float(rng.uniform(-3, 3)));
      poly.push_back(float(rng.uniform(0.5, 2)));
      f.push_back(std::uint8_t(rng.below(2)));
    }
    const detail::PlaneMask planes = detail::PlaneMask(rng.below(64));
    std::vector<float> a, b, sa, sb;
    std::vector<std::uint8_t> fo;
    const int na = detail::clip_polygon(poly.data(), count, 4, planes, 0, a, sa);
    const int nb =
        detail::clip_polygon_with_flags(poly.data(), count, 4, planes, 0, f.data(), b, sb, fo);
    ASSERT_EQ(na, nb);
    for (int k = 0; k < 4 * na; ++k)
      ASSERT_EQ(a[std::size_t(k)], b[std::size_t(k)]);
    if (planes == 0) {
      for (int k = 0; k < count; ++k)
        EXPECT_EQ(fo[std::size_t(k)], f[std::size_t(k)]);
    }
  }
}

TEST(EdgeFlags, VertexBufferKeepsThemAndLineModeHonoursThem) {
  Scene q;
  q.mode = Primitive::polygon;
  q.add(10.5, 10.5, 0, {1, 1, 1, 1});
  q.add(60.5, 10.5, 0, {1, 1, 1, 1});
  q.add(60.5, 50.5, 0, {1, 1, 1, 1});
  q.add(10.5, 50.5, 0, {1, 1, 1, 1});
  // Interleaved with a stride of 2 bytes: flags 1, 0, 1, 0.
  const std::uint8_t strided[8] = {1, 9, 0, 9, 1, 9, 0, 9};
  VertexArrays a = q.arrays();
  a.edge_flags = strided;
  a.edge_flag_stride = 2;
  VertexBuffer buffer = must(VertexBuffer::create(a));
  RenderState s = window_state();
  s.polygon_mode_front = s.polygon_mode_back = PolygonMode::line;
  Framebuffer direct = must(Framebuffer::create(kSide, kSide));
  Framebuffer buffered = must(Framebuffer::create(kSide, kSide));
  Renderer renderer(2);
  ASSERT_TRUE(renderer.draw(direct, s, a, q.call()).ok());
  ASSERT_TRUE(renderer.draw(buffered, s, buffer.arrays(), q.call()).ok());
  EXPECT_TRUE(std::equal(direct.color().pixels().begin(), direct.color().pixels().end(),
                         buffered.color().pixels().begin()));
  EXPECT_EQ(direct.color().at(30, 10), kWhite);  // edge 0 -> 1
  EXPECT_NE(direct.color().at(60, 30), kWhite);  // edge 1 -> 2 is not a boundary
  EXPECT_EQ(direct.color().at(30, 50), kWhite);  // edge 2 -> 3
  EXPECT_NE(direct.color().at(10, 30), kWhite);  // edge 3 -> 0 is not a boundary
}

TEST(Fog, PerVertexLinearFogMatchesPerFragment) {
  // Linear fog is linear in z_eye, so where no factor is clamped interpolating the factor or
  // the coordinate gives the same colour up to rounding.
  Rng rng{31};
  for (int trial = 0; trial < 20; ++trial) {
    RenderState s;
    s.set_viewport_to(kSide, kSide);
    s.projection = must(gl_frustum(-1, 1, -1, 1, 1, 20));
    // Start and end outside the triangles' distances: no vertex's factor is clamped.
    s.fog = {true, FogMode::linear, 1, rng.uniform(0, 1.5), rng.uniform(16, 24), random_color(rng),
             false};
    Scene scene;
    for (int k = 0; k < 3; ++k) {
      scene.add(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-14, -2), random_color(rng));
    }
    Framebuffer a = must(Framebuffer::create(kSide, kSide));
    Framebuffer b = must(Framebuffer::create(kSide, kSide));
    Renderer renderer(2);
    ASSERT_TRUE(renderer.draw(a, s, scene.arrays(), scene.call()).ok());
    s.fog.per_fragment = true;
    ASSERT_TRUE(renderer.draw(b, s, scene.arrays(), scene.call()).ok());
    EXPECT_EQ(compare(a.color(), b.color()).over1, 0u) << "trial " << trial;
  }
}

TEST(ClearBuffers, TheWholeBufferFastPathEqualsTheBoxPath) {
  Rng rng{41};
  for (int trial = 0; trial < 20; ++trial) {
    RenderState s = window_state();
    ClearRequest r{true, true, random_color(rng), rng.unit()};
    Framebuffer whole = must(Framebuffer::create(kSide, kSide));
    Framebuffer boxed = must(Framebuffer::create(kSide, kSide));
    clear_buffers(whole, s, r);
    // A scissor box larger than the buffer clears all of it through the row path.
    s.scissor = {true, -5, -5, kSide + 10, kSide + 10};
    clear_buffers(boxed, s, r);
    EXPECT_TRUE(std::equal(whole.color().pixels().begin(), whole.color().pixels().end(),
                           boxed.color().pixels().begin()));
    EXPECT_TRUE(std::equal(whole.depth().begin(), whole.depth().end(), boxed.depth().begin()));
    EXPECT_EQ(whole.depth()[0], std::uint32_t(std::lround(r.depth_value * Framebuffer::kDepthMax)));
  }
}

// ---------------------------------------------------------------------------------------
// Against llvmpipe.

struct MesaCase {
  const char* name;
  RenderState state;
  Scene scene;
  double max_over1, max_over8;  // fractions of the pixels
};

void check_against_mesa(const MesaCase& c) {
  const Frames f = render_both(c.state, c.scene);
  const Difference d = compare(f.mesa, f.rastrum);
  report(c.name, d);
  EXPECT_LE(double(d.over1), c.max_over1 * double(d.total)) << c.name << ": " << d.text();
  EXPECT_LE(double(d.over8), c.max_over8 * double(d.total)) << c.name << ": " << d.text();
  // The same bytes for any thread count.
  const Frames one = render_both(c.state, c.scene, 1);
  const Frames five = render_both(c.state, c.scene, 5);
  EXPECT_TRUE(std::equal(one.rastrum.pixels().begin(), one.rastrum.pixels().end(),
                         five.rastrum.pixels().begin()))
      << c.name;
}

TEST(FragmentVsMesa, BlendingWithRandomFactorsAndEquations) {
  Rng rng{101};
  for (int trial = 0; trial < 24; ++trial) {
    RenderState s = window_state();
    s.blend.enabled = true;
    s.blend.src_rgb = BlendFactor(rng.below(15));
    s.blend.dst_rgb = BlendFactor(rng.below(15));
    s.blend.src_alpha = BlendFactor(rng.below(15));
    s.blend.dst_alpha = BlendFactor(rng.below(15));
    s.blend.equation_rgb = BlendEquation(rng.below(5));
    s.blend.equation_alpha = BlendEquation(rng.below(5));
    s.blend.color = random_color(rng);
    s.shade_model = rng.below(2) ? ShadeModel::flat : ShadeModel::smooth;
    check_against_mesa({"blending", s, random_triangles(rng, 12), 0.01, 0.003});
  }
}

TEST(FragmentVsMesa, LogicOpsAndColourMasks) {
  Rng rng{202};
  for (int op = 0; op < 16; ++op) {
    RenderState s = window_state();
    s.logic_op_enabled = true;
    s.logic_op = LogicOp(op);
    s.blend.enabled = rng.below(2) == 1;  // the logic op replaces it
    for (bool& m : s.color_mask)
      m = rng.below(3) != 0;
    check_against_mesa({"logic op", s, random_triangles(rng, 10), 0.01, 0.003});
  }
}

TEST(FragmentVsMesa, AlphaTestAndScissor) {
  Rng rng{303};
  for (int trial = 0; trial < 16; ++trial) {
    RenderState s = window_state();
    s.alpha_test = true;
    s.alpha_func = CompareFunc(rng.below(8));
    s.alpha_ref = rng.unit();
    s.scissor = {true, int(rng.below(40)), int(rng.below(40)), int(rng.below(80)),
                 int(rng.below(80))};
    check_against_mesa({"alpha test and scissor", s, random_triangles(rng, 12), 0.01, 0.005});
  }
}

// Perspective triangles at eye distances 2 .. 12, for fog.
Scene random_perspective_triangles(Rng& rng, int count) {
  Scene s;
  for (int t = 0; t < count; ++t) {
    const double cx = rng.uniform(-3, 3), cy = rng.uniform(-3, 3), cz = rng.uniform(-12, -2);
    for (int k = 0; k < 3; ++k) {
      s.add(cx + rng.uniform(-2, 2), cy + rng.uniform(-2, 2), cz + rng.uniform(-2, 2),
            random_color(rng));
    }
  }
  return s;
}

TEST(FragmentVsMesa, FogModes) {
  Rng rng{404};
  for (int trial = 0; trial < 12; ++trial) {
    RenderState s;
    s.set_viewport_to(kSide, kSide);
    s.projection = must(gl_frustum(-1, 1, -1, 1, 1, 20));
    s.depth_test = true;
    s.fog.enabled = true;
    s.fog.mode = FogMode(trial % 3);
    s.fog.density = rng.uniform(0.05, 0.4);
    s.fog.start = rng.uniform(0, 4);
    s.fog.end = rng.uniform(8, 16);
    s.fog.color = random_color(rng);
    s.fog.per_fragment = true;
    s.shade_model = rng.below(2) ? ShadeModel::flat : ShadeModel::smooth;
    check_against_mesa({"fog", s, random_perspective_triangles(rng, 16), 0.02, 0.004});
  }
}

TEST(FragmentVsMesa, PolygonStippleAndOffset) {
  Rng rng{505};
  for (int trial = 0; trial < 8; ++trial) {
    RenderState s = window_state();
    s.polygon_stipple_enabled = true;
    for (auto& row : s.polygon_stipple)
      row = std::uint32_t(rng.next());
    s.depth_test = true;
    s.polygon_offset.fill = true;
    s.polygon_offset.factor = rng.uniform(-2, 2);
    s.polygon_offset.units = rng.uniform(-4, 4);
    check_against_mesa({"polygon stipple and offset", s, random_triangles(rng, 16), 0.02, 0.01});
  }
}

TEST(FragmentVsMesa, UnfilledPolygons) {
  Rng rng{606};
  for (int trial = 0; trial < 8; ++trial) {
    RenderState s = window_state();
    s.polygon_mode_front = PolygonMode(rng.below(3));
    s.polygon_mode_back = PolygonMode(rng.below(3));
    s.point_size = double(1 + rng.below(3));
    s.shade_model = ShadeModel::flat;
    Scene scene = random_triangles(rng, 10);
    check_against_mesa({"polygon modes", s, scene, 0.02, 0.01});
  }
}

TEST(FragmentVsMesa, StippledAndWideLinesAndLargePoints) {
  Rng rng{707};
  for (int trial = 0; trial < 8; ++trial) {
    RenderState s = window_state();
    s.line_stipple_enabled = true;
    s.line_stipple_factor = int(1 + rng.below(3));
    s.line_stipple_pattern = std::uint16_t(rng.next());
    s.line_width = double(1 + rng.below(3));
    s.shade_model = ShadeModel::flat;
    Scene scene;
    scene.mode = trial % 2 ? Primitive::line_strip : Primitive::lines;
    for (int k = 0; k < 12; ++k)
      scene.add(rng.uniform(2, kSide - 2), rng.uniform(2, kSide - 2), 0, random_color(rng));
    check_against_mesa({"stippled lines", s, scene, 0.02, 0.01});
    s.line_stipple_enabled = false;
    check_against_mesa({"wide lines", s, scene, 0.01, 0.005});
    s.point_size = double(1 + rng.below(4));
    scene.mode = Primitive::points;
    check_against_mesa({"large points", s, scene, 0.01, 0.005});
  }
}

TEST(FragmentVsMesa, ClippedUnfilledPolygonsWithOffset) {
  // Triangles reaching past the viewport: the edges clipping adds are not drawn.
  Rng rng{808};
  for (int trial = 0; trial < 8; ++trial) {
    RenderState s = window_state();
    s.polygon_mode_front = s.polygon_mode_back = trial % 2 ? PolygonMode::line : PolygonMode::point;
    s.depth_test = true;
    s.depth_func = CompareFunc::lequal;
    s.polygon_offset.line = s.polygon_offset.point = true;
    s.polygon_offset.factor = rng.uniform(-1, 1);
    s.polygon_offset.units = rng.uniform(-2, 2);
    s.point_size = 2;
    s.shade_model = ShadeModel::flat;
    Scene scene;
    for (int t = 0; t < 6; ++t) {
      for (int k = 0; k < 3; ++k) {
        scene.add(rng.uniform(-40, kSide + 40), rng.uniform(-40, kSide + 40),
                  rng.uniform(-0.9, 0.9), random_color(rng));
      }
    }
    check_against_mesa({"clipped unfilled polygons", s, scene, 0.01, 0.005});
  }
}

TEST(FragmentVsMesa, StippledOutlinesOfPolygons) {
  // Line mode with a line stipple: the counter starts at each polygon and runs on along
  // its edges. Independent triangles agree with llvmpipe up to one-pixel shifts; the odd
  // triangles of strips put the counter elsewhere on some edges in llvmpipe, hence the
  // looser bound.
  Rng rng{1111};
  for (int trial = 0; trial < 6; ++trial) {
    RenderState s = window_state();
    s.polygon_mode_front = s.polygon_mode_back = PolygonMode::line;
    s.line_stipple_enabled = true;
    s.line_stipple_pattern = std::uint16_t(rng.next());
    s.line_stipple_factor = int(1 + rng.below(3));
    s.shade_model = ShadeModel::flat;
    Scene scene = random_triangles(rng, 8);
    scene.mode = trial % 2 ? Primitive::triangles : Primitive::triangle_strip;
    check_against_mesa({"stippled outlines", s, scene, 0.025, 0.025});
  }
}

// Smooth lines take Mesa's coverage ramp. Smooth points and polygons take the exact area
// of each pixel square, which llvmpipe does not (it draws them aliased without
// multisampling): smooth_coverage_test.cpp checks those against closed forms.
TEST(FragmentVsMesa, SmoothLines) {
  Rng rng{909};
  for (int trial = 0; trial < 6; ++trial) {
    RenderState s = window_state();
    s.blend.enabled = true;
    s.blend.src_rgb = s.blend.src_alpha = BlendFactor::src_alpha;
    s.blend.dst_rgb = s.blend.dst_alpha = BlendFactor::one_minus_src_alpha;
    s.shade_model = ShadeModel::flat;
    Scene scene;
    for (int k = 0; k < 12; ++k) {
      scene.add(rng.uniform(4, kSide - 4), rng.uniform(4, kSide - 4), 0,
                {float(rng.unit()), float(rng.unit()), float(rng.unit()), 1});
    }
    s.line_smooth = true;
    s.line_width = rng.uniform(1, 3);
    scene.mode = Primitive::lines;
    check_against_mesa({"smooth lines", s, scene, 0.01, 0.002});
  }
}

TEST(FragmentVsMesa, TwoSidedLitPolygonsInLineAndPointMode) {
  Rng rng{1212};
  for (int trial = 0; trial < 4; ++trial) {
    RenderState s;
    s.set_viewport_to(kSide, kSide);
    s.projection = must(gl_frustum(-1, 1, -1, 1, 1, 20));
    s.lighting = true;
    s.light.model.two_side = true;
    s.light.lights[0].enabled = true;
    s.light.lights[0].position = {0.3, 0.5, 1, 0};
    s.light.front.diffuse = {0.9f, 0.3f, 0.2f, 1};
    s.light.back.diffuse = {0.2f, 0.4f, 0.9f, 1};
    s.polygon_mode_front = PolygonMode::line;
    s.polygon_mode_back = trial % 2 ? PolygonMode::point : PolygonMode::line;
    s.point_size = 2;
    s.shade_model = trial < 2 ? ShadeModel::smooth : ShadeModel::flat;
    Scene scene = random_perspective_triangles(rng, 12);
    check_against_mesa({"two-sided unfilled", s, scene, 0.01, 0.005});
  }
}

}  // namespace
}  // namespace rastrum::render3d

int main(int argc, char** argv) {
  // llvmpipe with one rasterizer thread: the reference renders the same bytes every run.
  setenv("LP_NUM_THREADS", "1", 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
