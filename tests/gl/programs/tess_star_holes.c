/* GLU tessellator: a self-intersecting star (a pentagram, whose centre winds twice) filled
 * under each winding rule side by side, and a square with two holes, one holding an island,
 * filled under the odd and the nonzero rule. The callbacks are glBegin, glVertex3dv and
 * glEnd themselves; the star's crossings come from a combine callback. */
#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>

static GLUtesselator* tess;

/* Vertices made by the combine callback, from a fixed pool (each star makes five). */
static GLdouble made[64][3];
static int made_count;

static void GLAPIENTRY combine(GLdouble coords[3], void* data[4], GLfloat weights[4], void** out) {
  (void)data;
  (void)weights;
  if (made_count == 64) {
    *out = 0;
    return;
  }
  made[made_count][0] = coords[0];
  made[made_count][1] = coords[1];
  made[made_count][2] = coords[2];
  *out = made[made_count++];
}

static void star(GLdouble cx, GLdouble cy, GLdouble r, GLenum rule) {
  GLdouble v[5][3];
  int i;
  for (i = 0; i < 5; ++i) {
    /* Every second point of a regular pentagon: the path crosses itself five times. */
    const double a = 1.5707963267948966 + 2.0 * 3.14159265358979323846 * (2 * i) / 5.0;
    v[i][0] = cx + r * cos(a);
    v[i][1] = cy + r * sin(a);
    v[i][2] = 0.0;
  }
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, rule);
  gluTessBeginPolygon(tess, 0);
  gluTessBeginContour(tess);
  for (i = 0; i < 5; ++i)
    gluTessVertex(tess, v[i], v[i]);
  gluTessEndContour(tess);
  gluTessEndPolygon(tess);
}

static void contour(GLdouble (*v)[3], int n) {
  int i;
  gluTessBeginContour(tess);
  for (i = 0; i < n; ++i)
    gluTessVertex(tess, v[i], v[i]);
  gluTessEndContour(tess);
}

static void holes(GLdouble x, GLdouble y, GLenum rule) {
  /* Outer square counter-clockwise, a triangle hole clockwise, a square hole
   * counter-clockwise with an island inside it. */
  GLdouble outer[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  GLdouble tri[3][3] = {{0.1, 0.55, 0}, {0.3, 0.9, 0}, {0.45, 0.55, 0}};
  GLdouble sq[4][3] = {{0.5, 0.1, 0}, {0.9, 0.1, 0}, {0.9, 0.5, 0}, {0.5, 0.5, 0}};
  GLdouble island[4][3] = {{0.6, 0.2, 0}, {0.6, 0.4, 0}, {0.8, 0.4, 0}, {0.8, 0.2, 0}};
  int i;
  for (i = 0; i < 4; ++i) {
    outer[i][0] = x + 1.6 * outer[i][0];
    outer[i][1] = y + 1.6 * outer[i][1];
    sq[i][0] = x + 1.6 * sq[i][0];
    sq[i][1] = y + 1.6 * sq[i][1];
    island[i][0] = x + 1.6 * island[i][0];
    island[i][1] = y + 1.6 * island[i][1];
  }
  for (i = 0; i < 3; ++i) {
    tri[i][0] = x + 1.6 * tri[i][0];
    tri[i][1] = y + 1.6 * tri[i][1];
  }
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, rule);
  gluTessBeginPolygon(tess, 0);
  contour(outer, 4);
  contour(tri, 3);
  contour(sq, 4);
  contour(island, 4);
  gluTessEndPolygon(tess);
}

static void display(void) {
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  made_count = 0;
  glColor3f(0.95f, 0.7f, 0.2f);
  star(-3.0, 1.1, 0.95, GLU_TESS_WINDING_ODD);
  glColor3f(0.3f, 0.8f, 0.4f);
  star(-1.0, 1.1, 0.95, GLU_TESS_WINDING_NONZERO);
  glColor3f(0.4f, 0.6f, 1.0f);
  star(1.0, 1.1, 0.95, GLU_TESS_WINDING_POSITIVE);
  glColor3f(0.9f, 0.4f, 0.8f);
  star(3.0, 1.1, 0.95, GLU_TESS_WINDING_ABS_GEQ_TWO);
  glColor3f(0.9f, 0.9f, 0.9f);
  holes(-2.6, -2.0, GLU_TESS_WINDING_ODD);
  glColor3f(0.9f, 0.5f, 0.3f);
  holes(1.0, -2.0, GLU_TESS_WINDING_NONZERO);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  /* 40 pixels a unit, shifted half a pixel: multiples of 0.025 fall on pixel centres. */
  gluOrtho2D(-4.0125, 3.9875, -2.4125, 2.3875);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(320, 192);
  glutCreateWindow("GLU tessellation: winding rules and holes");
  tess = gluNewTess();
  gluTessCallback(tess, GLU_TESS_BEGIN, (_GLUfuncptr)glBegin);
  gluTessCallback(tess, GLU_TESS_VERTEX, (_GLUfuncptr)glVertex3dv);
  gluTessCallback(tess, GLU_TESS_END, (_GLUfuncptr)glEnd);
  gluTessCallback(tess, GLU_TESS_COMBINE, (_GLUfuncptr)combine);
  gluTessNormal(tess, 0.0, 0.0, 1.0);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  gluDeleteTess(tess);
  return 0;
}
