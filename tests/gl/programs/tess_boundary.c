/* GLU tessellator, boundary only: the outlines of a pentagram under the odd, nonzero and
 * abs_geq_two rules, of two overlapping squares (their union, nonzero) and of a square
 * with holes (odd), drawn as the GL_LINE_LOOPs the tessellator sends. Each vertex carries a
 * colour; the combine callback gives a crossing the colour its weights mix, and the
 * crossings are marked with points. The colours are an affine function of the position, so
 * any weights that reproduce a crossing give it the same colour (GLU leaves free which
 * vertices a crossing is made from). Coordinates fall on pixel centres. */
#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>

typedef struct {
  GLdouble xyz[3];
  GLfloat rgb[3];
} Vertex;

static GLUtesselator* tess;
static Vertex made[64];
static int made_count;

static void GLAPIENTRY vertex(void* data) {
  const Vertex* v = (const Vertex*)data;
  glColor3fv(v->rgb);
  glVertex3dv(v->xyz);
}

static void GLAPIENTRY combine(GLdouble coords[3], void* data[4], GLfloat weights[4], void** out) {
  Vertex* v;
  int i, k;
  if (made_count == 64) {
    *out = 0;
    return;
  }
  v = &made[made_count++];
  for (k = 0; k < 3; ++k)
    v->xyz[k] = coords[k];
  for (k = 0; k < 3; ++k) {
    v->rgb[k] = 0.0f;
    for (i = 0; i < 4; ++i)
      if (data[i]) v->rgb[k] += weights[i] * ((const Vertex*)data[i])->rgb[k];
  }
  *out = v;
}

static void set(Vertex* v, double x, double y) {
  v->xyz[0] = x;
  v->xyz[1] = y;
  v->xyz[2] = 0.0;
  v->rgb[0] = (float)(0.5 + 0.12 * x);
  v->rgb[1] = (float)(0.5 + 0.2 * y);
  v->rgb[2] = (float)(0.75 - 0.06 * x);
}

static void contour(Vertex* v, int n) {
  int i;
  gluTessBeginContour(tess);
  for (i = 0; i < n; ++i)
    gluTessVertex(tess, v[i].xyz, &v[i]);
  gluTessEndContour(tess);
}

static void star(double cx, double cy, double r, GLenum rule) {
  Vertex v[5];
  int i;
  for (i = 0; i < 5; ++i) {
    const double a = 1.5707963267948966 + 2.0 * 3.14159265358979323846 * (2 * i) / 5.0;
    set(&v[i], cx + r * cos(a), cy + r * sin(a));
  }
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, rule);
  gluTessBeginPolygon(tess, 0);
  contour(v, 5);
  gluTessEndPolygon(tess);
}

static void squares(double x, double y) {
  Vertex a[4], b[4];
  set(&a[0], x, y);
  set(&a[1], x + 1.2, y);
  set(&a[2], x + 1.2, y + 1.2);
  set(&a[3], x, y + 1.2);
  set(&b[0], x + 0.6, y + 0.5);
  set(&b[1], x + 1.8, y + 0.5);
  set(&b[2], x + 1.8, y + 1.6);
  set(&b[3], x + 0.6, y + 1.6);
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
  gluTessBeginPolygon(tess, 0);
  contour(a, 4);
  contour(b, 4);
  gluTessEndPolygon(tess);
}

static void holes(double x, double y) {
  Vertex outer[4], tri[3], sq[4];
  set(&outer[0], x, y);
  set(&outer[1], x + 1.6, y);
  set(&outer[2], x + 1.6, y + 1.6);
  set(&outer[3], x, y + 1.6);
  set(&tri[0], x + 0.2, y + 0.9);
  set(&tri[1], x + 0.5, y + 1.4);
  set(&tri[2], x + 0.7, y + 0.9);
  /* A hole that crosses the outer square's right edge. */
  set(&sq[0], x + 0.9, y + 0.2);
  set(&sq[1], x + 1.9, y + 0.2);
  set(&sq[2], x + 1.9, y + 0.8);
  set(&sq[3], x + 0.9, y + 0.8);
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
  gluTessBeginPolygon(tess, 0);
  contour(outer, 4);
  contour(tri, 3);
  contour(sq, 4);
  gluTessEndPolygon(tess);
}

static void display(void) {
  int i;
  glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  made_count = 0;
  star(-2.7, 1.1, 0.95, GLU_TESS_WINDING_ODD);
  star(0.0, 1.1, 0.95, GLU_TESS_WINDING_NONZERO);
  star(2.7, 1.1, 0.95, GLU_TESS_WINDING_ABS_GEQ_TWO);
  squares(-3.3, -2.1);
  holes(0.6, -2.1);
  glPointSize(3.0f);
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_POINTS);
  for (i = 0; i < made_count; ++i)
    glVertex3dv(made[i].xyz);
  glEnd();
  glPointSize(1.0f);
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
  glutCreateWindow("GLU tessellation: boundaries");
  tess = gluNewTess();
  gluTessCallback(tess, GLU_TESS_BEGIN, (_GLUfuncptr)glBegin);
  gluTessCallback(tess, GLU_TESS_VERTEX, (_GLUfuncptr)vertex);
  gluTessCallback(tess, GLU_TESS_END, (_GLUfuncptr)glEnd);
  gluTessCallback(tess, GLU_TESS_COMBINE, (_GLUfuncptr)combine);
  gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
  gluTessNormal(tess, 0.0, 0.0, 1.0);
  glShadeModel(GL_SMOOTH);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  gluDeleteTess(tess);
  return 0;
}
