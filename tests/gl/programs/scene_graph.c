/* A textbook scene graph: a solar system whose nodes (sun, planets, moons, a ring) each hold
 * a transform relative to the parent and a shape. The tree is walked with an explicit stack
 * of matrices (glPushMatrix per child, glPopMatrix when leaving it), no recursion. */
#include <GL/glu.h>
#include <GL/glut.h>

enum Shape { SHAPE_NONE, SHAPE_SPHERE, SHAPE_RING };

struct Node {
  int parent;  /* index of the parent node, -1 for the root */
  float orbit; /* distance from the parent */
  float speed; /* degrees per frame about the parent's y axis */
  float tilt;  /* degrees about x, applied before the orbit */
  float radius;
  enum Shape shape;
  float colour[3];
};

/* Children follow their parent, and siblings are listed after the whole subtree of the one
 * before them, so a preorder walk is a walk of the array. */
static const struct Node kNodes[] = {
    {-1, 0.0f, 0.0f, 0.0f, 1.0f, SHAPE_SPHERE, {1.0f, 0.85f, 0.2f}},
    {0, 2.0f, 9.0f, 0.0f, 0.25f, SHAPE_SPHERE, {0.7f, 0.6f, 0.5f}},
    {0, 3.3f, 6.0f, 10.0f, 0.4f, SHAPE_SPHERE, {0.2f, 0.4f, 1.0f}},
    {2, 0.7f, 30.0f, 20.0f, 0.12f, SHAPE_SPHERE, {0.8f, 0.8f, 0.8f}},
    {0, 5.0f, 3.0f, -15.0f, 0.6f, SHAPE_SPHERE, {0.9f, 0.6f, 0.3f}},
    {4, 0.0f, 0.0f, 25.0f, 0.9f, SHAPE_RING, {0.8f, 0.7f, 0.5f}},
    {4, 1.1f, 20.0f, 0.0f, 0.1f, SHAPE_SPHERE, {0.6f, 0.9f, 0.6f}},
    {4, 1.5f, -12.0f, 40.0f, 0.15f, SHAPE_SPHERE, {0.9f, 0.5f, 0.9f}},
};
static const int kNodeCount = (int)(sizeof kNodes / sizeof kNodes[0]);
static GLUquadric* quadric;
static int frame_count = 0;

static void draw_node(const struct Node* node) {
  glColor3fv(node->colour);
  if (node->shape == SHAPE_SPHERE) {
    gluSphere(quadric, node->radius, 20, 14);
  } else if (node->shape == SHAPE_RING) {
    glPushMatrix();
    glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
    gluDisk(quadric, node->radius * 0.8, node->radius * 1.3, 32, 2);
    glPopMatrix();
  }
}

static void display(void) {
  const GLfloat sun_light[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  int depth_of[16];
  int stack_depth = 0, k;
  glClearColor(0.0f, 0.0f, 0.05f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 5.0, 10.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glLightfv(GL_LIGHT0, GL_POSITION, sun_light);
  for (k = 0; k < kNodeCount; ++k) {
    const struct Node* node = &kNodes[k];
    const int depth = node->parent < 0 ? 0 : depth_of[node->parent] + 1;
    /* Leave the subtrees that this node is not part of. */
    while (stack_depth > depth) {
      glPopMatrix();
      --stack_depth;
    }
    glPushMatrix();
    ++stack_depth;
    depth_of[k] = depth;
    glRotatef(node->tilt, 1.0f, 0.0f, 0.0f);
    glRotatef(node->speed * frame_count + 40.0f * k, 0.0f, 1.0f, 0.0f);
    glTranslatef(node->orbit, 0.0f, 0.0f);
    if (k == 0) glDisable(GL_LIGHTING); /* the sun glows, lit by nothing */
    draw_node(node);
    if (k == 0) glEnable(GL_LIGHTING);
  }
  while (stack_depth > 0) {
    glPopMatrix();
    --stack_depth;
  }
  glutSwapBuffers();
  ++frame_count;
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, (double)w / (double)h, 1.0, 40.0);
  glMatrixMode(GL_MODELVIEW);
}

static void idle(void) {
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 240);
  glutCreateWindow("scene graph");
  quadric = gluNewQuadric();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
