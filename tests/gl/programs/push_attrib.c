/* glPushAttrib and glPopAttrib: state changed inside a push (colour, lighting, depth, line
 * width, polygon mode, enable bits, blending, scissor, viewport) is restored by the pop, so
 * every right-hand cell must match the left-hand reference drawn before any change. */
#include <GL/glut.h>

static void cell(void) {
  glBegin(GL_TRIANGLES);
  glVertex2f(-0.8f, -0.8f);
  glVertex2f(0.8f, -0.8f);
  glVertex2f(0.0f, 0.8f);
  glEnd();
  glBegin(GL_LINES);
  glVertex2f(-0.9f, 0.9f);
  glVertex2f(0.9f, 0.7f);
  glEnd();
}

static void display(void) {
  int k;
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(0.9f, 0.5f, 0.2f);
  glLineWidth(1.0f);
  for (k = 0; k < 4; ++k) {
    glViewport(0, 64 * k, 64, 64);
    cell();
  }
  glPushAttrib(GL_CURRENT_BIT | GL_LINE_BIT | GL_POLYGON_BIT);
  glColor3f(0.0f, 1.0f, 0.0f);
  glLineWidth(5.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glViewport(64, 0, 64, 64);
  cell(); /* the changed state, for contrast */
  glPopAttrib();
  glViewport(128, 0, 64, 64);
  cell();
  glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 1, 1);
  glPushAttrib(GL_VIEWPORT_BIT | GL_SCISSOR_BIT);
  glScissor(64, 64, 32, 64);
  glViewport(64, 64, 64, 64);
  cell();
  glPopAttrib();
  glPopAttrib();
  glViewport(128, 64, 64, 64);
  cell();
  /* Lighting state pushed and popped: the lit cell must not leak lighting. */
  glPushAttrib(GL_LIGHTING_BIT | GL_ENABLE_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glShadeModel(GL_FLAT);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glViewport(64, 128, 64, 64);
  cell();
  glPopAttrib();
  glViewport(128, 128, 64, 64);
  cell();
  /* Client attributes: vertex array state restored by glPopClientAttrib. */
  {
    static const GLfloat tri[6] = {-0.8f, -0.8f, 0.8f, -0.8f, 0.0f, 0.8f};
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, tri);
    glViewport(64, 192, 64, 64);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glPopClientAttrib();
    glViewport(128, 192, 64, 64);
    if (!glIsEnabled(GL_VERTEX_ARRAY)) cell();
  }
  /* Depth state: a pushed depth function and mask. */
  glViewport(192, 0, 64, 256);
  glPushAttrib(GL_DEPTH_BUFFER_BIT);
  glDepthFunc(GL_NEVER);
  glPopAttrib();
  {
    GLint func = 0;
    glGetIntegerv(GL_DEPTH_FUNC, &func);
    glColor3f(func == GL_LESS ? 0.2f : 1.0f, func == GL_LESS ? 0.9f : 0.0f, 0.2f);
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
  }
  glViewport(0, 0, 256, 256);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(256, 256);
  glutCreateWindow("push and pop attributes");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
