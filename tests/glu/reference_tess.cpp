// Mesa's GLU tessellator: reads polygons, one a line, from standard input and writes what it
// sends for each: the triangles (fans and strips unrolled) or boundary loops, in
// hexadecimal floating point, then the errors and "end".
//
// A line: "poly RULE BOUNDARY CONTOURS" then, per contour, its vertex count and the x, y of
// each vertex (z is 0; the normal is (0, 0, 1)).
#include <GL/glu.h>

#include <cstdio>
#include <deque>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct V {
  GLdouble xyz[3];
};

std::deque<V> made;
GLenum type = 0;
std::vector<const V*> current;

void GLAPIENTRY on_begin(GLenum t) {
  type = t;
  current.clear();
}
void GLAPIENTRY on_vertex(void* v) {
  current.push_back(static_cast<const V*>(v));
}
void GLAPIENTRY on_error(GLenum e) {
  std::printf("error %u\n", e);
}
void GLAPIENTRY on_combine(GLdouble xyz[3], void* [4], GLfloat[4], void** out) {
  made.push_back({{xyz[0], xyz[1], xyz[2]}});
  *out = &made.back();
}

void triangle(const V* a, const V* b, const V* c) {
  std::printf("tri %a %a %a %a %a %a\n", a->xyz[0], a->xyz[1], b->xyz[0], b->xyz[1], c->xyz[0],
              c->xyz[1]);
}

void GLAPIENTRY on_end() {
  const auto& v = current;
  if (type == GL_TRIANGLES) {
    for (std::size_t i = 0; i + 2 < v.size(); i += 3)
      triangle(v[i], v[i + 1], v[i + 2]);
  } else if (type == GL_TRIANGLE_FAN) {
    for (std::size_t i = 1; i + 1 < v.size(); ++i)
      triangle(v[0], v[i], v[i + 1]);
  } else if (type == GL_TRIANGLE_STRIP) {
    for (std::size_t i = 0; i + 2 < v.size(); ++i) {
      if (i % 2 == 0) {
        triangle(v[i], v[i + 1], v[i + 2]);
      } else {
        triangle(v[i + 1], v[i], v[i + 2]);
      }
    }
  } else if (type == GL_LINE_LOOP) {
    std::printf("loop %zu", v.size());
    for (const V* p : v)
      std::printf(" %a %a", p->xyz[0], p->xyz[1]);
    std::printf("\n");
  }
}

}  // namespace

int main() {
  GLUtesselator* tess = gluNewTess();
  gluTessCallback(tess, GLU_TESS_BEGIN, reinterpret_cast<_GLUfuncptr>(on_begin));
  gluTessCallback(tess, GLU_TESS_VERTEX, reinterpret_cast<_GLUfuncptr>(on_vertex));
  gluTessCallback(tess, GLU_TESS_END, reinterpret_cast<_GLUfuncptr>(on_end));
  gluTessCallback(tess, GLU_TESS_ERROR, reinterpret_cast<_GLUfuncptr>(on_error));
  gluTessCallback(tess, GLU_TESS_COMBINE, reinterpret_cast<_GLUfuncptr>(on_combine));
  gluTessNormal(tess, 0, 0, 1);
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    std::string word;
    unsigned rule = 0;
    int boundary = 0, contours = 0;
    if (!(in >> word >> rule >> boundary >> contours) || word != "poly") return 2;
    std::vector<std::vector<V>> polygon(contours);
    for (auto& contour : polygon) {
      int n = 0;
      in >> n;
      for (int i = 0; i < n; ++i) {
        std::string x, y;
        in >> x >> y;
        contour.push_back({{std::strtod(x.c_str(), nullptr), std::strtod(y.c_str(), nullptr), 0}});
      }
    }
    made.clear();
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, rule);
    gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, boundary);
    gluTessBeginPolygon(tess, nullptr);
    for (auto& contour : polygon) {
      gluTessBeginContour(tess);
      for (V& v : contour)
        gluTessVertex(tess, v.xyz, &v);
      gluTessEndContour(tess);
    }
    gluTessEndPolygon(tess);
    std::printf("end\n");
  }
  gluDeleteTess(tess);
  return 0;
}
