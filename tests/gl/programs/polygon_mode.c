/* glPolygonMode: a ring of front- and back-facing polygons with fronts filled and backs as
 * lines, then fronts as points and backs filled, then both as lines with culling. */
#include <GL/glut.h>
#include <math.h>

static const double kPi = 3.14159265358979323846;

static void ring(void) {
  int k, i;
  for (k = 0; k < 6; ++k) {
    const double cx = 0.55 * cos(2.0 * kPi * k / 6.0), cy = 0.55 * sin(2.0 * kPi * k / 6.0);
    glColor3f(k % 2 ? 1.0f : 0.3f, 0.6f, k % 2 ? 0.2f : 1.0f);
    glBegin(GL_POLYGON);
    for (i = 0; i < 5; ++i) {
      /* Odd polygons wind clockwise: they are back faces. */
      const double a = (k % 2 ? -1.0 : 1.0) * 2.0 * kPi * i / 5.0;
      glVertex2d(cx + 0.3 * cos(a), cy + 0.3 * sin(a));
    }
    glEnd();
  }
}

static void display(void) {
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glPointSize(3.0f);
  glViewport(0, 0, 128, 128);
  glPolygonMode(GL_FRONT, GL_FILL);
  glPolygonMode(GL_BACK, GL_LINE);
  ring();
  glViewport(128, 0, 128, 128);
  glPolygonMode(GL_FRONT, GL_POINT);
  glPolygonMode(GL_BACK, GL_FILL);
  ring();
  glViewport(0, 128, 128, 128);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glEnable(GL_CULL_FACE);
  ring();
  glDisable(GL_CULL_FACE);
  glViewport(128, 128, 128, 128);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glBegin(GL_TRIANGLE_STRIP); /* every triangle of the strip outlined */
  {
    int i;
    for (i = 0; i < 8; ++i) {
      glColor3f(1.0f, i / 8.0f, 0.0f);
      glVertex2f(-0.9f + 0.25f * i, (i % 2) ? 0.5f : -0.5f);
    }
  }
  glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glPointSize(1.0f);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(256, 256);
  glutCreateWindow("polygon mode");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
