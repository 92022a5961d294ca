// Selection and feedback (GL 1.3 sections 5.2 and 5.3) through rastrum::gl::Context: hit
// records against a brute-force pick in double precision, feedback values against the
// transformation computed directly, clipped polygons against an independent clipper, the
// name stack's errors, overflow, every feedback type and token, and display lists.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "rastrum/gl/context.hpp"
#include "support/splitmix.hpp"

namespace {

using rastrum::gl::Context;
using rastrum::test_support::Rng;

std::unique_ptr<Context> make(int w = 64, int h = 64) {
  auto c = Context::create(w, h);
  EXPECT_TRUE(c.ok());
  return std::move(*c);
}

void ortho(Context& c, double w, double h) {
  c.MatrixMode(GL_PROJECTION);
  c.LoadIdentity();
  c.Ortho(0, w, 0, h, -1, 1);
  c.MatrixMode(GL_MODELVIEW);
  c.LoadIdentity();
}

GLint get_int(Context& c, GLenum pname) {
  GLint v = -12345;
  c.GetIntegerv(pname, &v);
  return v;
}

struct Hit {
  std::vector<GLuint> names;
  double zmin, zmax;
};

std::vector<Hit> parse_hits(const std::vector<GLuint>& buffer, GLint hits) {
  std::vector<Hit> out;
  std::size_t at = 0;
  for (GLint i = 0; i < hits; ++i) {
    Hit h;
    const GLuint n = buffer[at];
    h.zmin = buffer[at + 1] / 4294967295.0;
    h.zmax = buffer[at + 2] / 4294967295.0;
    h.names.assign(buffer.begin() + std::ptrdiff_t(at + 3),
                   buffer.begin() + std::ptrdiff_t(at + 3 + n));
    at += 3 + n;
    out.push_back(h);
  }
  return out;
}

// ---- An independent clipper in double: a convex polygon against a * p + b >= 0 planes.
using P3 = std::array<double, 3>;
std::vector<P3> clip_against(std::vector<P3> poly, int axis, double bound, bool keep_below) {
  std::vector<P3> out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const P3& a = poly[i];
    const P3& b = poly[(i + 1) % n];
    const double da = keep_below ? bound - a[std::size_t(axis)] : a[std::size_t(axis)] - bound;
    const double db = keep_below ? bound - b[std::size_t(axis)] : b[std::size_t(axis)] - bound;
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      out.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])});
    }
  }
  return out;
}
// The polygon's part inside the box [lo, hi] per axis.
std::vector<P3> clip_box(std::vector<P3> poly, const P3& lo, const P3& hi) {
  for (int axis = 0; axis < 3 && !poly.empty(); ++axis) {
    poly = clip_against(poly, axis, lo[std::size_t(axis)], false);
    if (!poly.empty()) poly = clip_against(poly, axis, hi[std::size_t(axis)], true);
  }
  return poly;
}

// ---- Name stack, errors and queries -------------------------------------------------

TEST(GlSelect, NameStackErrorsOnlyInSelectMode) {
  auto c = make();
  EXPECT_EQ(get_int(*c, GL_MAX_NAME_STACK_DEPTH), 64);
  EXPECT_EQ(get_int(*c, GL_RENDER_MODE), GL_RENDER);
  // Render mode: ignored, no error.
  c->PopName();
  c->LoadName(3);
  c->PushName(1);
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(get_int(*c, GL_NAME_STACK_DEPTH), 0);

  std::vector<GLuint> buf(64);
  c->SelectBuffer(GLsizei(buf.size()), buf.data());
  EXPECT_EQ(c->RenderMode(GL_SELECT), 0);
  EXPECT_EQ(get_int(*c, GL_RENDER_MODE), GL_SELECT);
  c->PopName();
  EXPECT_EQ(c->GetError(), GLenum(GL_STACK_UNDERFLOW));
  c->LoadName(4);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  for (GLuint i = 0; i < 64; ++i)
    c->PushName(i);
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(get_int(*c, GL_NAME_STACK_DEPTH), 64);
  c->PushName(99);
  EXPECT_EQ(c->GetError(), GLenum(GL_STACK_OVERFLOW));
  EXPECT_EQ(get_int(*c, GL_NAME_STACK_DEPTH), 64);
  c->Begin(GL_POINTS);
  c->PushName(1);
  c->InitNames();
  c->PassThrough(1);
  EXPECT_EQ(c->RenderMode(GL_RENDER), 0);
  c->End();
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(get_int(*c, GL_NAME_STACK_DEPTH), 64);
  c->SelectBuffer(8, buf.data());
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->InitNames();
  EXPECT_EQ(get_int(*c, GL_NAME_STACK_DEPTH), 0);
  EXPECT_EQ(c->RenderMode(GL_RENDER), 0);  // no hits
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
}

