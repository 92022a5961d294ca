// rastrum::gl::Context: GL's errors, immediate mode against closed forms, display lists and
// vertex arrays against immediate mode, glGet conversions and the attribute stacks.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <cstring>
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

std::vector<std::uint8_t> bytes_of(const Context& c) {
  const auto& img = c.framebuffer().color();
  std::vector<std::uint8_t> out;
  for (int j = 0; j < img.height(); ++j) {
    for (int i = 0; i < img.width(); ++i) {
      const auto p = img.at(i, j);
      out.insert(out.end(), {p.r, p.g, p.b, p.a});
    }
  }
  return out;
}

// Window-aligned projection: object coordinates are pixels.
void pixel_projection(Context& c, int w, int h) {
  c.MatrixMode(GL_PROJECTION);
  c.LoadIdentity();
  c.Ortho(0, w, 0, h, -1, 1);
  c.MatrixMode(GL_MODELVIEW);
  c.LoadIdentity();
}

TEST(GlContext, CreateRefusesSizesOutOfRange) {
  EXPECT_FALSE(Context::create(0, 10).ok());
  EXPECT_FALSE(Context::create(10, -1).ok());
  EXPECT_FALSE(Context::create(1000000, 1000000).ok());
  EXPECT_TRUE(Context::create(1, 1).ok());
}

TEST(GlContext, ErrorsFollowTheSpecification) {
  auto c = make();
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
  c->Begin(0x1234);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->End();
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->Enable(GL_TEXTURE_3D);  // not a GL 1.1 capability
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->LineWidth(0);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  // Only the first error is kept until it is read.
  c->PopMatrix();
  c->LineWidth(-1);
  EXPECT_EQ(c->GetError(), GLenum(GL_STACK_UNDERFLOW));
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
  for (int i = 0; i < 31; ++i)
    c->PushMatrix();
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
  c->PushMatrix();
  EXPECT_EQ(c->GetError(), GLenum(GL_STACK_OVERFLOW));
  // Between glBegin and glEnd most commands are errors and change nothing.
  c->Begin(GL_TRIANGLES);
  c->Enable(GL_DEPTH_TEST);
  c->MatrixMode(GL_PROJECTION);
  c->End();
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(c->IsEnabled(GL_DEPTH_TEST), GL_FALSE);
  GLint mode = 0;
  c->GetIntegerv(GL_MATRIX_MODE, &mode);
  EXPECT_EQ(mode, GL_MODELVIEW);
  c->Frustum(0, 1, 0, 1, 0, 1);  // near must be positive
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->Light(GL_LIGHT0, GL_SPOT_CUTOFF, 95.0f);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->Light(GL_LIGHT0, GL_POSITION, 1.0f);  // a vector parameter through the scalar call
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->NewList(0, GL_COMPILE);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->EndList();
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->DrawArrays(GL_TRIANGLES, 0, -1);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->DrawElements(GL_TRIANGLES, 3, GL_FLOAT, nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->BlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE);  // a source factor only
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->Clear(0x80000000u);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(c->GetString(0x1234), nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
}

TEST(GlContext, RectCoversExactlyItsPixels) {
  Rng rng{11};
  for (int trial = 0; trial < 200; ++trial) {
    auto c = make(48, 40);
    pixel_projection(*c, 48, 40);
    const int x1 = int(rng.below(40)), y1 = int(rng.below(32));
    const int x2 = x1 + 1 + int(rng.below(std::size_t(48 - x1)));
    const int y2 = y1 + 1 + int(rng.below(std::size_t(40 - y1)));
    c->Color(1, 0, 0, 1);
    // Either corner order: glRect draws the same pixels.
    if (trial % 2 == 0) {
      c->Rect(float(x1), float(y1), float(x2), float(y2));
    } else {
      c->Rect(float(x2), float(y2), float(x1), float(y1));
    }
    const auto& img = c->framebuffer().color();
    for (int j = 0; j < 40; ++j) {
      for (int i = 0; i < 48; ++i) {
        const bool inside = i >= x1 && i < x2 && j >= y1 && j < y2;
        ASSERT_EQ(img.at(i, j).r, inside ? 255 : 0) << i << "," << j << " trial " << trial;
      }
    }
  }
}

// Column-major 4 x 4 products computed here independently of render3d.
struct M4 {
  double e[16];
};
M4 identity() {
  M4 m{};
  for (int i = 0; i < 4; ++i)
    m.e[i * 5] = 1;
  return m;
}
M4 mul(const M4& a, const M4& b) {
  M4 r{};
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k)
        s += a.e[k * 4 + row] * b.e[col * 4 + k];
      r.e[col * 4 + row] = s;
    }
  }
  return r;
}

