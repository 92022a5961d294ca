/* Quads, a quad strip and a convex polygon, flat and smooth shaded. */
#include <GL/glut.h>
#include <math.h>

static const double kPi = 3.14159265358979323846;

static void display(void) {
  int i;
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glShadeModel(GL_FLAT);
  glBegin(GL_QUADS);
  for (i = 0; i < 4; ++i) {
    float x = -0.95f + 0.22f * i;
    glColor3f(0.2f + 0.2f * i, 0.8f - 0.2f * i, 0.4f);
    glVertex2f(x, 0.1f);
    glVertex2f(x + 0.18f, 0.12f + 0.05f * i);
    glVertex2f(x + 0.16f, 0.9f);
    glVertex2f(x + 0.02f, 0.8f - 0.1f * i);
  }
  glEnd();
  glShadeModel(GL_SMOOTH);
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= 8; ++i) {
    double a = kPi * i / 8.0;
    glColor3f((float)(i / 8.0), 0.3f, (float)(1.0 - i / 8.0));
    glVertex2d(0.5 + 0.45 * cos(a), 0.2 + 0.45 * sin(a));
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2d(0.5 + 0.25 * cos(a), 0.2 + 0.25 * sin(a));
  }
  glEnd();
  glBegin(GL_POLYGON);
  for (i = 0; i < 9; ++i) {
    double a = 2.0 * kPi * i / 9.0;
    glColor3f((float)(i / 9.0), (float)(0.5 + 0.5 * sin(a)), 0.9f);
    glVertex2d(-0.45 + 0.4 * cos(a), -0.5 + 0.35 * sin(a));
  }
  glEnd();
  glShadeModel(GL_FLAT);
  glBegin(GL_POLYGON);
  glColor3f(1.0f, 0.6f, 0.0f);
  glVertex2f(0.2f, -0.9f);
  glVertex2f(0.9f, -0.85f);
  glVertex2f(0.8f, -0.2f);
  glColor3f(0.0f, 0.0f, 1.0f); /* flat polygons take the first vertex's colour */
  glVertex2f(0.3f, -0.3f);
  glEnd();
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(256, 256);
  glutCreateWindow("quads");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
