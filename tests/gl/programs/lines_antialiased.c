/* Antialiased lines: GL_LINE_SMOOTH with source-alpha blending, a fan of thin and wide lines
 * next to the same fan aliased. */
#include <GL/glut.h>
#include <math.h>

static const double kPi = 3.14159265358979323846;

static void fan(float cx, float cy, float width) {
  int k;
  glLineWidth(width);
  glBegin(GL_LINES);
  for (k = 0; k < 16; ++k) {
    const double a = kPi * k / 16.0;
    glColor3f(1.0f, 0.5f + 0.03f * k, 0.3f);
    glVertex2d(cx + 10.0 * cos(a), cy + 10.0 * sin(a));
    glVertex2d(cx + 60.0 * cos(a), cy + 60.0 * sin(a));
  }
  glEnd();
}

static void display(void) {
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  fan(64.0f, 130.0f, 1.0f);
  fan(64.0f, 10.0f, 3.0f);
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
  fan(192.0f, 130.0f, 1.0f);
  fan(192.0f, 10.0f, 3.0f);
  glDisable(GL_BLEND);
  glDisable(GL_LINE_SMOOTH);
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
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA);
  glutInitWindowSize(256, 200);
  glutCreateWindow("antialiased lines");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
