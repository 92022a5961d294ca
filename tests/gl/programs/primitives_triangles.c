/* Triangles, a triangle strip and a triangle fan, smooth shaded. */
#include <GL/glut.h>
#include <math.h>

static const double kPi = 3.14159265358979323846;

static void display(void) {
  int i;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glShadeModel(GL_SMOOTH);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(-0.95f, 0.1f);
  glColor3f(0, 1, 0);
  glVertex2f(-0.1f, 0.15f);
  glColor3f(0, 0, 1);
  glVertex2f(-0.5f, 0.9f);
  glColor3f(1, 1, 0);
  glVertex2f(-0.9f, -0.1f);
  glColor3f(0, 1, 1);
  glVertex2f(-0.6f, -0.8f);
  glColor3f(1, 0, 1);
  glVertex2f(-0.2f, -0.3f);
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  for (i = 0; i <= 10; ++i) {
    float x = 0.05f + 0.09f * i;
    glColor3f(i / 10.0f, 0.5f, 1.0f - i / 10.0f);
    glVertex2f(x, 0.9f - 0.03f * i);
    glVertex2f(x, 0.5f + 0.02f * (i % 3));
  }
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 1, 1);
  glVertex2f(0.5f, -0.5f);
  for (i = 0; i <= 12; ++i) {
    double a = 2.0 * kPi * i / 12.0;
    glColor3f((float)(0.5 + 0.5 * cos(a)), (float)(0.5 + 0.5 * sin(a)), 0.3f);
    glVertex2d(0.5 + 0.42 * cos(a), -0.5 + 0.42 * sin(a));
  }
  glEnd();
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(256, 256);
  glutCreateWindow("triangles");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
