/* Texture objects in display lists, over three frames: a cube whose six faces bind six
 * texture objects (RGB, luminance, intensity, luminance-alpha, alpha and RGBA images)
 * inside a display list, drawn lit and rotating; glPushAttrib(GL_TEXTURE_BIT) keeps the
 * environment and binding around a second, decal-textured cube. */
#include <GL/glut.h>

static GLuint names[6], cube;
static int frame;

static void make_textures(void) {
  static const GLenum kFormats[6] = {GL_RGB,   GL_LUMINANCE, GL_INTENSITY, GL_LUMINANCE_ALPHA,
                                     GL_ALPHA, GL_RGBA};
  GLubyte img[16 * 16 * 4];
  int k, i, j;
  glGenTextures(6, names);
  for (k = 0; k < 6; ++k) {
    for (j = 0; j < 16; ++j)
      for (i = 0; i < 16; ++i) {
        GLubyte* p = &img[(j * 16 + i) * 4];
        const int on = ((i / 4) + (j / 4) + k) % 2;
        p[0] = (GLubyte)(on ? 230 : 40 + 30 * k);
        p[1] = (GLubyte)(i * 16);
        p[2] = (GLubyte)(j * 16);
        p[3] = (GLubyte)(on ? 255 : 90);
      }
    glBindTexture(GL_TEXTURE_2D, names[k]);
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)kFormats[k], 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
}

static void face(int k, const float* n, const float* u, const float* v) {
  glBindTexture(GL_TEXTURE_2D, names[k]);
  glBegin(GL_QUADS);
  glNormal3fv(n);
  glTexCoord2f(0, 0);
  glVertex3f(n[0] - u[0] - v[0], n[1] - u[1] - v[1], n[2] - u[2] - v[2]);
  glTexCoord2f(1, 0);
  glVertex3f(n[0] + u[0] - v[0], n[1] + u[1] - v[1], n[2] + u[2] - v[2]);
  glTexCoord2f(1, 1);
  glVertex3f(n[0] + u[0] + v[0], n[1] + u[1] + v[1], n[2] + u[2] + v[2]);
  glTexCoord2f(0, 1);
  glVertex3f(n[0] - u[0] + v[0], n[1] - u[1] + v[1], n[2] - u[2] + v[2]);
  glEnd();
}

static void make_cube(void) {
  static const float n[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  static const float u[6][3] = {{0, 0, -1}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {-1, 0, 0}};
  static const float v[6][3] = {{0, 1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}, {0, 1, 0}, {0, 1, 0}};
  int k;
  cube = glGenLists(1);
  glNewList(cube, GL_COMPILE);
  for (k = 0; k < 6; ++k)
    face(k, n[k], u[k], v[k]);
  glEndList();
}

static void display(void) {
  static const GLfloat light_pos[4] = {0.5f, 1.0f, 1.0f, 0.0f};
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, 2.0, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glTranslatef(0.0f, 0.0f, -7.0f);
  glPushMatrix();
  glTranslatef(-1.6f, 0.0f, 0.0f);
  glRotatef(30.0f + 17.0f * frame, 1.0f, 0.0f, 0.0f);
  glRotatef(40.0f + 23.0f * frame, 0.0f, 1.0f, 0.0f);
  glCallList(cube);
  glPopMatrix();
  glPushAttrib(GL_TEXTURE_BIT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glPushMatrix();
  glTranslatef(1.6f, 0.0f, 0.0f);
  glRotatef(-20.0f - 13.0f * frame, 1.0f, 1.0f, 0.0f);
  glCallList(cube);
  glPopMatrix();
  glPopAttrib();
  glDisable(GL_BLEND);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_LIGHTING);
  glutSwapBuffers();
}

static void idle(void) {
  ++frame;
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
  glutInitWindowSize(320, 160);
  glutCreateWindow("texture objects in lists");
  make_textures();
  make_cube();
  glutDisplayFunc(display);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
