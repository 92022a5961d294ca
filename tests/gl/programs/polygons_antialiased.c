/* Antialiased polygons the classic way: GL_POLYGON_SMOOTH with GL_SRC_ALPHA_SATURATE,
 * GL_ONE, drawn front to back into a buffer cleared to alpha 0. A fan of six coloured
 * triangles (shared edges must leave no seam), a thin rotated quad and a small star,
 * beside the same shapes aliased. */
#include <GL/glut.h>
#include <math.h>

static void shapes(void) {
  int k;
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(0.0f, 0.0f);
  for (k = 0; k <= 6; ++k) {
    const float a = 0.3f + (float)k * 6.2831853f / 6.0f;
    glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.4f);
    glVertex2f(40.0f * cosf(a), 40.0f * sinf(a));
  }
  glEnd();
  glPushMatrix();
  glTranslatef(0.0f, -70.0f, 0.0f);
  glRotatef(17.0f, 0.0f, 0.0f, 1.0f);
  glColor3f(0.9f, 0.8f, 0.2f);
  glRectf(-45.0f, -2.5f, 45.0f, 2.5f);
  glPopMatrix();
  glBegin(GL_TRIANGLES);
  for (k = 0; k < 5; ++k) {
    const float a = (float)k * 6.2831853f / 5.0f, b = a + 0.9f;
    glColor3f(0.3f, 0.6f, 1.0f);
    glVertex2f(0.0f, 75.0f);
    glVertex2f(22.0f * cosf(a), 75.0f + 22.0f * sinf(a));
    glVertex2f(9.0f * cosf(b), 75.0f + 9.0f * sinf(b));
  }
  glEnd();
}

static void display(void) {
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(64.5f, 128.0f, 0.0f);
  shapes();
  glLoadIdentity();
  glTranslatef(192.3f, 128.2f, 0.0f);
  glEnable(GL_POLYGON_SMOOTH);
  glHint(GL_POLYGON_SMOOTH_HINT, GL_NICEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
  shapes();
  glDisable(GL_BLEND);
  glDisable(GL_POLYGON_SMOOTH);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_ALPHA);
  glutInitWindowSize(256, 256);
  glutCreateWindow("antialiased polygons");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
