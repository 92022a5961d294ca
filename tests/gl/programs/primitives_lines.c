/* Lines: separate segments in every direction, a line strip and a line loop. */
#include <GL/glut.h>
#include <math.h>

static const double kPi = 3.14159265358979323846;

static void display(void) {
  int i;
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  /* A star of segments from the centre of the lower left quarter. */
  glBegin(GL_LINES);
  for (i = 0; i < 24; ++i) {
    double a = 2.0 * kPi * i / 24.0;
    glColor3f(1.0f, (float)(i / 24.0), 0.2f);
    glVertex2d(64.0, 64.0);
    glVertex2d(64.0 + 56.0 * cos(a), 64.0 + 56.0 * sin(a));
  }
  glEnd();
  /* A strip: a sine wave across the top half. */
  glColor3f(0.3f, 1.0f, 0.4f);
  glBegin(GL_LINE_STRIP);
  for (i = 0; i <= 60; ++i)
    glVertex2d(8.0 + 4.0 * i, 192.0 + 40.0 * sin(i * 0.25));
  glEnd();
  /* A loop: a heptagon, closed by the loop's last edge, with smooth colours. */
  glShadeModel(GL_SMOOTH);
  glBegin(GL_LINE_LOOP);
  for (i = 0; i < 7; ++i) {
    double a = 2.0 * kPi * i / 7.0 + 0.3;
    glColor3f((float)(i % 2), (float)(i % 3) / 2.0f, 1.0f);
    glVertex2d(192.0 + 52.0 * cos(a), 64.0 + 52.0 * sin(a));
  }
  glEnd();
  /* Horizontal and vertical lines on exact pixel rows and columns. */
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_LINES);
  glVertex2f(130.5f, 130.5f);
  glVertex2f(250.5f, 130.5f);
  glVertex2f(130.5f, 130.5f);
  glVertex2f(130.5f, 150.5f);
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
  glutCreateWindow("lines");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
