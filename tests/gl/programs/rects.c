/* glRect in every argument type and vector form, including reversed corners. */
#include <GL/glut.h>

static void display(void) {
  const GLshort sv[2][2] = {{10, 10}, {60, 60}};
  const GLint iv[2][2] = {{70, 10}, {120, 60}};
  const GLfloat fv[2][2] = {{130.5f, 10.25f}, {180.75f, 60.5f}};
  const GLdouble dv[2][2] = {{190.0, 10.0}, {245.0, 60.0}};
  glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 0.0f, 0.0f);
  glRects(10, 80, 60, 130);
  glColor3f(0.0f, 1.0f, 0.0f);
  glRecti(70, 80, 120, 130);
  glColor3f(0.0f, 0.0f, 1.0f);
  glRectf(130.3f, 80.6f, 180.2f, 130.9f);
  glColor3f(1.0f, 1.0f, 0.0f);
  glRectd(245.0, 130.0, 190.0, 80.0); /* corners given the other way round */
  glColor3f(1.0f, 0.5f, 0.0f);
  glRectsv(sv[0], sv[1]);
  glColor3f(0.0f, 1.0f, 1.0f);
  glRectiv(iv[0], iv[1]);
  glColor3f(1.0f, 0.0f, 1.0f);
  glRectfv(fv[0], fv[1]);
  glColor3f(1.0f, 1.0f, 1.0f);
  glRectdv(dv[0], dv[1]);
  /* Rectangles under a rotation: glRect goes through the modelview matrix. */
  glPushMatrix();
  glTranslatef(128.0f, 190.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  glColor3f(0.6f, 0.6f, 0.6f);
  glRectf(-60.0f, -20.0f, 60.0f, 20.0f);
  glColor3f(0.9f, 0.2f, 0.3f);
  glRectf(-10.0f, -40.0f, 10.0f, 40.0f);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(256, 256);
  glutCreateWindow("rects");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
