/* Every feedback type (GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE)
 * over the same primitives under a perspective projection: a point, a line, a triangle, a
 * bitmap at a raster position and a pass-through marker, every value printed. Texturing
 * is on, with a texture matrix, so that the texture coordinates are the transformed ones. */
#include <GL/glut.h>
#include <stdio.h>

static GLfloat buffer[1024];
static const GLubyte glyph[2] = {0xC0, 0xC0};

static void primitives(void) {
  glPassThrough(7.0f);
  glBegin(GL_POINTS);
  glColor4f(1.0f, 0.5f, 0.25f, 1.0f);
  glTexCoord2f(0.25f, 0.75f);
  glVertex3f(-1.0f, 1.0f, 0.0f);
  glEnd();
  glBegin(GL_LINES);
  glColor4f(0.0f, 1.0f, 0.0f, 0.5f);
  glTexCoord4f(0.0f, 0.0f, 0.5f, 1.0f);
  glVertex3f(-1.5f, -1.0f, 0.5f);
  glColor4f(0.0f, 0.0f, 1.0f, 1.0f);
  glTexCoord4f(1.0f, 0.5f, 0.0f, 2.0f);
  glVertex3f(1.0f, -1.0f, -1.5f);
  glEnd();
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glTexCoord2f(0.0f, 0.0f);
  glVertex3f(0.0f, 0.0f, 1.0f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glTexCoord2f(1.0f, 0.0f);
  glVertex3f(1.5f, 0.0f, 0.0f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glTexCoord2f(0.0f, 1.0f);
  glVertex3f(0.5f, 1.5f, -1.0f);
  glEnd();
  glColor3f(0.75f, 0.75f, 0.25f);
  glTexCoord2f(0.5f, 0.5f);
  glRasterPos3f(-1.0f, -0.5f, 1.0f);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1); /* the glyph's rows are one byte each */
  glBitmap(2, 2, 0.0f, 0.0f, 3.0f, 0.0f, glyph);
  glPassThrough(8.0f);
}

static const char* token_name(int token) {
  switch (token) {
    case GL_POINT_TOKEN:
      return "point";
    /* Mesa reports GL_LINE_TOKEN where GL resets the stipple: both print alike. */
    case GL_LINE_TOKEN:
    case GL_LINE_RESET_TOKEN:
      return "line";
    case GL_POLYGON_TOKEN:
      return "polygon";
    case GL_BITMAP_TOKEN:
      return "bitmap";
    case GL_DRAW_PIXEL_TOKEN:
      return "draw pixels";
    case GL_COPY_PIXEL_TOKEN:
      return "copy pixels";
    case GL_PASS_THROUGH_TOKEN:
      return "pass through";
    default:
      return "unknown";
  }
}

static void run(GLenum type, const char* name, int values_per_vertex) {
  GLint count, at = 0, type_back = 0, size_back = 0;
  glFeedbackBuffer(1024, type, buffer);
  glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &type_back);
  glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &size_back);
  glRenderMode(GL_FEEDBACK);
  primitives();
  count = glRenderMode(GL_RENDER);
  printf("%s (type 0x%04x, size %d): %d values\n", name, (unsigned)type_back, (int)size_back,
         (int)count);
  while (at < count) {
    const int token = (int)buffer[at++];
    int vertices = 1, v, k;
    printf("  %s", token_name(token));
    if (token == GL_PASS_THROUGH_TOKEN) {
      printf(" %.1f\n", buffer[at++]);
      continue;
    }
    if (token == GL_LINE_TOKEN || token == GL_LINE_RESET_TOKEN) vertices = 2;
    if (token == GL_POLYGON_TOKEN) vertices = (int)buffer[at++];
    printf("\n");
    for (v = 0; v < vertices; ++v) {
      printf("   ");
      for (k = 0; k < values_per_vertex; ++k)
        printf(" %.3f", buffer[at++]);
      printf("\n");
    }
  }
}

static void display(void) {
  static int printed = 0;
  if (!printed) {
    static const GLubyte texel[4] = {255, 255, 255, 255};
    printed = 1;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.5f, 0.0f, 0.0f);
    glScalef(2.0f, 1.0f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    run(GL_2D, "GL_2D", 2);
    run(GL_3D, "GL_3D", 3);
    run(GL_3D_COLOR, "GL_3D_COLOR", 7);
    run(GL_3D_COLOR_TEXTURE, "GL_3D_COLOR_TEXTURE", 11);
    run(GL_4D_COLOR_TEXTURE, "GL_4D_COLOR_TEXTURE", 12);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_TEXTURE_2D);
  }
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  primitives();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(60.0, (double)w / h, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(128, 128);
  glutCreateWindow("feedback_types");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
