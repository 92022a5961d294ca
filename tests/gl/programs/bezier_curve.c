/* One-dimensional evaluators: a cubic Bezier curve drawn with glEvalMesh1 in GL_LINE and
 * GL_POINT, the same curve as a glBegin/glEnd loop of glEvalCoord1f, its control polygon
 * and control points, a colour map along a quartic, and a rational (GL_MAP1_VERTEX_4)
 * quadratic that is an exact quarter circle. */
#include <GL/glut.h>

static const GLfloat cubic[4][3] = {
    {-0.9f, -0.7f, 0.0f}, {-0.6f, 0.8f, 0.0f}, {0.1f, -0.9f, 0.0f}, {0.5f, 0.6f, 0.0f}};
static const GLfloat quartic[5][3] = {{-0.95f, 0.55f, 0.0f},
                                      {-0.7f, 0.95f, 0.0f},
                                      {-0.3f, 0.2f, 0.0f},
                                      {0.0f, 0.95f, 0.0f},
                                      {0.35f, 0.85f, 0.0f}};
static const GLfloat colors[3][4] = {
    {1.0f, 0.2f, 0.2f, 1.0f}, {0.2f, 1.0f, 0.2f, 1.0f}, {0.3f, 0.4f, 1.0f, 1.0f}};
/* The quarter circle of radius 0.3 about (0.6, -0.6): the corner (0.9, -0.3) with weight
 * 1/sqrt(2), given premultiplied by it, between the end points of weight 1. */
static const GLfloat arc[3][4] = {{0.9f, -0.6f, 0.0f, 1.0f},
                                  {0.6363961f, -0.2121320f, 0.0f, 0.7071068f},
                                  {0.6f, -0.3f, 0.0f, 1.0f}};

static void control_points(const GLfloat* p, int n, int stride) {
  int i;
  glColor3f(0.45f, 0.45f, 0.45f);
  glBegin(GL_LINE_STRIP);
  for (i = 0; i < n; ++i)
    glVertex3fv(p + i * stride);
  glEnd();
  glPointSize(5.0f);
  glColor3f(1.0f, 1.0f, 0.0f);
  glBegin(GL_POINTS);
  for (i = 0; i < n; ++i)
    glVertex3fv(p + i * stride);
  glEnd();
  glPointSize(1.0f);
}

static void display(void) {
  int i;
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  /* A small offset keeps the control points off pixel boundaries, where line rasterizers
   * may break ties either way. */
  glLoadIdentity();
  glTranslatef(0.0137f, 0.0093f, 0.0f);

  /* The cubic: glEvalMesh1 lines over the whole domain. */
  control_points(&cubic[0][0], 4, 3);
  glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &cubic[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glColor3f(1.0f, 1.0f, 1.0f);
  glMapGrid1f(40, 0.0f, 1.0f);
  glEvalMesh1(GL_LINE, 0, 40);

  /* The same curve moved down, as a loop of glEvalCoord1f over a reversed domain, and its
   * grid points in GL_POINT mode. */
  glPushMatrix();
  glTranslatef(0.15f, -0.2f, 0.0f);
  glMap1f(GL_MAP1_VERTEX_3, 1.0f, 0.0f, 3, 4, &cubic[0][0]);
  glColor3f(0.3f, 0.9f, 1.0f);
  glBegin(GL_LINE_STRIP);
  for (i = 0; i <= 30; ++i)
    glEvalCoord1f((GLfloat)i / 30.0f);
  glEnd();
  glPointSize(3.0f);
  glColor3f(1.0f, 0.5f, 0.0f);
  glMapGrid1f(10, 0.0f, 1.0f);
  glEvalMesh1(GL_POINT, 0, 10);
  glPointSize(1.0f);
  glPopMatrix();

  /* A quartic whose colour comes from a quadratic colour map; the current colour stays. */
  control_points(&quartic[0][0], 5, 3);
  glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 5, &quartic[0][0]);
  glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 3, &colors[0][0]);
  glEnable(GL_MAP1_COLOR_4);
  glLineWidth(3.0f);
  glMapGrid1f(24, 0.0f, 1.0f);
  glEvalMesh1(GL_LINE, 0, 24);
  glLineWidth(1.0f);
  glDisable(GL_MAP1_COLOR_4);

  /* A rational quadratic: the exact quarter circle, half of it by grid indices. */
  glDisable(GL_MAP1_VERTEX_3);
  glMap1f(GL_MAP1_VERTEX_4, 0.0f, 1.0f, 4, 3, &arc[0][0]);
  glEnable(GL_MAP1_VERTEX_4);
  glColor3f(1.0f, 0.3f, 0.8f);
  glMapGrid1f(16, 0.0f, 1.0f);
  glEvalMesh1(GL_LINE, 0, 16);
  glColor3f(0.6f, 1.0f, 0.3f);
  glBegin(GL_POINTS);
  for (i = 0; i <= 8; ++i)
    glEvalPoint1(i);
  glEnd();
  glDisable(GL_MAP1_VERTEX_4);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0 * w / h, 1.0 * w / h, -1.0, 1.0, -1.0, 1.0); /* square units: a round arc */
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(320, 240);
  glutCreateWindow("bezier curve");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
