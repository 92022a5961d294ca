/* Spot lights on a tessellated wall: two cutoffs and exponents, and a spot whose direction
 * turns with GLUT_ELAPSED_TIME. */
#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>

static void wall(void) {
  int i, j;
  glNormal3f(0.0f, 0.0f, 1.0f);
  for (j = 0; j < 48; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 64; ++i) {
      float x = -2.0f + 0.0625f * i;
      glVertex3f(x, -1.5f + 0.0625f * j, 0.0f);
      glVertex3f(x, -1.5f + 0.0625f * (j + 1), 0.0f);
    }
    glEnd();
  }
}

static void display(void) {
  const double t = glutGet(GLUT_ELAPSED_TIME) / 1000.0;
  const GLfloat pos0[4] = {-1.0f, 0.5f, 2.0f, 1.0f};
  const GLfloat dir0[3] = {0.0f, 0.0f, -1.0f};
  const GLfloat pos1[4] = {1.0f, 0.5f, 2.0f, 1.0f};
  const GLfloat dir1[3] = {0.0f, -0.2f, -1.0f};
  const GLfloat pos2[4] = {0.0f, -0.8f, 1.5f, 1.0f};
  GLfloat dir2[3];
  const GLfloat yellow[4] = {1.0f, 1.0f, 0.3f, 1.0f};
  const GLfloat cyan[4] = {0.3f, 1.0f, 1.0f, 1.0f};
  const GLfloat magenta[4] = {1.0f, 0.3f, 1.0f, 1.0f};
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  dir2[0] = (float)(0.6 * sin(1.0 + 2.0 * t));
  dir2[1] = 0.0f;
  dir2[2] = -1.0f;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -4.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, pos0);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir0);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 20.0f);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, yellow);
  glLightfv(GL_LIGHT1, GL_POSITION, pos1);
  glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, dir1);
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30.0f);
  glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 20.0f);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, cyan);
  glLightfv(GL_LIGHT2, GL_POSITION, pos2);
  glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, dir2);
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 15.0f);
  glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 5.0f);
  glLightfv(GL_LIGHT2, GL_DIFFUSE, magenta);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, white);
  wall();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, (double)w / (double)h, 0.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

static void idle(void) {
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("spot lights");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_LIGHT2);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
