/* A lit bicubic NURBS surface, a hill on a 4 x 4 control net, trimmed by an outer square
 * (piecewise linear, counter-clockwise, a point every 1/32 of a side so that its edges follow
 * the surface wherever a GLU joins trim points by chords) and two holes (clockwise): a rational
 * circle made of a NURBS trimming curve, and a triangle of a NURBS segment closed by a polyline. */
#include <GL/glu.h>
#include <GL/glut.h>

static GLUnurbs* nurbs;
static GLfloat net[4][4][3];

static void make_net(void) {
  int u, v;
  for (u = 0; u < 4; ++u)
    for (v = 0; v < 4; ++v) {
      net[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
      net[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
      /* The inner points raise a hill, one corner dips. */
      net[u][v][2] = (u == 1 || u == 2) && (v == 1 || v == 2) ? 3.0f : -1.0f;
    }
  net[0][0][2] = -2.5f;
  net[3][1][2] = 1.0f;
}

static void surface(void) {
  GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
  GLfloat outer[129][2];
  /* A circle of radius 0.16 about (0.32, 0.62), clockwise: four rational quarter arcs. */
  const float h = 0.70710678f, cx = 0.32f, cy = 0.62f, r = 0.16f;
  GLfloat circle[9][3] = {{cx + r, cy, 1}, {(cx + r) * h, (cy - r) * h, h},
                          {cx, cy - r, 1}, {(cx - r) * h, (cy - r) * h, h},
                          {cx - r, cy, 1}, {(cx - r) * h, (cy + r) * h, h},
                          {cx, cy + r, 1}, {(cx + r) * h, (cy + r) * h, h},
                          {cx + r, cy, 1}};
  GLfloat circle_knots[12] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
  /* The triangle's curved side, a cubic from (0.55, 0.25) to (0.85, 0.25) bulging up. */
  GLfloat side[4][2] = {{0.55f, 0.25f}, {0.62f, 0.45f}, {0.78f, 0.45f}, {0.85f, 0.25f}};
  GLfloat side_knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
  GLfloat base[3][2] = {{0.85f, 0.25f}, {0.7f, 0.1f}, {0.55f, 0.25f}};

  int i;
  for (i = 0; i < 32; ++i) {
    const GLfloat t = (GLfloat)i / 32.0f;
    outer[i][0] = t, outer[i][1] = 0.0f;
    outer[32 + i][0] = 1.0f, outer[32 + i][1] = t;
    outer[64 + i][0] = 1.0f - t, outer[64 + i][1] = 1.0f;
    outer[96 + i][0] = 0.0f, outer[96 + i][1] = 1.0f - t;
  }
  outer[128][0] = 0.0f, outer[128][1] = 0.0f;

  gluBeginSurface(nurbs);
  gluNurbsSurface(nurbs, 8, knots, 8, knots, 4 * 3, 3, &net[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  gluBeginTrim(nurbs);
  gluPwlCurve(nurbs, 129, &outer[0][0], 2, GLU_MAP1_TRIM_2);
  gluEndTrim(nurbs);
  gluBeginTrim(nurbs);
  gluNurbsCurve(nurbs, 12, circle_knots, 3, &circle[0][0], 3, GLU_MAP1_TRIM_3);
  gluEndTrim(nurbs);
  /* Clockwise: the curved side runs left to right over the top, the polyline back below. */
  gluBeginTrim(nurbs);
  gluNurbsCurve(nurbs, 8, side_knots, 2, &side[0][0], 4, GLU_MAP1_TRIM_2);
  gluPwlCurve(nurbs, 3, &base[0][0], 2, GLU_MAP1_TRIM_2);
  gluEndTrim(nurbs);
  gluEndSurface(nurbs);
}

static void display(void) {
  const GLfloat light[4] = {0.3f, 0.5f, 1.0f, 0.0f};
  const GLfloat diffuse[4] = {0.8f, 0.5f, 0.25f, 1.0f};
  const GLfloat back[4] = {0.3f, 0.5f, 0.8f, 1.0f};
  const GLfloat specular[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_BACK, GL_DIFFUSE, back);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
  glTranslatef(0.0f, 0.0f, -14.0f);
  glRotatef(-58.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
  surface();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)w / (double)h, 3.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 256);
  glutCreateWindow("GLU trimmed NURBS surface");
  make_net();
  nurbs = gluNewNurbsRenderer();
  gluNurbsProperty(nurbs, GLU_SAMPLING_TOLERANCE, 4.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_NORMALIZE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  gluDeleteNurbsRenderer(nurbs);
  return 0;
}
