/* A directional light on three spheres of different tessellation, smooth and flat shaded,
 * with ambient, diffuse and specular terms and the global ambient light. */
#include <GL/glu.h>
#include <GL/glut.h>

static GLUquadric* quadric;

static void display(void) {
  const GLfloat direction[4] = {-1.0f, 1.0f, 1.0f, 0.0f};
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat dim[4] = {0.1f, 0.1f, 0.15f, 1.0f};
  const GLfloat red[4] = {0.8f, 0.1f, 0.1f, 1.0f};
  const GLfloat global_ambient[4] = {0.05f, 0.05f, 0.05f, 1.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);
  glLightfv(GL_LIGHT0, GL_POSITION, direction);
  glLightfv(GL_LIGHT0, GL_AMBIENT, dim);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
  glTranslatef(0.0f, 0.0f, -6.0f);
  glShadeModel(GL_SMOOTH);
  glPushMatrix();
  glTranslatef(-1.6f, 0.6f, 0.0f);
  gluSphere(quadric, 0.75, 32, 24);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.0f, 0.6f, 0.0f);
  gluSphere(quadric, 0.75, 10, 8);
  glPopMatrix();
  glShadeModel(GL_FLAT);
  glPushMatrix();
  glTranslatef(1.6f, 0.6f, 0.0f);
  gluSphere(quadric, 0.75, 16, 12);
  glPopMatrix();
  glShadeModel(GL_SMOOTH);
  /* A lit floor made of many quads facing up. */
  glBegin(GL_QUADS);
  {
    int i, j;
    for (j = 0; j < 8; ++j)
      for (i = 0; i < 16; ++i) {
        float x = -3.2f + 0.4f * i, z = -2.0f + 0.4f * j;
        glNormal3f(0.0f, 1.0f, 0.0f);
        glVertex3f(x, -0.8f, z);
        glVertex3f(x, -0.8f, z + 0.4f);
        glVertex3f(x + 0.4f, -0.8f, z + 0.4f);
        glVertex3f(x + 0.4f, -0.8f, z);
      }
  }
  glEnd();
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
  glutCreateWindow("directional light");
  quadric = gluNewQuadric();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
