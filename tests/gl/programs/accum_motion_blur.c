/* Motion blur with the accumulation buffer: a moving square and a turning bar drawn in
 * twelve steps, the accumulated trail faded by GL_MULT and each new frame added by
 * GL_ACCUM; then GL_ADD, GL_LOAD and a scissored GL_RETURN through a colour mask. */
#include <GL/glut.h>
#include <stdio.h>

#define S 112

static void frame(int step) {
  float x = 10.3f + step * 6.1f;
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 0.8f, 0.2f); /* whole 8-bit steps: no ties */
  glRectf(x, 20.2f, x + 14.6f, 36.7f);
  glPushMatrix();
  glTranslatef(56.2f, 76.3f, 0.0f);
  glRotatef(step * 7.5f, 0.0f, 0.0f, 1.0f);
  glColor3f(0.2f, 0.6f, 1.0f);
  glRectf(-30.1f, -3.3f, 30.2f, 3.4f);
  glPopMatrix();
}

static void display(void) {
  int step;
  GLubyte px[4];
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, S, 0.0, S, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  frame(0);
  glAccum(GL_LOAD, 1.0f);
  for (step = 1; step < 12; ++step) {
    frame(step);
    glAccum(GL_MULT, 0.75f);
    glAccum(GL_ACCUM, 0.25f);
  }
  glAccum(GL_RETURN, 1.0f);
  glReadPixels(70, 28, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  printf("trail (70, 28) %d %d %d\n", px[0], px[1], px[2]);
  /* The lower half darkened, returned through a scissor box and a mask (GL leaves sums
   * outside [-1, 1] undefined, so none is made). */
  glAccum(GL_ADD, -0.125f);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, S, 44);
  glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
  glAccum(GL_RETURN, 1.5f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_SCISSOR_TEST);
  glReadPixels(70, 28, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  printf("tinted (70, 28) %d %d %d\n", px[0], px[1], px[2]);
  printf("error %d\n", (int)glGetError());
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_ACCUM);
  glutInitWindowSize(S, S);
  glutCreateWindow("accum_motion_blur");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
