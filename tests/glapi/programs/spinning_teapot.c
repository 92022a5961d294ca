/* A classic GLUT program: a lit teapot turning on a checker floor; 'w' toggles wire frame.
   Built unchanged against rastrum's GL, GLU and GLUT, it runs headless under
   `rastrum run-gl` and its frames are written as PNG files. */
#include <GL/glut.h>

static int wire_frame = 0;
static float angle = 0.0f;

static void floor_tiles(void) {
  int i, j;
  glDisable(GL_LIGHTING);
  glBegin(GL_QUADS);
  for (i = -4; i < 4; ++i) {
    for (j = -4; j < 4; ++j) {
      const float shade = ((i + j) & 1) ? 0.85f : 0.35f;
      glColor3f(shade, shade, shade * 0.9f);
      glVertex3f((float)i * 0.5f, -0.6f, (float)j * 0.5f);
      glVertex3f((float)i * 0.5f, -0.6f, (float)(j + 1) * 0.5f);
      glVertex3f((float)(i + 1) * 0.5f, -0.6f, (float)(j + 1) * 0.5f);
      glVertex3f((float)(i + 1) * 0.5f, -0.6f, (float)j * 0.5f);
    }
  }
  glEnd();
  glEnable(GL_LIGHTING);
}

static void display(void) {
  static const GLfloat light_position[] = {2.0f, 3.0f, 2.0f, 1.0f};
  static const GLfloat brass[] = {0.78f, 0.57f, 0.11f, 1.0f};
  static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  gluLookAt(0.0, 1.2, 3.6, 0.0, -0.1, 0.0, 0.0, 1.0, 0.0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  floor_tiles();
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, brass);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
  glPushMatrix();
  glRotatef(angle, 0.0f, 1.0f, 0.0f);
  if (wire_frame)
    glutWireTeapot(0.7);
  else
    glutSolidTeapot(0.7);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)width / (double)(height > 0 ? height : 1), 0.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'w') wire_frame = !wire_frame;
  glutPostRedisplay();
}

/* The angle follows GLUT's clock, so a run's frames do not depend on the machine's speed. */
static void idle(void) {
  angle = 0.06f * (float)glutGet(GLUT_ELAPSED_TIME);
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("spinning teapot");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);
  glClearColor(0.12f, 0.16f, 0.24f, 1.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
