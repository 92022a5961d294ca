/* Every depth function: in each of eight cells a sloped quad is drawn over a flat one that
 * sits at the middle depth, with one glDepthFunc. */
#include <GL/glut.h>

static const GLenum kFuncs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                 GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};

static void display(void) {
  int k;
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  for (k = 0; k < 8; ++k) {
    glViewport((k % 4) * 64, (k / 4) * 64 + 32, 64, 64);
    glDepthFunc(GL_LESS);
    glColor3f(0.2f, 0.4f, 1.0f);
    glRectf(-0.8f, -0.8f, 0.8f, 0.8f); /* at depth 0 in NDC: window depth 0.5 */
    glDepthFunc(kFuncs[k]);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.3f, 0.1f);
    glVertex3f(-0.6f, -0.6f, -0.9f);
    glVertex3f(0.6f, -0.6f, 0.9f);
    glColor3f(1.0f, 1.0f, 0.2f);
    glVertex3f(0.6f, 0.6f, 0.9f);
    glVertex3f(-0.6f, 0.6f, -0.9f);
    glEnd();
  }
  /* GL_EQUAL against a surface drawn with the same vertices passes everywhere. */
  glViewport(0, 0, 256, 32);
  glDepthFunc(GL_LESS);
  glColor3f(0.5f, 0.5f, 0.5f);
  glRectf(-0.9f, -0.8f, 0.9f, 0.8f);
  glDepthFunc(GL_EQUAL);
  glColor3f(0.0f, 1.0f, 0.5f);
  glRectf(-0.9f, -0.8f, 0.9f, 0.8f);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(256, 160);
  glutCreateWindow("depth functions");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