TEST(GlContext, MatrixCommandsComposeAsTheSpecificationWrites) {
  Rng rng{5};
  for (int trial = 0; trial < 2000; ++trial) {
    auto c = make(8, 8);
    M4 expected = identity();
    for (int step = 0; step < 4; ++step) {
      M4 m = identity();
      switch (rng.below(4)) {
        case 0: {
          const double x = rng.uniform(-5, 5), y = rng.uniform(-5, 5), z = rng.uniform(-5, 5);
          c->Translate(x, y, z);
          m.e[12] = x, m.e[13] = y, m.e[14] = z;
          break;
        }
        case 1: {
          const double x = rng.uniform(0.1, 3), y = rng.uniform(-3, -0.1), z = rng.uniform(1, 2);
          c->Scale(x, y, z);
          m.e[0] = x, m.e[5] = y, m.e[10] = z;
          break;
        }
        case 2: {
          // Rotation about a unit axis (Rodrigues), as glRotate's man page writes it.
          double ax = rng.uniform(-1, 1), ay = rng.uniform(-1, 1), az = rng.uniform(-1, 1);
          const double len = std::sqrt(ax * ax + ay * ay + az * az);
          const double angle = rng.uniform(-360, 360);
          c->Rotate(angle, ax, ay, az);
          ax /= len, ay /= len, az /= len;
          const double r = angle * std::acos(-1.0) / 180, cs = std::cos(r), sn = std::sin(r);
          const double t = 1 - cs;
          const double rows[3][3] = {
              {ax * ax * t + cs, ax * ay * t - az * sn, ax * az * t + ay * sn},
              {ay * ax * t + az * sn, ay * ay * t + cs, ay * az * t - ax * sn},
              {az * ax * t - ay * sn, az * ay * t + ax * sn, az * az * t + cs}};
          for (int row = 0; row < 3; ++row) {
            for (int col = 0; col < 3; ++col)
              m.e[col * 4 + row] = rows[row][col];
          }
          break;
        }
        default: {
          const double l = rng.uniform(-2, -1), r = rng.uniform(1, 2), b = rng.uniform(-2, -1);
          const double t = rng.uniform(1, 2), n = rng.uniform(0.5, 1), f = rng.uniform(5, 9);
          c->Ortho(l, r, b, t, n, f);
          m.e[0] = 2 / (r - l), m.e[5] = 2 / (t - b), m.e[10] = -2 / (f - n);
          m.e[12] = -(r + l) / (r - l), m.e[13] = -(t + b) / (t - b), m.e[14] = -(f + n) / (f - n);
          break;
        }
      }
      expected = mul(expected, m);
    }
    double got[16];
    c->GetDoublev(GL_MODELVIEW_MATRIX, got);
    for (int k = 0; k < 16; ++k)
      ASSERT_NEAR(got[k], expected.e[k], 1e-9) << trial << " " << k;
  }
}

TEST(GlContext, FrustumMatchesItsClosedForm) {
  auto c = make(8, 8);
  c->MatrixMode(GL_PROJECTION);
  c->Frustum(-1, 2, -3, 4, 1.5, 10);
  double m[16];
  c->GetDoublev(GL_PROJECTION_MATRIX, m);
  const double l = -1, r = 2, b = -3, t = 4, n = 1.5, f = 10;
  const double expected[16] = {2 * n / (r - l),
                               0,
                               0,
                               0,
                               0,
                               2 * n / (t - b),
                               0,
                               0,
                               (r + l) / (r - l),
                               (t + b) / (t - b),
                               -(f + n) / (f - n),
                               -1,
                               0,
                               0,
                               -2 * f * n / (f - n),
                               0};
  for (int k = 0; k < 16; ++k)
    EXPECT_NEAR(m[k], expected[k], 1e-12) << k;
}

// Random coloured triangles with depth in a unit cube, drawn by `emit` in immediate mode.
void random_triangles(Context& c, Rng rng, int n) {
  for (int t = 0; t < n; ++t) {
    c.Begin(GL_TRIANGLES);
    for (int v = 0; v < 3; ++v) {
      c.Color(float(rng.unit()), float(rng.unit()), float(rng.unit()), 1);
      c.Vertex(float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)), 1);
    }
    c.End();
  }
}

