/* The name stack in selection mode: nested names, glLoadName replacing the top, hit records
 * written whenever the stack changes, the stack's errors, and a selection buffer too small
 * for the hits (glRenderMode returns -1). Outside selection mode the stack commands do
 * nothing. */
#include <GL/glut.h>
#include <stdio.h>

static GLuint buffer[64];

static void square(float x, float y, float z) {
  glBegin(GL_QUADS);
  glVertex3f(x, y, z);
  glVertex3f(x + 40.0f, y, z);
  glVertex3f(x + 40.0f, y + 40.0f, z);
  glVertex3f(x, y + 40.0f, z);
  glEnd();
}

static void print_hits(const char* what, GLint hits) {
  GLint i, k, at = 0;
  printf("%s: %d hits\n", what, (int)hits);
  for (i = 0; i < hits; ++i) {
    GLuint names = buffer[at];
    printf("  names %u, z %.3f .. %.3f:", names, buffer[at + 1] / 4294967295.0,
           buffer[at + 2] / 4294967295.0);
    for (k = 0; k < (GLint)names; ++k)
      printf(" %u", buffer[at + 3 + k]);
    printf("\n");
    at += 3 + (GLint)names;
  }
}

static void scene(void) {
  glInitNames();
  glPushName(10); /* group 10 */
  glPushName(1);
  glColor3f(1.0f, 0.3f, 0.3f);
  square(20.0f, 20.0f, 0.0f);
  glLoadName(2);
  glColor3f(0.3f, 1.0f, 0.3f);
  square(80.0f, 20.0f, -0.5f);
  glPopName();
  glLoadName(20); /* group 20 */
  glPushName(3);
  glPushName(7);
  glColor3f(0.3f, 0.3f, 1.0f);
  square(140.0f, 20.0f, 0.5f);
  glPopName();
  glPopName();
  glPopName();
  /* Drawn with an empty stack: a hit with no names. */
  glColor3f(1.0f, 1.0f, 0.3f);
  square(200.0f, 20.0f, 0.25f);
}

static void display(void) {
  static int printed = 0;
  if (!printed) {
    GLint depth = -1, max_depth = -1, i;
    printed = 1;
    glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &max_depth);
    printf("max name stack depth at least 64: %d\n", max_depth >= 64);
    /* Outside selection mode: ignored, no error. */
    glPushName(5);
    glPopName();
    glPopName();
    glLoadName(3);
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    printf("render mode: depth %d, error 0x%04x\n", (int)depth, glGetError());

    glSelectBuffer(64, buffer);
    glRenderMode(GL_SELECT);
    scene();
    print_hits("whole view", glRenderMode(GL_RENDER));

    /* A buffer too small for every record: -1. */
    glSelectBuffer(10, buffer);
    glRenderMode(GL_SELECT);
    scene();
    printf("small buffer: %d\n", (int)glRenderMode(GL_RENDER));

    /* Errors in selection mode. */
    glSelectBuffer(64, buffer);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPopName();
    printf("pop empty: 0x%04x\n", glGetError());
    glLoadName(4);
    printf("load empty: 0x%04x\n", glGetError());
    for (i = 0; i < max_depth; ++i)
      glPushName((GLuint)i);
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    printf("after %d pushes: depth %d, error 0x%04x\n", (int)max_depth, (int)depth, glGetError());
    glPushName(99);
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    printf("one more: depth %d, error 0x%04x\n", (int)depth, glGetError());
    glBegin(GL_POINTS);
    glPushName(1);
    glEnd();
    printf("inside begin/end: 0x%04x\n", glGetError());
    glSelectBuffer(64, buffer);
    printf("select buffer in select mode: 0x%04x\n", glGetError());
    printf("leaving: %d hits\n", (int)glRenderMode(GL_RENDER));
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    printf("depth after leaving: %d\n", (int)depth);
    depth = glRenderMode(GL_POINTS);
    printf("bad mode: %d, 0x%04x\n", (int)depth, glGetError());
  }
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  scene();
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
  glutInitWindowSize(256, 128);
  glutCreateWindow("select_name_stack");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
