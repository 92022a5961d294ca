// The evaluators' gl* entry points: the float and double forms of each command reach the
// current context alike, seen through drawn pixels and glGetMap.
#include <cmath>
#include <functional>
#include <vector>

#include "glapi/gl_fixture.hpp"

namespace rastrum::glapi_test {
namespace {

class EvalEntryPoints : public CurrentContext {
 protected:
  std::vector<unsigned char> frame() const {
    int width = 0, height = 0;
    const unsigned char* buffer = rastrumGetColorBuffer(context_, &width, &height);
    return {buffer, buffer + static_cast<long>(width) * height * 4};
  }
};

// A cubic across the window, on integers so that every evaluation is exact.
constexpr GLfloat kCurveF[4][3] = {{1, 1, 0}, {4, 22, 0}, {26, 22, 0}, {30, 2, 0}};
constexpr GLdouble kCurveD[4][3] = {{1, 1, 0}, {4, 22, 0}, {26, 22, 0}, {30, 2, 0}};

TEST_F(EvalEntryPoints, FloatAndDoubleFormsDrawTheSameCurve) {
  using Draw = std::function<void()>;
  const std::vector<Draw> variants = {
      [] {
        glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &kCurveF[0][0]);
        glMapGrid1f(16, 0.0f, 1.0f);
        glEvalMesh1(GL_POINT, 0, 16);
      },
      [] {
        glMap1d(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &kCurveD[0][0]);
        glMapGrid1d(16, 0.0, 1.0);
        glBegin(GL_POINTS);
        for (int i = 0; i <= 16; ++i)
          glEvalPoint1(i);
        glEnd();
      },
      [] {
        glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &kCurveF[0][0]);
        glBegin(GL_POINTS);
        for (int i = 0; i <= 16; ++i)
          glEvalCoord1f(GLfloat(i) / 16);
        glEnd();
      },
      [] {
        glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &kCurveF[0][0]);
        glBegin(GL_POINTS);
        for (int i = 0; i <= 16; ++i) {
          const GLdouble u = i / 16.0;
          glEvalCoord1dv(&u);
        }
        glEnd();
      },
      [] {
        glMap1d(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &kCurveD[0][0]);
        glBegin(GL_POINTS);
        for (int i = 0; i <= 16; ++i) {
          const GLfloat u = GLfloat(i) / 16;
          glEvalCoord1fv(&u);
        }
        glEnd();
      },
      [] {
        glMap1d(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &kCurveD[0][0]);
        glBegin(GL_POINTS);
        for (int i = 0; i <= 16; ++i)
          glEvalCoord1d(i / 16.0);
        glEnd();
      },
  };
  std::vector<unsigned char> first;
  for (std::size_t k = 0; k < variants.size(); ++k) {
    pixel_aligned_projection();
    clear_black_draw_white();
    glEnable(GL_MAP1_VERTEX_3);
    variants[k]();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "variant " << k;
    if (k == 0) {
      first = frame();
      EXPECT_GT(lit_count(), 10);
    } else {
      EXPECT_EQ(frame(), first) << "variant " << k;
    }
  }
}