TEST(GlSelect, RenderModeAndBufferErrors) {
  auto c = make();
  EXPECT_EQ(c->RenderMode(GL_POINTS), 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(c->RenderMode(GL_SELECT), 0);  // no buffer yet
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(get_int(*c, GL_RENDER_MODE), GL_RENDER);
  EXPECT_EQ(c->RenderMode(GL_FEEDBACK), 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  GLfloat fb[16];
  c->FeedbackBuffer(16, GL_RGBA, fb);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->FeedbackBuffer(-1, GL_3D, fb);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  GLuint sb[4];
  c->SelectBuffer(-1, sb);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->FeedbackBuffer(16, GL_3D_COLOR, fb);
  c->SelectBuffer(4, sb);
  EXPECT_EQ(get_int(*c, GL_FEEDBACK_BUFFER_SIZE), 16);
  EXPECT_EQ(get_int(*c, GL_FEEDBACK_BUFFER_TYPE), GL_3D_COLOR);
  EXPECT_EQ(get_int(*c, GL_SELECTION_BUFFER_SIZE), 4);
  void* p = nullptr;
  c->GetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
  EXPECT_EQ(p, fb);
  c->GetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
  EXPECT_EQ(p, sb);
  EXPECT_EQ(c->RenderMode(GL_FEEDBACK), 0);
  c->FeedbackBuffer(16, GL_2D, fb);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(get_int(*c, GL_FEEDBACK_BUFFER_TYPE), GL_3D_COLOR);
  c->PassThrough(5);
  EXPECT_EQ(c->RenderMode(GL_SELECT), 2);  // feedback's count on leaving it
  EXPECT_EQ(fb[0], GLfloat(GL_PASS_THROUGH_TOKEN));
  EXPECT_EQ(fb[1], 5.0f);
  EXPECT_EQ(c->RenderMode(GL_RENDER), 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
}

// ---- Hit records --------------------------------------------------------------------

TEST(GlSelect, HitRecordsWrittenWhenTheStackChanges) {
  auto c = make(100, 100);
  ortho(*c, 100, 100);
  std::vector<GLuint> buf(64, 0xDEADBEEF);
  c->SelectBuffer(64, buf.data());
  c->RenderMode(GL_SELECT);
  c->InitNames();
  c->PushName(7);
  c->PushName(1);
  c->Rect(10, 10, 20, 20);  // z = 0: window z 0.5
  c->LoadName(2);           // writes {2, 0.5, 0.5, 7, 1}
  c->LoadName(3);           // no hit pending: nothing
  c->Begin(GL_POINTS);
  c->Vertex(50, 50, 0.5f, 1);   // window z 0.25
  c->Vertex(50, 50, -0.5f, 1);  // 0.75
  c->Vertex(500, 50, 0, 1);     // clipped away
  c->End();
  c->PopName();                                 // writes {2, 0.25, 0.75, 7, 3}
  c->RasterPos(10, 10, 1, 1);                   // window z 0
  c->RasterPos(-10, 10, 0, 1);                  // invalid: no hit
  const GLint hits = c->RenderMode(GL_RENDER);  // writes {1, 0, 0, 7}
  ASSERT_EQ(hits, 3);
  const std::vector<Hit> h = parse_hits(buf, hits);
  EXPECT_EQ(h[0].names, (std::vector<GLuint>{7, 1}));
  EXPECT_NEAR(h[0].zmin, 0.5, 1e-7);
  EXPECT_NEAR(h[0].zmax, 0.5, 1e-7);
  EXPECT_EQ(h[1].names, (std::vector<GLuint>{7, 3}));
  EXPECT_NEAR(h[1].zmin, 0.25, 1e-7);
  EXPECT_NEAR(h[1].zmax, 0.75, 1e-7);
  EXPECT_EQ(h[2].names, (std::vector<GLuint>{7}));
  EXPECT_EQ(buf[11], 0u);
  EXPECT_EQ(buf[12], 0u);
  EXPECT_EQ(buf[13], 7u);
  EXPECT_EQ(buf[14], 0xDEADBEEFu);
  EXPECT_EQ(get_int(*c, GL_NAME_STACK_DEPTH), 0);  // cleared on leaving
}

TEST(GlSelect, OverflowReturnsMinusOneAndWritesNothingPastTheBuffer) {
  auto c = make(100, 100);
  ortho(*c, 100, 100);
  std::vector<GLuint> buf(16, 0xABCDABCD);
  for (GLsizei size = 0; size <= 12; ++size) {
    std::fill(buf.begin(), buf.end(), 0xABCDABCD);
    c->SelectBuffer(size, buf.data());
    c->RenderMode(GL_SELECT);
    c->PushName(1);
    c->Rect(10, 10, 20, 20);
    c->LoadName(2);
    c->Rect(10, 10, 20, 20);
    const GLint hits = c->RenderMode(GL_RENDER);  // two records of 4 values
    EXPECT_EQ(hits, size >= 8 ? 2 : -1) << size;
    for (std::size_t k = std::size_t(size); k < buf.size(); ++k)
      EXPECT_EQ(buf[k], 0xABCDABCDu) << size;
  }
  GLfloat fb[16];
  for (GLsizei size = 0; size <= 12; ++size) {
    std::fill(fb, fb + 16, -7.0f);
    c->FeedbackBuffer(size, GL_3D, fb);
    c->RenderMode(GL_FEEDBACK);
    c->Begin(GL_POINTS);
    c->Vertex(10, 10, 0, 1);
    c->Vertex(20, 10, 0, 1);
    c->End();
    EXPECT_EQ(c->RenderMode(GL_RENDER), size >= 8 ? 8 : -1) << size;
    for (int k = size; k < 16; ++k)
      EXPECT_EQ(fb[k], -7.0f) << size;
  }
}

// Seeded random scenes of named triangles picked through a pick matrix; the oracle clips
// each triangle against the pick box in double and needs it clearly in or clearly out.
TEST(GlSelect, RandomScenesMatchABruteForcePick) {
  Rng rng{20261225};
  auto c = make(128, 128);
  std::vector<GLuint> buf(1 << 14);
  int compared = 0;
  for (int scene = 0; scene < 200; ++scene) {
    const int n = 20;
    std::vector<std::array<P3, 3>> tris(static_cast<std::size_t>(n));
    for (auto& t : tris)
      for (auto& v : t)
        v = {rng.uniform(-20, 148), rng.uniform(-20, 148), rng.uniform(-1.2, 1.2)};
    const double px = rng.uniform(0, 128), py = rng.uniform(0, 128);
    const double pw = rng.uniform(1, 30), ph = rng.uniform(1, 30);
    // gluPickMatrix: the box [px - pw/2, px + pw/2] x [py - ph/2, py + ph/2] fills the view.
    c->MatrixMode(GL_PROJECTION);
    c->LoadIdentity();
    c->Translate((128 - 2 * (px - 0)) / pw, (128 - 2 * (py - 0)) / ph, 0);
    c->Scale(128 / pw, 128 / ph, 1);
    c->Ortho(0, 128, 0, 128, -1, 1);
    c->MatrixMode(GL_MODELVIEW);
    c->LoadIdentity();
    c->SelectBuffer(GLsizei(buf.size()), buf.data());
    c->RenderMode(GL_SELECT);
    c->InitNames();
    c->PushName(0);
    for (int i = 0; i < n; ++i) {
      c->LoadName(GLuint(i));
      c->Begin(GL_TRIANGLES);
      for (const P3& v : tris[std::size_t(i)])
        c->Vertex(float(v[0]), float(v[1]), float(v[2]), 1);
      c->End();
    }
    const GLint hits = c->RenderMode(GL_RENDER);
    ASSERT_GE(hits, 0);
    std::map<GLuint, Hit> got;
    for (const Hit& h : parse_hits(buf, hits)) {
      ASSERT_EQ(h.names.size(), 1u);
      got[h.names[0]] = h;
    }
    const double eps = 1e-3;
    for (int i = 0; i < n; ++i) {
      std::vector<P3> poly;
      for (const P3& v : tris[std::size_t(i)])
        poly.push_back({double(float(v[0])), double(float(v[1])), double(float(v[2]))});
      const P3 lo{px - pw / 2, py - ph / 2, -1}, hi{px + pw / 2, py + ph / 2, 1};
      const auto inner =
          clip_box(poly, {lo[0] + eps, lo[1] + eps, -1 + eps}, {hi[0] - eps, hi[1] - eps, 1 - eps});
      const auto outer =
          clip_box(poly, {lo[0] - eps, lo[1] - eps, -1 - eps}, {hi[0] + eps, hi[1] + eps, 1 + eps});
      const bool found = got.count(GLuint(i)) != 0;
      if (inner.size() >= 3) {
        EXPECT_TRUE(found) << scene << " " << i;
        if (!found) continue;
        // z_window = (1 - z_object) / 2 under this ortho; the exact range lies between
        // the inner and the outer polygon's.
        const auto exact = clip_box(poly, lo, hi);
        double zmin = 1, zmax = 0;
        for (const P3& v : exact) {
          zmin = std::min(zmin, (1 - v[2]) / 2);
          zmax = std::max(zmax, (1 - v[2]) / 2);
        }
        EXPECT_NEAR(got[GLuint(i)].zmin, zmin, 2e-3) << scene << " " << i;
        EXPECT_NEAR(got[GLuint(i)].zmax, zmax, 2e-3) << scene << " " << i;
        ++compared;
      } else if (outer.size() < 3) {
        EXPECT_FALSE(found) << scene << " " << i;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 3000);
}

// The same under a perspective projection: triangles in front of the eye, picked through
// the pick matrix times glFrustum; the oracle clips their normalized device coordinates
// (a projective map keeps lines and convex sets where w > 0).
TEST(GlSelect, RandomPerspectiveScenesMatchABruteForcePick) {
  Rng rng{99};
  auto c = make(128, 128);
  std::vector<GLuint> buf(1 << 14);
  int compared = 0;
  for (int scene = 0; scene < 200; ++scene) {
    const double px = rng.uniform(0, 128), py = rng.uniform(0, 128);
    const double pw = rng.uniform(1, 30), ph = rng.uniform(1, 30);
    const double sx = 128 / pw, sy = 128 / ph, tx = (128 - 2 * px) / pw, ty = (128 - 2 * py) / ph;
    const double n = 1, f = 30;
    c->MatrixMode(GL_PROJECTION);
    c->LoadIdentity();
    c->Translate(tx, ty, 0);
    c->Scale(sx, sy, 1);
    c->Frustum(-1, 1, -1, 1, n, f);
    c->MatrixMode(GL_MODELVIEW);
    c->LoadIdentity();
    auto ndc = [&](const P3& e) {
      // glFrustum(-1, 1, -1, 1, n, f): x_c = n x, y_c = n y, z_c = (-(f + n) z - 2 f n) / (f - n),
      // w_c = -z; then the pick matrix scales and shifts x and y.
      const double w = -e[2];
      const double xc = sx * n * e[0] + tx * w, yc = sy * n * e[1] + ty * w;
      const double zc = (-(f + n) * e[2] - 2 * f * n) / (f - n);
      return P3{xc / w, yc / w, zc / w};
    };
    const int count = 20;
    std::vector<std::array<P3, 3>> tris(static_cast<std::size_t>(count));
    for (auto& t : tris)
      for (auto& v : t) {
        const double z = rng.uniform(-32, -2);
        v = {double(float(rng.uniform(-1.2, 1.2) * -z)), double(float(rng.uniform(-1.2, 1.2) * -z)),
             double(float(z))};
      }
    c->SelectBuffer(GLsizei(buf.size()), buf.data());
    c->RenderMode(GL_SELECT);
    c->InitNames();
    c->PushName(0);
    for (int i = 0; i < count; ++i) {
      c->LoadName(GLuint(i));
      c->Begin(GL_TRIANGLES);
      for (const P3& v : tris[std::size_t(i)])
        c->Vertex(float(v[0]), float(v[1]), float(v[2]), 1);
      c->End();
    }
    const GLint hits = c->RenderMode(GL_RENDER);
    ASSERT_GE(hits, 0);
    std::map<GLuint, Hit> got;
    for (const Hit& h : parse_hits(buf, hits))
      got[h.names.at(0)] = h;
    const double eps = 1e-3;
    for (int i = 0; i < count; ++i) {
      std::vector<P3> poly;
      for (const P3& v : tris[std::size_t(i)])
        poly.push_back(ndc(v));
      const auto inner =
          clip_box(poly, {-1 + eps, -1 + eps, -1 + eps}, {1 - eps, 1 - eps, 1 - eps});
      const auto outer =
          clip_box(poly, {-1 - eps, -1 - eps, -1 - eps}, {1 + eps, 1 + eps, 1 + eps});
      const bool found = got.count(GLuint(i)) != 0;
      if (inner.size() >= 3) {
        ASSERT_TRUE(found) << scene << " " << i;
        double zmin = 1, zmax = 0;
        for (const P3& v : clip_box(poly, {-1, -1, -1}, {1, 1, 1})) {
          zmin = std::min(zmin, (v[2] + 1) / 2);
          zmax = std::max(zmax, (v[2] + 1) / 2);
        }
        EXPECT_NEAR(got[GLuint(i)].zmin, zmin, 1e-3) << scene << " " << i;
        EXPECT_NEAR(got[GLuint(i)].zmax, zmax, 1e-3) << scene << " " << i;
        ++compared;
      } else if (outer.size() < 3) {
        EXPECT_FALSE(found) << scene << " " << i;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 3000);
}

// ---- Feedback -----------------------------------------------------------------------

TEST(GlFeedback, EveryTypeLaysOutItsVertices) {
  const std::array<std::pair<GLenum, int>, 5> types = {{{GL_2D, 2},
                                                        {GL_3D, 3},
                                                        {GL_3D_COLOR, 7},
                                                        {GL_3D_COLOR_TEXTURE, 11},
                                                        {GL_4D_COLOR_TEXTURE, 12}}};
  for (const auto& [type, k] : types) {
    auto c = make(100, 100);
    ortho(*c, 100, 100);
    std::vector<GLfloat> fb(256, -1);
    c->FeedbackBuffer(256, type, fb.data());
    c->RenderMode(GL_FEEDBACK);
    c->Color(0.25f, 0.5f, 0.75f, 1);
    c->TexCoord(0.1f, 0.2f, 0.3f, 0.4f);
    c->Begin(GL_POINTS);
    c->Vertex(10, 20, 0.5f, 1);
    c->End();
    c->RasterPos(30, 40, 0, 1);
    const GLubyte bits[1] = {0x80};
    c->Bitmap(1, 1, 0, 0, 0, 0, bits);
    c->PassThrough(9);
    const GLint count = c->RenderMode(GL_RENDER);
    ASSERT_EQ(count, 2 * (1 + k) + 2) << type;
    EXPECT_EQ(fb[0], GLfloat(GL_POINT_TOKEN));
    EXPECT_FLOAT_EQ(fb[1], 10);
    EXPECT_FLOAT_EQ(fb[2], 20);
    int at = 3;
    if (k >= 3) {
      EXPECT_FLOAT_EQ(fb[std::size_t(at++)], 0.25f);  // z = (1 - 0.5) / 2
    }
    if (k == 12) {
      EXPECT_FLOAT_EQ(fb[std::size_t(at++)], 1);  // w
    }
    if (k >= 7) {
      EXPECT_FLOAT_EQ(fb[std::size_t(at)], 0.25f);
      EXPECT_FLOAT_EQ(fb[std::size_t(at + 2)], 0.75f);
      at += 4;
    }
    if (k >= 11) {
      EXPECT_FLOAT_EQ(fb[std::size_t(at)], 0.1f);
      EXPECT_FLOAT_EQ(fb[std::size_t(at + 3)], 0.4f);
      at += 4;
    }
    EXPECT_EQ(fb[std::size_t(at)], GLfloat(GL_BITMAP_TOKEN));
    EXPECT_FLOAT_EQ(fb[std::size_t(at + 1)], 30);
    EXPECT_FLOAT_EQ(fb[std::size_t(at + 2)], 40);
    EXPECT_EQ(fb[std::size_t(at + 1 + k)], GLfloat(GL_PASS_THROUGH_TOKEN));
    EXPECT_EQ(fb[std::size_t(at + 2 + k)], 9.0f);
  }
}

// Splits a GL_2D feedback buffer into (token, vertices) records.
struct Record {
  GLenum token;
  std::vector<std::array<double, 2>> v;
};
std::vector<Record> records_2d(const std::vector<GLfloat>& fb, GLint count) {
  std::vector<Record> out;
  GLint at = 0;
  while (at < count) {
    Record r{GLenum(fb[std::size_t(at++)]), {}};
    int n = 1;
    if (r.token == GL_LINE_TOKEN || r.token == GL_LINE_RESET_TOKEN) n = 2;
    if (r.token == GL_POLYGON_TOKEN) n = int(fb[std::size_t(at++)]);
    if (r.token == GL_PASS_THROUGH_TOKEN) {
      r.v.push_back({fb[std::size_t(at++)], 0});
      n = 0;
    }
    for (int i = 0; i < n; ++i, at += 2)
      r.v.push_back({fb[std::size_t(at)], fb[std::size_t(at + 1)]});
    out.push_back(r);
  }
  return out;
}

TEST(GlFeedback, LineTokensResetWhereTheStippleRestarts) {
  auto c = make(100, 100);
  ortho(*c, 100, 100);
  std::vector<GLfloat> fb(512);
  c->FeedbackBuffer(512, GL_2D, fb.data());
  c->RenderMode(GL_FEEDBACK);
  c->Begin(GL_LINES);
  for (float x : {10.f, 20.f, 30.f, 40.f})
    c->Vertex(x, 10, 0, 1);
  c->End();
  c->Begin(GL_LINE_LOOP);
  c->Vertex(-50, 50, 0, 1);  // the first segment is outside
  c->Vertex(-40, 50, 0, 1);
  c->Vertex(60, 50, 0, 1);
  c->End();
  const GLint count = c->RenderMode(GL_RENDER);
  const auto r = records_2d(fb, count);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].token, GLenum(GL_LINE_RESET_TOKEN));
  EXPECT_EQ(r[1].token, GLenum(GL_LINE_RESET_TOKEN));
  EXPECT_EQ(r[2].token, GLenum(GL_LINE_RESET_TOKEN));  // clipped (-40, 50) - (60, 50)
  EXPECT_NEAR(r[2].v[0][0], 0, 1e-4);
  EXPECT_EQ(r[3].token, GLenum(GL_LINE_TOKEN));  // the closing segment, clipped
  EXPECT_NEAR(r[3].v[0][0], 60, 1e-4);
  EXPECT_NEAR(r[3].v[1][0], 0, 1e-4);
}

TEST(GlFeedback, PolygonModesCullingAndEdgeFlags) {
  auto c = make(100, 100);
  ortho(*c, 100, 100);
  std::vector<GLfloat> fb(512);
  c->FeedbackBuffer(512, GL_2D, fb.data());
  c->RenderMode(GL_FEEDBACK);
  c->Enable(GL_CULL_FACE);
  c->Begin(GL_TRIANGLES);  // clockwise: culled
  c->Vertex(10, 10, 0, 1);
  c->Vertex(10, 20, 0, 1);
  c->Vertex(20, 10, 0, 1);
  c->End();
  c->Disable(GL_CULL_FACE);
  c->PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  c->Begin(GL_QUADS);
  c->Vertex(10, 10, 0, 1);
  c->EdgeFlag(GL_FALSE);
  c->Vertex(20, 10, 0, 1);
  c->EdgeFlag(GL_TRUE);
  c->Vertex(20, 20, 0, 1);
  c->Vertex(10, 20, 0, 1);
  c->End();
  c->PolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  c->Begin(GL_TRIANGLES);
  c->Vertex(30, 30, 0, 1);
  c->EdgeFlag(GL_FALSE);
  c->Vertex(40, 30, 0, 1);
  c->EdgeFlag(GL_TRUE);
  c->Vertex(40, 40, 0, 1);
  c->End();
  const GLint count = c->RenderMode(GL_RENDER);
  const auto r = records_2d(fb, count);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].token, GLenum(GL_LINE_RESET_TOKEN));  // (10,10)-(20,10)
  EXPECT_NEAR(r[0].v[1][0], 20, 1e-4);
  EXPECT_EQ(r[1].token, GLenum(GL_LINE_TOKEN));  // (20,20)-(10,20): (20,10)'s edge is off
  EXPECT_NEAR(r[1].v[0][1], 20, 1e-4);
  EXPECT_EQ(r[2].token, GLenum(GL_LINE_TOKEN));
  EXPECT_EQ(r[3].token, GLenum(GL_POINT_TOKEN));
  EXPECT_NEAR(r[3].v[0][0], 30, 1e-4);
  EXPECT_EQ(r[4].token, GLenum(GL_POINT_TOKEN));
  EXPECT_NEAR(r[4].v[0][1], 40, 1e-4);
}

// Random points under a random perspective: x, y, z, w against the transformation in
// double, and clipped points absent.
TEST(GlFeedback, RandomPointsMatchTheTransformation) {
  Rng rng{77};
  auto c = make(200, 150);
  std::vector<GLfloat> fb(64);
  int inside = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double l = rng.uniform(-2, -0.5), r = rng.uniform(0.5, 2), b = rng.uniform(-2, -0.5),
                 t = rng.uniform(0.5, 2), n = rng.uniform(0.5, 2), f = n + rng.uniform(1, 20);
    const double dn = rng.uniform(0, 0.4), df = rng.uniform(0.6, 1);
    c->MatrixMode(GL_PROJECTION);
    c->LoadIdentity();
    c->Frustum(l, r, b, t, n, f);
    c->MatrixMode(GL_MODELVIEW);
    c->LoadIdentity();
    c->DepthRange(dn, df);
    const float x = float(rng.uniform(-10, 10)), y = float(rng.uniform(-10, 10)),
                z = float(rng.uniform(-25, 0));
    c->FeedbackBuffer(64, GL_4D_COLOR_TEXTURE, fb.data());
    c->RenderMode(GL_FEEDBACK);
    c->Begin(GL_POINTS);
    c->Vertex(x, y, z, 1);
    c->End();
    const GLint count = c->RenderMode(GL_RENDER);
    // Clip coordinates of glFrustum, computed here.
    const double xc = (2 * n * x + (r + l) * z) / (r - l);
    const double yc = (2 * n * y + (t + b) * z) / (t - b);
    const double zc = (-(f + n) * z - 2 * f * n) / (f - n);
    const double wc = -z;
    const double margin = 1e-4 * std::abs(wc);
    const bool in = wc > 0 && std::abs(xc) < wc - margin && std::abs(yc) < wc - margin &&
                    std::abs(zc) < wc - margin;
    const bool out = !(wc > 0) || std::abs(xc) > wc + margin || std::abs(yc) > wc + margin ||
                     std::abs(zc) > wc + margin;
    if (in) {
      ASSERT_EQ(count, 13);
      EXPECT_NEAR(fb[1], (xc / wc + 1) * 100, 2e-3);
      EXPECT_NEAR(fb[2], (yc / wc + 1) * 75, 2e-3);
      EXPECT_NEAR(fb[3], (df - dn) / 2 * zc / wc + (dn + df) / 2, 1e-4);
      EXPECT_NEAR(fb[4], wc, 1e-4 * wc);
      ++inside;
    } else if (out) {
      EXPECT_EQ(count, 0);
    }
  }
  EXPECT_GT(inside, 300);
}

// Random triangles clipped by the view volume and a user plane, against the clipper above.
TEST(GlFeedback, RandomClippedPolygonsMatchAnIndependentClip) {
  Rng rng{4242};
  auto c = make(100, 100);
  ortho(*c, 100, 100);
  std::vector<GLfloat> fb(4096);
  int compared = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<P3> tri(3);
    for (P3& v : tri)
      v = {double(float(rng.uniform(-40, 140))), double(float(rng.uniform(-40, 140))),
           double(float(rng.uniform(-1.5, 1.5)))};
    const bool use_plane = trial % 2 == 1;
    const double cut = rng.uniform(20, 80);  // keeps y <= cut
    const double plane[4] = {0, -1, 0, cut};
    c->ClipPlane(GL_CLIP_PLANE0, plane);
    if (use_plane) {
      c->Enable(GL_CLIP_PLANE0);
    } else {
      c->Disable(GL_CLIP_PLANE0);
    }
    c->FeedbackBuffer(4096, GL_3D, fb.data());
    c->RenderMode(GL_FEEDBACK);
    c->Begin(GL_TRIANGLES);
    for (const P3& v : tri)
      c->Vertex(float(v[0]), float(v[1]), float(v[2]), 1);
    c->End();
    const GLint count = c->RenderMode(GL_RENDER);
    auto expected = clip_box(tri, {0, 0, -1}, {100, use_plane ? cut : 100, 1});
    double area = 0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      const P3& p = expected[i];
      const P3& q = expected[(i + 1) % expected.size()];
      area += p[0] * q[1] - q[0] * p[1];
    }
    if (std::abs(area) < 1e-2) continue;  // slivers: either answer is right
    ++compared;
    ASSERT_GT(count, 2) << trial;
    ASSERT_EQ(fb[0], GLfloat(GL_POLYGON_TOKEN));
    const int n = int(fb[1]);
    ASSERT_EQ(count, 2 + 3 * n);
    // Every expected vertex appears among the fed-back ones (window z = (1 - z) / 2); the
    // clipper may add vertices only where it meets a plane at a corner, within rounding.
    for (const P3& e : expected) {
      double best = 1e9;
      for (int k = 0; k < n; ++k) {
        const GLfloat* v = &fb[std::size_t(2 + 3 * k)];
        best = std::min(best, std::abs(v[0] - e[0]) + std::abs(v[1] - e[1]) +
                                  100 * std::abs(v[2] - (1 - e[2]) / 2));
      }
      EXPECT_LT(best, 2e-2) << trial;
    }
    double got_area = 0;
    for (int k = 0; k < n; ++k) {
      const GLfloat* p = &fb[std::size_t(2 + 3 * k)];
      const GLfloat* q = &fb[std::size_t(2 + 3 * ((k + 1) % n))];
      got_area += double(p[0]) * q[1] - double(q[0]) * p[1];
    }
    EXPECT_NEAR(got_area, area, 1e-3 * std::abs(area) + 1e-2) << trial;
  }
  EXPECT_GT(compared, 1000);
}

