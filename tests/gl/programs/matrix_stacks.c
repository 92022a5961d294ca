/* The matrix stacks: glPushMatrix/glPopMatrix on modelview and projection, glLoadMatrix,
 * glMultMatrix in float and double, glTranslate/glRotate/glScale in both types. */
#include <GL/glut.h>

static void square(float r, float g, float b) {
  glColor3f(r, g, b);
  glBegin(GL_QUADS);
  glVertex2f(-0.1f, -0.1f);
  glVertex2f(0.1f, -0.1f);
  glVertex2f(0.1f, 0.1f);
  glVertex2f(-0.1f, 0.1f);
  glEnd();
}

static void display(void) {
  const GLfloat shear[16] = {1, 0, 0, 0, 0.5f, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const GLdouble moved[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.6, -0.6, 0, 1};
  int i;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  /* A ring of squares, each placed from a pushed copy of the same matrix. */
  for (i = 0; i < 8; ++i) {
    glPushMatrix();
    glRotatef(45.0f * i, 0.0f, 0.0f, 1.0f);
    glTranslatef(0.6f, 0.0f, 0.0f);
    glScalef(1.0f - 0.08f * i, 1.0f, 1.0f);
    square(1.0f, i / 8.0f, 0.2f);
    glPopMatrix();
  }
  /* Nested pushes: each level adds a rotation and a smaller scale. */
  glPushMatrix();
  for (i = 0; i < 5; ++i) {
    glPushMatrix();
    glRotated(18.0 * i, 0.0, 0.0, 1.0);
    glScaled(1.5 - 0.25 * i, 1.5 - 0.25 * i, 1.0);
    square(0.2f, 0.3f + 0.15f * i, 1.0f - 0.15f * i);
  }
  for (i = 0; i < 5; ++i)
    glPopMatrix();
  glPopMatrix();
  /* glLoadMatrix and glMultMatrix. */
  glPushMatrix();
  glLoadMatrixd(moved);
  glMultMatrixf(shear);
  square(0.0f, 1.0f, 0.0f);
  glPopMatrix();
  /* The projection stack: a pushed, zoomed projection for one square, then restored. */
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glOrtho(-2.0, 2.0, -2.0, 2.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslated(-1.4, 1.4, 0.0);
  square(1.0f, 1.0f, 1.0f);
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(-0.7f, -0.7f, 0.0f);
  square(0.9f, 0.0f, 0.9f);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(256, 256);
  glutCreateWindow("matrix stacks");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
