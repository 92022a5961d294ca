/* The scissor test: scissored clears in a checkerboard of colours, a rotated triangle clipped
 * to a box, and a scissor box that leaves the window. */
#include <GL/glut.h>

static void display(void) {
  int i, j;
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  for (j = 0; j < 4; ++j)
    for (i = 0; i < 4; ++i) {
      glScissor(i * 32, 128 + j * 32, 32, 32);
      glClearColor((i + j) % 2 ? 1.0f : 0.2f, i / 3.0f, j / 3.0f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
    }
  glScissor(150, 150, 80, 60);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex2f(0.0f, 0.0f);
  glColor3f(0.0f, 1.0f, 1.0f);
  glVertex2f(1.0f, 0.4f);
  glColor3f(1.0f, 0.0f, 1.0f);
  glVertex2f(0.5f, 1.0f);
  glEnd();
  glScissor(200, -20, 100, 100); /* partly outside the window */
  glColor3f(0.3f, 0.9f, 0.3f);
  glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
  glScissor(20, 20, 0, 50); /* empty: nothing is drawn */
  glColor3f(1.0f, 0.0f, 0.0f);
  glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
  glScissor(30, 30, 120, 40);
  glBegin(GL_LINES);
  for (i = 0; i < 20; ++i) {
    glColor3f(1.0f, i / 20.0f, 0.5f);
    glVertex2f(-1.0f, -1.0f + 0.05f * i);
    glVertex2f(0.2f, -0.4f - 0.05f * i);
  }
  glEnd();
  glDisable(GL_SCISSOR_TEST);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(256, 256);
  glutCreateWindow("scissor");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
