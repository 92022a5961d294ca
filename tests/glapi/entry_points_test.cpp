// The gl* variants other than colours and normals: each one reaches the current context
// with GL's conversion, seen through drawn pixels or glGet.
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "glapi/gl_fixture.hpp"
#include "support/splitmix.hpp"

namespace rastrum::glapi_test {
namespace {

class EntryPoints : public CurrentContext {};

// Every glVertex variant draws one point at its own pixel: positions are converted
// directly (no scaling), glVertex2 puts z = 0 and w = 1, glVertex4 divides by w.
TEST_F(EntryPoints, EveryVertexVariantDrawsItsPoint) {
  pixel_aligned_projection();
  using Draw = std::function<void(int, int)>;
  const std::vector<Draw> variants = {
      [](int x, int y) { glVertex2s(GLshort(x), GLshort(y)); },
      [](int x, int y) {
        const GLshort v[] = {GLshort(x), GLshort(y)};
        glVertex2sv(v);
      },
      [](int x, int y) { glVertex2i(x, y); },
      [](int x, int y) {
        const GLint v[] = {x, y};
        glVertex2iv(v);
      },
      [](int x, int y) { glVertex2f(GLfloat(x), GLfloat(y)); },
      [](int x, int y) {
        const GLfloat v[] = {GLfloat(x), GLfloat(y)};
        glVertex2fv(v);
      },
      [](int x, int y) { glVertex2d(x, y); },
      [](int x, int y) {
        const GLdouble v[] = {GLdouble(x), GLdouble(y)};
        glVertex2dv(v);
      },
      [](int x, int y) { glVertex3s(GLshort(x), GLshort(y), 0); },
      [](int x, int y) {
        const GLshort v[] = {GLshort(x), GLshort(y), 0};
        glVertex3sv(v);
      },
      [](int x, int y) { glVertex3i(x, y, 0); },
      [](int x, int y) {
        const GLint v[] = {x, y, 0};
        glVertex3iv(v);
      },
      [](int x, int y) { glVertex3f(GLfloat(x), GLfloat(y), 0.5f); },
      [](int x, int y) {
        const GLfloat v[] = {GLfloat(x), GLfloat(y), -0.5f};
        glVertex3fv(v);
      },
      [](int x, int y) { glVertex3d(x, y, 0.25); },
      [](int x, int y) {
        const GLdouble v[] = {GLdouble(x), GLdouble(y), 0};
        glVertex3dv(v);
      },
      [](int x, int y) { glVertex4s(GLshort(2 * x), GLshort(2 * y), 0, 2); },
      [](int x, int y) {
        const GLshort v[] = {GLshort(3 * x), GLshort(3 * y), 0, 3};
        glVertex4sv(v);
      },
      [](int x, int y) { glVertex4i(2 * x, 2 * y, 0, 2); },
      [](int x, int y) {
        const GLint v[] = {4 * x, 4 * y, 0, 4};
        glVertex4iv(v);
      },
      [](int x, int y) { glVertex4f(0.5f * GLfloat(x), 0.5f * GLfloat(y), 0, 0.5f); },
      [](int x, int y) {
        const GLfloat v[] = {2.0f * x, 2.0f * y, 0, 2};
        glVertex4fv(v);
      },
      [](int x, int y) { glVertex4d(2.0 * x, 2.0 * y, 0, 2); },
      [](int x, int y) {
        const GLdouble v[] = {2.0 * x, 2.0 * y, 1, 2};
        glVertex4dv(v);
      },
  };
  for (std::size_t k = 0; k < variants.size(); ++k) {
    clear_black_draw_white();
    const int x = 1 + int(k % 8) * 3, y = 2 + int(k / 8) * 5;
    glBegin(GL_POINTS);
    variants[k](x, y);
    glEnd();
    EXPECT_TRUE(lit(x, y)) << "variant " << k;
    EXPECT_EQ(lit_count(), 1) << "variant " << k;
  }
  EXPECT_EQ(glGetError(), GLenum{GL_NO_ERROR});
}

TEST_F(EntryPoints, EveryRectVariantFillsItsRectangle) {
  pixel_aligned_projection();
  // Corners at pixel edges: (2, 3) to (7, 5) covers 5 x 2 pixels.
  const std::vector<std::function<void()>> variants = {
      [] { glRects(2, 3, 7, 5); },
      [] {
        const GLshort a[] = {2, 3}, b[] = {7, 5};
        glRectsv(a, b);
      },
      [] { glRecti(2, 3, 7, 5); },
      [] {
        const GLint a[] = {2, 3}, b[] = {7, 5};
        glRectiv(a, b);
      },
      [] { glRectf(2, 3, 7, 5); },
      [] {
        const GLfloat a[] = {2, 3}, b[] = {7, 5};
        glRectfv(a, b);
      },
      [] { glRectd(2, 3, 7, 5); },
      [] {
        const GLdouble a[] = {2, 3}, b[] = {7, 5};
        glRectdv(a, b);
      },
  };
  glViewport(0, 0, kWidth, kHeight);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, kWidth, 0, kHeight, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  for (std::size_t k = 0; k < variants.size(); ++k) {
    clear_black_draw_white();
    variants[k]();
    EXPECT_EQ(lit_count(), 10) << "variant " << k;
    EXPECT_TRUE(lit(2, 3) && lit(6, 4)) << "variant " << k;
    EXPECT_FALSE(lit(7, 4) || lit(2, 5)) << "variant " << k;
  }
}

std::array<float, 4> get4(GLenum pname) {
  std::array<float, 4> v{};
  glGetFloatv(pname, v.data());
  return v;
}
using F4 = std::array<float, 4>;

TEST_F(EntryPoints, EveryTexCoordVariantSetsTheCurrentCoordinates) {
  glTexCoord1s(3);
  EXPECT_EQ(get4(GL_CURRENT_TEXTURE_COORDS), (F4{3, 0, 0, 1}));
  const GLshort s2[] = {-4, 5};
  glTexCoord2sv(s2);
  EXPECT_EQ(get4(GL_CURRENT_TEXTURE_COORDS), (F4{-4, 5, 0, 1}));
  glTexCoord3i(7, 8, 9);
  EXPECT_EQ(get4(GL_CURRENT_TEXTURE_COORDS), (F4{7, 8, 9, 1}));
  const GLint i4[] = {1, 2, 3, 4};
  glTexCoord4iv(i4);
  EXPECT_EQ(get4(GL_CURRENT_TEXTURE_COORDS), (F4{1, 2, 3, 4}));
  glTexCoord2f(0.25f, 0.5f);
  EXPECT_EQ(get4(GL_CURRENT_TEXTURE_COORDS), (F4{0.25f, 0.5f, 0, 1}));
  const GLdouble d3[] = {0.1, 0.2, 0.3};
  glTexCoord3dv(d3);
  EXPECT_EQ(get4(GL_CURRENT_TEXTURE_COORDS), (F4{0.1f, 0.2f, 0.3f, 1}));
  glTexCoord4d(1, -1, 2, -2);
  EXPECT_EQ(get4(GL_CURRENT_TEXTURE_COORDS), (F4{1, -1, 2, -2}));
  const GLfloat f1[] = {6};
  glTexCoord1fv(f1);
  EXPECT_EQ(get4(GL_CURRENT_TEXTURE_COORDS), (F4{6, 0, 0, 1}));
  // The remaining variants, each checked against the float one.
  const std::vector<std::pair<std::function<void()>, F4>> rest = {
      {[] { glTexCoord1i(2); }, F4{2, 0, 0, 1}},
      {[] {
         const GLint v[] = {2};
         glTexCoord1iv(v);
       },
       F4{2, 0, 0, 1}},
      {[] {
         const GLshort v[] = {2};
         glTexCoord1sv(v);
       },
       F4{2, 0, 0, 1}},
      {[] { glTexCoord1f(2); }, F4{2, 0, 0, 1}},
      {[] { glTexCoord1d(2); }, F4{2, 0, 0, 1}},
      {[] {
         const GLdouble v[] = {2};
         glTexCoord1dv(v);
       },
       F4{2, 0, 0, 1}},
      {[] { glTexCoord2s(2, 3); }, F4{2, 3, 0, 1}},
      {[] { glTexCoord2i(2, 3); }, F4{2, 3, 0, 1}},
      {[] {
         const GLint v[] = {2, 3};
         glTexCoord2iv(v);
       },
       F4{2, 3, 0, 1}},
      {[] {
         const GLfloat v[] = {2, 3};
         glTexCoord2fv(v);
       },
       F4{2, 3, 0, 1}},
      {[] { glTexCoord2d(2, 3); }, F4{2, 3, 0, 1}},
      {[] {
         const GLdouble v[] = {2, 3};
         glTexCoord2dv(v);
       },
       F4{2, 3, 0, 1}},
      {[] { glTexCoord3s(2, 3, 4); }, F4{2, 3, 4, 1}},
      {[] {
         const GLshort v[] = {2, 3, 4};
         glTexCoord3sv(v);
       },
       F4{2, 3, 4, 1}},
      {[] {
         const GLint v[] = {2, 3, 4};
         glTexCoord3iv(v);
       },
       F4{2, 3, 4, 1}},
      {[] { glTexCoord3f(2, 3, 4); }, F4{2, 3, 4, 1}},
      {[] {
         const GLfloat v[] = {2, 3, 4};
         glTexCoord3fv(v);
       },
       F4{2, 3, 4, 1}},
      {[] { glTexCoord3d(2, 3, 4); }, F4{2, 3, 4, 1}},
      {[] { glTexCoord4s(2, 3, 4, 5); }, F4{2, 3, 4, 5}},
      {[] {
         const GLshort v[] = {2, 3, 4, 5};
         glTexCoord4sv(v);
       },
       F4{2, 3, 4, 5}},
      {[] { glTexCoord4i(2, 3, 4, 5); }, F4{2, 3, 4, 5}},
      {[] { glTexCoord4f(2, 3, 4, 5); }, F4{2, 3, 4, 5}},
      {[] {
         const GLfloat v[] = {2, 3, 4, 5};
         glTexCoord4fv(v);
       },
       F4{2, 3, 4, 5}},
      {[] {
         const GLdouble v[] = {2, 3, 4, 5};
         glTexCoord4dv(v);
       },
       F4{2, 3, 4, 5}},
  };
  for (std::size_t k = 0; k < rest.size(); ++k) {
    glTexCoord4f(-9, -9, -9, -9);
    rest[k].first();
    EXPECT_EQ(get4(GL_CURRENT_TEXTURE_COORDS), rest[k].second) << "variant " << k;
  }
}

// With window coordinates equal to object coordinates, the raster position reads back what
// each variant gave.
TEST_F(EntryPoints, EveryRasterPosVariantSetsTheRasterPosition) {
  glViewport(0, 0, kWidth, kHeight);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, kWidth, 0, kHeight, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const std::vector<std::function<void()>> variants = {
      [] { glRasterPos2s(5, 7); },
      [] {
        const GLshort v[] = {5, 7};
        glRasterPos2sv(v);
      },
      [] { glRasterPos2i(5, 7); },
      [] {
        const GLint v[] = {5, 7};
        glRasterPos2iv(v);
      },
      [] { glRasterPos2f(5, 7); },
      [] {
        const GLfloat v[] = {5, 7};
        glRasterPos2fv(v);
      },
      [] { glRasterPos2d(5, 7); },
      [] {
        const GLdouble v[] = {5, 7};
        glRasterPos2dv(v);
      },
      [] { glRasterPos3s(5, 7, 0); },
      [] {
        const GLshort v[] = {5, 7, 0};
        glRasterPos3sv(v);
      },
      [] { glRasterPos3i(5, 7, 0); },
      [] {
        const GLint v[] = {5, 7, 0};
        glRasterPos3iv(v);
      },
      [] { glRasterPos3f(5, 7, 0); },
      [] {
        const GLfloat v[] = {5, 7, 0};
        glRasterPos3fv(v);
      },
      [] { glRasterPos3d(5, 7, 0); },
      [] {
        const GLdouble v[] = {5, 7, 0};
        glRasterPos3dv(v);
      },
      [] { glRasterPos4s(10, 14, 0, 2); },
      [] {
        const GLshort v[] = {10, 14, 0, 2};
        glRasterPos4sv(v);
      },
      [] { glRasterPos4i(10, 14, 0, 2); },
      [] {
        const GLint v[] = {10, 14, 0, 2};
        glRasterPos4iv(v);
      },
      [] { glRasterPos4f(10, 14, 0, 2); },
      [] {
        const GLfloat v[] = {10, 14, 0, 2};
        glRasterPos4fv(v);
      },
      [] { glRasterPos4d(10, 14, 0, 2); },
      [] {
        const GLdouble v[] = {10, 14, 0, 2};
        glRasterPos4dv(v);
      },
  };
  for (std::size_t k = 0; k < variants.size(); ++k) {
    glRasterPos2f(0, 0);
    variants[k]();
    const F4 position = get4(GL_CURRENT_RASTER_POSITION);
    EXPECT_EQ(position[0], 5.0f) << "variant " << k;
    EXPECT_EQ(position[1], 7.0f) << "variant " << k;
    EXPECT_EQ(position[2], 0.5f) << "variant " << k;
  }
}

TEST_F(EntryPoints, EdgeFlagBothForms) {
  GLboolean flag = GL_TRUE;
  glEdgeFlag(GL_FALSE);
  glGetBooleanv(GL_EDGE_FLAG, &flag);
  EXPECT_EQ(flag, GL_FALSE);
  const GLboolean on = GL_TRUE;
  glEdgeFlagv(&on);
  glGetBooleanv(GL_EDGE_FLAG, &flag);
  EXPECT_EQ(flag, GL_TRUE);
}

constexpr GLint kIntMin = std::numeric_limits<GLint>::min();
constexpr GLint kIntMax = std::numeric_limits<GLint>::max();

// Light colours given as integers map linearly ([-2^31, 2^31 - 1] to [-1, 1]); positions,
// directions and scalars are converted directly. Reading back as integers inverts both.
TEST_F(EntryPoints, LightIntegerParameters) {
  const GLint colour[] = {kIntMax, 0, kIntMin, kIntMax};
  glLightiv(GL_LIGHT1, GL_DIFFUSE, colour);
  F4 got{};
  glGetLightfv(GL_LIGHT1, GL_DIFFUSE, got.data());
  EXPECT_EQ(got, (F4{1.0f, float(1.0 / 4294967295.0), -1.0f, 1.0f}));
  GLint back[4] = {};
  glGetLightiv(GL_LIGHT1, GL_DIFFUSE, back);
  EXPECT_EQ(back[0], kIntMax);
  EXPECT_EQ(back[1], 0);
  EXPECT_EQ(back[2], kIntMin);

  const GLint position[] = {1, -2, 3, 0};
  glLightiv(GL_LIGHT1, GL_POSITION, position);  // transformed by the (identity) modelview
  glGetLightfv(GL_LIGHT1, GL_POSITION, got.data());
  EXPECT_EQ(got, (F4{1, -2, 3, 0}));
  glGetLightiv(GL_LIGHT1, GL_POSITION, back);
  EXPECT_EQ(back[0], 1);
  EXPECT_EQ(back[1], -2);
  EXPECT_EQ(back[3], 0);

  glLighti(GL_LIGHT1, GL_SPOT_EXPONENT, 12);
  glGetLightfv(GL_LIGHT1, GL_SPOT_EXPONENT, got.data());
  EXPECT_EQ(got[0], 12.0f);
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30.4f);
  glGetLightiv(GL_LIGHT1, GL_SPOT_CUTOFF, back);
  EXPECT_EQ(back[0], 30);  // rounded to the nearest integer
  const GLfloat direction[] = {0, 0.5f, -1};
  glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, direction);
  glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, got.data());
  EXPECT_EQ((std::array<float, 3>{got[0], got[1], got[2]}), (std::array<float, 3>{0, 0.5f, -1}));
  EXPECT_EQ(glGetError(), GLenum{GL_NO_ERROR});
}

