// Selection and feedback through the C entry points: vertex arrays, evaluators and
// display lists all reach the front half; nothing is drawn; no current context is harmless.
#include <GL/gl.h>
#include <GL/rastrum.h>

#include <gtest/gtest.h>

#include <vector>

#include "gl_fixture.hpp"

namespace {

using SelectEntryPoints = rastrum::glapi_test::CurrentContext;

TEST_F(SelectEntryPoints, VertexArraysAreSelectedByIndex) {
  pixel_aligned_projection();
  const GLfloat vertices[] = {2, 2, 6, 2, 6, 6, 20, 10, 28, 10, 28, 20};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, vertices);
  GLuint buffer[32] = {};
  glSelectBuffer(32, buffer);
  glRenderMode(GL_SELECT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(18.5, 29.5, 8.5, 21.5, -1, 1);  // sees only the second triangle
  glMatrixMode(GL_MODELVIEW);
  glInitNames();
  glPushName(1);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glLoadName(2);
  glDrawArrays(GL_TRIANGLES, 3, 3);
  glLoadName(3);
  const GLubyte indices[] = {5, 4, 3};
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, indices);
  ASSERT_EQ(glRenderMode(GL_RENDER), 2);
  EXPECT_EQ(buffer[0], 1u);
  EXPECT_EQ(buffer[3], 2u);
  EXPECT_EQ(buffer[7], 3u);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glDisableClientState(GL_VERTEX_ARRAY);
}

TEST_F(SelectEntryPoints, EvaluatedCurvesAreFedBackAsLines) {
  pixel_aligned_projection();
  const GLfloat points[] = {2, 2, 0, 16, 20, 0, 30, 2, 0};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 3, points);
  glEnable(GL_MAP1_VERTEX_3);
  glMapGrid1f(4, 0, 1);
  GLfloat buffer[64];
  glFeedbackBuffer(64, GL_2D, buffer);
  glRenderMode(GL_FEEDBACK);
  glEvalMesh1(GL_LINE, 0, 4);
  ASSERT_EQ(glRenderMode(GL_RENDER), 4 * 5);  // a strip of four lines
  EXPECT_EQ(buffer[0], GLfloat(GL_LINE_RESET_TOKEN));
  EXPECT_EQ(buffer[5], GLfloat(GL_LINE_TOKEN));
  EXPECT_NEAR(buffer[1], 2.5, 1e-4);  // window = object + 1/2 here
  EXPECT_NEAR(buffer[18], 30.5, 1e-4);
  // The midpoint of the quadratic: (2 + 2 * 16 + 30) / 4 = 16, (2 + 40 + 2) / 4 = 11.
  EXPECT_NEAR(buffer[8], 16.5, 1e-4);
  EXPECT_NEAR(buffer[9], 11.5, 1e-4);
}

TEST_F(SelectEntryPoints, NothingIsDrawnAndListsReplay) {
  pixel_aligned_projection();
  clear_black_draw_white();
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPassThrough(42);
  glRectf(0, 0, 32, 24);
  glEndList();
  GLfloat buffer[32];
  glFeedbackBuffer(32, GL_2D, buffer);
  glRenderMode(GL_FEEDBACK);
  glCallList(list);
  EXPECT_EQ(glRenderMode(GL_RENDER), 2 + 2 + 4 * 2);
  EXPECT_EQ(buffer[0], GLfloat(GL_PASS_THROUGH_TOKEN));
  EXPECT_EQ(buffer[1], 42.0f);
  EXPECT_EQ(buffer[2], GLfloat(GL_POLYGON_TOKEN));
  EXPECT_EQ(lit_count(), 0);
  GLint mode = 0;
  glGetIntegerv(GL_RENDER_MODE, &mode);
  EXPECT_EQ(mode, GL_RENDER);
}

TEST(SelectWithoutContext, CommandsAreHarmless) {
  ASSERT_EQ(rastrumMakeCurrent(nullptr), 1);
  EXPECT_EQ(glRenderMode(GL_SELECT), 0);
  glSelectBuffer(4, nullptr);
  glFeedbackBuffer(4, GL_2D, nullptr);
  glInitNames();
  glPushName(1);
  glLoadName(2);
  glPopName();
  glPassThrough(1);
}

}  // namespace
