/* glDrawPixels at several zooms, negative ones included (the image mirrored), from
 * glWindowPos and glRasterPos, in several formats, with blending and the scissor test. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <stddef.h>

#define W 9
#define H 7

static GLubyte image[H][W][4];
static GLfloat lum[H][W];

static void make_images(void) {
  int i, j;
  for (j = 0; j < H; ++j)
    for (i = 0; i < W; ++i) {
      image[j][i][0] = (GLubyte)(i * 28);
      image[j][i][1] = (GLubyte)(j * 40);
      image[j][i][2] = (GLubyte)(((i + j) % 2) * 200 + 30);
      image[j][i][3] = (GLubyte)(255 - i * 20);
      lum[j][i] = (GLfloat)((i * 7 + j * 11) % 16) / 15.0f;
    }
}

static void display(void) {
  glClearColor(0.1f, 0.1f, 0.25f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  /* Integer raster positions and zooms of fifths: the zoomed pixels' edges never fall on
   * pixel centres. */
  glWindowPos2f(4.0f, 4.0f);
  glPixelZoom(1.0f, 1.0f);
  glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glWindowPos2f(20.0f, 4.0f);
  glPixelZoom(2.2f, 2.2f);
  glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glWindowPos2f(84.0f, 5.0f);
  glPixelZoom(-1.4f, 3.0f);
  glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glWindowPos2i(91, 60);
  glPixelZoom(4.0f, -2.6f);
  glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glWindowPos2s(30, 70);
  glPixelZoom(0.6f, 0.4f);
  glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glWindowPos2d(71.0, 120.0);
  glPixelZoom(-3.0f, -3.0f);
  glDrawPixels(W, H, GL_LUMINANCE, GL_FLOAT, lum);
  /* From glRasterPos in a window-sized projection, partly off the left edge. */
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRasterPos2f(2.0f, 90.0f);
  glBitmap(0, 0, 0.0f, 0.0f, -10.0f, 0.0f, NULL); /* moves the raster position off-window */
  glPixelZoom(2.0f, 2.0f);
  glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, image);
  /* Blended, and scissored. */
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glRasterPos2f(100.0f, 90.0f);
  glPixelZoom(1.8f, 3.2f);
  glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glDisable(GL_BLEND);
  glEnable(GL_SCISSOR_TEST);
  glScissor(40, 100, 20, 12);
  glRasterPos2f(36.0f, 96.0f);
  glPixelZoom(3.0f, 3.0f);
  glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glDisable(GL_SCISSOR_TEST);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(128, 128);
  glutCreateWindow("drawpixels_zoom");
  make_images();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
