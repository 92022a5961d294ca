/* Display lists: a leaf list (a coloured triangle), a list that calls it under transforms,
 * a list that calls that one (three levels), a list made with GL_COMPILE_AND_EXECUTE, a list
 * that records matrix and colour state, and lists deleted and rebuilt between frames. */
#include <GL/glut.h>

static GLuint leaf, ring, flower, stem;
static int frame_count = 0;

static void build_lists(void) {
  int i;
  leaf = glGenLists(3);
  ring = leaf + 1;
  flower = leaf + 2;
  glNewList(leaf, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.8f, 0.2f);
  glVertex2f(0.0f, 0.0f);
  glColor3f(1.0f, 0.2f, 0.4f);
  glVertex2f(0.3f, 0.05f);
  glVertex2f(0.25f, 0.15f);
  glEnd();
  glEndList();
  glNewList(ring, GL_COMPILE);
  for (i = 0; i < 8; ++i) {
    glRotatef(45.0f, 0.0f, 0.0f, 1.0f);
    glCallList(leaf);
  }
  glEndList();
  glNewList(flower, GL_COMPILE);
  glPushMatrix();
  glCallList(ring);
  glScalef(0.5f, 0.5f, 1.0f);
  glRotatef(22.5f, 0.0f, 0.0f, 1.0f);
  glCallList(ring);
  glPopMatrix();
  glEndList();
}

static void display(void) {
  int i;
  glClearColor(0.0f, 0.15f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  /* The stem list is rebuilt every frame, and its colour changes with the frame. */
  if (glIsList(stem)) glDeleteLists(stem, 1);
  stem = glGenLists(1);
  glNewList(stem, GL_COMPILE_AND_EXECUTE);
  glColor3f(0.2f, 0.6f + 0.1f * (frame_count % 4), 0.2f);
  glBegin(GL_QUADS);
  glVertex2f(-0.02f, -1.0f);
  glVertex2f(0.02f, -1.0f);
  glVertex2f(0.02f, 0.0f);
  glVertex2f(-0.02f, 0.0f);
  glEnd();
  glEndList();
  for (i = 0; i < 3; ++i) {
    glPushMatrix();
    glTranslatef(-0.6f + 0.6f * i, 0.3f * (i % 2), 0.0f);
    glCallList(stem); /* the same stem, replayed under another transform */
    glScalef(1.0f + 0.3f * i, 1.0f + 0.3f * i, 1.0f);
    glRotatef(10.0f * frame_count, 0.0f, 0.0f, 1.0f);
    glCallList(flower);
    glPopMatrix();
  }
  glutSwapBuffers();
  ++frame_count;
}

static void idle(void) {
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(256, 256);
  glutCreateWindow("nested display lists");
  build_lists();
  glutDisplayFunc(display);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
