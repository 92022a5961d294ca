/* The same wire-and-solid scene under glFrustum, glOrtho and gluPerspective, side by side
 * in three viewports. */
#include <GL/glu.h>
#include <GL/glut.h>

static int width = 384, height = 128;

static void box(float x, float z, float r, float g, float b) {
  glPushMatrix();
  glTranslatef(x, 0.0f, z);
  glColor3f(r, g, b);
  glBegin(GL_QUADS);
  glVertex3f(-0.5f, -0.5f, 0.5f);
  glVertex3f(0.5f, -0.5f, 0.5f);
  glVertex3f(0.5f, 0.5f, 0.5f);
  glVertex3f(-0.5f, 0.5f, 0.5f);
  glColor3f(r * 0.6f, g * 0.6f, b * 0.6f);
  glVertex3f(0.5f, -0.5f, 0.5f);
  glVertex3f(0.5f, -0.5f, -0.5f);
  glVertex3f(0.5f, 0.5f, -0.5f);
  glVertex3f(0.5f, 0.5f, 0.5f);
  glColor3f(r * 0.8f, g * 0.8f, b * 0.8f);
  glVertex3f(-0.5f, 0.5f, 0.5f);
  glVertex3f(0.5f, 0.5f, 0.5f);
  glVertex3f(0.5f, 0.5f, -0.5f);
  glVertex3f(-0.5f, 0.5f, -0.5f);
  glEnd();
  glPopMatrix();
}

static void scene(void) {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, -0.3f, -6.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
  box(-1.2f, 0.0f, 1.0f, 0.3f, 0.3f);
  box(0.0f, -1.5f, 0.3f, 1.0f, 0.3f);
  box(1.2f, -3.0f, 0.3f, 0.3f, 1.0f);
}

static void display(void) {
  const int w = width / 3;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glViewport(0, 0, w, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1.5, 20.0);
  scene();
  glViewport(w, 0, w, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-2.5, 2.5, -2.5, 2.5, 1.0, 20.0);
  scene();
  glViewport(2 * w, 0, w, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(60.0, 1.0, 1.0, 20.0);
  scene();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  width = w;
  height = h;
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(384, 128);
  glutCreateWindow("projections");
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
