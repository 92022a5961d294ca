/* GLUT's fonts: every bitmap font by name, and the stroke fonts scaled and turned. A key
   press (from the event script) changes the colour of the last line. */
#include <GL/freeglut.h>

static const struct {
  void* font;
  const char* name;
} bitmap_fonts[] = {
    {GLUT_BITMAP_8_BY_13, "GLUT_BITMAP_8_BY_13"},
    {GLUT_BITMAP_9_BY_15, "GLUT_BITMAP_9_BY_15"},
    {GLUT_BITMAP_TIMES_ROMAN_10, "GLUT_BITMAP_TIMES_ROMAN_10"},
    {GLUT_BITMAP_TIMES_ROMAN_24, "GLUT_BITMAP_TIMES_ROMAN_24"},
    {GLUT_BITMAP_HELVETICA_10, "GLUT_BITMAP_HELVETICA_10"},
    {GLUT_BITMAP_HELVETICA_12, "GLUT_BITMAP_HELVETICA_12"},
    {GLUT_BITMAP_HELVETICA_18, "GLUT_BITMAP_HELVETICA_18"},
};

static int highlighted = 0;

static void display(void) {
  int width = glutGet(GLUT_WINDOW_WIDTH), height = glutGet(GLUT_WINDOW_HEIGHT);
  int y = height - 24;
  unsigned i;
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0, width, 0, height);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(0.9f, 0.9f, 0.8f);
  for (i = 0; i < sizeof bitmap_fonts / sizeof bitmap_fonts[0]; ++i) {
    glRasterPos2i(12, y);
    glutBitmapString(bitmap_fonts[i].font, (const unsigned char*)bitmap_fonts[i].name);
    y -= glutBitmapHeight(bitmap_fonts[i].font) + 6;
  }
  /* Stroke fonts are geometry: scale them to 0.25 pixel per unit and tilt them. */
  glColor3f(0.4f, 0.8f, 1.0f);
  glPushMatrix();
  glTranslatef(12.0f, (float)y - 30.0f, 0.0f);
  glScalef(0.25f, 0.25f, 1.0f);
  glutStrokeString(GLUT_STROKE_ROMAN, (const unsigned char*)"Stroke Roman");
  glPopMatrix();
  if (highlighted) glColor3f(1.0f, 0.5f, 0.3f);
  glPushMatrix();
  glTranslatef(12.0f, (float)y - 75.0f, 0.0f);
  glRotatef(4.0f, 0.0f, 0.0f, 1.0f);
  glScalef(0.22f, 0.22f, 1.0f);
  glutStrokeString(GLUT_STROKE_MONO_ROMAN, (const unsigned char*)"Mono Roman 0123");
  glPopMatrix();
  glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)key;
  (void)x;
  (void)y;
  highlighted = !highlighted;
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(440, 300);
  glutCreateWindow("text");
  glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
