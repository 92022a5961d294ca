/* A spinning, lit teapot: a classic GLUT program. Offscreen, the angle follows the fixed
   clock, so frame N always shows the same picture. */
#include <GL/glut.h>

static float angle_degrees = 0.0f;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  gluLookAt(0.0, 1.2, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glRotatef(angle_degrees, 0.0f, 1.0f, 0.0f);
  glutSolidTeapot(1.0);
  glutSwapBuffers();
}

static void reshape(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)width / (double)(height > 0 ? height : 1), 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

static void idle(void) {
  /* 90 degrees a second. */
  angle_degrees = 0.09f * (float)glutGet(GLUT_ELAPSED_TIME);
  glutPostRedisplay();
}

static void init_lighting(void) {
  const GLfloat light_position[] = {3.0f, 4.0f, 5.0f, 0.0f};
  const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat brass_diffuse[] = {0.78f, 0.57f, 0.11f, 1.0f};
  const GLfloat brass_specular[] = {0.99f, 0.94f, 0.81f, 1.0f};
  glClearColor(0.12f, 0.14f, 0.2f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, brass_diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, brass_specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 28.0f);
  glShadeModel(GL_SMOOTH);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("teapot");
  init_lighting();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
