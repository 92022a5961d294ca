/* Positional lights with constant, linear and quadratic attenuation over a finely
 * tessellated floor: three pools of light of different falloff. */
#include <GL/glu.h>
#include <GL/glut.h>

static void floor_grid(void) {
  int i, j;
  glNormal3f(0.0f, 1.0f, 0.0f);
  for (j = 0; j < 40; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 60; ++i) {
      float x = -3.0f + 0.1f * i;
      glVertex3f(x, 0.0f, -2.0f + 0.1f * j);
      glVertex3f(x, 0.0f, -2.0f + 0.1f * (j + 1));
    }
    glEnd();
  }
}

static void display(void) {
  const GLfloat p0[4] = {-2.0f, 0.5f, 0.0f, 1.0f};
  const GLfloat p1[4] = {0.0f, 0.5f, 0.0f, 1.0f};
  const GLfloat p2[4] = {2.0f, 0.5f, 0.0f, 1.0f};
  const GLfloat red[4] = {1.0f, 0.2f, 0.2f, 1.0f};
  const GLfloat green[4] = {0.2f, 1.0f, 0.2f, 1.0f};
  const GLfloat blue[4] = {0.3f, 0.3f, 1.0f, 1.0f};
  const GLfloat grey[4] = {0.9f, 0.9f, 0.9f, 1.0f};
  const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 3.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
  glLightfv(GL_LIGHT0, GL_POSITION, p0);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, red);
  glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.5f);
  glLightfv(GL_LIGHT1, GL_POSITION, p1);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, green);
  glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.2f);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 1.5f);
  glLightfv(GL_LIGHT2, GL_POSITION, p2);
  glLightfv(GL_LIGHT2, GL_DIFFUSE, blue);
  glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, 0.1f);
  glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, 3.0f);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
  floor_grid();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, (double)w / (double)h, 0.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("positional lights");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_LIGHT2);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
