/* Picking in selection mode: gluPickMatrix narrows the view volume to a few pixels around
 * a point, the scene's objects are drawn with names, and the hit records tell which objects
 * reach the pick volume and over what depth range. Printed per pick point; the final frame
 * is the scene itself. */
#include <GL/glut.h>
#include <stdio.h>

static const GLubyte glyph[8] = {0x18, 0x3C, 0x7E, 0xFF, 0xFF, 0x7E, 0x3C, 0x18};

static void scene(void) {
  glLoadName(1); /* a flat square, z = -2 */
  glColor3f(0.9f, 0.2f, 0.2f);
  glBegin(GL_QUADS);
  glVertex3f(20.0f, 20.0f, -2.0f);
  glVertex3f(100.0f, 20.0f, -2.0f);
  glVertex3f(100.0f, 100.0f, -2.0f);
  glVertex3f(20.0f, 100.0f, -2.0f);
  glEnd();
  glLoadName(2); /* a quad tilted in depth, z from -5 to 5 along x */
  glColor3f(0.2f, 0.8f, 0.3f);
  glBegin(GL_QUADS);
  glVertex3f(70.0f, 50.0f, -5.0f);
  glVertex3f(170.0f, 50.0f, 5.0f);
  glVertex3f(170.0f, 150.0f, 5.0f);
  glVertex3f(70.0f, 150.0f, -5.0f);
  glEnd();
  glLoadName(3); /* a line across the window */
  glColor3f(1.0f, 1.0f, 0.2f);
  glBegin(GL_LINES);
  glVertex3f(10.0f, 200.0f, 1.0f);
  glVertex3f(246.0f, 180.0f, 3.0f);
  glEnd();
  glLoadName(4); /* points */
  glColor3f(0.3f, 0.9f, 0.9f);
  glPointSize(4.0f);
  glBegin(GL_POINTS);
  glVertex3f(30.0f, 199.0f, 4.0f);
  glVertex3f(220.0f, 40.0f, -4.0f);
  glEnd();
  glPointSize(1.0f);
  glLoadName(5); /* a turned cube: only its front faces can be hit */
  glPushMatrix();
  glTranslatef(190.0f, 110.0f, 0.0f);
  glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
  glColor3f(0.3f, 0.4f, 1.0f);
  glEnable(GL_CULL_FACE);
  glutSolidCube(60.0);
  glDisable(GL_CULL_FACE);
  glPopMatrix();
  glLoadName(6); /* a raster position and its bitmap */
  glColor3f(1.0f, 1.0f, 1.0f);
  glRasterPos3f(128.0f, 230.0f, 6.0f);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1); /* the glyph's rows are one byte each */
  glBitmap(8, 8, 4.0f, 4.0f, 0.0f, 0.0f, glyph);
}

static void projection(void) {
  glOrtho(0.0, 256.0, 0.0, 256.0, -60.0, 60.0);
}

static void pick(int x, int y, int size) {
  GLuint buffer[256];
  GLint viewport[4];
  GLint hits, i, k, at = 0;
  glGetIntegerv(GL_VIEWPORT, viewport);
  glSelectBuffer(256, buffer);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(0);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  gluPickMatrix(x, y, size, size, viewport);
  projection();
  glMatrixMode(GL_MODELVIEW);
  scene();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  hits = glRenderMode(GL_RENDER);
  printf("pick (%d, %d) size %d: %d hits\n", x, y, size, (int)hits);
  for (i = 0; i < hits; ++i) {
    GLuint names = buffer[at];
    printf("  names %u, z %.3f .. %.3f:", names, buffer[at + 1] / 4294967295.0,
           buffer[at + 2] / 4294967295.0);
    for (k = 0; k < (GLint)names; ++k)
      printf(" %u", buffer[at + 3 + k]);
    printf("\n");
    at += 3 + (GLint)names;
  }
}

static void display(void) {
  static int printed = 0;
  if (!printed) {
    printed = 1;
    pick(60, 60, 5);    /* square and tilted quad */
    pick(130, 100, 5);  /* tilted quad only */
    pick(30, 199, 4);   /* line and a point */
    pick(190, 110, 3);  /* the cube's centre: front faces only */
    pick(128, 230, 6);  /* the raster position */
    pick(5, 250, 3);    /* nothing */
    pick(100, 100, 40); /* a wide pick over several objects */
  }
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glInitNames();
  glPushName(0);
  scene();
  glDisable(GL_DEPTH_TEST);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  projection();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(256, 256);
  glutCreateWindow("select_picking");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
