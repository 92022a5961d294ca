/* Points: a grid of single-pixel points in a colour ramp, drawn with GL_POINTS. */
#include <GL/glut.h>

static void display(void) {
  int i, j;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_POINTS);
  for (j = 0; j < 32; ++j) {
    for (i = 0; i < 32; ++i) {
      glColor3f(i / 31.0f, j / 31.0f, 1.0f - i / 31.0f);
      glVertex2f(8.0f * i + 4.0f, 8.0f * j + 4.0f);
    }
  }
  /* A diagonal of points at non-centred positions. */
  glColor3f(1.0f, 1.0f, 1.0f);
  for (i = 0; i < 64; ++i)
    glVertex2f(2.0f + 3.9f * i, 1.3f + 3.7f * i);
  glEnd();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(256, 256);
  glutCreateWindow("points");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
