/* All eight lights at once, each a different colour and position around a white sphere and
 * a floor, positional and directional mixed; the lights circle with the frame count. */
#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>

static const double kPi = 3.14159265358979323846;
static GLUquadric* quadric;
static int frame_count = 0;

static void display(void) {
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  int k, i, j;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
  for (k = 0; k < 8; ++k) {
    const double a = 2.0 * kPi * k / 8.0 + 0.2 * frame_count;
    GLfloat position[4], colour[4];
    position[0] = (float)(2.0 * cos(a));
    position[1] = 0.8f;
    position[2] = (float)(2.0 * sin(a));
    position[3] = (k % 2 == 0) ? 1.0f : 0.0f;
    colour[0] = 0.3f * (float)((k & 1) != 0) + 0.08f;
    colour[1] = 0.3f * (float)((k & 2) != 0) + 0.08f;
    colour[2] = 0.3f * (float)((k & 4) != 0) + 0.08f;
    colour[3] = 1.0f;
    glLightfv(GL_LIGHT0 + k, GL_POSITION, position);
    glLightfv(GL_LIGHT0 + k, GL_DIFFUSE, colour);
    glLightfv(GL_LIGHT0 + k, GL_SPECULAR, colour);
    glLightf(GL_LIGHT0 + k, GL_LINEAR_ATTENUATION, 0.5f);
    glEnable(GL_LIGHT0 + k);
  }
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, white);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
  gluSphere(quadric, 0.9, 36, 24);
  glNormal3f(0.0f, 1.0f, 0.0f);
  for (j = 0; j < 30; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 30; ++i) {
      glVertex3f(-3.0f + 0.2f * i, -0.9f, -3.0f + 0.2f * j);
      glVertex3f(-3.0f + 0.2f * i, -0.9f, -3.0f + 0.2f * (j + 1));
    }
    glEnd();
  }
  glutSwapBuffers();
  ++frame_count;
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, (double)w / (double)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

static void idle(void) {
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("eight lights");
  quadric = gluNewQuadric();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
