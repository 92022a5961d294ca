/* gluBuild2DMipmaps from an image whose sizes are not powers of two (100 x 60, scaled by
 * GLU to 128 x 64), on a plane seen in perspective with GL_LINEAR_MIPMAP_LINEAR, and each
 * level shown flat with GL_NEAREST; the level sizes GL reports are printed. Also the
 * texture matrix: the flat quads are drawn with a scaled and rotated texture matrix. */
#include <GL/glut.h>
#include <stdio.h>

static GLuint texture;

static void make_texture(void) {
  static GLubyte image[60][100][3];
  int i, j, level;
  for (j = 0; j < 60; ++j) {
    for (i = 0; i < 100; ++i) {
      image[j][i][0] = (GLubyte)((i / 10 + j / 10) % 2 ? 230 : 40);
      image[j][i][1] = (GLubyte)(i * 255 / 99);
      image[j][i][2] = (GLubyte)(j * 255 / 59);
    }
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  if (gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 100, 60, GL_RGB, GL_UNSIGNED_BYTE, image) != 0) {
    printf("gluBuild2DMipmaps failed\n");
  }
  for (level = 0; level < 8; ++level) {
    GLint w = 0, h = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT, &h);
    printf("level %d: %d x %d\n", level, w, h);
  }
}

static void display(void) {
  int level;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  /* Each level flat: base and max level select it, nearest filtering. */
  glViewport(0, 0, 256, 64);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 8, 0, 2, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  for (level = 0; level < 8; ++level) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, level);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, level);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2f(level + 0.05f, 0.05f);
    glTexCoord2f(1, 0);
    glVertex2f(level + 0.95f, 0.05f);
    glTexCoord2f(1, 1);
    glVertex2f(level + 0.95f, 0.95f);
    glTexCoord2f(0, 1);
    glVertex2f(level + 0.05f, 0.95f);
    glEnd();
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1000);
  /* The texture matrix rotates and repeats the base level. */
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.5f, 0.5f, 0.0f);
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  glScalef(2.0f, 2.0f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(0.05f, 1.05f);
  glTexCoord2f(1, 0);
  glVertex2f(3.95f, 1.05f);
  glTexCoord2f(1, 1);
  glVertex2f(3.95f, 1.95f);
  glTexCoord2f(0, 1);
  glVertex2f(0.05f, 1.95f);
  glEnd();
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  /* Trilinear filtering in perspective. */
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glViewport(0, 64, 256, 192);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, 256.0 / 192.0, 0.5, 50.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0, 1.2, 2.5, 0, 0, -4, 0, 1, 0);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex3f(-3, 0, 2);
  glTexCoord2f(4, 0);
  glVertex3f(3, 0, 2);
  glTexCoord2f(4, 12);
  glVertex3f(3, 0, -20);
  glTexCoord2f(0, 12);
  glVertex3f(-3, 0, -20);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA);
  glutInitWindowSize(256, 256);
  glutCreateWindow("GLU mipmaps");
  make_texture();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
