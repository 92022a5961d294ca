/* glCopyPixels: overlapping copies of a scene onto itself (every direction), zoomed and
 * mirrored copies, and depth copies that decide, through the depth test, where the raster
 * colour lands. */
#include <GL/glut.h>
#include <stdio.h>

static void scene(void) {
  int i;
  glBegin(GL_TRIANGLES);
  for (i = 0; i < 6; ++i) {
    glColor3f(1.0f, i / 6.0f, 0.2f);
    glVertex3f(3.3f + i * 9.1f, 4.2f, 0.3f - i * 0.1f);
    glColor3f(0.1f, 0.3f + i * 0.1f, 1.0f);
    glVertex3f(12.6f + i * 9.1f, 8.7f, 0.1f);
    glColor3f(0.9f, 0.9f, i / 6.0f);
    glVertex3f(6.4f + i * 8.2f, 30.3f, -0.4f + i * 0.1f);
  }
  glEnd();
}

static void display(void) {
  float depth[4];
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  scene();
  glDisable(GL_DEPTH_TEST);
  /* Overlapping copies: right and up, then left and down over the result. */
  glRasterPos2i(5, 3);
  glCopyPixels(0, 0, 64, 34, GL_COLOR);
  glRasterPos2i(0, 36);
  glCopyPixels(4, 30, 60, 30, GL_COLOR);
  /* Zoomed by 1.5 (edges on quarter pixels) and mirrored. */
  glRasterPos2f(70.25f, 2.25f);
  glPixelZoom(1.5f, 1.5f);
  glCopyPixels(0, 0, 36, 24, GL_COLOR);
  glRasterPos2f(127.75f, 60.25f);
  glPixelZoom(-1.0f, 1.0f);
  glCopyPixels(64, 0, 40, 30, GL_COLOR);
  glRasterPos2f(70.25f, 127.75f);
  glPixelZoom(1.0f, -2.0f);
  glCopyPixels(0, 36, 50, 20, GL_COLOR);
  glPixelZoom(1.0f, 1.0f);
  /* A source partly outside the window copies only its inside. */
  glRasterPos2i(10, 70);
  glCopyPixels(-20, 10, 40, 20, GL_COLOR);
  /* Depth: the scene's depths copied up; the raster colour is written where the copied
   * depth passes GL_LESS against what is there. */
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glColor3f(1.0f, 0.0f, 1.0f);
  glRasterPos3f(30.0f, 92.0f, 0.0f);
  glCopyPixels(0, 0, 60, 32, GL_DEPTH);
  glDepthFunc(GL_ALWAYS);
  glColor3f(0.0f, 1.0f, 0.0f);
  glRasterPos3f(0.0f, 96.0f, 0.0f);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glCopyPixels(30, 92, 20, 20, GL_DEPTH);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_DEPTH_TEST);
  glReadPixels(10, 6, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth[0]);
  glReadPixels(40, 100, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth[1]);
  glReadPixels(5, 100, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth[2]);
  glReadPixels(120, 120, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth[3]);
  printf("depth %.4f %.4f %.4f %.4f\n", depth[0], depth[1], depth[2], depth[3]);
  printf("error %d\n", (int)glGetError());
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(128, 128);
  glutCreateWindow("copypixels");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
