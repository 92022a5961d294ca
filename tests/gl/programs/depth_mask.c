/* glDepthMask: opaque bars drawn with depth writes, then a bar with writes off (it is hidden
 * where nearer geometry lies, yet it hides nothing drawn later), then a bar behind it. */
#include <GL/glut.h>

static void bar(float x0, float x1, float z, float r, float g, float b) {
  glColor3f(r, g, b);
  glBegin(GL_QUADS);
  glVertex3f(x0, -0.9f, z);
  glVertex3f(x1, -0.9f, z);
  glVertex3f(x1, 0.9f, z);
  glVertex3f(x0, 0.9f, z);
  glEnd();
}

static void display(void) {
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  bar(-0.9f, -0.5f, -0.5f, 1.0f, 0.0f, 0.0f);
  glDepthMask(GL_FALSE);
  glBegin(GL_QUADS); /* a horizontal band at middle depth, not written to depth */
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex3f(-1.0f, -0.3f, 0.0f);
  glVertex3f(1.0f, -0.3f, 0.0f);
  glVertex3f(1.0f, 0.3f, 0.0f);
  glVertex3f(-1.0f, 0.3f, 0.0f);
  glEnd();
  glDepthMask(GL_TRUE);
  bar(-0.2f, 0.2f, 0.5f, 0.0f, 0.3f, 1.0f); /* behind the band, yet drawn over it */
  bar(0.5f, 0.9f, -0.8f, 1.0f, 1.0f, 0.0f);
  /* Clearing the depth buffer obeys the mask: with writes off the clear leaves it. */
  glDepthMask(GL_FALSE);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDepthMask(GL_TRUE);
  bar(-0.7f, 0.7f, 0.9f, 1.0f, 0.0f, 1.0f); /* far: hidden behind the bars, not the band */
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(256, 256);
  glutCreateWindow("depth mask");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