TEST(GlFeedback, LitColoursAreTheLitOnes) {
  auto c = make(100, 100);
  ortho(*c, 100, 100);
  c->Enable(GL_LIGHTING);
  c->Enable(GL_LIGHT0);
  const GLfloat diffuse[4] = {0.5f, 0.25f, 1.0f, 1.0f};
  c->Material(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  std::vector<GLfloat> fb(64);
  c->FeedbackBuffer(64, GL_3D_COLOR, fb.data());
  c->RenderMode(GL_FEEDBACK);
  c->Normal(0, 0.6f, 0.8f);
  c->Begin(GL_POINTS);
  c->Vertex(50, 50, 0, 1);
  c->End();
  ASSERT_EQ(c->RenderMode(GL_RENDER), 8);
  // Light 0: white diffuse from +z (direction (0, 0, 1)); ambient 0.2 * 0.2 global, the
  // material's ambient 0.2 times the light's black ambient: r = 0.04 + 0.5 * 0.8.
  EXPECT_NEAR(fb[4], 0.04 + 0.5 * 0.8, 1e-5);
  EXPECT_NEAR(fb[5], 0.04 + 0.25 * 0.8, 1e-5);
  EXPECT_NEAR(fb[6], 0.04 + 1.0 * 0.8, 1e-5);
  EXPECT_NEAR(fb[7], 1.0, 1e-6);
}

TEST(GlFeedback, NothingIsDrawnOutsideRenderMode) {
  auto c = make(32, 32);
  ortho(*c, 32, 32);
  c->ClearColor(0.5f, 0.5f, 0.5f, 1);
  c->Clear(GL_COLOR_BUFFER_BIT);
  std::vector<GLfloat> fb(256);
  std::vector<GLuint> sb(256);
  for (GLenum mode : {GLenum(GL_FEEDBACK), GLenum(GL_SELECT)}) {
    c->FeedbackBuffer(256, GL_2D, fb.data());
    c->SelectBuffer(256, sb.data());
    c->RenderMode(mode);
    c->ClearColor(1, 0, 0, 1);
    c->Clear(GL_COLOR_BUFFER_BIT);
    c->Color(0, 1, 0, 1);
    c->Rect(0, 0, 32, 32);
    c->RasterPos(4, 4, 0, 1);
    const GLubyte bits[2] = {0xFF, 0xFF};
    c->PixelStore(GL_UNPACK_ALIGNMENT, 1);  // rows of one byte
    c->Bitmap(8, 2, 0, 0, 0, 0, bits);
    c->RenderMode(GL_RENDER);
  }
  const auto& img = c->framebuffer().color();
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i)
      ASSERT_EQ(img.at(i, j).r, 128) << i << " " << j;
}

