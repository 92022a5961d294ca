/* Flat against smooth shading: the same coloured fan and strip, left flat, right smooth.
 * Flat triangles take the colour of their last vertex (the provoking vertex). */
#include <GL/glut.h>
#include <math.h>

static const double kPi = 3.14159265358979323846;

static void fan_and_strip(void) {
  int i;
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(0.0f, 0.4f);
  for (i = 0; i <= 8; ++i) {
    double a = 2.0 * kPi * i / 8.0;
    glColor3f((float)(i % 3 == 0), (float)(i % 3 == 1), (float)(i % 3 == 2));
    glVertex2d(0.45 * cos(a), 0.4 + 0.45 * sin(a));
  }
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  for (i = 0; i <= 6; ++i) {
    glColor3f(i / 6.0f, 1.0f - i / 6.0f, (float)(i % 2));
    glVertex2f(-0.45f + 0.15f * i, -0.9f + 0.4f * (i % 2));
  }
  glEnd();
}

static void display(void) {
  glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(-0.5f, 0.0f, 0.0f);
  glShadeModel(GL_FLAT);
  fan_and_strip();
  glLoadIdentity();
  glTranslatef(0.5f, 0.0f, 0.0f);
  glShadeModel(GL_SMOOTH);
  fan_and_strip();
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(320, 240);
  glutCreateWindow("flat and smooth");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
