// Deferred rendering (Renderer::set_deferred, flush) against drawing at once: seeded
// random sequences of draws and clears under varied state (depth functions and masks,
// blending, stipples, scissored and masked clears, smooth primitives, Phong lighting)
// must leave the same colour and depth, bit for bit, whatever the thread count and
// wherever the flushes fall, and state changed after a queued draw must not reach it.
// Two to four threads draw most draws by bands of rows and more threads by tiles: the same
// sequences, drawn at once, must also give the same pixels and statistics for 1 to 5.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "rastrum/render3d/pipeline.hpp"
#include "rastrum/render3d/transform3d.hpp"
#include "support/splitmix.hpp"

namespace rastrum::render3d {
namespace {

using test_support::Rng;

constexpr int kWidth = 200, kHeight = 150;  // tiles cut at the right and top edges

template <class T>
T must(Result<T> r) {
  EXPECT_TRUE(r.ok());
  return std::move(r).value();
}

struct Op {
  bool is_clear = false;
  RenderState state;
  ClearRequest clear;
  Primitive mode = Primitive::triangles;
  std::vector<float> positions, colors, normals;
  std::vector<std::uint32_t> indices;  // empty: the arrays in order
};

RenderState random_state(Rng& rng) {
  RenderState s;
  s.set_viewport_to(kWidth, kHeight);
  s.projection = must(gl_ortho(0, kWidth, 0, kHeight, -1, 1));
  s.depth_test = rng.below(4) != 0;
  s.depth_mask = rng.below(5) != 0;
  s.depth_func = rng.below(2) == 0 ? CompareFunc::less : CompareFunc::lequal;
  s.shade_model = rng.below(2) == 0 ? ShadeModel::flat : ShadeModel::smooth;
  if (rng.below(4) == 0) {
    s.blend.enabled = true;
    s.blend.src_rgb = s.blend.src_alpha = BlendFactor::src_alpha;
    s.blend.dst_rgb = s.blend.dst_alpha = BlendFactor::one_minus_src_alpha;
  }
  if (rng.below(6) == 0) {
    s.polygon_stipple_enabled = true;
    for (auto& row : s.polygon_stipple)
      row = std::uint32_t(rng.next());
  }
  if (rng.below(6) == 0) s.polygon_smooth = true;
  if (rng.below(5) == 0) {
    s.scissor = {true, int(rng.below(100)), int(rng.below(80)), 20 + int(rng.below(120)),
                 20 + int(rng.below(90))};
  }
  if (rng.below(6) == 0) {
    s.shade_model = ShadeModel::phong;
    s.lighting = true;
    s.light.lights[0].enabled = true;
    s.light.lights[0].position = {float(rng.uniform(-1, 1)), 0.5, 1, 0};
    s.light.front.specular = {0.8f, 0.8f, 0.8f, 1};
    s.light.front.shininess = 20;
  }
  if (rng.below(5) == 0) s.color_mask = {true, rng.below(2) == 0, true, rng.below(2) == 0};
  if (rng.below(5) == 0) {
    s.cull = true;
    s.cull_faces = rng.below(2) == 0 ? Faces::back : Faces::front;
  }
  if (rng.below(8) == 0) s.polygon_mode_back = PolygonMode::line;
  if (rng.below(10) == 0) s.polygon_mode_front = PolygonMode::point;
  if (rng.below(8) == 0) {
    s.polygon_offset.fill = true;
    s.polygon_offset.factor = 1;
    s.polygon_offset.units = 2;
  }
  if (rng.below(8) == 0) {
    s.fog.enabled = true;
    s.fog.mode = FogMode::linear;
    s.fog.end = 2;
    s.fog.color = {0.5f, 0.2f, 0.9f, 1};
  }
  if (rng.below(8) == 0) {
    s.line_stipple_enabled = true;
    s.line_stipple_pattern = std::uint16_t(rng.next());
  }
  if (rng.below(6) == 0) {
    // A viewport reaching past the framebuffer: rows outside it are never drawn.
    s.viewport = {rng.uniform(-60, 20), rng.uniform(-70, 20), rng.uniform(150, 320),
                  rng.uniform(120, 300)};
  }
  return s;
}

std::vector<Op> random_ops(std::uint64_t seed) {
  Rng rng{seed};
  std::vector<Op> ops;
  const int count = 6 + int(rng.below(12));
  for (int k = 0; k < count; ++k) {
    Op op;
    op.state = random_state(rng);
    if (rng.below(5) == 0) {
      op.is_clear = true;
      op.clear.color = rng.below(3) != 0;
      op.clear.depth = rng.below(3) != 0;
      op.clear.color_value = {float(rng.unit()), float(rng.unit()), float(rng.unit()), 1};
      op.clear.depth_value = rng.uniform(0.3, 1);
      ops.push_back(op);
      continue;
    }
    const int kind = int(rng.below(8));
    constexpr Primitive kModes[8] = {
        Primitive::lines,     Primitive::points, Primitive::triangles,      Primitive::triangles,
        Primitive::triangles, Primitive::quads,  Primitive::triangle_strip, Primitive::line_strip};
    op.mode = kModes[kind];
    const int vertices = op.mode == Primitive::lines    ? 2 * (1 + int(rng.below(20)))
                         : op.mode == Primitive::points ? 1 + int(rng.below(30))
                         : op.mode == Primitive::quads  ? 4 * (1 + int(rng.below(30)))
                                                        : 3 * (1 + int(rng.below(40)));
    if (kind == 3 || kind == 4) {
      // Indexed: vertices shared at random, as a mesh shares them.
      const int count = 3 * (1 + int(rng.below(60)));
      for (int k = 0; k < count; ++k)
        op.indices.push_back(std::uint32_t(rng.below(std::uint64_t(vertices))));
    }
    // A quarter of the draws are of pixel-sized primitives, half of those about the
    // boundary between two rows of tiles (bands of two threads).
    const bool fine = rng.below(4) == 0;
    const double size = fine ? rng.uniform(0.6, 2.5) : rng.uniform(3, 90);
    const double cx = rng.uniform(0, kWidth);
    const double cy = fine && rng.below(2) == 0 ? 64 + rng.uniform(-3, 3) : rng.uniform(0, kHeight);
    for (int v = 0; v < vertices; ++v) {
      op.positions.insert(op.positions.end(),
                          {float(cx + rng.uniform(-size, size)),
                           float(cy + rng.uniform(-size, size)), float(rng.uniform(-0.9, 0.9))});
      op.colors.insert(op.colors.end(), {float(rng.unit()), float(rng.unit()), float(rng.unit()),
                                         float(rng.uniform(0.3, 1))});
      op.normals.insert(op.normals.end(), {float(rng.uniform(-0.5, 0.5)), 0.2f, 1.0f});
    }
    if (op.mode == Primitive::points) op.state.point_size = rng.uniform(1, 6);
    if (op.mode == Primitive::lines) op.state.line_width = rng.uniform(1, 3);
    ops.push_back(op);
  }
  return ops;
}

struct Result2 {
  std::vector<Rgba8> color;
  std::vector<std::uint32_t> depth;
};

// Runs the ops; `flush_every` > 0 flushes after every that many ops (deferred only).
// `scramble` changes each state after its draw is queued, which must not matter. `stats`
// (drawing at once only) collects each draw's statistics.
Result2 run(const std::vector<Op>& ops, int threads, bool deferred, int flush_every,
            bool scramble = false, std::vector<DrawStats>* stats = nullptr) {
  Framebuffer fb = must(Framebuffer::create(kWidth, kHeight));
  fb.clear_color({10, 20, 30, 255});
  fb.clear_depth(0.9);
  Renderer renderer(threads);
  renderer.set_deferred(deferred);
  int done = 0;
  for (const Op& op : ops) {
    RenderState state = op.state;
    if (op.is_clear) {
      renderer.clear(fb, state, op.clear);
    } else {
      std::vector<float> positions = op.positions, colors = op.colors, normals = op.normals;
      VertexArrays a;
      a.count = positions.size() / 3;
      a.positions = {positions.data(), 3, 0};
      a.colors = {colors.data(), 4, 0};
      a.normals = {normals.data(), 3, 0};
      const DrawCall call = op.indices.empty()
                                ? DrawCall{op.mode, 0, a.count, {}}
                                : DrawCall{op.mode, 0, op.indices.size(), op.indices};
      EXPECT_TRUE(renderer.draw(fb, state, a, call).ok());
      if (stats != nullptr) stats->push_back(renderer.last_stats());
      if (scramble) {
        // The caller's arrays and state may change or die once draw returns.
        std::fill(positions.begin(), positions.end(), 0.0f);
        std::fill(colors.begin(), colors.end(), 1.0f);
        state.polygon_stipple.fill(0);
        state.light.lights[0].diffuse = {0, 0, 0, 1};
        state.light.front.specular = {0, 0, 0, 1};
      }
    }
    ++done;
    if (deferred && flush_every > 0 && done % flush_every == 0) renderer.flush();
  }
  renderer.flush();
  Result2 r;
  r.color.assign(fb.color().pixels().begin(), fb.color().pixels().end());
  r.depth.assign(fb.depth().begin(), fb.depth().end());
  return r;
}

bool same(const Result2& a, const Result2& b) {
  if (a.depth != b.depth) return false;
  for (std::size_t k = 0; k < a.color.size(); ++k) {
    const Rgba8 p = a.color[k], q = b.color[k];
    if (p.r != q.r || p.g != q.g || p.b != q.b || p.a != q.a) return false;
  }
  return true;
}

TEST(DeferredRendering, EqualsDrawingAtOnceForAnyThreadCountAndFlushPoints) {
  std::uint64_t changed = 0, pixels = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const std::vector<Op> ops = random_ops(seed * 7919);
    const Result2 at_once = run(ops, 1, false, 0);
    for (const Rgba8 p : at_once.color)
      changed += p.r != 10 || p.g != 20 || p.b != 30;
    pixels += at_once.color.size();
    ASSERT_TRUE(same(at_once, run(ops, 1, true, 0))) << "seed " << seed;
    ASSERT_TRUE(same(at_once, run(ops, 3, true, 0, true))) << "seed " << seed;
    ASSERT_TRUE(same(at_once, run(ops, 2, true, 1 + int(seed % 4)))) << "seed " << seed;
    ASSERT_TRUE(same(at_once, run(ops, 2, false, 0))) << "seed " << seed;
  }
  // The scenes draw something: most pixels end up changed.
  EXPECT_GT(changed, pixels / 2);
}

bool same_stats(const std::vector<DrawStats>& a, const std::vector<DrawStats>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const DrawStats &p = a[k], &q = b[k];
    if (p.vertices_transformed != q.vertices_transformed || p.primitives != q.primitives ||
        p.clipped != q.clipped || p.culled != q.culled ||
        p.triangles_rasterized != q.triangles_rasterized || p.fragments != q.fragments) {
      return false;
    }
  }
  return true;
}

