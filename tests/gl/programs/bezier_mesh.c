/* Two-dimensional evaluators: a lit bicubic Bezier patch with GL_MAP2_VERTEX_3 and
 * GL_AUTO_NORMAL over a glMapGrid2f grid, drawn with glEvalMesh2 in GL_FILL (left) and
 * GL_LINE (right), and a small patch whose colours come from a GL_MAP2_COLOR_4 map drawn
 * through glEvalPoint2 quads. The patch turns with GLUT's clock. */
#include <GL/glut.h>

static GLfloat patch[4][4][3];

static const GLfloat corner_colors[2][2][4] = {
    {{1.0f, 0.2f, 0.2f, 1.0f}, {0.2f, 1.0f, 0.2f, 1.0f}},
    {{0.2f, 0.3f, 1.0f, 1.0f}, {1.0f, 1.0f, 0.2f, 1.0f}}};

static void make_patch(void) {
  int i, j;
  for (j = 0; j < 4; ++j)
    for (i = 0; i < 4; ++i) {
      patch[j][i][0] = -1.5f + (GLfloat)i;
      patch[j][i][1] = -1.5f + (GLfloat)j;
      /* A hill in the middle, a dip at two corners. */
      patch[j][i][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 2.0f : 0.0f;
      if ((i == 0 && j == 3) || (i == 3 && j == 0)) patch[j][i][2] = -1.0f;
    }
}

static void draw_patch(GLenum mode, GLfloat x, GLfloat angle) {
  glPushMatrix();
  glTranslatef(x, 0.3f, 0.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(angle, 0.0f, 0.0f, 1.0f);
  glScalef(0.45f, 0.45f, 0.45f);
  glEvalMesh2(mode, 0, 16, 0, 16);
  glPopMatrix();
}

static void display(void) {
  const GLfloat angle = 20.0f + 0.4f * (GLfloat)glutGet(GLUT_ELAPSED_TIME);
  const GLfloat position[4] = {1.0f, 1.0f, 2.0f, 0.0f};
  const GLfloat gold[4] = {0.85f, 0.65f, 0.2f, 1.0f};
  const GLfloat blue[4] = {0.3f, 0.5f, 0.9f, 1.0f};
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  int i, j;
  glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);

  glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &patch[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glMapGrid2f(16, 0.0f, 1.0f, 16, 0.0f, 1.0f);

  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, gold);
  draw_patch(GL_FILL, -1.1f, angle);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, blue);
  draw_patch(GL_LINE, 1.1f, angle);

  /* The colour map feeds GL_COLOR_MATERIAL per vertex; the grid is a 6 x 4 one over part
   * of the domain, walked with glEvalPoint2. */
  glEnable(GL_COLOR_MATERIAL);
  glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 4, 2, 0.0f, 1.0f, 8, 2, &corner_colors[0][0][0]);
  glEnable(GL_MAP2_COLOR_4);
  glMapGrid2f(6, 0.1f, 0.9f, 4, 0.0f, 1.0f);
  glPushMatrix();
  glTranslatef(0.0f, -1.4f, 0.0f);
  glRotatef(-40.0f, 1.0f, 0.0f, 0.0f);
  glScalef(0.35f, 0.2f, 0.35f);
  for (j = 0; j < 4; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 6; ++i) {
      glEvalPoint2(i, j);
      glEvalPoint2(i, j + 1);
    }
    glEnd();
  }
  glPopMatrix();
  glDisable(GL_MAP2_COLOR_4);
  glDisable(GL_COLOR_MATERIAL);
  glutSwapBuffers();
}

static void idle(void) {
  glutPostRedisplay();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0 * w / h, 1.0 * w / h, -1.0, 1.0, 3.0, 12.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("bezier mesh");
  make_patch();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE); /* the patches are scaled */
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
