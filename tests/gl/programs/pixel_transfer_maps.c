/* The pixel transfer: scale and bias of each component, GL_MAP_COLOR through the colour
 * maps, colour-index images through the index maps, and the transfer on glReadPixels and
 * glCopyPixels. */
#include <GL/glut.h>
#include <stdio.h>

#define W 16
#define H 12

static GLubyte image[H][W][4];
static GLubyte indices[H][W];

static void make_images(void) {
  int i, j;
  for (j = 0; j < H; ++j)
    for (i = 0; i < W; ++i) {
      /* Even values: halving them never meets a tie. */
      image[j][i][0] = (GLubyte)(i * 16);
      image[j][i][1] = (GLubyte)(j * 20);
      image[j][i][2] = (GLubyte)(((i * j) % 8) * 32);
      image[j][i][3] = 254;
      indices[j][i] = (GLubyte)((i + j * 3) % 13);
    }
}

static void display(void) {
  GLfloat ramp[256], inverse[256], palette_r[16], palette_g[16], palette_b[16], palette_a[16];
  GLubyte px[4];
  GLint size;
  int k;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelZoom(3.0f, 3.0f);

  /* As it is. */
  glRasterPos2i(2, 2);
  glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, image);
  /* Scale and bias. */
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_GREEN_BIAS, 0.25f);
  glPixelTransferf(GL_BLUE_SCALE, -1.0f);
  glPixelTransferf(GL_BLUE_BIAS, 1.0f);
  glRasterPos2i(60, 2);
  glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_GREEN_BIAS, 0.0f);
  glPixelTransferf(GL_BLUE_SCALE, 1.0f);
  glPixelTransferf(GL_BLUE_BIAS, 0.0f);

  /* Colour maps: red inverted, green through a 4-step ramp, blue and alpha as they are. */
  for (k = 0; k < 256; ++k) {
    ramp[k] = (GLfloat)(k / 64) / 3.0f;
    inverse[k] = (GLfloat)(255 - k) / 255.0f;
  }
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, inverse);
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 256, ramp);
  for (k = 0; k < 256; ++k)
    ramp[k] = (GLfloat)k / 255.0f;
  glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 256, ramp);
  glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 256, ramp);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glRasterPos2i(2, 44);
  glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);

  /* Colour indices through a 16-entry palette, offset by 2. */
  for (k = 0; k < 16; ++k) {
    palette_r[k] = (GLfloat)(k % 4) / 3.0f;
    palette_g[k] = (GLfloat)(k / 4) / 3.0f;
    palette_b[k] = (GLfloat)((k * 5) % 16) / 15.0f;
    palette_a[k] = 1.0f;
  }
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 16, palette_r);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 16, palette_g);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 16, palette_b);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 16, palette_a);
  glRasterPos2i(60, 44);
  glDrawPixels(W, H, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, indices);
  /* A smaller red map: the indices are masked by its size less one. GL_INDEX_SHIFT and
   * GL_INDEX_OFFSET are left to the unit tests: the reference Mesa ignores them here. */
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, palette_b);
  glRasterPos2i(2, 86);
  glDrawPixels(W, H, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, indices);

  /* glCopyPixels goes through the transfer too: the first image with red zeroed. */
  glPixelTransferf(GL_RED_SCALE, 0.0f);
  glRasterPos2i(60, 86);
  glPixelZoom(1.0f, 1.0f);
  glCopyPixels(2, 2, 48, 36, GL_COLOR);
  glPixelTransferf(GL_RED_SCALE, 1.0f);

  /* And glReadPixels: a bias on what is read. */
  glPixelTransferf(GL_GREEN_BIAS, 0.2f); /* 51 steps: no tie */
  glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  printf("read with bias %d %d %d %d\n", px[0], px[1], px[2], px[3]);
  glPixelTransferf(GL_GREEN_BIAS, 0.0f);
  glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  printf("read %d %d %d %d\n", px[0], px[1], px[2], px[3]);
  glGetIntegerv(GL_PIXEL_MAP_I_TO_R_SIZE, &size);
  printf("I_TO_R size %d\n", size);
  {
    GLfloat back[16];
    GLushort us[16];
    glGetPixelMapfv(GL_PIXEL_MAP_I_TO_B, back);
    glGetPixelMapusv(GL_PIXEL_MAP_I_TO_B, us);
    printf("I_TO_B[5] %.3f %u\n", back[5], (unsigned)us[5]);
  }
  printf("error %d\n", (int)glGetError());
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(128, 128);
  glutCreateWindow("pixel_transfer_maps");
  make_images();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