TEST(DeferredRendering, BandsAndTilesGiveTheSamePixelsAndCountsAsOneThread) {
  std::uint64_t culled = 0, clipped = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const std::vector<Op> ops = random_ops(seed * 104729);
    std::vector<DrawStats> one;
    const Result2 at_once = run(ops, 1, false, 0, false, &one);
    for (const DrawStats& st : one) {
      culled += st.culled;
      clipped += st.clipped;
    }
    for (int threads = 2; threads <= 5; ++threads) {
      std::vector<DrawStats> many;
      ASSERT_TRUE(same(at_once, run(ops, threads, false, 0, false, &many)))
          << "seed " << seed << ", " << threads << " threads";
      ASSERT_TRUE(same_stats(one, many)) << "seed " << seed << ", " << threads << " threads";
    }
  }
  // The sequences cull and clip.
  EXPECT_GT(culled, 100u);
  EXPECT_GT(clipped, 100u);
}

TEST(DeferredRendering, NothingReachesTheFramebufferBeforeTheFlush) {
  Framebuffer fb = must(Framebuffer::create(64, 64));
  fb.clear_color({0, 0, 0, 255});
  Renderer renderer(2);
  renderer.set_deferred(true);
  EXPECT_TRUE(renderer.deferred());
  RenderState s;
  s.set_viewport_to(64, 64);
  s.projection = must(gl_ortho(0, 64, 0, 64, -1, 1));
  // Independent triangles from the arrays are queued at any thread count above one.
  const std::vector<float> quad = {4, 4, 0, 60, 4, 0, 60, 60, 0, 4, 4, 0, 60, 60, 0, 4, 60, 0};
  VertexArrays a;
  a.count = 6;
  a.positions = {quad.data(), 3, 0};
  s.current_color = {1, 0, 0, 1};
  ASSERT_TRUE(renderer.draw(fb, s, a, {Primitive::triangles, 0, 6, {}}).ok());
  ClearRequest clear;
  clear.color = true;
  clear.color_value = {0, 0, 1, 1};
  s.scissor = {true, 0, 0, 32, 64};
  renderer.clear(fb, s, clear);  // queued behind the draw
  EXPECT_EQ(fb.color().at(40, 40).r, 0);
  renderer.flush();
  EXPECT_EQ(fb.color().at(40, 40).r, 255);  // the quad
  EXPECT_EQ(fb.color().at(10, 40).b, 255);  // then the scissored clear over it
  EXPECT_EQ(fb.color().at(10, 40).r, 0);
  // Turning deferral off flushes what is queued.
  s.scissor.enabled = false;
  s.current_color = {0, 1, 0, 1};
  ASSERT_TRUE(renderer.draw(fb, s, a, {Primitive::triangles, 0, 6, {}}).ok());
  renderer.set_deferred(false);
  EXPECT_EQ(fb.color().at(40, 40).g, 255);
}

TEST(DeferredRendering, ALargeDrawFlushesAsItGoesAndStillMatches) {
  // More primitives than the queue holds: the draw flushes part way.
  Rng rng{4242};
  std::vector<float> positions;
  for (int k = 0; k < 3 * 90000; ++k) {
    positions.insert(positions.end(), {float(rng.uniform(0, kWidth)),
                                       float(rng.uniform(0, kHeight)), float(rng.uniform(-1, 1))});
  }
  std::vector<float> colors;
  for (int k = 0; k < 3 * 90000; ++k)
    colors.insert(colors.end(), {float(rng.unit()), float(rng.unit()), float(rng.unit()), 1});
  Op op;
  op.state = random_state(rng);
  op.state.depth_test = true;
  op.positions = positions;
  op.colors = colors;
  op.normals.assign(positions.size(), 0.0f);
  for (std::size_t k = 2; k < op.normals.size(); k += 3)
    op.normals[k] = 1;
  const std::vector<Op> ops = {op};
  EXPECT_TRUE(same(run(ops, 1, false, 0), run(ops, 2, true, 0)));
}

}  // namespace
}  // namespace rastrum::render3d
