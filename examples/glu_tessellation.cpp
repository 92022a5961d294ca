// GLU's tessellator through rastrum's GL front end (librastrum-glu.so over
// librastrum-gl.so): four sets of contours, one a row, each filled under the five winding
// rules, one a column (odd, nonzero, positive, negative, abs_geq_two). The input contours
// are drawn thin and grey, the region's boundary (GLU_TESS_BOUNDARY_ONLY) white.
// Writes PATH (default glu-tessellation.png).
#include <GL/glu.h>
#include <GL/rastrum.h>

#include <cmath>
#include <cstdio>
#include <deque>
#include <string>
#include <vector>

#include "rastrum/core/image.hpp"
#include "rastrum/io/png.hpp"

namespace {

constexpr int kCell = 128;
constexpr int kColumns = 5;
constexpr int kRows = 4;
constexpr double kPi = 3.14159265358979323846;

struct Point {
  GLdouble xyz[3];
};
using Contour = std::vector<Point>;

// Crossing vertices live until the picture is drawn.
std::deque<Point> made;

void GLAPIENTRY combine(GLdouble coords[3], void* /*data*/[4], GLfloat /*weights*/[4], void** out) {
  made.push_back({{coords[0], coords[1], coords[2]}});
  *out = made.back().xyz;
}

Contour circle(double cx, double cy, double r, bool ccw, int n = 48) {
  Contour c;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n * (ccw ? 1 : -1);
    c.push_back({{cx + r * std::cos(a), cy + r * std::sin(a), 0}});
  }
  return c;
}

Contour rectangle(double x0, double y0, double x1, double y1, bool ccw) {
  Contour c = {{{x0, y0, 0}}, {{x1, y0, 0}}, {{x1, y1, 0}}, {{x0, y1, 0}}};
  if (!ccw) std::swap(c[1], c[3]);
  return c;
}

std::vector<Contour> row_contours(int row) {
  switch (row) {
    case 0: {  // a pentagram: the points wind once, the middle twice
      Contour star;
      for (int i = 0; i < 5; ++i) {
        const double a = kPi / 2 + 2 * kPi * (2 * i) / 5;
        star.push_back({{0.9 * std::cos(a), 0.9 * std::sin(a) - 0.05, 0}});
      }
      return {star};
    }
    case 1:  // three nested counter-clockwise rectangles: windings 1, 2, 3
      return {rectangle(-0.9, -0.9, 0.9, 0.9, true), rectangle(-0.6, -0.6, 0.6, 0.6, true),
              rectangle(-0.3, -0.3, 0.3, 0.3, true)};
    case 2:  // the middle one turned round: windings 1, 0, 1
      return {rectangle(-0.9, -0.9, 0.9, 0.9, true), rectangle(-0.6, -0.6, 0.6, 0.6, false),
              rectangle(-0.3, -0.3, 0.3, 0.3, true)};
    default:  // two discs counter-clockwise and one clockwise: windings -1 to 2
      return {circle(-0.3, 0.2, 0.55, true), circle(0.3, 0.2, 0.55, true),
              circle(0.0, -0.3, 0.55, false)};
  }
}

void tessellate(GLUtesselator* tess, std::vector<Contour>& contours) {
  gluTessBeginPolygon(tess, nullptr);
  for (Contour& contour : contours) {
    gluTessBeginContour(tess);
    for (Point& p : contour)
      gluTessVertex(tess, p.xyz, p.xyz);
    gluTessEndContour(tess);
  }
  gluTessEndPolygon(tess);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "glu-tessellation.png";
  const int width = kColumns * kCell, height = kRows * kCell;
  RastrumContext* context = rastrumCreateContext(width, height);
  if (!context || !rastrumMakeCurrent(context)) {
    std::fprintf(stderr, "glu_tessellation: no GL context\n");
    return 1;
  }
  glClearColor(0.09f, 0.1f, 0.13f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  GLUtesselator* tess = gluNewTess();
  if (!tess) return 1;
  gluTessCallback(tess, GLU_TESS_BEGIN, reinterpret_cast<_GLUfuncptr>(glBegin));
  gluTessCallback(tess, GLU_TESS_VERTEX, reinterpret_cast<_GLUfuncptr>(glVertex3dv));
  gluTessCallback(tess, GLU_TESS_END, reinterpret_cast<_GLUfuncptr>(glEnd));
  gluTessCallback(tess, GLU_TESS_COMBINE, reinterpret_cast<_GLUfuncptr>(combine));
  gluTessNormal(tess, 0, 0, 1);
  const GLenum rules[kColumns] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO,
                                  GLU_TESS_WINDING_POSITIVE, GLU_TESS_WINDING_NEGATIVE,
                                  GLU_TESS_WINDING_ABS_GEQ_TWO};
  const GLfloat fills[kRows][3] = {
      {0.85f, 0.62f, 0.25f}, {0.35f, 0.7f, 0.45f}, {0.4f, 0.55f, 0.9f}, {0.8f, 0.4f, 0.7f}};
  for (int row = 0; row < kRows; ++row)
    for (int column = 0; column < kColumns; ++column) {
      // Row 0 at the top of the picture; GL's window origin is at the bottom.
      glViewport(column * kCell, (kRows - 1 - row) * kCell, kCell, kCell);
      glMatrixMode(GL_PROJECTION);
      glLoadIdentity();
      gluOrtho2D(-1.05, 1.05, -1.05, 1.05);
      glMatrixMode(GL_MODELVIEW);
      glLoadIdentity();
      std::vector<Contour> contours = row_contours(row);
      gluTessProperty(tess, GLU_TESS_WINDING_RULE, rules[column]);
      gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, GL_FALSE);
      glColor3fv(fills[row]);
      tessellate(tess, contours);
      glColor3f(0.45f, 0.45f, 0.5f);
      for (const Contour& contour : contours) {
        glBegin(GL_LINE_LOOP);
        for (const Point& p : contour)
          glVertex3dv(p.xyz);
        glEnd();
      }
      gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
      glColor3f(1.0f, 1.0f, 1.0f);
      tessellate(tess, contours);
    }
  gluDeleteTess(tess);
  glFinish();

  int buffer_width = 0, buffer_height = 0;
  const unsigned char* pixels = rastrumGetColorBuffer(context, &buffer_width, &buffer_height);
  auto image = rastrum::Image::create(buffer_width, buffer_height);
  if (!pixels || !image) return 1;
  for (int y = 0; y < buffer_height; ++y)
    for (int x = 0; x < buffer_width; ++x) {
      const unsigned char* p = pixels + 4 * (std::size_t(y) * buffer_width + x);
      image->at(x, y) = rastrum::Rgba8{p[0], p[1], p[2], 255};
    }
  rastrumDestroyContext(context);
  const rastrum::Status written = rastrum::io::write_png(*image, path);
  if (!written) {
    std::fprintf(stderr, "glu_tessellation: %s\n", written.message().c_str());
    return 1;
  }
  return 0;
}
