/* A plain C99 program against GL/gl.h and GL/rastrum.h: draws a red triangle on blue and
   checks a pixel inside and one outside. Exit status 0 when both are right. */
#include <GL/gl.h>
#include <GL/rastrum.h>

#include <stdio.h>

static int pixel_is(const unsigned char* buffer, int width, int i, int j, unsigned char r,
                    unsigned char g, unsigned char b) {
  const unsigned char* p = buffer + ((long)j * width + i) * 4;
  return p[0] == r && p[1] == g && p[2] == b && p[3] == 255;
}

int main(void) {
  RastrumContext* context = rastrumCreateContext(64, 48);
  const unsigned char* buffer;
  int width = 0, height = 0;
  if (context == NULL || !rastrumMakeCurrent(context)) {
    fprintf(stderr, "no context\n");
    return 1;
  }
  glViewport(0, 0, 64, 48);
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor3ub(255, 0, 0);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glVertex2f(-1.0f, 1.0f);
  glEnd();
  glFinish();
  if (glGetError() != GL_NO_ERROR) {
    fprintf(stderr, "GL error\n");
    return 1;
  }
  buffer = rastrumGetColorBuffer(context, &width, &height);
  if (buffer == NULL || width != 64 || height != 48) {
    fprintf(stderr, "no colour buffer\n");
    return 1;
  }
  /* Pixel (2, 2) is near the bottom-left corner, inside; (61, 45) is outside. */
  if (!pixel_is(buffer, width, 2, 2, 255, 0, 0) || !pixel_is(buffer, width, 61, 45, 0, 0, 255)) {
    fprintf(stderr, "wrong pixels\n");
    return 1;
  }
  rastrumMakeCurrent(NULL);
  rastrumDestroyContext(context);
  printf("c api ok\n");
  return 0;
}