void depth_scene_state(Context& c) {
  c.Enable(GL_DEPTH_TEST);
  c.ClearColor(0.1f, 0.2f, 0.3f, 1);
  c.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

TEST(GlContext, DisplayListsReplayWhatImmediateModeDraws) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    auto direct = make(), listed = make(), both = make();
    depth_scene_state(*direct);
    depth_scene_state(*listed);
    depth_scene_state(*both);
    direct->Rotate(30, 0, 0, 1);
    random_triangles(*direct, Rng{seed}, 30);

    const GLuint list = listed->GenLists(1);
    listed->NewList(list, GL_COMPILE);
    listed->Rotate(30, 0, 0, 1);
    random_triangles(*listed, Rng{seed}, 30);
    listed->EndList();
    // Compiling drew nothing and changed no state.
    double m[16];
    listed->GetDoublev(GL_MODELVIEW_MATRIX, m);
    EXPECT_EQ(m[1], 0.0);
    EXPECT_NE(bytes_of(*listed), bytes_of(*direct));
    listed->CallList(list);
    EXPECT_EQ(bytes_of(*listed), bytes_of(*direct)) << seed;

    // GL_COMPILE_AND_EXECUTE draws while compiling.
    const GLuint list2 = both->GenLists(1);
    both->NewList(list2, GL_COMPILE_AND_EXECUTE);
    both->Rotate(30, 0, 0, 1);
    random_triangles(*both, Rng{seed}, 30);
    both->EndList();
    EXPECT_EQ(bytes_of(*both), bytes_of(*direct)) << seed;
    EXPECT_EQ(both->GetError(), GLenum(GL_NO_ERROR));
  }
}

TEST(GlContext, NestedListsStopAtTheNestingLimit) {
  auto c = make(8, 8);
  const GLuint self = c->GenLists(1);
  c->NewList(self, GL_COMPILE);
  c->Translate(1, 0, 0);
  c->CallList(self);  // calls itself: GL stops at GL_MAX_LIST_NESTING
  c->EndList();
  c->CallList(self);
  double m[16];
  c->GetDoublev(GL_MODELVIEW_MATRIX, m);
  GLint limit = 0;
  c->GetIntegerv(GL_MAX_LIST_NESTING, &limit);
  EXPECT_EQ(m[12], double(limit));
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
}

TEST(GlContext, GenListsFindsFreeRunsAndDeleteListsFreesThem) {
  auto c = make(8, 8);
  const GLuint a = c->GenLists(3);
  EXPECT_EQ(a, 1u);
  EXPECT_EQ(c->IsList(2), GL_TRUE);
  const GLuint b = c->GenLists(2);
  EXPECT_EQ(b, 4u);
  c->DeleteLists(2, 1);
  EXPECT_EQ(c->IsList(2), GL_FALSE);
  EXPECT_EQ(c->GenLists(1), 2u);
  EXPECT_EQ(c->GenLists(2), 6u);
  EXPECT_EQ(c->GenLists(0), 0u);
}

TEST(GlContext, CallListsReadsEveryTypeAndAddsTheListBase) {
  // List 100 + k sets pixel (k, 0): the pixels drawn show which lists ran.
  auto c = make(16, 4);
  pixel_projection(*c, 16, 4);
  for (GLuint k = 0; k < 16; ++k) {
    c->NewList(100 + k, GL_COMPILE);
    c->Color(1, 1, 1, 1);
    c->Rect(float(k), 0, float(k + 1), 1);
    c->EndList();
  }
  auto drawn = [&]() {
    std::vector<int> ks;
    const auto& img = c->framebuffer().color();
    for (int k = 0; k < 16; ++k) {
      if (img.at(k, 0).r == 255) ks.push_back(k);
    }
    c->Clear(GL_COLOR_BUFFER_BIT);
    return ks;
  };
  const std::vector<int> want = {1, 3, 7};
  c->ListBase(100);
  const GLbyte b[] = {1, 3, 7};
  c->CallLists(3, GL_BYTE, b);
  EXPECT_EQ(drawn(), want);
  const GLubyte ub[] = {1, 3, 7};
  c->CallLists(3, GL_UNSIGNED_BYTE, ub);
  EXPECT_EQ(drawn(), want);
  const GLshort sh[] = {1, 3, 7};
  c->CallLists(3, GL_SHORT, sh);
  EXPECT_EQ(drawn(), want);
  const GLushort us[] = {1, 3, 7};
  c->CallLists(3, GL_UNSIGNED_SHORT, us);
  EXPECT_EQ(drawn(), want);
  const GLint in[] = {1, 3, 7};
  c->CallLists(3, GL_INT, in);
  EXPECT_EQ(drawn(), want);
  const GLuint ui[] = {1, 3, 7};
  c->CallLists(3, GL_UNSIGNED_INT, ui);
  EXPECT_EQ(drawn(), want);
  const GLfloat fl[] = {1, 3, 7};
  c->CallLists(3, GL_FLOAT, fl);
  EXPECT_EQ(drawn(), want);
  const GLubyte two[] = {0, 1, 0, 3, 0, 7};
  c->CallLists(3, GL_2_BYTES, two);
  EXPECT_EQ(drawn(), want);
  const GLubyte three[] = {0, 0, 1, 0, 0, 3, 0, 0, 7};
  c->CallLists(3, GL_3_BYTES, three);
  EXPECT_EQ(drawn(), want);
  const GLubyte four[] = {0, 0, 0, 1, 0, 0, 0, 3, 0, 0, 0, 7};
  c->CallLists(3, GL_4_BYTES, four);
  EXPECT_EQ(drawn(), want);
  // A negative byte offset reaches below the base.
  c->ListBase(105);
  const GLbyte neg[] = {-4, -2, 2};
  c->CallLists(3, GL_BYTE, neg);
  EXPECT_EQ(drawn(), want);
  // The base in force when the list executes is used, not the one at compile time.
  c->ListBase(0);
  c->NewList(1, GL_COMPILE);
  c->CallLists(3, GL_UNSIGNED_BYTE, ub);
  c->EndList();
  c->ListBase(100);
  c->CallList(1);
  EXPECT_EQ(drawn(), want);
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
}

