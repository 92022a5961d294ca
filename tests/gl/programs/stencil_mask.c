/* A stencil mask, the classic way: a diamond is drawn into the stencil buffer only (colour
 * writes off), then a lit scene is drawn where the stencil is 1 and a flat backdrop where it
 * is not. The stencil state queries are printed. */
#include <GL/glut.h>
#include <stdio.h>

static void display(void) {
  static const GLfloat light_pos[4] = {1.0f, 1.0f, 1.0f, 0.0f};
  GLint func, ref, mask, bits, pass;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.2, 1.2, -1.2, 1.2, -3.0, 3.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  /* The mask. */
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glBegin(GL_QUADS);
  glVertex2f(0.013f, -0.91f);
  glVertex2f(0.93f, 0.017f);
  glVertex2f(0.013f, 0.93f);
  glVertex2f(-0.91f, 0.017f);
  glEnd();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  /* Outside: stripes. */
  glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
  glBegin(GL_QUADS);
  {
    int k;
    for (k = 0; k < 12; ++k) {
      const float y = -1.2f + 0.2f * k + 0.013f;
      glColor3f(0.2f + 0.05f * k, 0.1f, 0.4f);
      glVertex2f(-1.2f, y);
      glVertex2f(1.2f, y);
      glVertex2f(1.2f, y + 0.1f);
      glVertex2f(-1.2f, y + 0.1f);
    }
  }
  glEnd();
  /* Inside: a lit teapot. */
  glStencilFunc(GL_EQUAL, 1, 0xFF);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
  glutSolidTeapot(0.7);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glGetIntegerv(GL_STENCIL_FUNC, &func);
  glGetIntegerv(GL_STENCIL_REF, &ref);
  glGetIntegerv(GL_STENCIL_VALUE_MASK, &mask);
  glGetIntegerv(GL_STENCIL_BITS, &bits);
  glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &pass);
  printf("func 0x%x ref %d mask 0x%x bits %d pass 0x%x\n", func, ref, mask, bits, pass);
  glDisable(GL_STENCIL_TEST);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL);
  glutInitWindowSize(256, 256);
  glutCreateWindow("stencil mask");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
