/* Feedback mode with GL_3D_COLOR: points, lines, strips and loops (GL_LINE_RESET_TOKEN where
 * the stipple restarts), lines and polygons clipped by the view volume and a user plane,
 * lit polygons, culling, polygon modes, and glPassThrough markers. Points
 * and lines are printed token by token. A polygon may reach feedback as one polygon or as
 * triangles, so sections of polygons (markers 100 and up) are printed in a canonical form:
 * the total window area, the distinct vertices and the distinct line segments, sorted. */
#include <GL/glut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define VERTEX_VALUES 7
static GLfloat buffer[4096];

typedef struct {
  char text[96];
} Entry;
static Entry points[256], segments[256];
static int n_points, n_segments;
static double area;

static void vertex_text(const GLfloat* v, char* out, size_t size) {
  snprintf(out, size, "(%.2f %.2f %.3f | %.2f %.2f %.2f %.2f)", v[0], v[1], v[2], v[3], v[4], v[5],
           v[6]);
}

static int compare(const void* a, const void* b) {
  return strcmp(((const Entry*)a)->text, ((const Entry*)b)->text);
}

static void add(Entry* list, int* n, const char* text) {
  int i;
  for (i = 0; i < *n; ++i)
    if (strcmp(list[i].text, text) == 0) return;
  if (*n < 256) strcpy(list[(*n)++].text, text);
}

static void flush_section(void) {
  int i;
  if (n_points == 0 && n_segments == 0) return;
  printf("  area %.1f\n", area);
  qsort(points, (size_t)n_points, sizeof(Entry), compare);
  qsort(segments, (size_t)n_segments, sizeof(Entry), compare);
  for (i = 0; i < n_points; ++i)
    printf("  vertex %s\n", points[i].text);
  for (i = 0; i < n_segments; ++i)
    printf("  segment %s\n", segments[i].text);
  n_points = n_segments = 0;
  area = 0;
}

static void print_buffer(GLint count) {
  GLint at = 0;
  int canonical = 0;
  char a[48], b[48], pair[96];
  while (at < count) {
    const int token = (int)buffer[at++];
    if (token == GL_PASS_THROUGH_TOKEN) {
      flush_section();
      canonical = buffer[at] >= 100.0f;
      printf("marker %.0f\n", buffer[at++]);
    } else if (token == GL_POINT_TOKEN) {
      vertex_text(&buffer[at], a, sizeof a);
      if (canonical)
        add(points, &n_points, a);
      else
        printf("  point %s\n", a);
      at += VERTEX_VALUES;
    } else if (token == GL_LINE_TOKEN || token == GL_LINE_RESET_TOKEN) {
      vertex_text(&buffer[at], a, sizeof a);
      vertex_text(&buffer[at + VERTEX_VALUES], b, sizeof b);
      if (canonical) {
        /* Undirected: the smaller end first. */
        if (strcmp(a, b) < 0)
          snprintf(pair, sizeof pair, "%s %s", a, b);
        else
          snprintf(pair, sizeof pair, "%s %s", b, a);
        add(segments, &n_segments, pair);
      } else {
        /* GL resets the stipple (GL_LINE_RESET_TOKEN) at each line of GL_LINES and at
         * the start of each strip and loop; Mesa reports GL_LINE_TOKEN there, so both
         * tokens print alike. */
        printf("  line %s %s\n", a, b);
      }
      at += 2 * VERTEX_VALUES;
    } else if (token == GL_POLYGON_TOKEN) {
      const int n = (int)buffer[at++];
      int i;
      for (i = 0; i < n; ++i) {
        const GLfloat* p = &buffer[at + i * VERTEX_VALUES];
        const GLfloat* q = &buffer[at + ((i + 1) % n) * VERTEX_VALUES];
        vertex_text(p, a, sizeof a);
        add(points, &n_points, a);
        area += 0.5 * ((double)p[0] * q[1] - (double)q[0] * p[1]);
      }
      at += n * VERTEX_VALUES;
    } else {
      printf("  unexpected token %d\n", token);
      break;
    }
  }
  flush_section();
}