// A flat 2 x 2 patch over the window (z = 0), evaluated by every glEvalCoord2 form.
TEST_F(EvalEntryPoints, TwoDimensionalFormsDrawTheSamePatch) {
  const GLfloat pf[2][2][3] = {{{2, 2, 0}, {29, 2, 0}}, {{2, 21, 0}, {29, 21, 0}}};
  const GLdouble pd[2][2][3] = {{{2, 2, 0}, {29, 2, 0}}, {{2, 21, 0}, {29, 21, 0}}};
  using Draw = std::function<void()>;
  const std::vector<Draw> variants = {
      [&] {
        glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, &pf[0][0][0]);
        glMapGrid2f(4, 0, 1, 4, 0, 1);
        glEvalMesh2(GL_FILL, 0, 4, 0, 4);
      },
      [&] {
        glMap2d(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, &pd[0][0][0]);
        glMapGrid2d(4, 0, 1, 4, 0, 1);
        glEvalMesh2(GL_FILL, 0, 4, 0, 4);
      },
      [&] {
        glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, &pf[0][0][0]);
        for (int j = 0; j < 4; ++j) {
          glBegin(GL_QUAD_STRIP);
          for (int i = 0; i <= 4; ++i) {
            glEvalCoord2f(i / 4.0f, j / 4.0f);
            const GLfloat next[2] = {i / 4.0f, (j + 1) / 4.0f};
            glEvalCoord2fv(next);
          }
          glEnd();
        }
      },
      [&] {
        glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, &pf[0][0][0]);
        for (int j = 0; j < 4; ++j) {
          glBegin(GL_QUAD_STRIP);
          for (int i = 0; i <= 4; ++i) {
            glEvalCoord2d(i / 4.0, j / 4.0);
            const GLdouble next[2] = {i / 4.0, (j + 1) / 4.0};
            glEvalCoord2dv(next);
          }
          glEnd();
        }
      },
      [&] {
        glMap2d(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, &pd[0][0][0]);
        glMapGrid2d(4, 0, 1, 4, 0, 1);
        for (int j = 0; j < 4; ++j) {
          glBegin(GL_QUAD_STRIP);
          for (int i = 0; i <= 4; ++i) {
            glEvalPoint2(i, j);
            glEvalPoint2(i, j + 1);
          }
          glEnd();
        }
      },
  };
  std::vector<unsigned char> first;
  for (std::size_t k = 0; k < variants.size(); ++k) {
    pixel_aligned_projection();
    clear_black_draw_white();
    glEnable(GL_MAP2_VERTEX_3);
    variants[k]();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "variant " << k;
    if (k == 0) {
      first = frame();
      EXPECT_EQ(lit_count(), 27 * 19);  // the patch covers x 2..28, y 2..20
    } else {
      EXPECT_EQ(frame(), first) << "variant " << k;
    }
  }
}

TEST_F(EvalEntryPoints, GetMapInEachType) {
  const GLdouble points[2][4] = {{0.25, -1.5, 2.5, 1}, {3.75, 4, -0.5, 2}};
  glMap1d(GL_MAP1_VERTEX_4, -2.0, 3.0, 4, 2, &points[0][0]);
  GLdouble d[8] = {};
  GLfloat f[8] = {};
  GLint i[8] = {};
  glGetMapdv(GL_MAP1_VERTEX_4, GL_COEFF, d);
  glGetMapfv(GL_MAP1_VERTEX_4, GL_COEFF, f);
  glGetMapiv(GL_MAP1_VERTEX_4, GL_COEFF, i);
  const GLint rounded[8] = {0, -1, 3, 1, 4, 4, 0, 2};  // halves round up, as glGetIntegerv
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(d[k], points[k / 4][k % 4]);
    EXPECT_EQ(f[k], GLfloat(points[k / 4][k % 4]));
    EXPECT_EQ(i[k], rounded[k]) << k;
  }
  glGetMapiv(GL_MAP1_VERTEX_4, GL_ORDER, i);
  EXPECT_EQ(i[0], 2);
  glGetMapfv(GL_MAP1_VERTEX_4, GL_DOMAIN, f);
  EXPECT_EQ(f[0], -2.0f);
  EXPECT_EQ(f[1], 3.0f);
  glGetMapiv(GL_MAP2_NORMAL, GL_COEFF, i);
  EXPECT_EQ(i[2], 1);  // the default normal (0, 0, 1)
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glGetMapdv(GL_MAP1_VERTEX_4, GL_MAP1_VERTEX_4, d);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  GLboolean enabled = GL_TRUE;
  glGetBooleanv(GL_MAP1_VERTEX_4, &enabled);
  EXPECT_EQ(enabled, GL_FALSE);
  glEnable(GL_MAP1_VERTEX_4);
  EXPECT_EQ(glIsEnabled(GL_MAP1_VERTEX_4), GL_TRUE);
}

}  // namespace
}  // namespace rastrum::glapi_test
