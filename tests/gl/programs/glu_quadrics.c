/* GLU quadrics: sphere, cylinder (a cone), disk and partial disk in each draw style (fill,
 * line, silhouette, point), one row per style, lit with smooth normals; the fill row also
 * has flat normals and an inside orientation on the cylinder. */
#include <GL/glu.h>
#include <GL/glut.h>

static GLUquadric* quadric;

static void row(GLenum style, float y) {
  gluQuadricDrawStyle(quadric, style);
  glPushMatrix();
  glTranslatef(-2.4f, y, 0.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  gluSphere(quadric, 0.6, 14, 10);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(-0.8f, y - 0.5f, 0.0f);
  glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
  gluCylinder(quadric, 0.5, 0.2, 1.0, 12, 3);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.8f, y, 0.0f);
  glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
  gluDisk(quadric, 0.2, 0.6, 16, 3);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(2.4f, y, 0.0f);
  glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
  gluPartialDisk(quadric, 0.15, 0.6, 12, 2, 30.0, 240.0);
  glPopMatrix();
}

static void display(void) {
  const GLfloat light[4] = {0.5f, 1.0f, 1.0f, 0.0f};
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glTranslatef(0.0f, 0.0f, -9.0f);
  glPointSize(2.0f);
  gluQuadricNormals(quadric, GLU_SMOOTH);
  gluQuadricOrientation(quadric, GLU_OUTSIDE);
  glColor3f(0.9f, 0.6f, 0.3f);
  row(GLU_FILL, 2.4f);
  glColor3f(0.4f, 0.9f, 0.4f);
  row(GLU_LINE, 0.8f);
  glColor3f(0.4f, 0.6f, 1.0f);
  row(GLU_SILHOUETTE, -0.8f);
  glColor3f(1.0f, 1.0f, 0.5f);
  row(GLU_POINT, -2.4f);
  gluQuadricDrawStyle(quadric, GLU_FILL);
  gluQuadricNormals(quadric, GLU_FLAT);
  gluQuadricOrientation(quadric, GLU_INSIDE);
  glColor3f(0.8f, 0.3f, 0.8f);
  glPushMatrix();
  glTranslatef(3.6f, 2.4f, 0.0f);
  glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
  gluCylinder(quadric, 0.3, 0.3, 0.8, 10, 1);
  glPopMatrix();
  glPointSize(1.0f);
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
  glutInitWindowSize(320, 256);
  glutCreateWindow("GLU quadrics");
  quadric = gluNewQuadric();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  gluDeleteQuadric(quadric);
  return 0;
}
