/* GLU NURBS curves of orders 2 to 5, a rational quarter-circle arc and a closed rational
 * circle, each drawn over its control polygon (grey) and control points (yellow). */
#include <GL/glu.h>
#include <GL/glut.h>

static GLUnurbs* nurbs;

static void polygon(const GLfloat* points, int count, int stride) {
  int i;
  glColor3f(0.45f, 0.45f, 0.45f);
  glBegin(GL_LINE_STRIP);
  for (i = 0; i < count; ++i) {
    const GLfloat* p = points + i * stride;
    if (stride == 4)
      glVertex3f(p[0] / p[3], p[1] / p[3], p[2] / p[3]);
    else
      glVertex3fv(p);
  }
  glEnd();
  glColor3f(1.0f, 0.9f, 0.2f);
  glBegin(GL_POINTS);
  for (i = 0; i < count; ++i) {
    const GLfloat* p = points + i * stride;
    if (stride == 4)
      glVertex3f(p[0] / p[3], p[1] / p[3], p[2] / p[3]);
    else
      glVertex3fv(p);
  }
  glEnd();
}

/* One open (clamped) curve of the given order through the same six control points. */
static void open_curve(int order, float x, float y, float r, float g, float b) {
  GLfloat points[6][3];
  GLfloat knots[12];
  const float shape[6][2] = {{0.0f, 0.0f}, {0.3f, 1.0f}, {0.9f, 1.1f},
                             {1.2f, 0.1f}, {1.8f, 0.0f}, {2.0f, 1.0f}};
  int i, n = 6 + order;
  for (i = 0; i < 6; ++i) {
    points[i][0] = x + shape[i][0];
    points[i][1] = y + shape[i][1];
    points[i][2] = 0.0f;
  }
  for (i = 0; i < n; ++i) {
    if (i < order)
      knots[i] = 0.0f;
    else if (i >= 6)
      knots[i] = (float)(6 - order + 1);
    else
      knots[i] = (float)(i - order + 1);
  }
  polygon(&points[0][0], 6, 3);
  glColor3f(r, g, b);
  gluBeginCurve(nurbs);
  gluNurbsCurve(nurbs, n, knots, 3, &points[0][0], order, GL_MAP1_VERTEX_3);
  gluEndCurve(nurbs);
}

static void display(void) {
  /* A rational circle of four quarter arcs: weights 1, 1/sqrt(2), 1, ... */
  const float h = 0.70710678f;
  GLfloat circle[9][4] = {{1, 0, 0, 1},  {h, h, 0, h},  {0, 1, 0, 1},
                          {-h, h, 0, h}, {-1, 0, 0, 1}, {-h, -h, 0, h},
                          {0, -1, 0, 1}, {h, -h, 0, h}, {1, 0, 0, 1}};
  GLfloat circle_knots[12] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
  GLfloat arc[3][4] = {{0, 0, 0, 1}, {0, 0, 0, 0}, {0, 0, 0, 1}};
  GLfloat arc_knots[6] = {0, 0, 0, 1, 1, 1};
  /* A uniform (unclamped) cubic B-spline: it starts and ends away from its polygon. */
  GLfloat uniform[7][3] = {{0, 0, 0},       {0.4f, 0.9f, 0}, {1.0f, 1.0f, 0}, {1.3f, 0.2f, 0},
                           {1.9f, 0.0f, 0}, {2.1f, 0.9f, 0}, {2.4f, 1.1f, 0}};
  GLfloat uniform_knots[11] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  int i;
  glClearColor(0.08f, 0.08f, 0.12f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  /* Off the pixel grid, so that no line of the polygons lies on a pixel boundary, where GL
   * lets implementations round either way. */
  glTranslatef(0.0123f, 0.0077f, 0.0f);
  glPointSize(3.0f);

  open_curve(2, -3.6f, 1.2f, 1.0f, 0.4f, 0.4f);
  open_curve(3, -0.9f, 1.2f, 0.4f, 1.0f, 0.4f);
  open_curve(4, 1.8f, 1.2f, 0.4f, 0.7f, 1.0f);
  open_curve(5, -3.6f, -0.6f, 1.0f, 0.5f, 1.0f);

  for (i = 0; i < 7; ++i) {
    uniform[i][0] += -0.9f;
    uniform[i][1] += -0.6f;
  }
  polygon(&uniform[0][0], 7, 3);
  glColor3f(0.3f, 1.0f, 1.0f);
  gluBeginCurve(nurbs);
  gluNurbsCurve(nurbs, 11, uniform_knots, 3, &uniform[0][0], 4, GL_MAP1_VERTEX_3);
  gluEndCurve(nurbs);

  /* A quarter circle: the middle control point is the corner, with weight 1/sqrt 2. */
  arc[0][0] = 1.9f;
  arc[0][1] = -0.6f;
  arc[1][0] = 1.9f * h;
  arc[1][1] = 0.4f * h;
  arc[1][3] = h;
  arc[2][0] = 2.9f;
  arc[2][1] = 0.4f;
  polygon(&arc[0][0], 3, 4);
  glColor3f(1.0f, 0.7f, 0.3f);
  gluNurbsCurve(nurbs, 6, arc_knots, 4, &arc[0][0], 3, GL_MAP1_VERTEX_4);

  glPushMatrix();
  glTranslatef(0.0f, -2.0f, 0.0f);
  glScalef(0.8f, 0.8f, 1.0f);
  polygon(&circle[0][0], 9, 4);
  glColor3f(1.0f, 1.0f, 1.0f);
  gluBeginCurve(nurbs);
  gluNurbsCurve(nurbs, 12, circle_knots, 4, &circle[0][0], 3, GL_MAP1_VERTEX_4);
  gluEndCurve(nurbs);
  glPopMatrix();
  glPointSize(1.0f);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-4.0, 4.0, -3.2, 3.2, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(320, 256);
  glutCreateWindow("GLU NURBS curves");
  nurbs = gluNewNurbsRenderer();
  gluNurbsProperty(nurbs, GLU_SAMPLING_TOLERANCE, 1.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  gluDeleteNurbsRenderer(nurbs);
  return 0;
}
