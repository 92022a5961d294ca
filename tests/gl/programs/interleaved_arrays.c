/* glInterleavedArrays in several formats (GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F,
 * GL_C3F_V3F, GL_N3F_V3F, GL_C4F_N3F_V3F, GL_T2F_V3F) and with an explicit stride. Each cell
 * draws a quad as a triangle fan from one interleaved block. */
#include <GL/glut.h>
#include <string.h>

static void cell(int k) {
  glLoadIdentity();
  glTranslatef(-0.75f + 0.5f * (k % 4), 0.5f - 1.0f * (k / 4), 0.0f);
}

static void display(void) {
  static const GLfloat v2f[8] = {-0.2f, -0.3f, 0.2f, -0.3f, 0.2f, 0.3f, -0.2f, 0.3f};
  static const GLfloat v3f[12] = {-0.2f, -0.3f, 0, 0.2f, -0.3f, 0, 0.2f, 0.3f, 0, -0.2f, 0.3f, 0};
  static const GLfloat c3f_v3f[24] = {1, 0, 0, -0.2f, -0.3f, 0, 0, 1, 0, 0.2f,  -0.3f, 0,
                                      0, 0, 1, 0.2f,  0.3f,  0, 1, 1, 1, -0.2f, 0.3f,  0};
  static const GLfloat n3f_v3f[24] = {-0.5f, -0.5f, 0.7f,  -0.2f, -0.3f, 0,     0.5f, -0.5f,
                                      0.7f,  0.2f,  -0.3f, 0,     0.5f,  0.5f,  0.7f, 0.2f,
                                      0.3f,  0,     -0.5f, 0.5f,  0.7f,  -0.2f, 0.3f, 0};
  static const GLfloat c4f_n3f_v3f[40] = {
      1, 0.5f, 0, 1, 0, 0, 1, -0.2f, -0.3f, 0, 0, 0.5f, 1, 1, 0, 0, 1, 0.2f,  -0.3f, 0,
      1, 1,    1, 1, 0, 0, 1, 0.2f,  0.3f,  0, 0, 1,    0, 1, 0, 0, 1, -0.2f, 0.3f,  0};
  static const GLfloat t2f_v3f[20] = {0, 0, -0.2f, -0.3f, 0, 1, 0, 0.2f,  -0.3f, 0,
                                      1, 1, 0.2f,  0.3f,  0, 0, 1, -0.2f, 0.3f,  0};
  /* Explicit stride: each V2F vertex followed by two unused floats. */
  static const GLfloat padded[16] = {-0.2f, -0.3f, 9, 9, 0.2f,  -0.3f, 9, 9,
                                     0.2f,  0.3f,  9, 9, -0.2f, 0.3f,  9, 9};
  static GLubyte c4ub_v2f[4 * 12];
  static GLubyte c4ub_v3f[4 * 16];
  static const GLubyte colours[4][4] = {
      {255, 0, 128, 255}, {0, 255, 128, 255}, {128, 128, 255, 255}, {255, 255, 0, 255}};
  int k;
  for (k = 0; k < 4; ++k) {
    memcpy(c4ub_v2f + 12 * k, colours[k], 4);
    memcpy(c4ub_v2f + 12 * k + 4, v2f + 2 * k, 8);
    memcpy(c4ub_v3f + 16 * k, colours[3 - k], 4);
    memcpy(c4ub_v3f + 16 * k + 4, v3f + 3 * k, 12);
  }
  glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glColor3f(0.8f, 0.8f, 0.8f);
  k = 0;
  cell(k++);
  glInterleavedArrays(GL_V2F, 0, v2f);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  cell(k++);
  glInterleavedArrays(GL_V3F, 0, v3f);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  cell(k++);
  glInterleavedArrays(GL_C4UB_V2F, 0, c4ub_v2f);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  cell(k++);
  glInterleavedArrays(GL_C4UB_V3F, 0, c4ub_v3f);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  cell(k++);
  glInterleavedArrays(GL_C3F_V3F, 0, c3f_v3f);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  cell(k++);
  glInterleavedArrays(GL_N3F_V3F, 0, n3f_v3f);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  glEnable(GL_COLOR_MATERIAL);
  cell(k++);
  glInterleavedArrays(GL_C4F_N3F_V3F, 0, c4f_n3f_v3f);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  glDisable(GL_COLOR_MATERIAL);
  glDisable(GL_LIGHTING);
  glDisableClientState(GL_NORMAL_ARRAY);
  /* Texture coordinates are ignored with texturing off; the stride form last. */
  glColor3f(0.3f, 0.9f, 0.9f);
  glInterleavedArrays(GL_T2F_V3F, 0, t2f_v3f);
  glLoadIdentity();
  glTranslatef(0.55f, -0.35f, 0.0f);
  glScalef(0.5f, 0.5f, 1.0f);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glColor3f(0.9f, 0.4f, 0.9f);
  glInterleavedArrays(GL_V2F, 4 * sizeof(GLfloat), padded);
  glLoadIdentity();
  glTranslatef(0.95f, -0.65f, 0.0f);
  glScalef(0.5f, 0.5f, 1.0f);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  glDisableClientState(GL_VERTEX_ARRAY);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(320, 240);
  glutCreateWindow("interleaved arrays");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
