/* gluLookAt: a camera that orbits a grid of coloured columns, one step per frame of
 * GLUT_ELAPSED_TIME, looking slightly down at the centre. */
#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>

static void column(int i, int j) {
  const float h = 0.3f + 0.2f * (float)((i * 3 + j * 5) % 4);
  glColor3f(0.2f + 0.15f * i, 0.2f + 0.15f * j, 0.8f - 0.1f * (i + j));
  glPushMatrix();
  glTranslatef(i - 2.0f, h / 2.0f, j - 2.0f);
  glScalef(0.5f, h, 0.5f);
  glutSolidCube(1.0);
  glColor3f(0.0f, 0.0f, 0.0f);
  glutWireCube(1.0);
  glPopMatrix();
}

static void display(void) {
  const double t = glutGet(GLUT_ELAPSED_TIME) / 1000.0;
  const double angle = 0.4 + t * 0.5;
  int i, j;
  glClearColor(0.6f, 0.7f, 0.9f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(6.0 * cos(angle), 3.5, 6.0 * sin(angle), 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glColor3f(0.3f, 0.5f, 0.3f);
  glBegin(GL_QUADS);
  glVertex3f(-3.0f, 0.0f, -3.0f);
  glVertex3f(-3.0f, 0.0f, 3.0f);
  glVertex3f(3.0f, 0.0f, 3.0f);
  glVertex3f(3.0f, 0.0f, -3.0f);
  glEnd();
  for (j = 0; j < 5; ++j)
    for (i = 0; i < 5; ++i)
      column(i, j);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (double)w / (double)h, 0.5, 50.0);
  glMatrixMode(GL_MODELVIEW);
}

static void idle(void) {
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("look at");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
