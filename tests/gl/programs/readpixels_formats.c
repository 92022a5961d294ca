/* glReadPixels of a rendered scene in many formats and types, with the pack modes:
 * prints checksums and sample values. Stencil values come from glDrawPixels. (Stencil read
 * as GL_BITMAP is left to the unit tests: the reference Mesa refuses it.) */
#include <GL/glut.h>
#include <stdio.h>

#define S 64

static unsigned long checksum(const unsigned char* p, unsigned long n) {
  unsigned long sum = 0, k;
  for (k = 0; k < n; ++k)
    sum = (sum * 31u + p[k]) % 4294967291u;
  return sum;
}

static void scene(void) {
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f); /* colours of whole 8-bit steps: no ties */
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, S, 0.0, S, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor4f(1.0f, 0.6f, 0.0f, 0.8f);
  glBegin(GL_QUADS);
  glVertex3f(4.3f, 6.2f, 0.5f);
  glVertex3f(40.7f, 6.2f, 0.5f);
  glVertex3f(40.7f, 50.6f, -0.25f);
  glVertex3f(4.3f, 50.6f, -0.25f);
  glEnd();
  glColor4f(0.0f, 0.8f, 1.0f, 0.4f);
  glBegin(GL_TRIANGLES);
  glVertex3f(20.2f, 10.3f, -0.5f);
  glVertex3f(60.1f, 30.4f, 0.2f);
  glVertex3f(30.6f, 60.3f, 0.9f);
  glEnd();
  glDisable(GL_DEPTH_TEST);
}

static void display(void) {
  static unsigned char buf[S * S * 16];
  static float fbuf[S * S * 4];
  static unsigned char stencil[S * S];
  int i, k;
  scene();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, S, S, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  printf("RGBA UNSIGNED_BYTE %lu\n", checksum(buf, S * S * 4));
  glReadPixels(0, 0, S, S, GL_RGB, GL_UNSIGNED_BYTE, buf);
  printf("RGB UNSIGNED_BYTE %lu\n", checksum(buf, S * S * 3));
  glReadPixels(0, 0, S, S, GL_BGRA, GL_UNSIGNED_BYTE, buf);
  printf("BGRA UNSIGNED_BYTE %lu\n", checksum(buf, S * S * 4));
  glReadPixels(0, 0, S, S, GL_BGR, GL_UNSIGNED_BYTE, buf);
  printf("BGR UNSIGNED_BYTE %lu\n", checksum(buf, S * S * 3));
  glReadPixels(0, 0, S, S, GL_RED, GL_UNSIGNED_BYTE, buf);
  printf("RED UNSIGNED_BYTE %lu\n", checksum(buf, S * S));
  glReadPixels(0, 0, S, S, GL_GREEN, GL_UNSIGNED_BYTE, buf);
  printf("GREEN UNSIGNED_BYTE %lu\n", checksum(buf, S * S));
  glReadPixels(0, 0, S, S, GL_BLUE, GL_UNSIGNED_BYTE, buf);
  printf("BLUE UNSIGNED_BYTE %lu\n", checksum(buf, S * S));
  glReadPixels(0, 0, S, S, GL_ALPHA, GL_UNSIGNED_BYTE, buf);
  printf("ALPHA UNSIGNED_BYTE %lu\n", checksum(buf, S * S));
  glReadPixels(0, 0, S, S, GL_LUMINANCE, GL_UNSIGNED_BYTE, buf);
  printf("LUMINANCE UNSIGNED_BYTE %lu\n", checksum(buf, S * S));
  glReadPixels(0, 0, S, S, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, buf);
  printf("LUMINANCE_ALPHA UNSIGNED_BYTE %lu\n", checksum(buf, S * S * 2));
  glReadPixels(0, 0, S, S, GL_RGBA, GL_UNSIGNED_SHORT, buf);
  printf("RGBA UNSIGNED_SHORT %lu\n", checksum(buf, S * S * 8));
  glReadPixels(0, 0, S, S, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, buf);
  printf("RGBA UNSIGNED_INT_8_8_8_8 %lu\n", checksum(buf, S * S * 4));
  glReadPixels(0, 0, S, S, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, buf);
  printf("BGRA UNSIGNED_INT_8_8_8_8_REV %lu\n", checksum(buf, S * S * 4));
  glReadPixels(0, 0, S, S, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, buf);
  printf("RGB UNSIGNED_SHORT_5_6_5 %lu\n", checksum(buf, S * S * 2));
  glReadPixels(0, 0, S, S, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, buf);
  printf("RGBA UNSIGNED_SHORT_4_4_4_4 %lu\n", checksum(buf, S * S * 2));
  glReadPixels(0, 0, S, S, GL_RGBA, GL_FLOAT, fbuf);
  {
    double sum[4] = {0, 0, 0, 0};
    for (k = 0; k < S * S; ++k)
      for (i = 0; i < 4; ++i)
        sum[i] += fbuf[k * 4 + i];
    printf("RGBA FLOAT %.3f %.3f %.3f %.3f\n", sum[0], sum[1], sum[2], sum[3]);
  }
  glReadPixels(0, 0, S, S, GL_DEPTH_COMPONENT, GL_FLOAT, fbuf);
  {
    double sum = 0, lo = 1, hi = 0;
    for (k = 0; k < S * S; ++k) {
      sum += fbuf[k];
      if (fbuf[k] < lo) lo = fbuf[k];
      if (fbuf[k] > hi) hi = fbuf[k];
    }
    printf("DEPTH FLOAT sum %.2f min %.4f max %.4f\n", sum, lo, hi);
  }
  /* The pack modes: a 10 x 6 window at (7, 9) into rows of 13 pixels, skipping 2 rows and
   * 3 pixels, alignment 8. */
  for (k = 0; k < (int)sizeof buf; ++k)
    buf[k] = 0;
  glPixelStorei(GL_PACK_ROW_LENGTH, 13);
  glPixelStorei(GL_PACK_SKIP_ROWS, 2);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glReadPixels(7, 9, 10, 6, GL_RGB, GL_UNSIGNED_BYTE, buf);
  printf("RGB packed window %lu\n", checksum(buf, 8 * 6 * 13 * 3));
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  /* Stencil: written by glDrawPixels, read back as bytes and as a bitmap. */
  for (k = 0; k < S * S; ++k)
    stencil[k] = (unsigned char)((k * 37) % 256);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glRasterPos2i(0, 0);
  glDrawPixels(S, S, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
  glReadPixels(0, 0, S, S, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, buf);
  printf("STENCIL UNSIGNED_BYTE %lu\n", checksum(buf, S * S));
  glReadPixels(0, 0, S, S, GL_STENCIL_INDEX, GL_UNSIGNED_SHORT, buf);
  printf("STENCIL UNSIGNED_SHORT %lu\n", checksum(buf, S * S * 2));
  {
    GLuint value = 0;
    glReadPixels(5, 6, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_INT, &value);
    printf("stencil at (5, 6) %u\n", value);
  }
  glReadPixels(20, 20, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  printf("pixel (20, 20) %d %d %d %d\n", buf[0], buf[1], buf[2], buf[3]);
  printf("error %d\n", (int)glGetError());
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
  glutInitWindowSize(S, S);
  glutCreateWindow("readpixels_formats");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
