/* glCallLists with every name type and glListBase: sixteen lists draw one glyph-like tile
 * each (and move right); each row calls a sequence of them through one index type. */
#include <GL/glut.h>

static GLuint base;

static void build_tiles(void) {
  int k;
  base = glGenLists(16);
  for (k = 0; k < 16; ++k) {
    glNewList(base + k, GL_COMPILE);
    glColor3f((k & 1) ? 1.0f : 0.3f, (k & 2) ? 1.0f : 0.3f, (k & 4) ? 1.0f : 0.3f);
    glRectf(1.0f, 1.0f, 12.0f, 4.0f + k);
    if (k & 8) {
      glColor3f(0.0f, 0.0f, 0.0f);
      glRectf(4.0f, 2.0f, 9.0f, 3.0f + k / 2);
    }
    glTranslatef(14.0f, 0.0f, 0.0f);
    glEndList();
  }
}

static void row(int r) {
  glLoadIdentity();
  glTranslatef(4.0f, 4.0f + 21.0f * r, 0.0f);
}

static void display(void) {
  const GLubyte ub[4] = {0, 5, 10, 15};
  const GLbyte b[4] = {1, 6, 11, 14};
  const GLushort us[4] = {2, 7, 12, 13};
  const GLshort s[4] = {3, 4, 9, 8};
  const GLuint ui[4] = {15, 14, 13, 12};
  const GLint i[4] = {0, 1, 2, 3};
  const GLfloat f[4] = {4.0f, 5.0f, 6.0f, 7.0f};
  const GLubyte two[8] = {0, 8, 0, 9, 0, 10, 0, 11}; /* big-endian pairs */
  const GLubyte three[6] = {0, 0, 12, 0, 0, 3};
  const GLubyte four[8] = {0, 0, 0, 1, 0, 0, 0, 14};
  const GLubyte shifted[3] = {0, 1, 2};
  int r = 0;
  glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glListBase(base);
  row(r++);
  glCallLists(4, GL_UNSIGNED_BYTE, ub);
  row(r++);
  glCallLists(4, GL_BYTE, b);
  row(r++);
  glCallLists(4, GL_UNSIGNED_SHORT, us);
  row(r++);
  glCallLists(4, GL_SHORT, s);
  row(r++);
  glCallLists(4, GL_UNSIGNED_INT, ui);
  row(r++);
  glCallLists(4, GL_INT, i);
  row(r++);
  glCallLists(4, GL_FLOAT, f);
  row(r++);
  glCallLists(4, GL_2_BYTES, two);
  row(r++);
  glCallLists(2, GL_3_BYTES, three);
  row(r++);
  glCallLists(2, GL_4_BYTES, four);
  /* A different base: the same names now pick later lists; names outside the range do
   * nothing. */
  glListBase(base + 10);
  row(r++);
  glCallLists(3, GL_UNSIGNED_BYTE, shifted);
  glListBase(base + 14);
  row(r++);
  glCallLists(3, GL_UNSIGNED_BYTE, shifted);
  glListBase(0);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(256, 256);
  glutCreateWindow("glCallLists");
  build_tiles();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
