/* Every stencil operation: overlapping translucent discs increment (GL_INCR, GL_INCR_WRAP),
 * decrement, invert, zero or replace the stencil per column of the window, with value
 * and write masks; then each stencil value from 0 to 7 is shown in its own colour by a
 * full-window quad under GL_EQUAL. */
#include <GL/glut.h>
#include <math.h>

static void disc(float cx, float cy, float r) {
  int k;
  glBegin(GL_POLYGON);
  for (k = 0; k < 40; ++k) {
    const float a = 6.2831853f * k / 40.0f;
    glVertex2f(cx + r * cosf(a), cy + r * sinf(a));
  }
  glEnd();
}

static void display(void) {
  static const GLenum kOps[6] = {GL_INCR, GL_INCR_WRAP, GL_DECR, GL_INVERT, GL_ZERO, GL_REPLACE};
  int col, k, v;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearStencil(2);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 6, 0, 2, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_STENCIL_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  for (col = 0; col < 6; ++col) {
    glStencilOp(GL_KEEP, GL_KEEP, kOps[col]);
    glStencilFunc(GL_ALWAYS, 5, 0xFF);
    glStencilMask(col == 3 ? 0x03 : 0xFF);
    for (k = 0; k < 4; ++k)
      disc(col + 0.37f + 0.09f * k, 1.03f + 0.13f * (k % 2), 0.33f);
    /* The lower half only where the stencil (masked to its low bit) is odd. */
    glStencilFunc(GL_EQUAL, 1, 0x01);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    disc(col + 0.51f, 0.47f, 0.31f);
  }
  glStencilMask(0xFF);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  for (v = 0; v < 8; ++v) {
    glStencilFunc(GL_EQUAL, v, 0x07);
    glColor3f((v & 1) ? 1.0f : 0.2f, (v & 2) ? 1.0f : 0.2f, (v & 4) ? 1.0f : 0.2f);
    glRectf(0.0f, 0.0f, 6.0f, 2.0f);
  }
  glDisable(GL_STENCIL_TEST);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_STENCIL);
  glutInitWindowSize(300, 100);
  glutCreateWindow("stencil operations");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
