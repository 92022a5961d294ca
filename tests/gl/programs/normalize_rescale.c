/* Scaled models and their normals: spheres scaled by 0.4 and by 2.5 drawn without
 * correction (too bright or too dark), with GL_RESCALE_NORMAL and with GL_NORMALIZE (the
 * last also on a non-uniformly scaled sphere). */
#include <GL/glu.h>
#include <GL/glut.h>

static GLUquadric* quadric;

static void scaled_sphere(float x, float y, float scale) {
  glPushMatrix();
  glTranslatef(x, y, 0.0f);
  glScalef(scale, scale, scale);
  gluSphere(quadric, 0.6 / scale, 24, 16);
  glPopMatrix();
}

static void display(void) {
  const GLfloat light[4] = {1.0f, 1.0f, 1.0f, 0.0f};
  const GLfloat colour[4] = {0.6f, 0.6f, 0.9f, 1.0f};
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
  glTranslatef(0.0f, 0.0f, -6.0f);
  glDisable(GL_NORMALIZE);
  glDisable(GL_RESCALE_NORMAL);
  scaled_sphere(-1.6f, 0.75f, 0.4f);
  scaled_sphere(-1.6f, -0.75f, 2.5f);
  glEnable(GL_RESCALE_NORMAL);
  scaled_sphere(0.0f, 0.75f, 0.4f);
  scaled_sphere(0.0f, -0.75f, 2.5f);
  glDisable(GL_RESCALE_NORMAL);
  glEnable(GL_NORMALIZE);
  scaled_sphere(1.6f, 0.75f, 0.4f);
  glPushMatrix();
  glTranslatef(1.6f, -0.75f, 0.0f);
  glScalef(0.5f, 1.0f, 2.0f);
  gluSphere(quadric, 0.6, 24, 16);
  glPopMatrix();
  glDisable(GL_NORMALIZE);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (double)w / (double)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("normalize and rescale normal");
  quadric = gluNewQuadric();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
