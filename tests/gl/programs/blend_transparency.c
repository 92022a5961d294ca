/* Transparency: opaque objects first, then translucent quads back to front with
 * GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA and the depth mask off; alpha from glColor4f and
 * from smooth-shaded vertex alphas. */
#include <GL/glu.h>
#include <GL/glut.h>

static void quad(float x, float y, float z, float s) {
  glBegin(GL_QUADS);
  glVertex3f(x - s, y - s, z);
  glVertex3f(x + s, y - s, z);
  glVertex3f(x + s, y + s, z);
  glVertex3f(x - s, y + s, z);
  glEnd();
}

static void display(void) {
  int k;
  glClearColor(0.9f, 0.9f, 0.9f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glDisable(GL_BLEND);
  glColor3f(0.1f, 0.1f, 0.1f);
  for (k = 0; k < 6; ++k)
    quad(-1.5f + 0.6f * k, 0.0f, -1.0f, 0.12f);
  glColor3f(0.2f, 0.6f, 0.2f);
  quad(0.0f, -0.9f, -0.2f, 0.5f);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glColor4f(1.0f, 0.0f, 0.0f, 0.5f);
  quad(-0.5f, 0.3f, -0.5f, 0.8f);
  glColor4f(0.0f, 0.0f, 1.0f, 0.3f);
  quad(0.3f, 0.0f, 0.0f, 0.8f);
  glColor4f(1.0f, 1.0f, 0.0f, 0.75f);
  quad(0.0f, 0.7f, 0.5f, 0.4f);
  /* Alpha interpolated across a quad: a fade from opaque to clear. */
  glBegin(GL_QUADS);
  glColor4f(0.5f, 0.0f, 0.5f, 1.0f);
  glVertex3f(-1.8f, -1.6f, 0.2f);
  glColor4f(0.5f, 0.0f, 0.5f, 0.0f);
  glVertex3f(1.8f, -1.6f, 0.2f);
  glVertex3f(1.8f, -1.2f, 0.2f);
  glColor4f(0.5f, 0.0f, 0.5f, 1.0f);
  glVertex3f(-1.8f, -1.2f, 0.2f);
  glEnd();
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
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
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("transparency");
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
