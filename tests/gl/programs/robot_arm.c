/* A robot arm on the modelview stack: shoulder, elbow and two fingers, each joint a rotation
 * about the end of its parent segment. The joints move with the frame count. */
#include <GL/glut.h>

static int frame_count = 0;

static void segment(float length, float thickness) {
  glPushMatrix();
  glTranslatef(length / 2.0f, 0.0f, 0.0f);
  glScalef(length, thickness, thickness);
  glutSolidCube(1.0);
  glPopMatrix();
}

static void display(void) {
  const float shoulder = -30.0f + 12.0f * frame_count;
  const float elbow = 40.0f + 8.0f * frame_count;
  const float finger = 20.0f - 4.0f * frame_count;
  const GLfloat light_position[4] = {1.0f, 2.0f, 3.0f, 0.0f};
  glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glTranslatef(-1.5f, -0.5f, -7.0f);
  glColor3f(0.9f, 0.5f, 0.2f);
  glRotatef(shoulder, 0.0f, 0.0f, 1.0f);
  segment(2.0f, 0.4f);
  glTranslatef(2.0f, 0.0f, 0.0f);
  glRotatef(elbow, 0.0f, 0.0f, 1.0f);
  glColor3f(0.3f, 0.6f, 0.9f);
  segment(1.6f, 0.3f);
  glTranslatef(1.6f, 0.0f, 0.0f);
  glColor3f(0.8f, 0.8f, 0.3f);
  glPushMatrix();
  glRotatef(finger, 0.0f, 0.0f, 1.0f);
  segment(0.6f, 0.1f);
  glPopMatrix();
  glPushMatrix();
  glRotatef(-finger, 0.0f, 0.0f, 1.0f);
  segment(0.6f, 0.1f);
  glPopMatrix();
  glutSwapBuffers();
  ++frame_count;
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, (double)w / (double)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

static void idle(void) {
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("robot arm");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
