/* Hidden-line drawing with glPolygonOffset: a lit, filled mesh pushed back by the offset and
 * its wireframe drawn over it, next to the same mesh without the offset (stitching). */
#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>

static void surface(void) {
  int i, j;
  for (j = 0; j < 12; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 12; ++i) {
      const double x = -1.0 + i / 6.0, z0 = -1.0 + j / 6.0, z1 = -1.0 + (j + 1) / 6.0;
      glNormal3d(-0.6 * cos(2.0 * x) * cos(z0), 1.0, 0.3 * sin(2.0 * x) * sin(z0));
      glVertex3d(x, 0.3 * sin(2.0 * x) * cos(z0), z0);
      glNormal3d(-0.6 * cos(2.0 * x) * cos(z1), 1.0, 0.3 * sin(2.0 * x) * sin(z1));
      glVertex3d(x, 0.3 * sin(2.0 * x) * cos(z1), z1);
    }
    glEnd();
  }
}

static void draw(int with_offset) {
  glEnable(GL_LIGHTING);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  if (with_offset) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
  }
  surface();
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_LIGHTING);
  glColor3f(0.0f, 0.0f, 0.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  surface();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

static void display(void) {
  const GLfloat light[4] = {0.3f, 1.0f, 0.5f, 0.0f};
  const GLfloat colour[4] = {0.9f, 0.8f, 0.5f, 1.0f};
  glClearColor(0.4f, 0.5f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, colour);
  gluLookAt(0.0, 1.6, 2.4, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glViewport(0, 0, 160, 160);
  draw(1);
  glViewport(160, 0, 160, 160);
  draw(0);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  (void)w;
  (void)h;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 160);
  glutCreateWindow("polygon offset");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
