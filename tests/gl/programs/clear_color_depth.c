/* Clearing: glClearColor per frame, glClearDepth at 0.25 and 0.75 under GL_LESS and
 * GL_GREATER, and a scissored partial depth clear. */
#include <GL/glut.h>

static int frame_count = 0;

static void quads_at_depths(void) {
  int k;
  for (k = 0; k < 8; ++k) {
    const float z = -0.875f + 0.25f * k; /* window depths 1/16, 3/16, ..., 15/16 */
    glColor3f(k / 7.0f, 0.5f, 1.0f - k / 7.0f);
    glBegin(GL_QUADS);
    glVertex3f(-1.0f + 0.25f * k, -0.9f, z);
    glVertex3f(-0.75f + 0.25f * k, -0.9f, z);
    glVertex3f(-0.75f + 0.25f * k, 0.9f, z);
    glVertex3f(-1.0f + 0.25f * k, 0.9f, z);
    glEnd();
  }
}

static void display(void) {
  glClearColor(0.1f * (frame_count % 4), 0.2f, 0.3f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 128, 256, 64);
  glClearDepth(0.25);
  glClear(GL_DEPTH_BUFFER_BIT);
  glScissor(0, 64, 256, 64);
  glClearDepth(0.75);
  glClear(GL_DEPTH_BUFFER_BIT);
  glScissor(0, 0, 256, 64);
  glClearDepth(0.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  /* Top band: depth 1. Then 0.25, 0.75 and 0 below it. */
  glViewport(0, 0, 128, 256);
  glDepthFunc(GL_LESS);
  quads_at_depths();
  glViewport(128, 0, 128, 256);
  glDepthFunc(GL_GREATER);
  quads_at_depths();
  glDepthFunc(GL_LESS);
  glutSwapBuffers();
  ++frame_count;
}

static void idle(void) {
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(256, 256);
  glutCreateWindow("clear colour and depth");
  glutDisplayFunc(display);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
