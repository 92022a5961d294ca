/* Two-sided lighting: an open tube seen from above, gold outside and blue inside, with
 * GL_LIGHT_MODEL_TWO_SIDE on the right and off on the left. */
#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>

static const double kPi = 3.14159265358979323846;

static void tube(void) {
  int i;
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= 24; ++i) {
    double a = 2.0 * kPi * i / 24.0;
    glNormal3d(cos(a), 0.0, sin(a));
    glVertex3d(0.6 * cos(a), -0.8, 0.6 * sin(a));
    glVertex3d(0.6 * cos(a), 0.8, 0.6 * sin(a));
  }
  glEnd();
}

static void display(void) {
  const GLfloat light[4] = {0.5f, 1.0f, 1.0f, 0.0f};
  const GLfloat gold[4] = {0.9f, 0.7f, 0.2f, 1.0f};
  const GLfloat blue[4] = {0.2f, 0.4f, 1.0f, 1.0f};
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, blue);
  glTranslatef(0.0f, 0.0f, -5.0f);
  glRotatef(50.0f, 1.0f, 0.0f, 0.0f);
  glPushMatrix();
  glTranslatef(-0.9f, 0.0f, 0.0f);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  tube();
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.9f, 0.0f, 0.0f);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  tube();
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

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("two-sided lighting");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
