/* glVertex, glColor and glNormal in every argument type and vector form: each row of
 * triangles uses one type, and every row must look alike. */
#include <GL/glut.h>

static void row_begin(int row) {
  glLoadIdentity();
  glTranslatef(0.0f, 30.0f * row + 8.0f, 0.0f);
}

static void display(void) {
  const GLbyte bc[3] = {127, 0, 64};
  const GLubyte ubc[4] = {255, 128, 0, 255};
  const GLshort sc[3] = {0, 32767, 16384};
  const GLushort usc[4] = {65535, 65535, 0, 65535};
  const GLint ic[3] = {2147483647, 0, 2147483647};
  const GLuint uic[3] = {0u, 4294967295u, 4294967295u};
  const GLfloat fc[4] = {0.5f, 0.5f, 1.0f, 1.0f};
  const GLdouble dc[3] = {1.0, 0.25, 0.25};
  const GLshort sv[2] = {20, 20};
  const GLint iv[3] = {40, 0, 0};
  const GLfloat fv[4] = {20.0f, 0.0f, 0.0f, 1.0f};
  const GLdouble dv[4] = {40.0, 40.0, 0.0, 2.0}; /* w = 2 halves x and y */
  const GLbyte bn[3] = {0, 0, 127};
  const GLshort snv[3] = {0, 0, 32767};
  int row = 0;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);

  row_begin(row++);
  glBegin(GL_TRIANGLES);
  glColor3b(127, 0, 0);
  glVertex2s(0, 0);
  glColor3bv(bc);
  glVertex2i(20, 0);
  glColor4b(0, 127, 0, 127);
  glVertex2f(10.0f, 20.0f);
  glColor3ub(255, 255, 0);
  glVertex2d(30.0, 0.0);
  glColor3ubv(ubc);
  glVertex2sv(sv);
  glColor4ubv(ubc);
  glVertex2iv(iv);
  glEnd();

  row_begin(row++);
  glBegin(GL_TRIANGLES);
  glColor3s(32767, 0, 0);
  glVertex3s(0, 0, 0);
  glColor3sv(sc);
  glVertex3i(20, 0, 0);
  glColor4s(0, 0, 32767, 32767);
  glVertex3f(10.0f, 20.0f, 0.0f);
  glColor3us(65535, 0, 65535);
  glVertex3d(30.0, 0.0, 0.0);
  glColor3usv(usc);
  glVertex3iv(iv);
  glColor4usv(usc);
  glVertex3fv(fv);
  glEnd();

  row_begin(row++);
  glBegin(GL_TRIANGLES);
  glColor3i(0, 2147483647, 0);
  glVertex4s(0, 0, 0, 1);
  glColor3iv(ic);
  glVertex4i(20, 0, 0, 1);
  glColor4i(2147483647, 2147483647, 2147483647, 2147483647);
  glVertex4f(10.0f, 20.0f, 0.0f, 1.0f);
  glColor3ui(4294967295u, 0u, 0u);
  glVertex4d(60.0, 0.0, 0.0, 2.0);
  glColor3uiv(uic);
  glVertex4fv(fv);
  glColor4ui(0u, 0u, 4294967295u, 4294967295u);
  glVertex4dv(dv);
  glEnd();

  row_begin(row++);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.5f);
  glVertex2fv(fv);
  glColor3fv(fc);
  glVertex2dv(dv);
  glColor4fv(fc);
  glVertex3sv((const GLshort[3]){30, 20, 0});
  glColor3d(0.0, 1.0, 0.5);
  glVertex3dv((const GLdouble[3]){50.0, 0.0, 0.0});
  glColor3dv(dc);
  glVertex4sv((const GLshort[4]){70, 0, 0, 1});
  glColor4d(0.2, 0.9, 0.9, 1.0);
  glVertex4iv((const GLint[4]){60, 20, 0, 1});
  glEnd();

  /* Normals in every type under lighting: each quad must be lit the same. */
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  row_begin(row++);
  glBegin(GL_QUADS);
  glNormal3b(0, 0, 127);
  glVertex2i(0, 0);
  glVertex2i(20, 0);
  glVertex2i(20, 20);
  glVertex2i(0, 20);
  glNormal3bv(bn);
  glVertex2i(30, 0);
  glVertex2i(50, 0);
  glVertex2i(50, 20);
  glVertex2i(30, 20);
  glNormal3s(0, 0, 32767);
  glVertex2i(60, 0);
  glVertex2i(80, 0);
  glVertex2i(80, 20);
  glVertex2i(60, 20);
  glNormal3sv(snv);
  glVertex2i(90, 0);
  glVertex2i(110, 0);
  glVertex2i(110, 20);
  glVertex2i(90, 20);
  glNormal3i(0, 0, 2147483647);
  glVertex2i(120, 0);
  glVertex2i(140, 0);
  glVertex2i(140, 20);
  glVertex2i(120, 20);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex2i(150, 0);
  glVertex2i(170, 0);
  glVertex2i(170, 20);
  glVertex2i(150, 20);
  glNormal3d(0.0, 0.6, 0.8);
  glVertex2i(180, 0);
  glVertex2i(200, 0);
  glVertex2i(200, 20);
  glVertex2i(180, 20);
  glNormal3dv((const GLdouble[3]){0.6, 0.0, 0.8});
  glVertex2i(210, 0);
  glVertex2i(230, 0);
  glVertex2i(230, 20);
  glVertex2i(210, 20);
  glEnd();
  glDisable(GL_LIGHTING);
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
  glutInitWindowSize(256, 160);
  glutCreateWindow("vertex variants");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