TEST_F(EntryPoints, ARejectedLightQueryLeavesTheIntegersAlone) {
  GLint back[4] = {11, 22, 33, 44};
  glGetLightiv(GL_LIGHT0 + 100, GL_DIFFUSE, back);
  EXPECT_EQ(glGetError(), GLenum{GL_INVALID_ENUM});
  EXPECT_EQ(back[0], 11);
  EXPECT_EQ(back[3], 44);
}

TEST_F(EntryPoints, MaterialAndLightModelIntegerParameters) {
  const GLint half[] = {kIntMax / 2, kIntMax / 2, 0, kIntMax};
  glMaterialiv(GL_FRONT, GL_EMISSION, half);
  F4 got{};
  glGetMaterialfv(GL_FRONT, GL_EMISSION, got.data());
  EXPECT_NEAR(got[0], 0.5f, 1e-6f);
  EXPECT_EQ(got[3], 1.0f);
  GLint back[4] = {};
  glGetMaterialiv(GL_FRONT, GL_EMISSION, back);
  EXPECT_NEAR(double(back[0]), double(kIntMax / 2), 256.0);  // through a float's precision
  EXPECT_EQ(back[3], kIntMax);

  glMateriali(GL_FRONT, GL_SHININESS, 17);
  glGetMaterialfv(GL_FRONT, GL_SHININESS, got.data());
  EXPECT_EQ(got[0], 17.0f);
  const GLint shininess[] = {33};
  glMaterialiv(GL_BACK, GL_SHININESS, shininess);
  glGetMaterialiv(GL_BACK, GL_SHININESS, back);
  EXPECT_EQ(back[0], 33);
  glMaterialf(GL_BACK, GL_SHININESS, 2.5f);
  glGetMaterialfv(GL_BACK, GL_SHININESS, got.data());
  EXPECT_EQ(got[0], 2.5f);
  const GLfloat red[] = {1, 0, 0, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
  glGetMaterialfv(GL_BACK, GL_DIFFUSE, got.data());
  EXPECT_EQ(got, (F4{1, 0, 0, 1}));

  const GLint ambient[] = {0, kIntMax, kIntMin, kIntMax};
  glLightModeliv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glGetFloatv(GL_LIGHT_MODEL_AMBIENT, got.data());
  EXPECT_EQ(got[1], 1.0f);
  EXPECT_EQ(got[2], -1.0f);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  GLboolean two_side = GL_FALSE;
  glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &two_side);
  EXPECT_EQ(two_side, GL_TRUE);
  const GLint local[] = {1};
  glLightModeliv(GL_LIGHT_MODEL_LOCAL_VIEWER, local);
  glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &two_side);
  EXPECT_EQ(two_side, GL_TRUE);
  glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 0.0f);
  glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &two_side);
  EXPECT_EQ(two_side, GL_FALSE);
  const GLfloat grey[] = {0.5f, 0.5f, 0.5f, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, grey);
  glGetFloatv(GL_LIGHT_MODEL_AMBIENT, got.data());
  EXPECT_EQ(got, (F4{0.5f, 0.5f, 0.5f, 1}));
  EXPECT_EQ(glGetError(), GLenum{GL_NO_ERROR});
}

