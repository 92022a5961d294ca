/* Three lit gears in display lists, meshing as they turn: each gear is a ring of teeth with
 * flat front and back faces and an outward-facing rim, built once with glNewList. The angle
 * advances a fixed step per frame. */
#include <GL/glut.h>
#include <math.h>

static const double kPi = 3.14159265358979323846;
static GLuint gear_lists[3];
static int frame_count = 0;

/* One gear: inner radius, outer radius at the tooth roots, width and tooth depth. */
static void build_gear(double inner, double outer, double width, int teeth, double depth) {
  const double root = outer - depth / 2.0, tip = outer + depth / 2.0;
  const double step = 2.0 * kPi / teeth / 4.0;
  int face, i;
  glShadeModel(GL_FLAT);
  for (face = 0; face < 2; ++face) {
    const double z = face == 0 ? width / 2.0 : -width / 2.0;
    glNormal3d(0.0, 0.0, face == 0 ? 1.0 : -1.0);
    /* The annulus between the hole and the tooth roots. */
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= teeth; ++i) {
      const double a = i * 2.0 * kPi / teeth;
      const double s = face == 0 ? 1.0 : -1.0;
      glVertex3d(inner * cos(s * a), inner * sin(s * a), z);
      glVertex3d(root * cos(s * a), root * sin(s * a), z);
    }
    glEnd();
    /* The teeth, each a quad from the root circle to the tip. */
    glBegin(GL_QUADS);
    for (i = 0; i < teeth; ++i) {
      const double a = i * 2.0 * kPi / teeth;
      const double s = face == 0 ? 1.0 : -1.0;
      glVertex3d(root * cos(s * a), root * sin(s * a), z);
      glVertex3d(tip * cos(s * (a + step)), tip * sin(s * (a + step)), z);
      glVertex3d(tip * cos(s * (a + 2 * step)), tip * sin(s * (a + 2 * step)), z);
      glVertex3d(root * cos(s * (a + 3 * step)), root * sin(s * (a + 3 * step)), z);
    }
    glEnd();
  }
  /* The outward faces of the teeth and the roots between them. */
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i < teeth; ++i) {
    const double a = i * 2.0 * kPi / teeth;
    const double corners[4][2] = {
        {root, a}, {tip, a + step}, {tip, a + 2 * step}, {root, a + 3 * step}};
    int c;
    for (c = 0; c < 4; ++c) {
      const double r = corners[c][0], t = corners[c][1];
      const double next_r = c < 3 ? corners[c + 1][0] : root;
      const double next_t = c < 3 ? corners[c + 1][1] : a + 4 * step;
      const double dx = next_r * cos(next_t) - r * cos(t), dy = next_r * sin(next_t) - r * sin(t);
      glNormal3d(dy, -dx, 0.0);
      glVertex3d(r * cos(t), r * sin(t), width / 2.0);
      glVertex3d(r * cos(t), r * sin(t), -width / 2.0);
    }
  }
  glVertex3d(root, 0.0, width / 2.0);
  glVertex3d(root, 0.0, -width / 2.0);
  glEnd();
  /* The inside of the hole, smooth shaded. */
  glShadeModel(GL_SMOOTH);
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= teeth; ++i) {
    const double a = i * 2.0 * kPi / teeth;
    glNormal3d(-cos(a), -sin(a), 0.0);
    glVertex3d(inner * cos(a), inner * sin(a), -width / 2.0);
    glVertex3d(inner * cos(a), inner * sin(a), width / 2.0);
  }
  glEnd();
}

static void make_gears(void) {
  static const GLfloat colours[3][4] = {
      {0.8f, 0.1f, 0.0f, 1.0f}, {0.0f, 0.8f, 0.2f, 1.0f}, {0.2f, 0.2f, 1.0f, 1.0f}};
  static const double shape[3][5] = {
      {1.0, 4.0, 1.0, 20, 0.7}, {0.5, 2.0, 2.0, 10, 0.7}, {1.3, 2.0, 0.5, 10, 0.7}};
  int k;
  for (k = 0; k < 3; ++k) {
    gear_lists[k] = glGenLists(1);
    glNewList(gear_lists[k], GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colours[k]);
    build_gear(shape[k][0], shape[k][1], shape[k][2], (int)shape[k][3], shape[k][4]);
    glEndList();
  }
}

static void display(void) {
  const GLfloat light[4] = {5.0f, 5.0f, 10.0f, 0.0f};
  const float angle = 7.0f * frame_count;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glTranslatef(0.0f, 0.0f, -40.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glPushMatrix();
  glTranslatef(-3.0f, -2.0f, 0.0f);
  glRotatef(angle, 0.0f, 0.0f, 1.0f);
  glCallList(gear_lists[0]);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(3.1f, -2.0f, 0.0f);
  glRotatef(-2.0f * angle - 9.0f, 0.0f, 0.0f, 1.0f);
  glCallList(gear_lists[1]);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(-3.1f, 4.2f, 0.0f);
  glRotatef(-2.0f * angle - 25.0f, 0.0f, 0.0f, 1.0f);
  glCallList(gear_lists[2]);
  glPopMatrix();
  glutSwapBuffers();
  ++frame_count;
}

static void reshape(int w, int h) {
  const double aspect = (double)h / (double)w;
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -aspect, aspect, 5.0, 60.0);
  glMatrixMode(GL_MODELVIEW);
}

static void idle(void) {
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(300, 300);
  glutCreateWindow("gears");
  glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  make_gears();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
