/* Contour stripes: a 1D texture with object-linear and eye-linear texture generation
 * (the classic texgen example) on a lit teapot, the stripes from gluBuild1DMipmaps. */
#include <GL/glut.h>

static void make_stripes(void) {
  GLubyte stripes[32 * 3];
  int i;
  for (i = 0; i < 32; ++i) {
    stripes[i * 3 + 0] = (GLubyte)(i < 4 ? 255 : 0);
    stripes[i * 3 + 1] = (GLubyte)(i < 4 ? 40 : 220);
    stripes[i * 3 + 2] = (GLubyte)(i < 4 ? 40 : 90);
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGB, 32, GL_RGB, GL_UNSIGNED_BYTE, stripes);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
}

static void display(void) {
  static const GLfloat plane[4] = {1.5f, 1.5f, 1.5f, 0.0f};
  glClearColor(0.0f, 0.0f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_TEXTURE_1D);
  glEnable(GL_TEXTURE_GEN_S);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, 2.0, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  /* Object linear: the stripes follow the teapot. */
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
  glPushMatrix();
  glTranslatef(-1.3f, 0.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glutSolidTeapot(0.8);
  glPopMatrix();
  /* Eye linear: the stripes stay in the eye's frame. */
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexGenfv(GL_S, GL_EYE_PLANE, plane);
  glPushMatrix();
  glTranslatef(1.3f, 0.0f, 0.0f);
  glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
  glutSolidTeapot(0.8);
  glPopMatrix();
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_1D);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
  glutInitWindowSize(320, 160);
  glutCreateWindow("1D texgen");
  make_stripes();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
