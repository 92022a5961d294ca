/* Environment mapping with GL_SPHERE_MAP texture generation: a lit teapot and a sphere
 * reflect a procedural sky-and-ground map, one with GL_MODULATE, one with GL_DECAL. */
#include <GL/glut.h>

#define N 64

static void make_map(void) {
  static GLubyte map[N * N * 3];
  int i, j;
  for (j = 0; j < N; ++j) {
    for (i = 0; i < N; ++i) {
      GLubyte* p = &map[(j * N + i) * 3];
      const float dx = (i - N / 2 + 0.5f) / (N / 2), dy = (j - N / 2 + 0.5f) / (N / 2);
      const int band = ((int)((dx * dx + dy * dy) * 6.0f)) % 2;
      p[0] = (GLubyte)(j > N / 2 ? 90 + band * 40 : 140 + band * 60);
      p[1] = (GLubyte)(j > N / 2 ? 150 + band * 50 : 100 + band * 30);
      p[2] = (GLubyte)(j > N / 2 ? 240 : 60 + band * 40);
    }
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, N, N, 0, GL_RGB, GL_UNSIGNED_BYTE, map);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

static void display(void) {
  static const GLfloat light_pos[4] = {1.0f, 1.0f, 2.0f, 0.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glEnable(GL_TEXTURE_2D);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, 2.0, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glPushMatrix();
  glTranslatef(-1.2f, 0.0f, 0.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glutSolidTeapot(0.8);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.3f, 0.0f, 0.0f);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glutSolidSphere(0.9, 32, 24);
  glPopMatrix();
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_TEXTURE_2D);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
  glutInitWindowSize(320, 160);
  glutCreateWindow("sphere map");
  make_map();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
