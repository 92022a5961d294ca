// render3d::feedback_draw: the pipeline's front half against closed forms: window
// coordinates of random indexed draws, flat shading's provoking vertices, two-sided
// lighting's back colours, polygon modes per face, quad strips' orientation, and refusals.
#include "rastrum/render3d/feedback.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/splitmix.hpp"

namespace {

using namespace rastrum;
using namespace rastrum::render3d;
using rastrum::test_support::Rng;

struct Captured {
  FeedbackKind kind;
  std::vector<FeedbackVertex> v;
};

std::vector<Captured> run(const RenderState& s, const VertexArrays& a, const DrawCall& call,
                          bool* ok = nullptr) {
  std::vector<Captured> out;
  const Status st = feedback_draw(s, a, call, [&](const FeedbackPrimitive& p) {
    out.push_back({p.kind, std::vector<FeedbackVertex>(p.vertices.begin(), p.vertices.end())});
  });
  if (ok != nullptr) *ok = bool(st);
  return out;
}

// Window-aligned state: object coordinates are pixels of a 100 x 100 window, z in [-1, 1].
RenderState pixels() {
  RenderState s;
  s.set_viewport_to(100, 100);
  s.projection = Mat4::identity();
  s.projection.m[0][0] = 2.0 / 100;
  s.projection.m[0][3] = -1;
  s.projection.m[1][1] = 2.0 / 100;
  s.projection.m[1][3] = -1;
  return s;
}

TEST(Feedback, RandomIndexedPointsMatchTheTransformation) {
  Rng rng{5};
  for (int trial = 0; trial < 2000; ++trial) {
    RenderState s;
    s.viewport = {rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(1, 400),
                  rng.uniform(1, 400)};
    s.depth_range = {rng.uniform(0, 0.5), rng.uniform(0.5, 1)};
    s.modelview = gl_translate(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    std::vector<float> pos;
    for (int k = 0; k < 8; ++k)
      pos.push_back(float(rng.uniform(-1.5, 1.5)));
    VertexArrays a;
    a.count = 2;
    a.positions = {pos.data(), 4, 0};
    pos[3] = pos[7] = 1;
    const std::vector<std::uint32_t> idx = {1, 0, 1};
    DrawCall call;
    call.mode = Primitive::points;
    call.count = 3;
    call.indices = idx;
    const auto got = run(s, a, call);
    std::size_t at = 0;
    for (std::uint32_t i : idx) {
      const Vec4 c = apply(s.modelview, {pos[i * 4], pos[i * 4 + 1], pos[i * 4 + 2], 1});
      const bool in = std::abs(c.x) < 0.999 && std::abs(c.y) < 0.999 && std::abs(c.z) < 0.999;
      const bool out = std::abs(c.x) > 1.001 || std::abs(c.y) > 1.001 || std::abs(c.z) > 1.001;
      if (out) continue;
      if (!in) return;  // too close to call: stop comparing this trial
      ASSERT_LT(at, got.size());
      const Vec4& w = got[at++].v[0].window;
      EXPECT_NEAR(w.x, (c.x + 1) * s.viewport.width / 2 + s.viewport.x0, 1e-4);
      EXPECT_NEAR(w.y, (c.y + 1) * s.viewport.height / 2 + s.viewport.y0, 1e-4);
      const double n = s.depth_range.near_value, f = s.depth_range.far_value;
      EXPECT_NEAR(w.z, (f - n) / 2 * c.z + (n + f) / 2, 1e-6);
    }
    EXPECT_EQ(at, got.size());
  }
}

TEST(Feedback, FlatShadingTakesTheProvokingVertex) {
  RenderState s = pixels();
  s.shade_model = ShadeModel::flat;
  const float pos[] = {10, 10, 0, 1, 50, 10, 0, 1, 50, 50, 0, 1, 10, 50, 0, 1};
  const float col[] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 0, 1};
  VertexArrays a;
  a.count = 4;
  a.positions = {pos, 4, 0};
  a.colors = {col, 4, 0};
  DrawCall call;
  call.count = 4;
  // Each primitive's colour: the last vertex for lines, triangles and quads, the first
  // for a polygon (GL 1.3 table 2.8).
  const std::vector<std::pair<Primitive, float>> cases = {{Primitive::lines, 0},
                                                          {Primitive::triangles, 0},
                                                          {Primitive::quads, 1},
                                                          {Primitive::polygon, 1}};
  for (const auto& [mode, red] : cases) {
    call.mode = mode;
    const auto got = run(s, a, call);
    ASSERT_FALSE(got.empty());
    for (const FeedbackVertex& v : got[0].v)
      EXPECT_EQ(v.color.r, red) << int(mode);
  }
  call.mode = Primitive::lines;
  EXPECT_EQ(run(s, a, call)[0].v[0].color.g, 1);  // vertex 1's green
}

TEST(Feedback, BackFacesTakeTheBackColoursAndMode) {
  RenderState s = pixels();
  s.lighting = true;
  s.light.lights[0].enabled = true;
  s.light.model.two_side = true;
  s.light.back.emission = {0, 0, 1, 1};
  s.polygon_mode_back = PolygonMode::line;
  s.current_normal = {0, 0, 1};
  // Clockwise in the window: a back face, lit with the back material and the negated
  // normal (no diffuse), in line mode.
  const float pos[] = {10, 10, 0, 1, 10, 50, 0, 1, 50, 10, 0, 1};
  VertexArrays a;
  a.count = 3;
  a.positions = {pos, 4, 0};
  DrawCall call;
  call.mode = Primitive::triangles;
  call.count = 3;
  const auto got = run(s, a, call);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].kind, FeedbackKind::line_reset);
  EXPECT_EQ(got[1].kind, FeedbackKind::line);
  const LitColor back = light_vertex(s.light, {10, 10, 0, 1}, {0, 0, 1}, {1, 1, 1, 1}, true);
  EXPECT_NEAR(got[0].v[0].color.b, back.primary.b, 1e-6);
  EXPECT_NEAR(got[0].v[0].color.r, back.primary.r, 1e-6);
  s.cull = true;  // culls back faces
  EXPECT_TRUE(run(s, a, call).empty());
}