// Vertex arrays of every type draw what immediate mode draws with the converted values.
template <typename T>
std::vector<T> convert(const std::vector<double>& v) {
  return std::vector<T>(v.begin(), v.end());
}

TEST(GlContext, VertexArraysOfEveryTypeMatchImmediateMode) {
  Rng rng{77};
  const int n = 60;  // 20 triangles
  std::vector<double> pos, col;
  std::vector<std::uint8_t> col8;
  for (int i = 0; i < n; ++i) {
    // Integer positions so that every position type holds them exactly.
    pos.insert(pos.end(), {double(int(rng.below(64))), double(int(rng.below(64))), 0});
    for (int k = 0; k < 4; ++k)
      col8.push_back(std::uint8_t(rng.below(256)));
  }
  for (std::uint8_t b : col8)
    col.push_back(b / 255.0);

  auto reference = make();
  pixel_projection(*reference, 64, 64);
  reference->Begin(GL_TRIANGLES);
  for (int i = 0; i < n; ++i) {
    reference->Color(col8[4 * i] / 255.0f, col8[4 * i + 1] / 255.0f, col8[4 * i + 2] / 255.0f,
                     col8[4 * i + 3] / 255.0f);
    reference->Vertex(float(pos[3 * i]), float(pos[3 * i + 1]), 0, 1);
  }
  reference->End();
  const auto want = bytes_of(*reference);

  const auto ps = convert<GLshort>(pos);
  const auto pi = convert<GLint>(pos);
  const auto pf = convert<GLfloat>(pos);
  const auto pd = convert<GLdouble>(pos);
  const auto cf = convert<GLfloat>(col);
  const auto cd = convert<GLdouble>(col);
  struct Case {
    GLenum ptype;
    const void* p;
    GLenum ctype;
    const void* cptr;
  };
  const Case cases[] = {{GL_SHORT, ps.data(), GL_UNSIGNED_BYTE, col8.data()},
                        {GL_INT, pi.data(), GL_FLOAT, cf.data()},
                        {GL_FLOAT, pf.data(), GL_DOUBLE, cd.data()},
                        {GL_DOUBLE, pd.data(), GL_UNSIGNED_BYTE, col8.data()}};
  std::vector<GLushort> indices(n);
  for (int i = 0; i < n; ++i)
    indices[std::size_t(i)] = GLushort(i);
  for (const Case& k : cases) {
    for (int way = 0; way < 3; ++way) {
      auto c = make();
      pixel_projection(*c, 64, 64);
      c->EnableClientState(GL_VERTEX_ARRAY);
      c->EnableClientState(GL_COLOR_ARRAY);
      c->VertexPointer(3, k.ptype, 0, k.p);
      c->ColorPointer(4, k.ctype, 0, k.cptr);
      if (way == 0) {
        c->DrawArrays(GL_TRIANGLES, 0, n);
      } else if (way == 1) {
        c->DrawElements(GL_TRIANGLES, n, GL_UNSIGNED_SHORT, indices.data());
      } else {
        c->Begin(GL_TRIANGLES);
        for (int i = 0; i < n; ++i)
          c->ArrayElement(i);
        c->End();
      }
      EXPECT_EQ(bytes_of(*c), want) << "type " << k.ptype << " way " << way;
      EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
    }
  }
}

