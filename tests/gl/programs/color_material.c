/* glColorMaterial: the current colour drives the ambient and diffuse, the diffuse only,
 * the specular, and the emission, one sphere each, in a colour ramp. */
#include <GL/glu.h>
#include <GL/glut.h>

static GLUquadric* quadric;

static void display(void) {
  const GLenum modes[4] = {GL_AMBIENT_AND_DIFFUSE, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION};
  const GLfloat light[4] = {1.0f, 1.0f, 2.0f, 0.0f};
  const GLfloat grey[4] = {0.4f, 0.4f, 0.4f, 1.0f};
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  int k, i;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glTranslatef(0.0f, 0.0f, -8.0f);
  for (k = 0; k < 4; ++k) {
    /* Reset the material so each row starts from the same state. */
    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT, GL_AMBIENT, grey);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_EMISSION, black);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glColorMaterial(GL_FRONT, modes[k]);
    glEnable(GL_COLOR_MATERIAL);
    for (i = 0; i < 4; ++i) {
      glColor3f(i / 3.0f, 0.3f + 0.2f * k, 1.0f - i / 3.0f);
      glPushMatrix();
      glTranslatef(-2.4f + 1.6f * i, 2.4f - 1.6f * k, 0.0f);
      gluSphere(quadric, 0.7, 20, 14);
      glPopMatrix();
    }
  }
  glDisable(GL_COLOR_MATERIAL);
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
  glutInitWindowSize(256, 256);
  glutCreateWindow("colour material");
  quadric = gluNewQuadric();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
