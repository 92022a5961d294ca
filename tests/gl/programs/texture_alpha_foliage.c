/* Alpha-tested foliage, the classic billboard trick: an RGBA leaf texture whose alpha is 0
 * outside the leaf, drawn on crossed quads with GL_ALPHA_TEST (GL_GREATER 0.5) so that
 * depth is written only where the leaf is, over a GL_REPLACE-textured ground with
 * GL_CLAMP_TO_EDGE and a GL_LINEAR_MIPMAP_NEAREST chain. */
#include <GL/glut.h>

static GLuint leaf, ground;

static void make_textures(void) {
  static GLubyte img[32 * 32 * 4];
  int i, j, level, size;
  for (j = 0; j < 32; ++j)
    for (i = 0; i < 32; ++i) {
      GLubyte* p = &img[(j * 32 + i) * 4];
      const float x = (i - 15.5f) / 16.0f, y = (j - 15.5f) / 16.0f;
      const int inside = x * x * 2.2f + (y - 0.1f) * (y - 0.1f) * 1.1f < 0.8f || (x * x < 0.002f);
      p[0] = (GLubyte)(40 + i * 2);
      p[1] = (GLubyte)(120 + j * 3);
      p[2] = (GLubyte)(30);
      p[3] = (GLubyte)(inside ? 255 : 0);
    }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glGenTextures(1, &leaf);
  glBindTexture(GL_TEXTURE_2D, leaf);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenTextures(1, &ground);
  glBindTexture(GL_TEXTURE_2D, ground);
  for (level = 0, size = 32; size >= 1; ++level, size /= 2) {
    for (j = 0; j < size; ++j)
      for (i = 0; i < size; ++i) {
        GLubyte* p = &img[(j * size + i) * 4];
        const int stripe = size >= 4 ? (i * 4 / size) % 2 : 0;
        p[0] = (GLubyte)(stripe ? 150 : 110);
        p[1] = (GLubyte)(stripe ? 110 : 90);
        p[2] = (GLubyte)(60 + level * 20);
        p[3] = 255;
      }
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

static void display(void) {
  int k;
  glClearColor(0.5f, 0.7f, 0.9f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_TEXTURE_2D);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, 1.5, 0.5, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.13, 1.1, 4.07, 0.0, 0.6, 0.0, 0.0, 1.0, 0.0);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBindTexture(GL_TEXTURE_2D, ground);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex3f(-6.03f, 0, 3.01f);
  glTexCoord2f(6, 0);
  glVertex3f(6.03f, 0, 3.01f);
  glTexCoord2f(6, 12);
  glVertex3f(6.03f, 0, -15.01f);
  glTexCoord2f(0, 12);
  glVertex3f(-6.03f, 0, -15.01f);
  glEnd();
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.5f);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glBindTexture(GL_TEXTURE_2D, leaf);
  for (k = 0; k < 5; ++k) {
    const float x = -1.7f + 0.83f * k, z = -0.37f * (k % 3);
    glColor3f(0.8f + 0.04f * k, 1.0f, 0.8f);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex3f(x - 0.51f, 0.01f, z);
    glTexCoord2f(1, 0);
    glVertex3f(x + 0.51f, 0.01f, z);
    glTexCoord2f(1, 1);
    glVertex3f(x + 0.51f, 1.41f, z);
    glTexCoord2f(0, 1);
    glVertex3f(x - 0.51f, 1.41f, z);
    glTexCoord2f(0, 0);
    glVertex3f(x, 0.01f, z - 0.51f);
    glTexCoord2f(1, 0);
    glVertex3f(x, 0.01f, z + 0.51f);
    glTexCoord2f(1, 1);
    glVertex3f(x, 1.41f, z + 0.51f);
    glTexCoord2f(0, 1);
    glVertex3f(x, 1.41f, z - 0.51f);
    glEnd();
  }
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_TEXTURE_2D);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
  glutInitWindowSize(300, 200);
  glutCreateWindow("alpha-tested foliage");
  make_textures();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
