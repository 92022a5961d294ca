/* The texture environment: rows are GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND and
 * GL_ADD; columns are textures of the six base formats (alpha, luminance, luminance-alpha,
 * intensity, RGB, RGBA), each a 4 x 4 pattern drawn magnified with GL_NEAREST over quads
 * with smoothly shaded colours, blended over a checker so that alpha shows. No edge
 * lies on a pixel centre, where a texture coordinate would be exactly 1. */
#include <GL/glut.h>

static const GLenum kModes[5] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD};
static const GLenum kFormats[6] = {GL_ALPHA,     GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                   GL_INTENSITY, GL_RGB,       GL_RGBA};
static GLuint names[6];

static void make_textures(void) {
  GLubyte texels[16 * 4];
  int k, i;
  for (i = 0; i < 16; ++i) {
    texels[i * 4 + 0] = (GLubyte)(i * 16 + 15);
    texels[i * 4 + 1] = (GLubyte)(255 - i * 12);
    texels[i * 4 + 2] = (GLubyte)((i % 4) * 80);
    texels[i * 4 + 3] = (GLubyte)((i / 4) * 70 + 30);
  }
  glGenTextures(6, names);
  for (k = 0; k < 6; ++k) {
    glBindTexture(GL_TEXTURE_2D, names[k]);
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)kFormats[k], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
}

static void display(void) {
  static const GLfloat env_color[4] = {0.2f, 0.9f, 0.4f, 0.6f};
  int row, col, i, j;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 6, 0, 5, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  /* A checker behind, to show alpha. */
  glBegin(GL_QUADS);
  for (j = 0; j < 20; ++j) {
    for (i = 0; i < 24; ++i) {
      const float c = (i + j) % 2 ? 0.35f : 0.15f;
      glColor3f(c, c, c);
      glVertex2f(i * 0.25f, j * 0.25f);
      glVertex2f(i * 0.25f + 0.25f, j * 0.25f);
      glVertex2f(i * 0.25f + 0.25f, j * 0.25f + 0.25f);
      glVertex2f(i * 0.25f, j * 0.25f + 0.25f);
    }
  }
  glEnd();
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_TEXTURE_2D);
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
  for (row = 0; row < 5; ++row) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)kModes[row]);
    for (col = 0; col < 6; ++col) {
      const float x = col + 0.043f, y = 4 - row + 0.043f;
      glBindTexture(GL_TEXTURE_2D, names[col]);
      glBegin(GL_QUADS);
      glColor4f(1.0f, 0.5f, 0.2f, 1.0f);
      glTexCoord2f(0, 0);
      glVertex2f(x, y);
      glColor4f(0.3f, 0.6f, 1.0f, 0.8f);
      glTexCoord2f(1, 0);
      glVertex2f(x + 0.911f, y);
      glColor4f(0.9f, 0.9f, 0.9f, 0.5f);
      glTexCoord2f(1, 1);
      glVertex2f(x + 0.911f, y + 0.911f);
      glColor4f(0.5f, 1.0f, 0.3f, 0.9f);
      glTexCoord2f(0, 1);
      glVertex2f(x, y + 0.911f);
      glEnd();
    }
  }
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_BLEND);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA);
  glutInitWindowSize(300, 250);
  glutCreateWindow("texture environment");
  make_textures();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