TEST_F(EntryPoints, FogIntegerParameters) {
  glFogi(GL_FOG_MODE, GL_LINEAR);
  GLint mode = 0;
  glGetIntegerv(GL_FOG_MODE, &mode);
  EXPECT_EQ(mode, GL_LINEAR);
  const GLint exp2[] = {GL_EXP2};
  glFogiv(GL_FOG_MODE, exp2);
  glGetIntegerv(GL_FOG_MODE, &mode);
  EXPECT_EQ(mode, GL_EXP2);
  // The fog colour maps like any integer colour, then GL clamps it to [0, 1].
  const GLint colour[] = {kIntMax, kIntMax / 2, kIntMin, kIntMax};
  glFogiv(GL_FOG_COLOR, colour);
  F4 got = get4(GL_FOG_COLOR);
  EXPECT_EQ(got[0], 1.0f);
  EXPECT_EQ(got[1], 0.5f);
  EXPECT_EQ(got[2], 0.0f);
  const GLint end[] = {40};
  glFogiv(GL_FOG_END, end);
  glFogf(GL_FOG_START, 2.5f);
  EXPECT_EQ(get4(GL_FOG_END)[0], 40.0f);
  EXPECT_EQ(get4(GL_FOG_START)[0], 2.5f);
  const GLfloat density[] = {0.75f};
  glFogfv(GL_FOG_DENSITY, density);
  EXPECT_EQ(get4(GL_FOG_DENSITY)[0], 0.75f);
  EXPECT_EQ(glGetError(), GLenum{GL_NO_ERROR});
}

