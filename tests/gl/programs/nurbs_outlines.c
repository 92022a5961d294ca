/* GLU NURBS outline display modes. Top left: a wavy bicubic surface coloured by a
 * GL_MAP2_COLOR_4 map in GLU_OUTLINE_PATCH (its knot lines). Top right: a rational half
 * cylinder in GLU_OUTLINE_POLYGON (its sampling grid). Bottom: a bicubic hill trimmed by an
 * outer polyline and a rational circle hole, in GLU_OUTLINE_PATCH (its trimming loops). */
#include <GL/glu.h>
#include <GL/glut.h>

static GLUnurbs* nurbs;

static void wavy(void) {
  GLfloat knots[10] = {0, 0, 0, 0, 1, 2, 3, 3, 3, 3};
  GLfloat points[6][6][3];
  GLfloat colors[6][6][4];
  int i, j;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j) {
      points[i][j][0] = (GLfloat)i * 0.5f - 1.25f;
      points[i][j][1] = (GLfloat)j * 0.5f - 1.25f;
      points[i][j][2] = ((i + j) % 3 == 0) ? 0.6f : ((i * j) % 4 == 1 ? -0.5f : 0.0f);
      colors[i][j][0] = (GLfloat)i / 5.0f;
      colors[i][j][1] = (GLfloat)j / 5.0f;
      colors[i][j][2] = 1.0f - (GLfloat)(i + j) / 10.0f;
      colors[i][j][3] = 1.0f;
    }
  gluNurbsProperty(nurbs, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
  gluNurbsProperty(nurbs, GLU_SAMPLING_TOLERANCE, 2.0f);
  gluBeginSurface(nurbs);
  gluNurbsSurface(nurbs, 10, knots, 10, knots, 6 * 3, 3, &points[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  gluNurbsSurface(nurbs, 10, knots, 10, knots, 6 * 4, 4, &colors[0][0][0], 4, 4, GL_MAP2_COLOR_4);
  gluEndSurface(nurbs);
}

static void half_cylinder(void) {
  const float h = 0.70710678f;
  const float arc[5][3] = {{1, 0, 1}, {h, h, h}, {0, 1, 1}, {-h, h, h}, {-1, 0, 1}};
  GLfloat u_knots[8] = {0, 0, 0, 1, 1, 2, 2, 2};
  GLfloat v_knots[4] = {0, 0, 1, 1};
  GLfloat points[5][2][4];
  int i, j;
  for (i = 0; i < 5; ++i)
    for (j = 0; j < 2; ++j) {
      points[i][j][0] = arc[i][0];
      points[i][j][1] = arc[i][1];
      points[i][j][2] = (j == 0 ? -1.2f : 1.2f) * arc[i][2];
      points[i][j][3] = arc[i][2];
    }
  gluNurbsProperty(nurbs, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON);
  gluNurbsProperty(nurbs, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
  gluNurbsProperty(nurbs, GLU_U_STEP, 6.0f);
  gluNurbsProperty(nurbs, GLU_V_STEP, 3.0f);
  gluBeginSurface(nurbs);
  gluNurbsSurface(nurbs, 8, u_knots, 4, v_knots, 2 * 4, 4, &points[0][0][0], 3, 2,
                  GL_MAP2_VERTEX_4);
  gluEndSurface(nurbs);
  gluNurbsProperty(nurbs, GLU_SAMPLING_METHOD, GLU_PATH_LENGTH);
}

static void trimmed_hill(void) {
  GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
  GLfloat net[4][4][3];
  GLfloat outer[5][2] = {
      {0.05f, 0.05f}, {0.95f, 0.05f}, {0.95f, 0.95f}, {0.05f, 0.95f}, {0.05f, 0.05f}};
  const float h = 0.70710678f, cx = 0.5f, cy = 0.5f, r = 0.22f;
  GLfloat circle[9][3] = {{cx + r, cy, 1}, {(cx + r) * h, (cy - r) * h, h},
                          {cx, cy - r, 1}, {(cx - r) * h, (cy - r) * h, h},
                          {cx - r, cy, 1}, {(cx - r) * h, (cy + r) * h, h},
                          {cx, cy + r, 1}, {(cx + r) * h, (cy + r) * h, h},
                          {cx + r, cy, 1}};
  GLfloat circle_knots[12] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
  int u, v;
  for (u = 0; u < 4; ++u)
    for (v = 0; v < 4; ++v) {
      net[u][v][0] = 1.2f * ((GLfloat)u - 1.5f);
      net[u][v][1] = 0.6f * ((GLfloat)v - 1.5f);
      net[u][v][2] = (u == 1 || u == 2) && (v == 1 || v == 2) ? 1.5f : -0.5f;
    }
  gluNurbsProperty(nurbs, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
  gluNurbsProperty(nurbs, GLU_SAMPLING_TOLERANCE, 4.0f);
  gluBeginSurface(nurbs);
  gluNurbsSurface(nurbs, 8, knots, 8, knots, 4 * 3, 3, &net[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  gluBeginTrim(nurbs);
  gluPwlCurve(nurbs, 5, &outer[0][0], 2, GLU_MAP1_TRIM_2);
  gluEndTrim(nurbs);
  gluBeginTrim(nurbs);
  gluNurbsCurve(nurbs, 12, circle_knots, 3, &circle[0][0], 3, GLU_MAP1_TRIM_3);
  gluEndTrim(nurbs);
  gluEndSurface(nurbs);
}

static void display(void) {
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -8.0f);

  glPushMatrix();
  glTranslatef(-1.6f, 0.9f, 0.0f);
  glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
  glScalef(0.7f, 0.7f, 0.7f);
  wavy();
  glPopMatrix();

  glPushMatrix();
  glTranslatef(1.6f, 0.7f, 0.0f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
  glScalef(0.7f, 0.7f, 0.7f);
  glColor3f(0.4f, 0.9f, 0.5f);
  half_cylinder();
  glPopMatrix();

  glPushMatrix();
  glTranslatef(0.0f, -1.2f, 0.0f);
  glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(15.0f, 0.0f, 0.0f, 1.0f);
  glColor3f(1.0f, 0.7f, 0.4f);
  trimmed_hill();
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)w / (double)h, 2.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(320, 256);
  glutCreateWindow("GLU NURBS outlines");
  nurbs = gluNewNurbsRenderer();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  gluDeleteNurbsRenderer(nurbs);
  return 0;
}
