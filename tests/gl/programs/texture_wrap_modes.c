/* Wrap modes. Columns: GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE and GL_CLAMP_TO_BORDER for s
 * (t takes the next mode), with texture coordinates from -1 to 2, on a 4 x 4 texture over
 * a yellow border colour, filtered GL_NEAREST (bottom row) and GL_LINEAR (top row). The
 * level queries are printed. */
#include <GL/glut.h>
#include <stdio.h>

static const GLenum kWraps[4] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER};
static GLuint names[2];

static void make_textures(void) {
  static const GLfloat border_color[4] = {0.9f, 0.8f, 0.1f, 1.0f};
  GLubyte with_border[6 * 6 * 3], plain[4 * 4 * 3];
  int i, j;
  GLint w, h, b, f;
  for (j = 0; j < 6; ++j) {
    for (i = 0; i < 6; ++i) {
      GLubyte* p = &with_border[(j * 6 + i) * 3];
      const int edge = i == 0 || j == 0 || i == 5 || j == 5;
      p[0] = (GLubyte)(edge ? 40 : 60 * i);
      p[1] = (GLubyte)(edge ? 200 : 50 * j);
      p[2] = (GLubyte)(edge ? 220 : 255 - 40 * (i + j));
    }
  }
  for (j = 0; j < 4; ++j) {
    for (i = 0; i < 4; ++i) {
      GLubyte* p = &plain[(j * 4 + i) * 3];
      p[0] = (GLubyte)(((i + j) % 2) * 200 + 30);
      p[1] = (GLubyte)(i * 60);
      p[2] = (GLubyte)(j * 60);
    }
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glGenTextures(2, names);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, plain);
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border_color);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER, &b);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &f);
  printf("level 0: %d x %d, border %d, internal format 0x%x\n", w, h, b, f);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 6, 6, 1, GL_RGB, GL_UNSIGNED_BYTE, with_border);
}

static void display(void) {
  int k, row;
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 4, 0, 2, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  for (row = 0; row < 2; ++row) {
    const GLint filter = row % 2 ? GL_LINEAR : GL_NEAREST;
    glBindTexture(GL_TEXTURE_2D, names[row / 2]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    for (k = 0; k < 4; ++k) {
      const float x = k + 0.043f, y = row + 0.043f, size = 0.911f;
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)kWraps[k]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)kWraps[(k + row) % 4]);
      glBegin(GL_QUADS);
      glTexCoord2f(-1, -1);
      glVertex2f(x, y);
      glTexCoord2f(2, -1);
      glVertex2f(x + size, y);
      glTexCoord2f(2, 2);
      glVertex2f(x + size, y + size);
      glTexCoord2f(-1, 2);
      glVertex2f(x, y + size);
      glEnd();
    }
  }
  glDisable(GL_TEXTURE_2D);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA);
  glutInitWindowSize(256, 128);
  glutCreateWindow("wrap modes");
  make_textures();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
