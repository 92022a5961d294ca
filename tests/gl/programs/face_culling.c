/* Face culling: the same pair of triangles (one counter-clockwise, one clockwise) with no
 * culling, culling back faces, culling front faces, and culling back faces with
 * glFrontFace(GL_CW). Front-and-back culling leaves its cell empty but lines still show. */
#include <GL/glut.h>

static void pair(void) {
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.5f, 0.0f); /* counter-clockwise */
  glVertex2f(-0.9f, -0.8f);
  glVertex2f(-0.1f, -0.8f);
  glVertex2f(-0.5f, 0.8f);
  glColor3f(0.0f, 0.7f, 1.0f); /* clockwise */
  glVertex2f(0.1f, -0.8f);
  glVertex2f(0.5f, 0.8f);
  glVertex2f(0.9f, -0.8f);
  glEnd();
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_LINES);
  glVertex2f(-0.9f, 0.9f);
  glVertex2f(0.9f, 0.9f);
  glEnd();
}

static void display(void) {
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glViewport(0, 128, 128, 128);
  glDisable(GL_CULL_FACE);
  pair();
  glEnable(GL_CULL_FACE);
  glViewport(128, 128, 128, 128);
  glCullFace(GL_BACK);
  pair();
  glViewport(0, 0, 128, 128);
  glCullFace(GL_FRONT);
  pair();
  glViewport(128, 0, 128, 128);
  glCullFace(GL_BACK);
  glFrontFace(GL_CW);
  pair();
  glFrontFace(GL_CCW);
  glViewport(96, 96, 64, 64);
  glCullFace(GL_FRONT_AND_BACK);
  pair();
  glDisable(GL_CULL_FACE);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(256, 256);
  glutCreateWindow("face culling");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
