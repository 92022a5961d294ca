/* GLU NURBS surfaces with extra maps and other sampling methods. Left: an unlit wavy
 * bicubic surface of 6 x 6 control points coloured by a GL_MAP2_COLOR_4 map, sampled by
 * GLU_PARAMETRIC_ERROR. Right: a lit rational surface, a half cylinder (quadratic arcs of
 * weight 1/sqrt 2 along u, a line along v), with automatic normals, sampled by
 * GLU_DOMAIN_DISTANCE, its control points given column by column. */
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
  gluNurbsProperty(nurbs, GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR);
  gluNurbsProperty(nurbs, GLU_PARAMETRIC_TOLERANCE, 0.1f);
  gluBeginSurface(nurbs);
  gluNurbsSurface(nurbs, 10, knots, 10, knots, 6 * 3, 3, &points[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  gluNurbsSurface(nurbs, 10, knots, 10, knots, 6 * 4, 4, &colors[0][0][0], 4, 4, GL_MAP2_COLOR_4);
  gluEndSurface(nurbs);
}

static void half_cylinder(void) {
  /* Along u: (1, 0) to (0, 1) to (-1, 0) through the corners (1, 1) and (-1, 1). */
  const float h = 0.70710678f;
  const float arc[5][3] = {{1, 0, 1}, {h, h, h}, {0, 1, 1}, {-h, h, h}, {-1, 0, 1}};
  GLfloat u_knots[8] = {0, 0, 0, 1, 1, 2, 2, 2};
  GLfloat v_knots[4] = {0, 0, 1, 1};
  GLfloat points[2][5][4]; /* [v][u]: column by column, so the u stride is 4 */
  int i, j;
  for (j = 0; j < 2; ++j)
    for (i = 0; i < 5; ++i) {
      points[j][i][0] = arc[i][0];
      points[j][i][1] = arc[i][1];
      points[j][i][2] = (j == 0 ? -1.2f : 1.2f) * arc[i][2];
      points[j][i][3] = arc[i][2];
    }
  gluNurbsProperty(nurbs, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
  gluNurbsProperty(nurbs, GLU_U_STEP, 12.0f);
  gluNurbsProperty(nurbs, GLU_V_STEP, 4.0f);
  gluBeginSurface(nurbs);
  gluNurbsSurface(nurbs, 8, u_knots, 4, v_knots, 4, 5 * 4, &points[0][0][0], 3, 2,
                  GL_MAP2_VERTEX_4);
  gluEndSurface(nurbs);
}

static void display(void) {
  const GLfloat light[4] = {0.4f, 0.8f, 1.0f, 0.0f};
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glTranslatef(0.0f, 0.0f, -8.0f);

  glPushMatrix();
  glTranslatef(-1.6f, 0.0f, 0.0f);
  glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
  glDisable(GL_LIGHTING);
  wavy();
  glPopMatrix();

  glPushMatrix();
  glTranslatef(1.7f, -0.3f, 0.0f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
  glEnable(GL_LIGHTING);
  glColor3f(0.4f, 0.8f, 0.5f);
  half_cylinder();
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
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 256);
  glutCreateWindow("GLU NURBS surface maps");
  nurbs = gluNewNurbsRenderer();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_NORMALIZE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  gluDeleteNurbsRenderer(nurbs);
  return 0;
}