// Matrices in float and double agree with each other and with the matrix read back.
TEST_F(EntryPoints, MatrixVariants) {
  test_support::Rng rng{0x5eed0005};
  std::array<GLfloat, 16> mf{};
  std::array<GLdouble, 16> md{};
  for (int k = 0; k < 16; ++k) {
    mf[k] = float(rng.uniform(-2, 2));
    md[k] = mf[k];
  }
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(mf.data());
  std::array<GLdouble, 16> got_f{}, got_d{};
  glGetDoublev(GL_MODELVIEW_MATRIX, got_f.data());
  EXPECT_EQ(got_f, md);
  glLoadMatrixd(md.data());
  glGetDoublev(GL_MODELVIEW_MATRIX, got_d.data());
  EXPECT_EQ(got_d, md);

  glLoadIdentity();
  glMultMatrixf(mf.data());
  glGetDoublev(GL_MODELVIEW_MATRIX, got_f.data());
  EXPECT_EQ(got_f, md);
  glLoadIdentity();
  glMultMatrixd(md.data());
  glGetDoublev(GL_MODELVIEW_MATRIX, got_d.data());
  EXPECT_EQ(got_d, md);

  const auto same_as = [](const std::function<void()>& a, const std::function<void()>& b) {
    std::array<GLdouble, 16> ma{}, mb{};
    glLoadIdentity();
    a();
    glGetDoublev(GL_MODELVIEW_MATRIX, ma.data());
    glLoadIdentity();
    b();
    glGetDoublev(GL_MODELVIEW_MATRIX, mb.data());
    return ma == mb;
  };
  EXPECT_TRUE(same_as([] { glTranslatef(1.5f, -2, 0.25f); }, [] { glTranslated(1.5, -2, 0.25); }));
  EXPECT_TRUE(same_as([] { glScalef(2, 0.5f, -1); }, [] { glScaled(2, 0.5, -1); }));
  EXPECT_TRUE(same_as([] { glRotatef(30, 0, 0, 1); }, [] { glRotated(30, 0, 0, 1); }));
  std::array<GLdouble, 16> m{};
  glLoadIdentity();
  glTranslated(3, 4, 5);
  glGetDoublev(GL_MODELVIEW_MATRIX, m.data());
  EXPECT_EQ(m[12], 3.0);
  EXPECT_EQ(m[13], 4.0);
  EXPECT_EQ(m[14], 5.0);
  glLoadIdentity();
  glScaled(2, 3, 4);
  glGetDoublev(GL_MODELVIEW_MATRIX, m.data());
  EXPECT_EQ(m[0], 2.0);
  EXPECT_EQ(m[5], 3.0);
  EXPECT_EQ(m[10], 4.0);
}

