/* A textured ground plane seen in perspective, mipmapped: a checkerboard whose every
 * level has its own tint (so the level chosen shows), with the four mipmap filters side
 * by side, the base level uploaded with glTexImage2D and the others by hand. */
#include <GL/glut.h>

#define SIZE 64

static GLubyte levels[7][SIZE * SIZE * 4];

static void make_levels(void) {
  static const GLubyte tint[7][3] = {{255, 255, 255}, {255, 80, 80},  {80, 255, 80}, {80, 80, 255},
                                     {255, 255, 80},  {255, 80, 255}, {80, 255, 255}};
  int level, size, i, j;
  for (level = 0, size = SIZE; size >= 1; ++level, size /= 2) {
    for (j = 0; j < size; ++j) {
      for (i = 0; i < size; ++i) {
        GLubyte* p = &levels[level][(j * size + i) * 4];
        const int on = ((i * 8 / size) + (j * 8 / size)) % 2 == 0 || size < 8;
        p[0] = (GLubyte)(on ? tint[level][0] : tint[level][0] / 4);
        p[1] = (GLubyte)(on ? tint[level][1] : tint[level][1] / 4);
        p[2] = (GLubyte)(on ? tint[level][2] : tint[level][2] / 4);
        p[3] = 255;
      }
    }
  }
}

static void upload(GLuint name, GLenum min_filter) {
  int level, size;
  glBindTexture(GL_TEXTURE_2D, name);
  for (level = 0, size = SIZE; size >= 1; ++level, size /= 2) {
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 levels[level]);
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)min_filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

static GLuint names[4];
static const GLenum kFilters[4] = {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                   GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};

static void display(void) {
  int k;
  glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  for (k = 0; k < 4; ++k) {
    glViewport((k % 2) * 128, (k / 2) * 128, 128, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -1.0f, -2.0f);
    glBindTexture(GL_TEXTURE_2D, names[k]);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 1.0f, 1.0f);
    glTexCoord2f(0.0f, 0.0f);
    glVertex3f(-8.0f, 0.0f, 0.0f);
    glTexCoord2f(8.0f, 0.0f);
    glVertex3f(8.0f, 0.0f, 0.0f);
    glTexCoord2f(8.0f, 24.0f);
    glVertex3f(8.0f, 0.0f, -48.0f);
    glTexCoord2f(0.0f, 24.0f);
    glVertex3f(-8.0f, 0.0f, -48.0f);
    glEnd();
  }
  glDisable(GL_TEXTURE_2D);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  int k;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
  glutInitWindowSize(256, 256);
  glutCreateWindow("mipmapped plane");
  make_levels();
  glGenTextures(4, names);
  for (k = 0; k < 4; ++k)
    upload(names[k], kFilters[k]);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
