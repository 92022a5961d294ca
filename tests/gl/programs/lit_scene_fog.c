/* A lit scene from display lists, in fog: a tiled floor list, a tree list made of GLU
 * quadrics, a forest of instances that fades into exponential fog, and a positional lamp;
 * the camera walks forward with GLUT_ELAPSED_TIME. */
#include <GL/glu.h>
#include <GL/glut.h>

static GLuint floor_list, tree_list;

static void make_lists(void) {
  GLUquadric* q = gluNewQuadric();
  int i, j;
  floor_list = glGenLists(2);
  tree_list = floor_list + 1;
  glNewList(floor_list, GL_COMPILE);
  glNormal3f(0.0f, 1.0f, 0.0f);
  glBegin(GL_QUADS);
  for (j = 0; j < 20; ++j)
    for (i = 0; i < 20; ++i) {
      const float x = -10.0f + i, z = -20.0f + j;
      glColor3f((i + j) % 2 ? 0.35f : 0.25f, (i + j) % 2 ? 0.55f : 0.45f, 0.25f);
      glVertex3f(x, 0.0f, z);
      glVertex3f(x, 0.0f, z + 1.0f);
      glVertex3f(x + 1.0f, 0.0f, z + 1.0f);
      glVertex3f(x + 1.0f, 0.0f, z);
    }
  glEnd();
  glEndList();
  glNewList(tree_list, GL_COMPILE);
  glPushMatrix();
  glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
  glColor3f(0.45f, 0.3f, 0.15f);
  gluCylinder(q, 0.12, 0.1, 0.8, 8, 1);
  glTranslatef(0.0f, 0.0f, 0.6f);
  glColor3f(0.1f, 0.5f, 0.15f);
  gluCylinder(q, 0.5, 0.0, 1.2, 12, 2);
  glPopMatrix();
  glEndList();
  gluDeleteQuadric(q);
}

static void display(void) {
  const double t = glutGet(GLUT_ELAPSED_TIME) / 1000.0;
  const GLfloat sun[4] = {0.3f, 1.0f, 0.4f, 0.0f};
  const GLfloat lamp[4] = {1.0f, 1.0f, -4.0f, 1.0f};
  const GLfloat lamp_colour[4] = {1.0f, 0.8f, 0.4f, 1.0f};
  const GLfloat fog_colour[4] = {0.7f, 0.75f, 0.8f, 1.0f};
  int i, j;
  glClearColor(0.7f, 0.75f, 0.8f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 1.5, 2.0 - 1.5 * t, 0.0, 0.8, -5.0 - 1.5 * t, 0.0, 1.0, 0.0);
  glLightfv(GL_LIGHT0, GL_POSITION, sun);
  glLightfv(GL_LIGHT1, GL_POSITION, lamp);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, lamp_colour);
  glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.3f);
  glFogi(GL_FOG_MODE, GL_EXP);
  glFogf(GL_FOG_DENSITY, 0.12f);
  glFogfv(GL_FOG_COLOR, fog_colour);
  glCallList(floor_list);
  for (j = 0; j < 6; ++j)
    for (i = 0; i < 5; ++i) {
      glPushMatrix();
      glTranslatef(-4.0f + 2.0f * i + (j % 2), 0.0f, -2.0f - 3.0f * j);
      glCallList(tree_list);
      glPopMatrix();
    }
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, (double)w / (double)h, 0.3, 40.0);
  glMatrixMode(GL_MODELVIEW);
}

static void idle(void) {
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("lit scene in fog");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_FOG);
  glEnable(GL_CULL_FACE);
  make_lists();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