TEST(GlContext, InterleavedArraysMatchSeparateArrays) {
  // T2F_C4F_N3F_V3F with an extra float of padding per vertex: a stride test too.
  Rng rng{3};
  const int n = 30;
  std::vector<float> data;
  std::vector<float> col, pos;
  for (int i = 0; i < n; ++i) {
    const float c4[4] = {float(rng.unit()), float(rng.unit()), float(rng.unit()), 1};
    const float v3[3] = {float(rng.uniform(0, 64)), float(rng.uniform(0, 64)), 0};
    data.insert(data.end(),
                {0.5f, 0.5f, c4[0], c4[1], c4[2], c4[3], 0, 0, 1, v3[0], v3[1], v3[2], -7.0f});
    col.insert(col.end(), c4, c4 + 4);
    pos.insert(pos.end(), v3, v3 + 3);
  }
  auto a = make(), b = make();
  pixel_projection(*a, 64, 64);
  pixel_projection(*b, 64, 64);
  a->InterleavedArrays(GL_T2F_C4F_N3F_V3F, 13 * sizeof(float), data.data());
  a->DrawArrays(GL_TRIANGLES, 0, n);
  b->EnableClientState(GL_VERTEX_ARRAY);
  b->EnableClientState(GL_COLOR_ARRAY);
  b->VertexPointer(3, GL_FLOAT, 0, pos.data());
  b->ColorPointer(4, GL_FLOAT, 0, col.data());
  b->DrawArrays(GL_TRIANGLES, 0, n);
  EXPECT_EQ(bytes_of(*a), bytes_of(*b));
  EXPECT_EQ(a->IsEnabled(GL_NORMAL_ARRAY), GL_TRUE);
  EXPECT_EQ(a->IsEnabled(GL_TEXTURE_COORD_ARRAY), GL_TRUE);
  GLint stride = 0;
  a->GetIntegerv(GL_VERTEX_ARRAY_STRIDE, &stride);
  EXPECT_EQ(stride, GLint(13 * sizeof(float)));
}

TEST(GlContext, ListsCopyClientArraysAtCompileTime) {
  std::vector<float> pos = {0, 0, 0, 60, 0, 0, 0, 60, 0};
  auto a = make(), b = make();
  pixel_projection(*a, 64, 64);
  pixel_projection(*b, 64, 64);
  a->EnableClientState(GL_VERTEX_ARRAY);
  a->VertexPointer(3, GL_FLOAT, 0, pos.data());
  a->NewList(1, GL_COMPILE);
  a->DrawArrays(GL_TRIANGLES, 0, 3);
  a->EndList();
  std::vector<float> original = pos;
  std::fill(pos.begin(), pos.end(), 0.0f);  // the list must not see this
  a->CallList(1);
  b->EnableClientState(GL_VERTEX_ARRAY);
  b->VertexPointer(3, GL_FLOAT, 0, original.data());
  b->DrawArrays(GL_TRIANGLES, 0, 3);
  EXPECT_EQ(bytes_of(*a), bytes_of(*b));
}

TEST(GlContext, GetConvertsAsTheSpecificationSays) {
  auto c = make(8, 8);
  c->Color(1, 0.5f, -1, 0);
  GLint i[4];
  c->GetIntegerv(GL_CURRENT_COLOR, i);
  EXPECT_EQ(i[0], INT_MAX);
  EXPECT_NEAR(double(i[1]), 1073741823.5, 1.0);
  EXPECT_EQ(i[2], INT_MIN);
  EXPECT_EQ(i[3], 0);
  GLfloat f[4];
  c->GetFloatv(GL_CURRENT_COLOR, f);
  EXPECT_EQ(f[2], -1.0f);  // kept as given; clamped only when used
  GLboolean b[4];
  c->GetBooleanv(GL_CURRENT_COLOR, b);
  EXPECT_EQ(b[0], GL_TRUE);
  EXPECT_EQ(b[3], GL_FALSE);
  c->LineWidth(2.6f);
  c->GetIntegerv(GL_LINE_WIDTH, i);
  EXPECT_EQ(i[0], 3);  // rounded
  c->Viewport(1, 2, 3, 4);
  double d[4];
  c->GetDoublev(GL_VIEWPORT, d);
  EXPECT_EQ(d[0], 1.0);
  EXPECT_EQ(d[3], 4.0);
  c->Enable(GL_FOG);
  c->GetBooleanv(GL_FOG, b);
  EXPECT_EQ(b[0], GL_TRUE);
  c->GetIntegerv(GL_DEPTH_BITS, i);
  EXPECT_EQ(i[0], 24);
  c->GetIntegerv(GL_MAX_LIGHTS, i);
  EXPECT_EQ(i[0], 8);
  c->GetIntegerv(0x1234, i);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_STREQ(reinterpret_cast<const char*>(c->GetString(GL_VENDOR)), "rastrum");
}

