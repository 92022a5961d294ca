/* Every GLUT wire shape (the rhombic dodecahedron from freeglut), unlit, in a 4x3 grid; the shapes
 * turn with the frame count. */
#include <GL/freeglut.h>

static int frame_count = 0;

static void place(int k) {
  glLoadIdentity();
  glTranslatef(-3.0f + 2.0f * (k % 4), 2.0f - 2.0f * (k / 4), -10.0f);
  glRotatef(25.0f + 15.0f * frame_count, 1.0f, 0.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
}

static void display(void) {
  int k = 0;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glColor3f(1.0f, 0.4f, 0.4f);
  place(k++);
  glutWireSphere(0.8, 16, 10);
  glColor3f(0.4f, 1.0f, 0.4f);
  place(k++);
  glutWireCube(1.1);
  glColor3f(0.5f, 0.5f, 1.0f);
  place(k++);
  glutWireCone(0.7, 1.3, 12, 4);
  glColor3f(1.0f, 1.0f, 0.4f);
  place(k++);
  glutWireTorus(0.25, 0.6, 10, 16);
  glColor3f(1.0f, 0.4f, 1.0f);
  place(k++);
  glScalef(0.7f, 0.7f, 0.7f);
  glutWireTetrahedron();
  glColor3f(0.4f, 1.0f, 1.0f);
  place(k++);
  glScalef(0.8f, 0.8f, 0.8f);
  glutWireOctahedron();
  glColor3f(1.0f, 0.7f, 0.4f);
  place(k++);
  glScalef(0.45f, 0.45f, 0.45f);
  glutWireDodecahedron();
  glColor3f(0.7f, 1.0f, 0.4f);
  place(k++);
  glScalef(0.8f, 0.8f, 0.8f);
  glutWireIcosahedron();
  glColor3f(0.6f, 0.7f, 1.0f);
  place(k++);
  glScalef(0.7f, 0.7f, 0.7f);
  glutWireRhombicDodecahedron();
  glColor3f(1.0f, 1.0f, 1.0f);
  place(k++);
  glutWireTeapot(0.6);
  glutSwapBuffers();
  ++frame_count;
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)w / (double)h, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
}

static void idle(void) {
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(320, 240);
  glutCreateWindow("GLUT wire shapes");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