TEST_F(EntryPoints, PixelStoreFloatForms) {
  GLint value = 0;
  glPixelStoref(GL_UNPACK_ALIGNMENT, 2.4f);  // rounded to 2
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &value);
  EXPECT_EQ(value, 2);
  glPixelStoref(GL_UNPACK_ALIGNMENT, 7.6f);  // rounded to 8
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &value);
  EXPECT_EQ(value, 8);
  GLboolean lsb = GL_FALSE;
  glPixelStoref(GL_UNPACK_LSB_FIRST, 0.25f);  // any non-zero value is true
  glGetBooleanv(GL_UNPACK_LSB_FIRST, &lsb);
  EXPECT_EQ(lsb, GL_TRUE);
  glPixelStorei(GL_UNPACK_LSB_FIRST, 0);
  glGetBooleanv(GL_UNPACK_LSB_FIRST, &lsb);
  EXPECT_EQ(lsb, GL_FALSE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &value);
  EXPECT_EQ(value, 1);
}

TEST_F(EntryPoints, QueriesAndErrorsReachTheContext) {
  glViewport(1, 2, 20, 10);
  GLint viewport[4] = {};
  glGetIntegerv(GL_VIEWPORT, viewport);
  EXPECT_EQ(viewport[0], 1);
  EXPECT_EQ(viewport[3], 10);
  GLdouble viewport_d[4] = {};
  glGetDoublev(GL_VIEWPORT, viewport_d);
  EXPECT_EQ(viewport_d[2], 20.0);
  glEnable(GL_DEPTH_TEST);
  EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_TRUE);
  glDisable(GL_DEPTH_TEST);
  EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_FALSE);
  glEnable(0x1234);
  EXPECT_EQ(glGetError(), GLenum{GL_INVALID_ENUM});
  EXPECT_EQ(glGetError(), GLenum{GL_NO_ERROR});
  ASSERT_NE(glGetString(GL_VERSION), nullptr);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(glGetString(GL_VERSION))).substr(0, 2), "1.");
}

