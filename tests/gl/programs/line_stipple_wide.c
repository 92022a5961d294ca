/* Line stipple patterns and repeat factors, on separate lines, strips and loops (the pattern
 * restarts with each segment of GL_LINES, runs on along a strip), and wide lines 1 to 7. */
#include <GL/glut.h>
#include <math.h>

static const double kPi = 3.14159265358979323846;

static void display(void) {
  static const GLushort patterns[4] = {0x0F0F, 0xAAAA, 0x1C47, 0xFF00};
  int k;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LINE_STIPPLE);
  for (k = 0; k < 8; ++k) {
    glLineStipple(1 + k / 4, patterns[k % 4]);
    glColor3f(1.0f, 0.3f + 0.1f * k, 0.2f);
    glBegin(GL_LINES);
    glVertex2f(10.0f, 250.0f - 10.0f * k);
    glVertex2f(150.0f, 250.0f - 10.0f * k);
    glVertex2f(160.0f, 250.0f - 10.0f * k);
    glVertex2f(250.0f, 245.0f - 10.0f * k);
    glEnd();
  }
  glLineStipple(3, 0x5F5F);
  glColor3f(0.3f, 1.0f, 0.3f);
  glBegin(GL_LINE_STRIP);
  for (k = 0; k <= 20; ++k)
    glVertex2d(10.0 + 12.0 * k, 150.0 + 20.0 * sin(k * 0.6));
  glEnd();
  glLineStipple(2, 0x3333);
  glColor3f(0.3f, 0.6f, 1.0f);
  glBegin(GL_LINE_LOOP);
  for (k = 0; k < 6; ++k)
    glVertex2d(200.0 + 40.0 * cos(2.0 * kPi * k / 6.0), 80.0 + 40.0 * sin(2.0 * kPi * k / 6.0));
  glEnd();
  glDisable(GL_LINE_STIPPLE);
  for (k = 1; k <= 7; ++k) {
    glLineWidth((GLfloat)k);
    glColor3f(0.6f + 0.05f * k, 0.6f, 1.0f - 0.1f * k);
    glBegin(GL_LINES);
    glVertex2f(10.0f + 20.0f * k, 20.0f);
    glVertex2f(20.0f + 20.0f * k, 110.0f); /* steep: widened horizontally */
    glVertex2f(10.0f, 8.0f + 3.0f * k);
    glVertex2f(150.0f, 5.0f + 2.0f * k); /* shallow: widened vertically */
    glEnd();
  }
  glLineWidth(4.0f);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(1, 0xF0F0);
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_LINES);
  glVertex2f(170.0f, 20.0f);
  glVertex2f(250.0f, 30.0f);
  glEnd();
  glDisable(GL_LINE_STIPPLE);
  glLineWidth(1.0f);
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
  glutCreateWindow("line stipple and width");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