static void lines_and_points(void) {
  glPassThrough(1.0f); /* points: the third is outside the view and clipped away */
  glBegin(GL_POINTS);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex3f(10.0f, 20.0f, 0.5f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex3f(100.5f, 60.25f, -0.5f);
  glVertex3f(300.0f, 60.0f, 0.0f);
  glEnd();
  glPassThrough(2.0f); /* independent lines, one clipped at the right edge */
  glBegin(GL_LINES);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(10.0f, 10.0f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(50.0f, 90.0f);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex3f(200.0f, 100.0f, 0.5f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex3f(300.0f, 150.0f, -0.5f);
  glEnd();
  glPassThrough(3.0f); /* a strip whose first segment is outside: the reset moves on */
  glColor3f(0.5f, 0.5f, 0.5f);
  glBegin(GL_LINE_STRIP);
  glVertex2f(-50.0f, 10.5f);
  glVertex2f(-10.0f, 30.5f);
  glVertex2f(40.5f, 30.5f);
  glVertex2f(40.5f, 80.5f);
  glEnd();
  glPassThrough(4.0f); /* a loop */
  glBegin(GL_LINE_LOOP);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(120.5f, 120.5f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(160.5f, 120.5f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(160.5f, 160.5f);
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex2f(120.5f, 160.5f);
  glEnd();
}

static void polygons(void) {
  static const GLfloat light_position[4] = {0.0f, 0.5f, 1.0f, 0.0f};
  static const GLfloat diffuse[4] = {0.8f, 0.6f, 0.2f, 1.0f};
  static const GLdouble plane[4] = {-1.0, 0.0, 0.0, 200.0}; /* keeps x <= 200 */
  glPassThrough(100.0f);                                    /* a lit quad */
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex2f(20.0f, 20.0f);
  glNormal3f(0.6f, 0.0f, 0.8f);
  glVertex2f(80.0f, 20.0f);
  glNormal3f(0.0f, 0.6f, 0.8f);
  glVertex2f(80.0f, 80.0f);
  glNormal3f(-0.6f, 0.0f, 0.8f);
  glVertex2f(20.0f, 80.0f);
  glEnd();
  glDisable(GL_LIGHTING);
  glPassThrough(101.0f); /* a triangle clipped by the left edge */
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex3f(-40.0f, 100.0f, 0.5f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex3f(60.0f, 120.0f, 0.0f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex3f(20.0f, 200.0f, -0.5f);
  glEnd();
  glPassThrough(102.0f); /* a triangle clipped by a user plane */
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex2f(150.0f, 20.0f);
  glColor3f(0.0f, 1.0f, 1.0f);
  glVertex2f(250.0f, 40.0f);
  glColor3f(1.0f, 0.0f, 1.0f);
  glVertex2f(180.0f, 90.0f);
  glEnd();
  glDisable(GL_CLIP_PLANE0);
  glPassThrough(103.0f); /* back faces culled: only the counter-clockwise triangle is left */
  glEnable(GL_CULL_FACE);
  glColor3f(0.2f, 0.4f, 0.6f);
  glBegin(GL_TRIANGLES);
  glVertex2f(100.0f, 100.0f);
  glVertex2f(100.0f, 140.0f);
  glVertex2f(140.0f, 100.0f);
  glVertex2f(150.0f, 100.0f);
  glVertex2f(190.0f, 100.0f);
  glVertex2f(150.0f, 140.0f);
  glEnd();
  glDisable(GL_CULL_FACE);
  glPassThrough(104.0f); /* a polygon in line mode, its top clipped away */
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(0.9f, 0.9f, 0.9f);
  glBegin(GL_POLYGON);
  glVertex2f(30.5f, 150.5f);
  glVertex2f(70.5f, 150.5f);
  glVertex2f(90.5f, 180.5f);
  glVertex2f(50.5f, 290.5f);
  glVertex2f(10.5f, 180.5f);
  glEnd();
  glPassThrough(105.0f); /* a quad in point mode */
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glRectf(200.0f, 200.0f, 240.0f, 230.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

static void display(void) {
  static int printed = 0;
  if (!printed) {
    GLint count;
    printed = 1;
    glFeedbackBuffer(4096, GL_3D_COLOR, buffer);
    glRenderMode(GL_FEEDBACK);
    lines_and_points();
    count = glRenderMode(GL_RENDER);
    printf("points and lines: %d values\n", (int)count);
    print_buffer(count);

    glFeedbackBuffer(4096, GL_3D_COLOR, buffer);
    glRenderMode(GL_FEEDBACK);
    polygons();
    count = glRenderMode(GL_RENDER);
    print_buffer(count);

    /* Overflow: three 3D points need 12 values. */
    glFeedbackBuffer(10, GL_3D, buffer);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glVertex2f(10.0f, 10.0f);
    glVertex2f(20.0f, 10.0f);
    glVertex2f(30.0f, 10.0f);
    glEnd();
    printf("overflow: %d\n", (int)glRenderMode(GL_RENDER));
    printf("first values: %.0f %.2f %.2f\n", buffer[0], buffer[1], buffer[2]);
  }
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  lines_and_points();
  polygons();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(256, 256);
  glutCreateWindow("feedback_buffer");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