TEST(GlContext, PushAttribRestoresItsGroupsOnly) {
  auto c = make(8, 8);
  c->PushAttrib(GL_LINE_BIT | GL_ENABLE_BIT);
  c->LineWidth(5);
  c->Enable(GL_LIGHTING);
  c->Enable(GL_LIGHT3);
  c->PointSize(4);  // the point group is not saved
  c->ClearColor(1, 0, 0, 1);
  c->PopAttrib();
  GLfloat v = 0;
  c->GetFloatv(GL_LINE_WIDTH, &v);
  EXPECT_EQ(v, 1.0f);
  EXPECT_EQ(c->IsEnabled(GL_LIGHTING), GL_FALSE);
  EXPECT_EQ(c->IsEnabled(GL_LIGHT3), GL_FALSE);
  c->GetFloatv(GL_POINT_SIZE, &v);
  EXPECT_EQ(v, 4.0f);
  GLfloat cc[4];
  c->GetFloatv(GL_COLOR_CLEAR_VALUE, cc);
  EXPECT_EQ(cc[0], 1.0f);

  c->PushAttrib(GL_ALL_ATTRIB_BITS);
  c->ClearColor(0, 1, 0, 1);
  c->DepthFunc(GL_GREATER);
  c->MatrixMode(GL_PROJECTION);
  const GLfloat red[4] = {1, 0, 0, 1};
  c->Material(GL_FRONT, GL_DIFFUSE, red);
  c->PopAttrib();
  c->GetFloatv(GL_COLOR_CLEAR_VALUE, cc);
  EXPECT_EQ(cc[1], 0.0f);
  GLint e = 0;
  c->GetIntegerv(GL_DEPTH_FUNC, &e);
  EXPECT_EQ(e, GL_LESS);
  c->GetIntegerv(GL_MATRIX_MODE, &e);
  EXPECT_EQ(e, GL_MODELVIEW);
  GLfloat diffuse[4];
  c->GetMaterial(GL_FRONT, GL_DIFFUSE, diffuse);
  EXPECT_FLOAT_EQ(diffuse[0], 0.8f);

  c->PopAttrib();
  EXPECT_EQ(c->GetError(), GLenum(GL_STACK_UNDERFLOW));
  for (int k = 0; k < 16; ++k)
    c->PushAttrib(GL_CURRENT_BIT);
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
  c->PushAttrib(GL_CURRENT_BIT);
  EXPECT_EQ(c->GetError(), GLenum(GL_STACK_OVERFLOW));

  c->PushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  c->PixelStore(GL_UNPACK_ALIGNMENT, 1);
  c->PopClientAttrib();
  c->GetIntegerv(GL_UNPACK_ALIGNMENT, &e);
  EXPECT_EQ(e, 4);
}

TEST(GlContext, ColorMaterialMakesTheMaterialTrackTheColour) {
  auto c = make(8, 8);
  c->ColorMaterial(GL_FRONT, GL_DIFFUSE);
  c->Color(0.25f, 0.5f, 0.75f, 1);
  c->Enable(GL_COLOR_MATERIAL);  // takes the current colour at once
  GLfloat m[4];
  c->GetMaterial(GL_FRONT, GL_DIFFUSE, m);
  EXPECT_EQ(m[0], 0.25f);
  c->Color(1, 0, 0, 1);
  c->Disable(GL_COLOR_MATERIAL);
  c->Color(0, 1, 0, 1);
  c->GetMaterial(GL_FRONT, GL_DIFFUSE, m);
  EXPECT_EQ(m[0], 1.0f);  // the last colour while enabled stays
  c->GetMaterial(GL_BACK, GL_DIFFUSE, m);
  EXPECT_FLOAT_EQ(m[0], 0.8f);  // the back face did not track
}

TEST(GlContext, LightPositionIsStoredInEyeCoordinates) {
  auto c = make(8, 8);
  c->Translate(1, 2, 3);
  const GLfloat p[4] = {1, 1, 1, 1};
  c->Light(GL_LIGHT1, GL_POSITION, p);
  GLfloat got[4];
  c->GetLight(GL_LIGHT1, GL_POSITION, got);
  EXPECT_EQ(got[0], 2.0f);
  EXPECT_EQ(got[1], 3.0f);
  EXPECT_EQ(got[2], 4.0f);
  EXPECT_EQ(got[3], 1.0f);
}

TEST(GlContext, BitmapsDrawTheirBitsAtTheRasterPositionAndAdvance) {
  Rng rng{21};
  for (int trial = 0; trial < 100; ++trial) {
    auto c = make(40, 40);
    pixel_projection(*c, 40, 40);
    const int w = 1 + int(rng.below(20)), h = 1 + int(rng.below(12));
    const int alignment = 1 << rng.below(4);
    const bool lsb = rng.below(2) == 1;
    c->PixelStore(GL_UNPACK_ALIGNMENT, alignment);
    c->PixelStore(GL_UNPACK_LSB_FIRST, lsb);
    const int row_bytes = ((w + 7) / 8 + alignment - 1) / alignment * alignment;
    std::vector<GLubyte> bitmap(std::size_t(row_bytes * h));
    for (auto& byte : bitmap)
      byte = GLubyte(rng.below(256));
    const int rx = int(rng.below(16)), ry = int(rng.below(16));
    c->Color(0, 1, 0, 1);
    c->RasterPos(float(rx) + 0.25f, float(ry) + 0.75f, 0, 1);
    c->Bitmap(w, h, 0, 0, 3.0f, 0.5f, bitmap.data());
    const auto& img = c->framebuffer().color();
    for (int j = 0; j < 40; ++j) {
      for (int i = 0; i < 40; ++i) {
        bool on = false;
        const int bi = i - rx, bj = j - ry;
        if (bi >= 0 && bi < w && bj >= 0 && bj < h) {
          const GLubyte byte = bitmap[std::size_t(bj * row_bytes + bi / 8)];
          on = (byte >> (lsb ? bi % 8 : 7 - bi % 8)) & 1;
        }
        ASSERT_EQ(img.at(i, j).g, on ? 255 : 0) << trial << " " << i << "," << j;
      }
    }
    GLfloat raster[4];
    c->GetFloatv(GL_CURRENT_RASTER_POSITION, raster);
    EXPECT_FLOAT_EQ(raster[0], float(rx) + 3.25f);
    EXPECT_FLOAT_EQ(raster[1], float(ry) + 1.25f);
  }
}