TEST(GlFeedback, DisplayListsRecordNamesAndPassThrough) {
  auto c = make(100, 100);
  ortho(*c, 100, 100);
  const GLuint list = c->GenLists(1);
  std::vector<GLuint> sb(64);
  c->SelectBuffer(64, sb.data());
  c->NewList(list, GL_COMPILE);
  c->RenderMode(GL_SELECT);  // not compiled: runs now
  c->InitNames();
  c->PushName(5);
  c->Rect(10, 10, 20, 20);
  c->LoadName(6);
  c->PassThrough(3);
  c->EndList();
  EXPECT_EQ(get_int(*c, GL_RENDER_MODE), GL_SELECT);
  EXPECT_EQ(c->RenderMode(GL_RENDER), 0);  // compiling drew nothing
  c->SelectBuffer(64, sb.data());
  c->RenderMode(GL_SELECT);
  c->CallList(list);
  c->Rect(30, 30, 40, 40);
  ASSERT_EQ(c->RenderMode(GL_RENDER), 2);
  EXPECT_EQ(sb[0], 1u);
  EXPECT_EQ(sb[3], 5u);
  EXPECT_EQ(sb[4], 1u);
  EXPECT_EQ(sb[7], 6u);
  std::vector<GLfloat> fb(64);
  c->FeedbackBuffer(64, GL_2D, fb.data());
  c->RenderMode(GL_FEEDBACK);
  c->CallList(list);
  const GLint count = c->RenderMode(GL_RENDER);
  ASSERT_EQ(count, 2 + 4 * 2 + 2);
  EXPECT_EQ(fb[0], GLfloat(GL_POLYGON_TOKEN));
  EXPECT_EQ(fb[1], 4.0f);
  EXPECT_EQ(fb[10], GLfloat(GL_PASS_THROUGH_TOKEN));
  EXPECT_EQ(fb[11], 3.0f);
}

}  // namespace
