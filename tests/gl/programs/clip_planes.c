/* User clip planes: a sphere cut by one plane, a box cut by two, and a plane that turns with
 * GLUT_ELAPSED_TIME; the planes are given under different modelview matrices. */
#include <GL/glu.h>
#include <GL/glut.h>

static GLUquadric* quadric;

static void display(void) {
  const double t = glutGet(GLUT_ELAPSED_TIME) / 1000.0;
  const GLdouble cut_x[4] = {1.0, 0.0, 0.0, 0.2};
  const GLdouble cut_y[4] = {0.0, -1.0, 0.0, 0.3};
  const GLdouble cut_diag[4] = {1.0, 1.0, 0.0, 0.0};
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glPushMatrix();
  glTranslatef(-1.7f, 0.0f, 0.0f);
  glClipPlane(GL_CLIP_PLANE0, cut_x);
  glEnable(GL_CLIP_PLANE0);
  glColor3f(0.9f, 0.4f, 0.2f);
  gluSphere(quadric, 0.8, 24, 16);
  glDisable(GL_CLIP_PLANE0);
  glPopMatrix();
  glPushMatrix();
  glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
  glClipPlane(GL_CLIP_PLANE1, cut_x);
  glClipPlane(GL_CLIP_PLANE2, cut_y);
  glEnable(GL_CLIP_PLANE1);
  glEnable(GL_CLIP_PLANE2);
  glColor3f(0.2f, 0.8f, 0.4f);
  glutSolidCube(1.3);
  glDisable(GL_CLIP_PLANE1);
  glDisable(GL_CLIP_PLANE2);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.7f, 0.0f, 0.0f);
  glRotated(40.0 * t + 10.0, 0.0, 0.0, 1.0);
  glClipPlane(GL_CLIP_PLANE5, cut_diag);
  glEnable(GL_CLIP_PLANE5);
  glRotatef(70.0f, 1.0f, 0.0f, 0.0f);
  glColor3f(0.3f, 0.5f, 1.0f);
  gluCylinder(quadric, 0.7, 0.7, 1.0, 24, 4);
  glDisable(GL_CLIP_PLANE5);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (double)w / (double)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

static void idle(void) {
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("clip planes");
  quadric = gluNewQuadric();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
