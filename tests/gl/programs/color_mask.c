/* glColorMask: overlapping discs drawn with one channel enabled each, a clear under a mask
 * (only the masked-in channel is cleared), and a white quad with red writes off. */
#include <GL/glut.h>
#include <math.h>

static const double kPi = 3.14159265358979323846;

static void disc(float x, float y, float r) {
  int i;
  glBegin(GL_TRIANGLE_FAN);
  glVertex2f(x, y);
  for (i = 0; i <= 40; ++i) {
    const double a = 2.0 * kPi * i / 40.0;
    glVertex2d(x + r * cos(a), y + r * sin(a));
  }
  glEnd();
}

static void display(void) {
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
  disc(-0.25f, 0.1f, 0.45f);
  glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
  disc(0.25f, 0.1f, 0.45f);
  glColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_TRUE);
  disc(0.0f, 0.5f, 0.45f);
  /* A masked clear inside a scissor: only blue is set to the clear colour's 0.5. */
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 128, 60);
  glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
  glColor3f(1.0f, 0.8f, 0.6f);
  glRectf(0.1f, -0.95f, 0.9f, -0.55f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA);
  glutInitWindowSize(256, 256);
  glutCreateWindow("colour mask");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
