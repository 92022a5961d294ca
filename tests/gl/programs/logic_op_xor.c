/* Logic operations: rubber-band style XOR rectangles (drawn twice to erase), XOR over a
 * colour ramp, and a strip of the other fifteen operations over the same background. */
#include <GL/glut.h>

static const GLenum kOps[16] = {GL_CLEAR,         GL_AND,         GL_AND_REVERSE, GL_COPY,
                                GL_AND_INVERTED,  GL_NOOP,        GL_XOR,         GL_OR,
                                GL_NOR,           GL_EQUIV,       GL_INVERT,      GL_OR_REVERSE,
                                GL_COPY_INVERTED, GL_OR_INVERTED, GL_NAND,        GL_SET};
static int frame_count = 0;

static void display(void) {
  int k;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_COLOR_LOGIC_OP);
  glBegin(GL_QUADS);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(0.0f, 0.0f);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(256.0f, 0.0f);
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex2f(256.0f, 256.0f);
  glColor3f(0.0f, 1.0f, 1.0f);
  glVertex2f(0.0f, 256.0f);
  glEnd();
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_XOR);
  glColor3f(1.0f, 1.0f, 1.0f);
  for (k = 0; k < 5; ++k)
    glRecti(20 + 12 * k, 100 + 8 * k, 140 + 12 * k, 220 - 4 * k);
  /* A rectangle drawn twice with XOR vanishes; the moving one stays. */
  glRecti(150, 150, 240, 240);
  glRecti(150, 150, 240, 240);
  glRecti(160 + 5 * frame_count, 160, 200 + 5 * frame_count, 200);
  for (k = 0; k < 16; ++k) {
    glLogicOp(kOps[k]);
    glColor3ub(200, 90, 30);
    glRecti(16 * k, 10, 16 * k + 14, 80);
  }
  glDisable(GL_COLOR_LOGIC_OP);
  glutSwapBuffers();
  ++frame_count;
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
}

static void idle(void) {
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(256, 256);
  glutCreateWindow("logic op");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
