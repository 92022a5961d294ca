/* Every GLUT shape, solid on the top row of each pair and wire below, lit by one light. */
#include <GL/freeglut.h>

#define COLUMNS 6

static void draw_shape(int index, int wire) {
  switch (index) {
    case 0:
      wire ? glutWireSphere(0.8, 20, 12) : glutSolidSphere(0.8, 20, 12);
      break;
    case 1:
      wire ? glutWireCube(1.2) : glutSolidCube(1.2);
      break;
    case 2:
      wire ? glutWireCone(0.7, 1.4, 16, 4) : glutSolidCone(0.7, 1.4, 16, 4);
      break;
    case 3:
      wire ? glutWireTorus(0.25, 0.6, 12, 24) : glutSolidTorus(0.25, 0.6, 12, 24);
      break;
    case 4:
      wire ? glutWireCylinder(0.6, 1.2, 16, 3) : glutSolidCylinder(0.6, 1.2, 16, 3);
      break;
    case 5:
      wire ? glutWireTeapot(0.6) : glutSolidTeapot(0.6);
      break;
    case 6:
      wire ? glutWireTetrahedron() : glutSolidTetrahedron();
      break;
    case 7:
      wire ? glutWireOctahedron() : glutSolidOctahedron();
      break;
    case 8:
      wire ? glutWireDodecahedron() : glutSolidDodecahedron();
      break;
    case 9:
      wire ? glutWireIcosahedron() : glutSolidIcosahedron();
      break;
    case 10:
      wire ? glutWireRhombicDodecahedron() : glutSolidRhombicDodecahedron();
      break;
    default:
      break;
  }
}

static void display(void) {
  int index, wire;
  const int width = glutGet(GLUT_WINDOW_WIDTH), height = glutGet(GLUT_WINDOW_HEIGHT);
  const int cell_width = width / COLUMNS, cell_height = height / 4;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (index = 0; index < 11; ++index) {
    for (wire = 0; wire < 2; ++wire) {
      const int column = index % COLUMNS, row = 2 * (index / COLUMNS) + wire;
      glViewport(column * cell_width, height - (row + 1) * cell_height, cell_width, cell_height);
      glMatrixMode(GL_PROJECTION);
      glLoadIdentity();
      gluPerspective(30.0, (double)cell_width / cell_height, 1.0, 20.0);
      glMatrixMode(GL_MODELVIEW);
      glLoadIdentity();
      gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
      glRotatef(-25.0f, 1.0f, 0.0f, 0.0f);
      glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
      if (index == 2 || index == 4) {
        glRotatef(-90.0f, 1.0f, 0.0f, 0.0f); /* axis up */
        glTranslatef(0.0f, 0.0f, -0.6f);
      }
      if (wire) {
        glDisable(GL_LIGHTING);
        glColor3f(0.75f, 0.85f, 1.0f);
      } else {
        glEnable(GL_LIGHTING);
      }
      draw_shape(index, wire);
    }
  }
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  const GLfloat light_position[] = {2.0f, 3.0f, 4.0f, 0.0f};
  const GLfloat diffuse[] = {0.85f, 0.55f, 0.35f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(600, 400);
  glutCreateWindow("shapes");
  glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
