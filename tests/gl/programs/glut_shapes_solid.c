/* Every GLUT solid shape (the rhombic dodecahedron from freeglut), lit: sphere, cube, cone, torus,
 * tetrahedron, octahedron, dodecahedron, icosahedron, rhombic dodecahedron and teapot, in a 4x3
 * grid. */
#include <GL/freeglut.h>

static void place(int k) {
  glLoadIdentity();
  glTranslatef(-3.0f + 2.0f * (k % 4), 2.0f - 2.0f * (k / 4), -10.0f);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
}

static void display(void) {
  const GLfloat light[4] = {1.0f, 1.0f, 1.0f, 0.0f};
  int k = 0;
  glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glColor3f(0.8f, 0.3f, 0.3f);
  place(k++);
  glutSolidSphere(0.8, 20, 14);
  glColor3f(0.3f, 0.8f, 0.3f);
  place(k++);
  glutSolidCube(1.1);
  glColor3f(0.3f, 0.3f, 0.8f);
  place(k++);
  glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
  glutSolidCone(0.7, 1.3, 16, 4);
  glColor3f(0.8f, 0.8f, 0.3f);
  place(k++);
  glutSolidTorus(0.25, 0.6, 12, 20);
  glColor3f(0.8f, 0.3f, 0.8f);
  place(k++);
  glScalef(0.7f, 0.7f, 0.7f);
  glutSolidTetrahedron();
  glColor3f(0.3f, 0.8f, 0.8f);
  place(k++);
  glScalef(0.8f, 0.8f, 0.8f);
  glutSolidOctahedron();
  glColor3f(0.9f, 0.6f, 0.3f);
  place(k++);
  glScalef(0.45f, 0.45f, 0.45f);
  glutSolidDodecahedron();
  glColor3f(0.6f, 0.9f, 0.3f);
  place(k++);
  glScalef(0.8f, 0.8f, 0.8f);
  glutSolidIcosahedron();
  glColor3f(0.5f, 0.6f, 0.9f);
  place(k++);
  glScalef(0.7f, 0.7f, 0.7f);
  glutSolidRhombicDodecahedron();
  glColor3f(0.9f, 0.9f, 0.9f);
  place(k++);
  glFrontFace(GL_CW);
  glutSolidTeapot(0.6);
  glFrontFace(GL_CCW);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)w / (double)h, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("GLUT solid shapes");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_NORMALIZE);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
