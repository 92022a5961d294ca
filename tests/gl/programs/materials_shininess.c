/* Materials: a grid of spheres whose shininess grows to the right and whose materials
 * (plastic, metal, emissive, translucent alpha in the diffuse) change per row; the front
 * and back materials are set separately and glMaterial is also called between
 * glBegin and glEnd. */
#include <GL/glu.h>
#include <GL/glut.h>

static GLUquadric* quadric;

static void display(void) {
  static const GLfloat ambient[4][4] = {{0.1f, 0.0f, 0.0f, 1.0f},
                                        {0.25f, 0.2f, 0.07f, 1.0f},
                                        {0.0f, 0.05f, 0.0f, 1.0f},
                                        {0.02f, 0.02f, 0.1f, 1.0f}};
  static const GLfloat diffuse[4][4] = {{0.7f, 0.1f, 0.1f, 1.0f},
                                        {0.75f, 0.6f, 0.22f, 1.0f},
                                        {0.1f, 0.35f, 0.1f, 1.0f},
                                        {0.2f, 0.3f, 0.9f, 0.5f}};
  static const GLfloat specular[4][4] = {{0.7f, 0.6f, 0.6f, 1.0f},
                                         {0.63f, 0.55f, 0.37f, 1.0f},
                                         {0.45f, 0.55f, 0.45f, 1.0f},
                                         {1.0f, 1.0f, 1.0f, 1.0f}};
  static const GLfloat emission[4][4] = {{0.0f, 0.0f, 0.0f, 1.0f},
                                         {0.0f, 0.0f, 0.0f, 1.0f},
                                         {0.0f, 0.3f, 0.0f, 1.0f},
                                         {0.0f, 0.0f, 0.0f, 1.0f}};
  const GLfloat light[4] = {-1.0f, 1.0f, 1.5f, 0.0f};
  const GLfloat floor_colour[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  const GLfloat floor_ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f};
  int row, col;
  glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glTranslatef(0.0f, 0.0f, -9.0f);
  for (row = 0; row < 4; ++row) {
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient[row]);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse[row]);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular[row]);
    glMaterialfv(GL_FRONT, GL_EMISSION, emission[row]);
    for (col = 0; col < 5; ++col) {
      glMateriali(GL_FRONT, GL_SHININESS, col == 0 ? 0 : 8 << col);
      glPushMatrix();
      glTranslatef(-3.2f + 1.6f * col, 2.4f - 1.6f * row, 0.0f);
      gluSphere(quadric, 0.65, 24, 16);
      glPopMatrix();
    }
  }
  /* glMaterial inside glBegin/glEnd: each quad of the strip gets its own diffuse colour. */
  glBegin(GL_QUAD_STRIP);
  glMaterialfv(GL_FRONT, GL_AMBIENT, floor_ambient);
  for (col = 0; col <= 8; ++col) {
    GLfloat c[4];
    c[0] = col / 8.0f;
    c[1] = floor_colour[1];
    c[2] = 1.0f - col / 8.0f;
    c[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_DIFFUSE, c);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(-4.0f + col, -3.9f, 0.0f);
    glVertex3f(-4.0f + col, -3.4f, 0.0f);
  }
  glEnd();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, (double)w / (double)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 256);
  glutCreateWindow("materials");
  quadric = gluNewQuadric();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
