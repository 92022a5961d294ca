/* Scene antialiasing with the accumulation buffer, as in the classic accpersp example:
 * the scene is drawn eight times with the projection jittered by a fraction of a pixel,
 * each pass added with weight 1/8, and the sum returned. */
#include <GL/glut.h>
#include <stdio.h>

#define S 96

/* Sub-pixel offsets that keep the scene's edges off pixel centres. */
static const float jitter[8][2] = {{0.0625f, 0.4375f}, {0.3125f, 0.1875f}, {0.5625f, 0.6875f},
                                   {0.8125f, 0.9375f}, {0.1875f, 0.8125f}, {0.4375f, 0.3125f},
                                   {0.6875f, 0.0625f}, {0.9375f, 0.5625f}};

static void scene(void) {
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.8f, 0.2f);
  glVertex2f(8.13f, 10.27f);
  glVertex2f(80.41f, 22.69f);
  glVertex2f(30.77f, 85.33f);
  glColor3f(0.2f, 0.4f, 1.0f);
  glVertex2f(50.21f, 40.38f);
  glVertex2f(90.17f, 70.91f);
  glVertex2f(40.63f, 91.12f);
  glEnd();
  glColor3f(1.0f, 0.2f, 0.4f);
  glBegin(GL_QUADS);
  glVertex2f(60.37f, 5.21f);
  glVertex2f(88.93f, 12.44f);
  glVertex2f(84.18f, 35.71f);
  glVertex2f(57.62f, 30.09f);
  glEnd();
}

static void display(void) {
  int pass;
  GLint bits;
  GLubyte px[4];
  glClearColor(0.0f, 0.0f, 0.2f, 1.0f); /* whole 8-bit steps: no ties */
  glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_ACCUM_BUFFER_BIT);
  for (pass = 0; pass < 8; ++pass) {
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* A shift of the view by (dx, dy) pixels. */
    glOrtho(-jitter[pass][0], S - jitter[pass][0], -jitter[pass][1], S - jitter[pass][1], -1.0,
            1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    scene();
    glAccum(GL_ACCUM, 1.0f / 8.0f);
  }
  glAccum(GL_RETURN, 1.0f);
  glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
  printf("accumulation bits %s\n", bits >= 16 ? "16 or more" : "fewer than 16");
  glReadPixels(45, 48, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  printf("pixel (45, 48) %d %d %d\n", px[0], px[1], px[2]);
  printf("error %d\n", (int)glGetError());
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_ACCUM);
  glutInitWindowSize(S, S);
  glutCreateWindow("accum_antialias");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
