/* The light model: an infinite against a local viewer (top row) and, on a dark green
 * material, the single against the separate specular colour (bottom row). */
#include <GL/glu.h>
#include <GL/glut.h>

static GLUquadric* quadric;

static void spheres_row(float y) {
  int i;
  for (i = 0; i < 3; ++i) {
    glPushMatrix();
    glTranslatef(-1.2f + 1.2f * i, y, 0.0f);
    gluSphere(quadric, 0.5, 28, 20);
    glPopMatrix();
  }
}

static void display(void) {
  const GLfloat light[4] = {0.0f, 2.0f, 4.0f, 1.0f};
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat green[4] = {0.1f, 0.5f, 0.2f, 1.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
  glTranslatef(0.0f, 0.0f, -4.5f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
  glViewport(0, 120, 160, 120);
  spheres_row(0.0f);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glViewport(160, 120, 160, 120);
  spheres_row(0.0f);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  glViewport(0, 0, 160, 120);
  spheres_row(0.0f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glViewport(160, 0, 160, 120);
  spheres_row(0.0f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  (void)w;
  (void)h;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, 4.0 / 3.0, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("local viewer and separate specular");
  quadric = gluNewQuadric();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
