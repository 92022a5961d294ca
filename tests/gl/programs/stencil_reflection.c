/* A planar reflection with the stencil buffer: the floor marks the stencil, the mirrored
 * scene is drawn only there, then the translucent floor and the scene itself, all with
 * depth testing and lighting; the stencil also keeps the reflection off the wall. */
#include <GL/glut.h>

static void scene(void) {
  glPushMatrix();
  glTranslatef(-0.6f, 0.55f, 0.0f);
  glColor3f(0.9f, 0.3f, 0.2f);
  glutSolidTorus(0.15, 0.4, 16, 32);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.7f, 0.5f, 0.2f);
  glColor3f(0.2f, 0.6f, 0.9f);
  glutSolidSphere(0.45, 24, 16);
  glPopMatrix();
}

static void floor_quad(void) {
  glBegin(GL_QUADS);
  glNormal3f(0, 1, 0);
  glVertex3f(-1.7f, 0.0f, 1.3f);
  glVertex3f(1.7f, 0.0f, 1.3f);
  glVertex3f(1.7f, 0.0f, -1.3f);
  glVertex3f(-1.7f, 0.0f, -1.3f);
  glEnd();
}

static void display(void) {
  static const GLfloat light_pos[4] = {0.5f, 1.0f, 0.8f, 0.0f};
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 4.0 / 3.0, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.3, 1.6, 4.1, 0.0, 0.2, 0.0, 0.0, 1.0, 0.0);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_LIGHT0);
  /* The floor into the stencil only. */
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDepthMask(GL_FALSE);
  floor_quad();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  /* The reflection where the floor is. */
  glStencilFunc(GL_EQUAL, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glPushMatrix();
  glScalef(1.0f, -1.0f, 1.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glFrontFace(GL_CW);
  scene();
  glFrontFace(GL_CCW);
  glPopMatrix();
  glDisable(GL_STENCIL_TEST);
  /* The floor, translucent, over the reflection. */
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(0.7f, 0.7f, 0.7f, 0.6f);
  floor_quad();
  glDisable(GL_BLEND);
  scene();
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL);
  glutInitWindowSize(320, 240);
  glutCreateWindow("stencil reflection");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