TEST(Feedback, StripsKeepOneOrientation) {
  RenderState s = pixels();
  s.cull = true;
  const float pos[] = {10, 10, 0, 1, 10, 30, 0, 1, 30, 10, 0, 1,
                       30, 30, 0, 1, 50, 10, 0, 1, 50, 30, 0, 1};
  VertexArrays a;
  a.count = 6;
  a.positions = {pos, 4, 0};
  DrawCall call;
  call.count = 6;
  call.mode = Primitive::triangle_strip;  // (0,1,2) is clockwise: so is every triangle
  EXPECT_TRUE(run(s, a, call).empty());
  s.front_face = FrontFace::cw;
  EXPECT_EQ(run(s, a, call).size(), 4u);
  call.mode = Primitive::quad_strip;  // 0, 1, 3, 2 is clockwise
  const auto quads = run(s, a, call);
  ASSERT_EQ(quads.size(), 2u);
  EXPECT_EQ(quads[0].v.size(), 4u);
  EXPECT_NEAR(quads[1].v[0].window.x, 30, 1e-4);
}

TEST(Feedback, RefusesWhatRenderingRefuses) {
  RenderState s = pixels();
  const float pos[] = {10, 10, 0, 1};
  VertexArrays a;
  a.count = 1;
  a.positions = {pos, 4, 0};
  DrawCall call;
  call.mode = Primitive::points;
  call.count = 2;  // past the arrays
  bool ok = true;
  EXPECT_TRUE(run(s, a, call, &ok).empty());
  EXPECT_FALSE(ok);
  call.count = 1;
  s.modelview.m[0][0] = std::nan("");
  EXPECT_TRUE(run(s, a, call, &ok).empty());
  EXPECT_FALSE(ok);
  s.modelview = Mat4::identity();
  a.positions = {};
  EXPECT_TRUE(run(s, a, call, &ok).empty());
  EXPECT_FALSE(ok);
  a.positions = {pos, 4, 0};
  s.viewport = {0, 0, 0, 0};  // an empty viewport still feeds back
  EXPECT_EQ(run(s, a, call, &ok).size(), 1u);
  EXPECT_TRUE(ok);
}

}  // namespace
