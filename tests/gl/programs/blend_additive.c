/* Additive blending (GL_ONE, GL_ONE) of overlapping discs that saturate to white, and other
 * factor pairs side by side: GL_DST_COLOR/GL_ZERO (multiply), GL_ONE_MINUS_DST_COLOR/GL_ZERO
 * (invert), GL_SRC_ALPHA/GL_ONE and GL_ZERO/GL_SRC_COLOR. */
#include <GL/glut.h>
#include <math.h>

static const double kPi = 3.14159265358979323846;

static void disc(float x, float y, float r) {
  int i;
  glBegin(GL_TRIANGLE_FAN);
  glVertex2f(x, y);
  for (i = 0; i <= 32; ++i) {
    const double a = 2.0 * kPi * i / 32.0;
    glVertex2d(x + r * cos(a), y + r * sin(a));
  }
  glEnd();
}

static void background(void) {
  glDisable(GL_BLEND);
  glBegin(GL_QUADS);
  glColor3f(0.2f, 0.2f, 0.2f);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glColor3f(0.8f, 0.6f, 0.4f);
  glVertex2f(1.0f, 1.0f);
  glVertex2f(-1.0f, 1.0f);
  glEnd();
  glEnable(GL_BLEND);
}

static void display(void) {
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glViewport(0, 0, 192, 192);
  glBlendFunc(GL_ONE, GL_ONE);
  glColor3f(0.6f, 0.1f, 0.1f);
  disc(-0.3f, -0.2f, 0.55f);
  glColor3f(0.1f, 0.6f, 0.1f);
  disc(0.3f, -0.2f, 0.55f);
  glColor3f(0.1f, 0.1f, 0.6f);
  disc(0.0f, 0.3f, 0.55f);
  glColor3f(0.4f, 0.4f, 0.4f);
  disc(0.0f, 0.0f, 0.25f);
  glViewport(192, 96, 96, 96);
  background();
  glBlendFunc(GL_DST_COLOR, GL_ZERO);
  glColor3f(0.5f, 1.0f, 0.5f);
  disc(0.0f, 0.0f, 0.7f);
  glViewport(192, 0, 96, 96);
  background();
  glBlendFunc(GL_ONE_MINUS_DST_COLOR, GL_ZERO);
  glColor3f(1.0f, 1.0f, 1.0f);
  disc(0.0f, 0.0f, 0.7f);
  glViewport(0, 192, 144, 96);
  background();
  glBlendFunc(GL_SRC_ALPHA, GL_ONE);
  glColor4f(0.3f, 0.5f, 1.0f, 0.5f);
  disc(-0.2f, 0.0f, 0.6f);
  disc(0.2f, 0.0f, 0.6f);
  glViewport(144, 192, 144, 96);
  background();
  glBlendFunc(GL_ZERO, GL_SRC_COLOR);
  glColor3f(1.0f, 0.3f, 0.3f);
  disc(0.0f, 0.0f, 0.6f);
  glDisable(GL_BLEND);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA);
  glutInitWindowSize(288, 288);
  glutCreateWindow("additive and other blending");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
