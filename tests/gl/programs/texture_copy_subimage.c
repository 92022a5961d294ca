/* Render to texture the GL 1.1 way: a shaded triangle is drawn, copied into a texture
 * with glCopyTexImage2D, part of it replaced with glTexSubImage2D and glCopyTexSubImage2D,
 * and the texture drawn on a tilted quad; glGetTexImage reads the image back and a row of
 * it is printed. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static void display(void) {
  static const GLubyte patch[8 * 8 * 4] = {0};
  GLubyte* all;
  int i;
  glViewport(0, 0, 256, 256);
  glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 256, 0, 256, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(4, 4);
  glColor3f(0, 1, 0);
  glVertex2f(60, 10);
  glColor3f(0, 0, 1);
  glVertex2f(20, 60);
  glEnd();
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 64, 64, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 40, 40, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, patch);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 48, 0, 8, 8, 16, 16);
  all = (GLubyte*)malloc(64 * 64 * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, all);
  printf("row 10:");
  for (i = 0; i < 64; i += 7)
    printf(" %d,%d,%d", all[(10 * 64 + i) * 4], all[(10 * 64 + i) * 4 + 1],
           all[(10 * 64 + i) * 4 + 2]);
  printf("\n");
  free(all);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -3);
  glRotatef(-50, 1, 0, 0);
  glRotatef(20, 0, 0, 1);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(-1, -1);
  glTexCoord2f(1, 0);
  glVertex2f(1, -1);
  glTexCoord2f(1, 1);
  glVertex2f(1, 1);
  glTexCoord2f(0, 1);
  glVertex2f(-1, 1);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA);
  glutInitWindowSize(256, 256);
  glutCreateWindow("copy to texture");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