TEST_F(EntryPoints, DisplayListsThroughTheCApi) {
  pixel_aligned_projection();
  const GLuint base = glGenLists(2);
  ASSERT_NE(base, 0u);
  EXPECT_EQ(glIsList(base), GL_TRUE);  // glGenLists makes empty lists
  EXPECT_EQ(glIsList(base + 2), GL_FALSE);
  glNewList(base, GL_COMPILE);
  glBegin(GL_POINTS);
  glVertex2i(3, 3);
  glEnd();
  glEndList();
  glNewList(base + 1, GL_COMPILE);
  glBegin(GL_POINTS);
  glVertex2i(5, 6);
  glEnd();
  glEndList();
  EXPECT_EQ(glIsList(base), GL_TRUE);
  clear_black_draw_white();
  const GLubyte offsets[] = {0, 1};
  glListBase(base);
  glCallLists(2, GL_UNSIGNED_BYTE, offsets);
  EXPECT_TRUE(lit(3, 3));
  EXPECT_TRUE(lit(5, 6));
  EXPECT_EQ(lit_count(), 2);
  glDeleteLists(base, 2);
  EXPECT_EQ(glIsList(base), GL_FALSE);
}

TEST_F(EntryPoints, VertexArraysThroughTheCApi) {
  pixel_aligned_projection();
  clear_black_draw_white();
  const GLshort points[] = {1, 1, 4, 2, 9, 9};
  glVertexPointer(2, GL_SHORT, 0, points);
  glEnableClientState(GL_VERTEX_ARRAY);
  glDrawArrays(GL_POINTS, 0, 3);
  const GLubyte second[] = {1};
  glDrawElements(GL_POINTS, 1, GL_UNSIGNED_BYTE, second);
  glDisableClientState(GL_VERTEX_ARRAY);
  EXPECT_TRUE(lit(1, 1) && lit(4, 2) && lit(9, 9));
  EXPECT_EQ(lit_count(), 3);
  void* pointer = nullptr;
  glGetPointerv(GL_VERTEX_ARRAY_POINTER, &pointer);
  EXPECT_EQ(pointer, static_cast<const void*>(points));
}

// Without a current context every entry point does nothing and the queries answer zero.
TEST(NoCurrentContext, CallsDoNothing) {
  ASSERT_EQ(rastrumMakeCurrent(nullptr), 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor4ub(1, 2, 3, 4);
  glVertex3f(0, 0, 0);
  glEnd();
  GLint viewport[4] = {7, 7, 7, 7};
  glGetIntegerv(GL_VIEWPORT, viewport);
  EXPECT_EQ(viewport[0], 7);
  GLint light[4] = {5, 5, 5, 5};
  glGetLightiv(GL_LIGHT0, GL_DIFFUSE, light);
  EXPECT_EQ(light[0], 5);
  EXPECT_EQ(glGetError(), GLenum{GL_NO_ERROR});
  EXPECT_EQ(glGetString(GL_VENDOR), nullptr);
  EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_FALSE);
  EXPECT_EQ(glGenLists(1), 0u);
  EXPECT_EQ(glIsList(1), GL_FALSE);
}

}  // namespace
}  // namespace rastrum::glapi_test
