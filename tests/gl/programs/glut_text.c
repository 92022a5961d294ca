/* GLUT text: every bitmap font through glRasterPos and glutBitmapCharacter, and the two
 * stroke fonts scaled and rotated on the modelview stack, with glutBitmapWidth and
 * glutStrokeWidth used to centre a line. */
#include <GL/glut.h>

static void bitmap_line(void* font, int x, int y, const char* text) {
  glRasterPos2i(x, y);
  for (; *text; ++text)
    glutBitmapCharacter(font, *text);
}

static int bitmap_length(void* font, const char* text) {
  int w = 0;
  for (; *text; ++text)
    w += glutBitmapWidth(font, *text);
  return w;
}

static void stroke_line(void* font, const char* text) {
  for (; *text; ++text)
    glutStrokeCharacter(font, *text);
}

static void display(void) {
  static const char* centred = "Centred by width";
  int width;
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1.0f, 1.0f, 1.0f);
  bitmap_line(GLUT_BITMAP_8_BY_13, 8, 280, "8 by 13: Hello, GL 1.x!");
  glColor3f(1.0f, 0.8f, 0.3f);
  bitmap_line(GLUT_BITMAP_9_BY_15, 8, 262, "9 by 15: {}[]()<>#%&");
  glColor3f(0.5f, 1.0f, 0.5f);
  bitmap_line(GLUT_BITMAP_TIMES_ROMAN_10, 8, 246, "Times Roman 10: the quick brown fox");
  bitmap_line(GLUT_BITMAP_TIMES_ROMAN_24, 8, 222, "Times 24 Qg");
  glColor3f(0.5f, 0.8f, 1.0f);
  bitmap_line(GLUT_BITMAP_HELVETICA_10, 8, 204, "Helvetica 10: 0123456789");
  bitmap_line(GLUT_BITMAP_HELVETICA_12, 8, 190, "Helvetica 12: jumps over");
  bitmap_line(GLUT_BITMAP_HELVETICA_18, 8, 172, "Helvetica 18: lazy dogs");
  width = bitmap_length(GLUT_BITMAP_HELVETICA_12, centred);
  glColor3f(1.0f, 0.4f, 0.4f);
  bitmap_line(GLUT_BITMAP_HELVETICA_12, (320 - width) / 2, 152, centred);
  glColor3f(0.9f, 0.9f, 0.3f);
  glPushMatrix();
  glTranslatef(10.0f, 90.0f, 0.0f);
  glScalef(0.25f, 0.25f, 1.0f);
  stroke_line(GLUT_STROKE_ROMAN, "Stroke Roman");
  glPopMatrix();
  glColor3f(0.3f, 0.9f, 0.9f);
  glPushMatrix();
  glTranslatef(20.0f, 20.0f, 0.0f);
  glRotatef(10.0f, 0.0f, 0.0f, 1.0f);
  glScalef(0.2f, 0.3f, 1.0f);
  glLineWidth(2.0f);
  stroke_line(GLUT_STROKE_MONO_ROMAN, "Mono 42");
  glLineWidth(1.0f);
  glPopMatrix();
  glColor3f(0.7f, 0.7f, 0.7f);
  glPushMatrix();
  width = 0;
  {
    const char* p = "width";
    for (; *p; ++p)
      width += glutStrokeWidth(GLUT_STROKE_ROMAN, *p);
  }
  glTranslatef(310.0f - 0.15f * width, 60.0f, 0.0f);
  glScalef(0.15f, 0.15f, 1.0f);
  stroke_line(GLUT_STROKE_ROMAN, "width");
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(320, 300);
  glutCreateWindow("GLUT text");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