TEST(GlContext, RasterPositionOutsideTheViewVolumeIsInvalid) {
  auto c = make(16, 16);
  c->RasterPos(2, 0, 0, 1);  // x = 2 is outside [-1, 1]
  GLboolean valid = GL_TRUE;
  c->GetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  EXPECT_EQ(valid, GL_FALSE);
  const GLubyte one = 0x80;
  c->Bitmap(1, 1, 0, 0, 0, 0, &one);  // draws nothing
  for (auto b : bytes_of(*c))
    ASSERT_EQ(b, 0);
}

TEST(GlContext, PolygonStippleRoundTripsAndUnpacksWithThePixelStore) {
  auto c = make(8, 8);
  std::array<GLubyte, 128> pattern{};
  Rng rng{8};
  for (auto& b : pattern)
    b = GLubyte(rng.below(256));
  c->PolygonStipple(pattern.data());
  std::array<GLubyte, 128> back{};
  c->GetPolygonStipple(back.data());
  EXPECT_EQ(back, pattern);
  // LSB-first unpacking reverses the bits of every byte.
  c->PixelStore(GL_UNPACK_LSB_FIRST, 1);
  c->PolygonStipple(pattern.data());
  c->GetPolygonStipple(back.data());
  for (std::size_t k = 0; k < 128; ++k) {
    GLubyte reversed = 0;
    for (int bit = 0; bit < 8; ++bit) {
      if ((pattern[k] >> bit) & 1) reversed |= GLubyte(0x80 >> bit);
    }
    ASSERT_EQ(back[k], reversed) << k;
  }
}

TEST(GlContext, ClipPlanesAreStoredInEyeCoordinates) {
  auto c = make(8, 8);
  c->Translate(0, 0, -5);
  const double plane[4] = {0, 0, 1, 0};  // z >= 0 in object space
  c->ClipPlane(GL_CLIP_PLANE2, plane);
  double eye[4];
  c->GetClipPlane(GL_CLIP_PLANE2, eye);
  // z_object = z_eye + 5, so the plane is z_eye + 5 >= 0.
  EXPECT_EQ(eye[2], 1.0);
  EXPECT_EQ(eye[3], 5.0);
}

TEST(GlContext, ClearHonoursScissorAndColourMask) {
  auto c = make(16, 16);
  c->ClearColor(1, 1, 1, 1);
  c->Enable(GL_SCISSOR_TEST);
  c->Scissor(4, 4, 8, 8);
  c->ColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  c->Clear(GL_COLOR_BUFFER_BIT);
  const auto& img = c->framebuffer().color();
  int cleared = 0;
  for (int j = 0; j < 16; ++j) {
    for (int i = 0; i < 16; ++i) {
      const auto p = img.at(i, j);
      const bool inside = i >= 4 && i < 12 && j >= 4 && j < 12;
      ASSERT_EQ(p.r, inside ? 255 : 0);
      ASSERT_EQ(p.g, 0);
      cleared += inside;
    }
  }
  EXPECT_EQ(cleared, 64);
}

}  // namespace

