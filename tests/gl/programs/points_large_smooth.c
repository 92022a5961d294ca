/* Large points, square (sizes 1 to 10, even and odd) and round (GL_POINT_SMOOTH with
 * blending), at pixel centres and between them. */
#include <GL/glut.h>

static void display(void) {
  int k;
  glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  for (k = 1; k <= 10; ++k) {
    glPointSize((GLfloat)k);
    glBegin(GL_POINTS);
    glColor3f(1.0f, 0.1f * k, 0.2f);
    glVertex2f(20.0f * k + 0.5f, 230.5f);
    glColor3f(0.2f, 1.0f, 0.1f * k);
    glVertex2f(20.0f * k, 200.0f);
    glColor3f(0.1f * k, 0.4f, 1.0f);
    glVertex2f(20.0f * k + 0.3f, 170.7f);
    glEnd();
  }
  glEnable(GL_POINT_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glHint(GL_POINT_SMOOTH_HINT, GL_NICEST);
  for (k = 1; k <= 10; ++k) {
    glPointSize(1.5f * k);
    glBegin(GL_POINTS);
    glColor3f(1.0f, 1.0f, 0.3f);
    glVertex2f(22.0f * k, 120.0f);
    glColor4f(0.3f, 1.0f, 1.0f, 0.6f);
    glVertex2f(22.0f * k + 0.4f, 70.25f);
    glEnd();
  }
  glDisable(GL_BLEND);
  glDisable(GL_POINT_SMOOTH);
  glPointSize(1.0f);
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
  glutInitWindowSize(256, 256);
  glutCreateWindow("large and smooth points");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
