/* The alpha test with every comparison: each band is a left-to-right alpha ramp drawn
 * opaque (blending off) under one glAlphaFunc with reference 0.5. */
#include <GL/glut.h>

static const GLenum kFuncs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                 GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};

static void display(void) {
  int k;
  glClearColor(0.0f, 0.0f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_ALPHA_TEST);
  for (k = 0; k < 8; ++k) {
    const float y0 = -1.0f + 0.25f * k + 0.02f, y1 = y0 + 0.2f;
    glAlphaFunc(kFuncs[k], 0.5f);
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.4f, 0.1f * k, 0.0f);
    glVertex2f(-1.0f, y0);
    glColor4f(0.2f, 1.0f, 0.1f * k, 1.0f);
    glVertex2f(1.0f, y0);
    glVertex2f(1.0f, y1);
    glColor4f(1.0f, 0.4f, 0.1f * k, 0.0f);
    glVertex2f(-1.0f, y1);
    glEnd();
  }
  /* A constant alpha exactly at the reference passes GL_EQUAL and GL_GEQUAL. */
  glAlphaFunc(GL_GEQUAL, 0.25f);
  glColor4f(1.0f, 1.0f, 1.0f, 0.25f);
  glRectf(-0.1f, -0.98f, 0.1f, 0.98f);
  glDisable(GL_ALPHA_TEST);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA);
  glutInitWindowSize(256, 256);
  glutCreateWindow("alpha test");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
