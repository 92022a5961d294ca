/* Viewports and glDepthRange: four viewports of one scene; the two on the right draw the
 * far plane of depth into [0.5, 1] and the near one into [0, 0.5] so a later full-window
 * quad at depth 0.5 covers exactly what lies behind it. */
#include <GL/glut.h>

static void scene(void) {
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.2f, 0.2f);
  glVertex3f(-0.9f, -0.9f, -0.9f);
  glVertex3f(0.9f, -0.9f, 0.9f);
  glVertex3f(0.0f, 0.9f, 0.0f);
  glColor3f(0.2f, 0.2f, 1.0f);
  glVertex3f(-0.9f, 0.6f, 0.5f);
  glVertex3f(0.9f, 0.6f, -0.5f);
  glVertex3f(0.0f, -0.8f, 0.0f);
  glEnd();
}

static void display(void) {
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glViewport(0, 128, 128, 128);
  glDepthRange(0.0, 1.0);
  scene();
  glViewport(128, 128, 128, 128);
  glDepthRange(0.5, 1.0);
  scene();
  glViewport(0, 0, 128, 128);
  glDepthRange(1.0, 0.0); /* reversed: the far triangle wins */
  scene();
  glViewport(128, 0, 128, 128);
  glDepthRange(0.0, 0.5);
  scene();
  /* A grey veil at window depth 0.5 over the whole window. */
  glViewport(0, 0, 256, 256);
  glDepthRange(0.5, 0.5);
  glColor3f(0.5f, 0.5f, 0.5f);
  glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
  glDepthRange(0.0, 1.0);
  /* A viewport that reaches outside the window. */
  glViewport(192, 192, 128, 128);
  glDisable(GL_DEPTH_TEST);
  glColor3f(0.0f, 1.0f, 0.0f);
  glBegin(GL_LINE_LOOP);
  glVertex2f(-0.9f, -0.9f);
  glVertex2f(0.9f, -0.9f);
  glVertex2f(0.9f, 0.9f);
  glVertex2f(-0.9f, 0.9f);
  glEnd();
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(256, 256);
  glutCreateWindow("viewports and depth range");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
