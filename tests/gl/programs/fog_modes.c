/* Fog: a row of columns receding into the distance under linear, exponential and squared
 * exponential fog in three viewports, with GL_FOG_HINT nicest and fastest, lit and unlit. */
#include <GL/glu.h>
#include <GL/glut.h>

static void columns(void) {
  int k;
  for (k = 0; k < 8; ++k) {
    glPushMatrix();
    glTranslatef(k % 2 ? 0.6f : -0.6f, 0.0f, -2.0f - 1.5f * k);
    glColor3f(0.9f, 0.3f + 0.08f * k, 0.2f);
    glScalef(0.4f, 2.0f, 0.4f);
    glutSolidCube(1.0);
    glPopMatrix();
  }
  glColor3f(0.3f, 0.6f, 0.3f);
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 1.0f, 0.0f);
  glVertex3f(-3.0f, -1.0f, 0.0f);
  glVertex3f(3.0f, -1.0f, 0.0f);
  glVertex3f(3.0f, -1.0f, -16.0f);
  glVertex3f(-3.0f, -1.0f, -16.0f);
  glEnd();
}

static void display(void) {
  const GLfloat fog_colour[4] = {0.6f, 0.65f, 0.7f, 1.0f};
  glClearColor(0.6f, 0.65f, 0.7f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_FOG);
  glFogfv(GL_FOG_COLOR, fog_colour);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, -0.3f, 0.0f);

  glViewport(0, 0, 128, 240);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 2.0f);
  glFogf(GL_FOG_END, 14.0f);
  glHint(GL_FOG_HINT, GL_NICEST);
  columns();

  glViewport(128, 0, 128, 240);
  glFogi(GL_FOG_MODE, GL_EXP);
  glFogf(GL_FOG_DENSITY, 0.15f);
  glHint(GL_FOG_HINT, GL_FASTEST);
  columns();

  glViewport(256, 0, 128, 240);
  glFogi(GL_FOG_MODE, GL_EXP2);
  glFogf(GL_FOG_DENSITY, 0.12f);
  glHint(GL_FOG_HINT, GL_DONT_CARE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  columns();
  glDisable(GL_COLOR_MATERIAL);
  glDisable(GL_LIGHTING);
  glDisable(GL_FOG);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  (void)w;
  (void)h;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, 128.0 / 240.0, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(384, 240);
  glutCreateWindow("fog");
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
