/* Vertex arrays: glDrawArrays with every primitive, glDrawElements with unsigned byte, short
 * and int indices, glArrayElement inside glBegin/glEnd, and strided arrays of structs. */
#include <GL/glut.h>
#include <stddef.h>

struct Vertex {
  GLfloat position[3];
  GLubyte colour[4];
  GLfloat pad;
};

static GLfloat grid_xy[2 * 25];
static GLfloat grid_rgb[3 * 25];
static struct Vertex hexagon[7];

static void make_data(void) {
  static const GLfloat hx[7][2] = {{0, 0},  {1, 0},          {0.5f, 0.87f}, {-0.5f, 0.87f},
                                   {-1, 0}, {-0.5f, -0.87f}, {0.5f, -0.87f}};
  int i, j;
  for (j = 0; j < 5; ++j)
    for (i = 0; i < 5; ++i) {
      const int k = j * 5 + i;
      grid_xy[2 * k] = 0.06f * i + 0.01f * j;
      grid_xy[2 * k + 1] = 0.08f * j;
      grid_rgb[3 * k] = i / 4.0f;
      grid_rgb[3 * k + 1] = j / 4.0f;
      grid_rgb[3 * k + 2] = 0.5f;
    }
  for (i = 0; i < 7; ++i) {
    hexagon[i].position[0] = 0.2f * hx[i][0];
    hexagon[i].position[1] = 0.2f * hx[i][1];
    hexagon[i].position[2] = 0.0f;
    hexagon[i].colour[0] = (GLubyte)(i * 36);
    hexagon[i].colour[1] = (GLubyte)(255 - i * 36);
    hexagon[i].colour[2] = 200;
    hexagon[i].colour[3] = 255;
    hexagon[i].pad = 0.0f;
  }
}

static void at(float x, float y) {
  glLoadIdentity();
  glTranslatef(x, y, 0.0f);
}

static void display(void) {
  static const GLubyte strip_bytes[10] = {0, 5, 1, 6, 2, 7, 3, 8, 4, 9};
  static const GLushort quad_shorts[8] = {5, 6, 11, 10, 7, 8, 13, 12};
  static const GLuint fan_ints[7] = {12, 6, 7, 8, 13, 18, 17};
  static const GLubyte hex_fan[8] = {0, 1, 2, 3, 4, 5, 6, 1};
  static const GLenum modes[6] = {GL_POINTS,    GL_LINES,     GL_LINE_STRIP,
                                  GL_LINE_LOOP, GL_TRIANGLES, GL_QUAD_STRIP};
  int k;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, grid_xy);
  glColorPointer(3, GL_FLOAT, 0, grid_rgb);
  for (k = 0; k < 6; ++k) {
    at(-0.95f + 0.32f * k, 0.5f);
    glDrawArrays(modes[k], 0, 25);
  }
  at(-0.95f, 0.0f);
  glDrawElements(GL_TRIANGLE_STRIP, 10, GL_UNSIGNED_BYTE, strip_bytes);
  at(-0.45f, 0.0f);
  glDrawElements(GL_QUADS, 8, GL_UNSIGNED_SHORT, quad_shorts);
  at(0.05f, 0.0f);
  glDrawElements(GL_TRIANGLE_FAN, 7, GL_UNSIGNED_INT, fan_ints);
  at(0.55f, 0.0f);
  glDrawArrays(GL_TRIANGLES, 3, 18); /* a first vertex other than zero */
  /* glArrayElement between glBegin and glEnd, mixed with immediate-mode calls. */
  at(-0.95f, -0.55f);
  glBegin(GL_POLYGON);
  glArrayElement(0);
  glArrayElement(4);
  glArrayElement(24);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(0.0f, 0.45f);
  glEnd();
  /* Strided arrays inside an array of structs, unsigned byte colours. */
  glVertexPointer(3, GL_FLOAT, sizeof(struct Vertex), hexagon[0].position);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(struct Vertex), hexagon[0].colour);
  at(-0.1f, -0.55f);
  glDrawElements(GL_TRIANGLE_FAN, 8, GL_UNSIGNED_BYTE, hex_fan);
  /* The colour array off: the current colour applies to every vertex. */
  glDisableClientState(GL_COLOR_ARRAY);
  glColor3f(0.9f, 0.9f, 0.2f);
  at(0.55f, -0.55f);
  glDrawArrays(GL_LINE_LOOP, 1, 6);
  glDisableClientState(GL_VERTEX_ARRAY);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(320, 240);
  glutCreateWindow("vertex arrays");
  make_data();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
