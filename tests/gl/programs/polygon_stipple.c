/* glPolygonStipple: a 32x32 pattern built from rings and a checker, on a rectangle, a fan
 * and a rotated triangle; the pattern stays fixed to the window as shapes move. */
#include <GL/glut.h>

static GLubyte rings[128];
static GLubyte checker[128];
static int frame_count = 0;

static void make_patterns(void) {
  int x, y;
  for (y = 0; y < 32; ++y)
    for (x = 0; x < 32; ++x) {
      const int dx = x - 16, dy = y - 16;
      const int bit = 7 - (x % 8);
      if (((dx * dx + dy * dy) / 24) % 2 == 0) rings[y * 4 + x / 8] |= (GLubyte)(1 << bit);
      if (((x / 4) + (y / 4)) % 2 == 0) checker[y * 4 + x / 8] |= (GLubyte)(1 << bit);
    }
}

static void display(void) {
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(0.3f, 0.3f, 0.3f);
  glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
  glEnable(GL_POLYGON_STIPPLE);
  glPolygonStipple(rings);
  glColor3f(1.0f, 0.5f, 0.0f);
  glRectf(-0.9f + 0.02f * frame_count, -0.9f, 0.0f, 0.0f);
  glPolygonStipple(checker);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(0.0f, 0.8f, 1.0f);
  glVertex2f(0.5f, 0.5f);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(0.1f, 0.1f);
  glVertex2f(0.9f, 0.1f);
  glVertex2f(0.9f, 0.9f);
  glVertex2f(0.1f, 0.9f);
  glVertex2f(0.1f, 0.1f);
  glEnd();
  glPolygonStipple(rings);
  glPushMatrix();
  glRotatef(20.0f + 5.0f * frame_count, 0.0f, 0.0f, 1.0f);
  glColor3f(0.2f, 1.0f, 0.3f);
  glBegin(GL_TRIANGLES);
  glVertex2f(-0.8f, 0.1f);
  glVertex2f(-0.1f, 0.3f);
  glVertex2f(-0.5f, 0.9f);
  glEnd();
  glPopMatrix();
  glDisable(GL_POLYGON_STIPPLE);
  glColor3f(1.0f, 1.0f, 0.0f);
  glRectf(0.1f, -0.9f, 0.9f, -0.1f);
  glutSwapBuffers();
  ++frame_count;
}

static void idle(void) {
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(256, 256);
  glutCreateWindow("polygon stipple");
  make_patterns();
  glutDisplayFunc(display);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