namespace {

TEST(GlContext, EdgeFlagsHideTheInnerEdgesOfLineModePolygons) {
  // A quad in line mode draws its four sides; two triangles with the diagonal's edges
  // flagged off must draw the same pixels, from immediate mode and from an edge-flag array.
  auto quad = make(), flagged = make(), arrays = make();
  for (auto* c : {quad.get(), flagged.get(), arrays.get()}) {
    pixel_projection(*c, 64, 64);
    c->PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    c->Color(1, 1, 1, 1);
  }
  const float v[4][2] = {{8, 8}, {56, 10}, {50, 54}, {6, 50}};
  quad->Begin(GL_QUADS);
  for (const auto& p : v)
    quad->Vertex(p[0], p[1], 0, 1);
  quad->End();
  // Triangles (0, 1, 2) and (0, 2, 3); the edge from a vertex to the next is flagged at it.
  const int order[6] = {0, 1, 2, 0, 2, 3};
  const GLboolean flags[6] = {GL_TRUE, GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE, GL_TRUE};
  flagged->Begin(GL_TRIANGLES);
  for (int k = 0; k < 6; ++k) {
    flagged->EdgeFlag(flags[k]);
    flagged->Vertex(v[order[k]][0], v[order[k]][1], 0, 1);
  }
  flagged->End();
  EXPECT_EQ(bytes_of(*flagged), bytes_of(*quad));
  std::vector<float> pos;
  for (int k : order)
    pos.insert(pos.end(), {v[k][0], v[k][1]});
  arrays->EnableClientState(GL_VERTEX_ARRAY);
  arrays->EnableClientState(GL_EDGE_FLAG_ARRAY);
  arrays->VertexPointer(2, GL_FLOAT, 0, pos.data());
  arrays->EdgeFlagPointer(0, flags);
  arrays->DrawArrays(GL_TRIANGLES, 0, 6);
  EXPECT_EQ(bytes_of(*arrays), bytes_of(*quad));
  // Without the flags the diagonal shows.
  auto plain = make();
  pixel_projection(*plain, 64, 64);
  plain->PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  plain->Begin(GL_TRIANGLES);
  for (int k : order)
    plain->Vertex(v[k][0], v[k][1], 0, 1);
  plain->End();
  EXPECT_NE(bytes_of(*plain), bytes_of(*quad));
}

}  // namespace

namespace {

TEST(GlContext, LineStripsStayOpenAndLineLoopsClose) {
  // Three points of a right angle: the loop draws the hypotenuse, the strip does not.
  auto strip = make(), loop = make();
  for (auto* c : {strip.get(), loop.get()})
    pixel_projection(*c, 64, 64);
  for (auto [c, mode] : {std::pair{strip.get(), GLenum(GL_LINE_STRIP)},
                         std::pair{loop.get(), GLenum(GL_LINE_LOOP)}}) {
    c->Begin(mode);
    c->Vertex(10.5f, 10.5f, 0, 1);
    c->Vertex(50.5f, 10.5f, 0, 1);
    c->Vertex(50.5f, 50.5f, 0, 1);
    c->End();
  }
  // The hypotenuse's midpoint.
  EXPECT_EQ(strip->framebuffer().color().at(30, 30).r, 0);
  EXPECT_EQ(loop->framebuffer().color().at(30, 30).r, 255);
  // Both draw the two legs.
  EXPECT_EQ(strip->framebuffer().color().at(30, 10).r, 255);
  EXPECT_EQ(strip->framebuffer().color().at(50, 30).r, 255);
}

TEST(GlContext, MaterialsBetweenBeginAndEndApplyFromTheNextVertex) {
  // A lit quad strip whose diffuse colour changes at every pair of vertices, against the
  // same strip with colour material tracking glColor: the same picture within one level.
  auto by_material = make(), by_color = make();
  for (auto* c : {by_material.get(), by_color.get()}) {
    pixel_projection(*c, 64, 64);
    c->Enable(GL_LIGHTING);
    c->Enable(GL_LIGHT0);
  }
  by_color->ColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
  by_color->Enable(GL_COLOR_MATERIAL);
  by_material->Begin(GL_QUAD_STRIP);
  by_color->Begin(GL_QUAD_STRIP);
  for (int k = 0; k <= 6; ++k) {
    const GLfloat diffuse[4] = {float(k) / 6, 0.3f, 1 - float(k) / 6, 1};
    by_material->Material(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    by_color->Color(diffuse[0], diffuse[1], diffuse[2], diffuse[3]);
    for (auto* c : {by_material.get(), by_color.get()}) {
      c->Normal(0, 0, 1);
      c->Vertex(float(4 + 9 * k), 8, 0, 1);
      c->Vertex(float(4 + 9 * k), 56, 0, 1);
    }
  }
  by_material->End();
  by_color->End();
  const auto a = bytes_of(*by_material), b = bytes_of(*by_color);
  int max_diff = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    max_diff = std::max(max_diff, std::abs(a[k] - b[k]));
  EXPECT_LE(max_diff, 1);
  // The ramp is there: left and right ends differ in red and blue.
  const auto& img = by_material->framebuffer().color();
  EXPECT_LT(img.at(6, 30).r, img.at(56, 30).r);
  EXPECT_GT(img.at(6, 30).b, img.at(56, 30).b);
  // After glEnd the material is the last one set, as GL keeps it.
  GLfloat m[4];
  by_material->GetMaterial(GL_FRONT, GL_DIFFUSE, m);
  EXPECT_EQ(m[0], 1.0f);
}

}  // namespace
