// The GLU tessellator against independent oracles: the winding number of sample points
// computed directly from the contours, exact areas in integer arithmetic, the boundary
// loops' own winding numbers and Mesa's libGLU (in a reference program); plus the call
// sequence, properties and bad input.
#include <GL/glu.h>
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "glu/reference_process.hpp"
#include "glu/tess_p.hpp"

namespace {

struct Vtx {
  double xyz[3];
};

using Contours = std::vector<std::vector<Vtx>>;

struct Tri {
  const Vtx* v[3];
  bool flag[3];
};

// Records what the tessellator sends, as triangles (fans and strips unrolled) or loops.
struct Recording {
  std::vector<Tri> triangles;
  std::vector<std::vector<const Vtx*>> loops;
  std::vector<GLenum> errors;
  std::vector<GLenum> types;
  std::deque<Vtx> made;  // vertices made by the combine callback
  int combines = 0;
  double worst_combine = 0;
  bool provide_combine = true;
  // Current primitive.
  GLenum type = 0;
  std::vector<const Vtx*> current;
  std::vector<bool> flags;
  bool flag = true;
  bool in_primitive = false;
  bool nested = false;
  void* polygon_data = nullptr;
  bool data_mismatch = false;
};

Recording* rec = nullptr;

void GLAPIENTRY on_begin(GLenum type) {
  if (rec->in_primitive) rec->nested = true;
  rec->in_primitive = true;
  rec->type = type;
  rec->types.push_back(type);
  rec->current.clear();
  rec->flags.clear();
}
void GLAPIENTRY on_vertex(void* data) {
  rec->current.push_back(static_cast<const Vtx*>(data));
  rec->flags.push_back(rec->flag);
}
void GLAPIENTRY on_edge_flag(GLboolean flag) {
  rec->flag = flag != GL_FALSE;
}
void GLAPIENTRY on_end() {
  rec->in_primitive = false;
  const auto& c = rec->current;
  if (rec->type == GL_TRIANGLES) {
    for (std::size_t i = 0; i + 2 < c.size(); i += 3)
      rec->triangles.push_back(
          {{c[i], c[i + 1], c[i + 2]}, {rec->flags[i], rec->flags[i + 1], rec->flags[i + 2]}});
  } else if (rec->type == GL_TRIANGLE_FAN) {
    for (std::size_t i = 1; i + 1 < c.size(); ++i)
      rec->triangles.push_back({{c[0], c[i], c[i + 1]}, {true, true, true}});
  } else if (rec->type == GL_TRIANGLE_STRIP) {
    for (std::size_t i = 0; i + 2 < c.size(); ++i) {
      if (i % 2 == 0) {
        rec->triangles.push_back({{c[i], c[i + 1], c[i + 2]}, {true, true, true}});
      } else {
        rec->triangles.push_back({{c[i + 1], c[i], c[i + 2]}, {true, true, true}});
      }
    }
  } else if (rec->type == GL_LINE_LOOP) {
    rec->loops.push_back(c);
  }
}
void GLAPIENTRY on_error(GLenum error) {
  rec->errors.push_back(error);
}
void GLAPIENTRY on_combine(GLdouble xyz[3], void* data[4], GLfloat weights[4], void** out) {
  ++rec->combines;
  if (!rec->provide_combine) return;
  // The weights must reproduce the new vertex from the ones it is made of.
  double p[3] = {0, 0, 0}, scale = 1;
  for (int i = 0; i < 4; ++i) {
    if (!data[i]) continue;
    for (int k = 0; k < 3; ++k) {
      p[k] += weights[i] * static_cast<Vtx*>(data[i])->xyz[k];
      scale = std::max(scale, std::fabs(static_cast<Vtx*>(data[i])->xyz[k]));
    }
  }
  for (int k = 0; k < 3; ++k)
    rec->worst_combine = std::max(rec->worst_combine, std::fabs(p[k] - xyz[k]) / scale);
  rec->made.push_back({{xyz[0], xyz[1], xyz[2]}});
  *out = &rec->made.back();
}

// The _DATA forms, checking that the polygon's data comes back.
void GLAPIENTRY on_begin_data(GLenum type, void* d) {
  if (d != rec->polygon_data) rec->data_mismatch = true;
  on_begin(type);
}
void GLAPIENTRY on_vertex_data(void* v, void* d) {
  if (d != rec->polygon_data) rec->data_mismatch = true;
  on_vertex(v);
}
void GLAPIENTRY on_end_data(void* d) {
  if (d != rec->polygon_data) rec->data_mismatch = true;
  on_end();
}
void GLAPIENTRY on_error_data(GLenum e, void* d) {
  if (d != rec->polygon_data) rec->data_mismatch = true;
  on_error(e);
}
void GLAPIENTRY on_combine_data(GLdouble xyz[3], void* data[4], GLfloat w[4], void** out, void* d) {
  if (d != rec->polygon_data) rec->data_mismatch = true;
  on_combine(xyz, data, w, out);
}

_GLUfuncptr fn(auto f) {
  return reinterpret_cast<_GLUfuncptr>(f);
}

struct Tess {
  GLUtesselator* t = gluNewTess();
  Tess() {
    gluTessCallback(t, GLU_TESS_BEGIN, fn(on_begin));
    gluTessCallback(t, GLU_TESS_VERTEX, fn(on_vertex));
    gluTessCallback(t, GLU_TESS_END, fn(on_end));
    gluTessCallback(t, GLU_TESS_ERROR, fn(on_error));
    gluTessCallback(t, GLU_TESS_COMBINE, fn(on_combine));
  }
  ~Tess() { gluDeleteTess(t); }
};

void run(GLUtesselator* t, Contours& contours, Recording& r, void* data = nullptr) {
  rec = &r;
  r.polygon_data = data;
  gluTessBeginPolygon(t, data);
  for (auto& contour : contours) {
    gluTessBeginContour(t);
    for (auto& v : contour)
      gluTessVertex(t, v.xyz, &v);
    gluTessEndContour(t);
  }
  gluTessEndPolygon(t);
}

// Winding number of (x, y) about the contours (in the xy plane), by crossings of a ray
// towards +x, with long double cross products (the sample points keep away from edges).
long long winding(const Contours& contours, double x, double y) {
  long long w = 0;
  for (const auto& c : contours) {
    for (std::size_t i = 0; i < c.size(); ++i) {
      const double* a = c[i].xyz;
      const double* b = c[(i + 1) % c.size()].xyz;
      const long double cross = (static_cast<long double>(b[0]) - a[0]) * (y - a[1]) -
                                (static_cast<long double>(b[1]) - a[1]) * (x - a[0]);
      if (a[1] <= y && b[1] > y && cross > 0) ++w;
      if (a[1] > y && b[1] <= y && cross < 0) --w;
    }
  }
  return w;
}

bool rule_inside(GLenum rule, long long w) {
  switch (rule) {
    case GLU_TESS_WINDING_ODD:
      return w % 2 != 0;
    case GLU_TESS_WINDING_NONZERO:
      return w != 0;
    case GLU_TESS_WINDING_POSITIVE:
      return w > 0;
    case GLU_TESS_WINDING_NEGATIVE:
      return w < 0;
    default:
      return std::llabs(w) >= 2;
  }
}

long double cross3(const double* a, const double* b, double x, double y) {
  return (static_cast<long double>(b[0]) - a[0]) * (y - a[1]) -
         (static_cast<long double>(b[1]) - a[1]) * (x - a[0]);
}

// Distance-like margin of (x, y) from the segment a-b's line, scaled by its length.
double line_distance(const double* a, const double* b, double x, double y) {
  const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
  if (len == 0) return std::hypot(x - a[0], y - a[1]);
  return std::fabs(static_cast<double>(cross3(a, b, x, y))) / len;
}

// Whether a sample is too near an input edge or an output edge to judge (crossing vertices
// are rounded).
bool near_edges(const Contours& contours, const std::vector<Tri>& tris, double x, double y,
                double eps) {
  for (const auto& c : contours)
    for (std::size_t i = 0; i < c.size(); ++i)
      if (line_distance(c[i].xyz, c[(i + 1) % c.size()].xyz, x, y) < eps) return true;
  for (const Tri& t : tris)
    for (int i = 0; i < 3; ++i)
      if (line_distance(t.v[i]->xyz, t.v[(i + 1) % 3]->xyz, x, y) < eps) return true;
  return false;
}

int covering(const std::vector<Tri>& tris, double x, double y) {
  int n = 0;
  for (const Tri& t : tris) {
    const long double c0 = cross3(t.v[0]->xyz, t.v[1]->xyz, x, y);
    const long double c1 = cross3(t.v[1]->xyz, t.v[2]->xyz, x, y);
    const long double c2 = cross3(t.v[2]->xyz, t.v[0]->xyz, x, y);
    if (c0 > 0 && c1 > 0 && c2 > 0) ++n;
  }
  return n;
}

long long loops_winding(const std::vector<std::vector<const Vtx*>>& loops, double x, double y) {
  Contours c;
  for (const auto& loop : loops) {
    c.emplace_back();
    for (const Vtx* v : loop)
      c.back().push_back(*v);
  }
  return winding(c, x, y);
}

const GLenum kRules[] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                         GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};

// Random contours on a small integer grid: duplicates, collinear runs, crossings and
// overlapping edges all come up often.
Contours random_grid_polygon(std::mt19937& rng, int grid) {
  std::uniform_int_distribution<int> coord(0, grid), count(3, 9), contours(1, 3);
  Contours c(contours(rng));
  for (auto& contour : c) {
    const int n = count(rng);
    for (int i = 0; i < n; ++i)
      contour.push_back({{double(coord(rng)), double(coord(rng)), 0}});
  }
  return c;
}

// A star-shaped simple polygon about (cx, cy), counter-clockwise or not.
std::vector<Vtx> star(std::mt19937& rng, double cx, double cy, double r0, double r1, int n,
                      bool ccw) {
  std::uniform_real_distribution<double> radius(r0, r1);
  std::vector<Vtx> v;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n * (ccw ? 1 : -1);
    const double r = radius(rng);
    v.push_back({{std::round(cx + r * std::cos(a)), std::round(cy + r * std::sin(a)), 0}});
  }
  return v;
}

int exact_sign(double ax, double ay, double bx, double by, double cx, double cy) {
  const mpq_class d =
      (mpq_class(bx) - ax) * (mpq_class(cy) - ay) - (mpq_class(by) - ay) * (mpq_class(cx) - ax);
  return sgn(d);
}

// Checks triangles (and then boundary loops) against the winding rule at sample points.
void check_coverage(const Contours& input, GLenum rule, std::mt19937& rng, double lo, double hi,
                    int samples, const std::string& what) {
  Contours contours = input;
  Recording r;
  {
    Tess t;
    gluTessNormal(t.t, 0, 0, 1);
    gluTessProperty(t.t, GLU_TESS_WINDING_RULE, rule);
    run(t.t, contours, r);
  }
  ASSERT_TRUE(r.errors.empty()) << what;
  ASSERT_FALSE(r.nested) << what;
  // The weights are single precision.
  EXPECT_LT(r.worst_combine, 1e-6) << what;
  for (const Tri& t : r.triangles) {
    ASSERT_EQ(exact_sign(t.v[0]->xyz[0], t.v[0]->xyz[1], t.v[1]->xyz[0], t.v[1]->xyz[1],
                         t.v[2]->xyz[0], t.v[2]->xyz[1]),
              1)
        << what << ": a triangle turns clockwise or has no area " << rule << " " << t.v[0]->xyz[0]
        << "," << t.v[0]->xyz[1] << " " << t.v[1]->xyz[0] << "," << t.v[1]->xyz[1] << " "
        << t.v[2]->xyz[0] << "," << t.v[2]->xyz[1] << " mine "
        << rastrum::glu_tess::orient2d(t.v[0]->xyz[0], t.v[0]->xyz[1], t.v[1]->xyz[0],
                                       t.v[1]->xyz[1], t.v[2]->xyz[0], t.v[2]->xyz[1]);
  }
  Recording b;
  Contours again = input;  // the loops point into it
  {
    Tess t;
    gluTessNormal(t.t, 0, 0, 1);
    gluTessProperty(t.t, GLU_TESS_WINDING_RULE, rule);
    gluTessProperty(t.t, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
    run(t.t, again, b);
  }
  ASSERT_TRUE(b.errors.empty()) << what;
  for (GLenum type : b.types)
    ASSERT_EQ(type, static_cast<GLenum>(GL_LINE_LOOP)) << what;
  std::uniform_real_distribution<double> coord(lo, hi);
  for (int s = 0; s < samples; ++s) {
    const double x = coord(rng), y = coord(rng);
    if (near_edges(contours, r.triangles, x, y, 1e-7)) continue;
    const bool inside = rule_inside(rule, winding(contours, x, y));
    ASSERT_EQ(covering(r.triangles, x, y), inside ? 1 : 0)
        << what << " at (" << x << ", " << y << ")";
    ASSERT_EQ(loops_winding(b.loops, x, y), inside ? 1 : 0)
        << what << ": boundary at (" << x << ", " << y << ")";
  }
}

TEST(Tessellator, OrientationIsExact) {
  // Nearly collinear points, where the rounded formula often has the wrong sign, against
  // exact rational arithmetic.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> nudge(-3, 3);
  for (int i = 0; i < 20000; ++i) {
    const double scale = std::ldexp(1.0, static_cast<int>(rng() % 200) - 100);
    const double ax = u(rng) * scale, ay = u(rng) * scale, t = u(rng) * 4;
    const double bx = ax + u(rng) * scale, by = ay + u(rng) * scale;
    double cx = ax + t * (bx - ax), cy = ay + t * (by - ay);
    for (int k = nudge(rng); k != 0; k += k > 0 ? -1 : 1)
      cy = std::nextafter(cy, k > 0 ? 1e300 : -1e300);
    ASSERT_EQ(rastrum::glu_tess::orient2d(ax, ay, bx, by, cx, cy),
              exact_sign(ax, ay, bx, by, cx, cy))
        << i;
  }
  EXPECT_EQ(rastrum::glu_tess::orient2d(0, 0, 1, 1, 2, 2), 0);
  EXPECT_EQ(rastrum::glu_tess::orient2d(0, 0, 1, 0, 0.5, 1e-300), 1);
}

TEST(Tessellator, RandomGridPolygonsEveryRule) {
  std::mt19937 rng(1234);
  for (int i = 0; i < 1500; ++i) {
    const Contours c = random_grid_polygon(rng, i % 3 == 0 ? 4 : 12);
    for (GLenum rule : kRules) {
      check_coverage(c, rule, rng, -0.5, 12.5, 40, "polygon " + std::to_string(i));
      if (HasFatalFailure()) return;
    }
  }
}

TEST(Tessellator, RandomRealPolygonsEveryRule) {
  // Coordinates that are not on a grid: every crossing vertex is rounded.
  std::mt19937 rng(4321);
  std::uniform_real_distribution<double> coord(0, 1);
  std::uniform_int_distribution<int> count(3, 12), contours(1, 3);
  for (int i = 0; i < 1000; ++i) {
    Contours c(contours(rng));
    for (auto& contour : c) {
      const int n = count(rng);
      for (int k = 0; k < n; ++k)
        contour.push_back({{coord(rng), coord(rng), 0}});
    }
    for (GLenum rule : kRules) {
      check_coverage(c, rule, rng, 0, 1, 40, "real polygon " + std::to_string(i));
      if (HasFatalFailure()) return;
    }
  }
}

TEST(Tessellator, LargeTangledPolygonsEveryRule) {
  // Long random contours: hundreds of crossings each, several through nearly one point.
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> coord(0, 1);
  for (int i = 0; i < 80; ++i) {
    Contours c(1 + i % 2);
    for (auto& contour : c) {
      const int n = 20 + static_cast<int>(rng() % 40);
      for (int k = 0; k < n; ++k)
        contour.push_back({{coord(rng), coord(rng), 0}});
    }
    for (GLenum rule : kRules) {
      check_coverage(c, rule, rng, 0, 1, 100, "tangle " + std::to_string(i));
      if (HasFatalFailure()) return;
    }
  }
}

TEST(Tessellator, OverlappingEdgesOnATinyGridEveryRule) {
  // On a 3 x 3 grid nearly every edge overlaps another, runs through vertices or retraces.
  std::mt19937 rng(31);
  for (int i = 0; i < 1500; ++i) {
    const Contours c = random_grid_polygon(rng, 2);
    for (GLenum rule : kRules) {
      check_coverage(c, rule, rng, -0.5, 2.5, 30, "tiny grid " + std::to_string(i));
      if (HasFatalFailure()) return;
    }
  }
}

TEST(Tessellator, NearlyCollinearPolygonsEveryRule) {
  // Vertices on a few lines, each moved by a few units in the last place: orientation is
  // decided at the limit of double precision everywhere.
  std::mt19937 rng(555);
  std::uniform_real_distribution<double> t(0, 1);
  std::uniform_int_distribution<int> ulps(-4, 4), count(3, 10);
  for (int i = 0; i < 600; ++i) {
    const double lines[3][4] = {
        {0.1, 0.2, 0.9, 0.7}, {0.2, 0.9, 0.8, 0.1}, {0.05, 0.5, 0.95, 0.52}};
    Contours c(1 + i % 2);
    for (auto& contour : c) {
      const int n = count(rng);
      for (int k = 0; k < n; ++k) {
        const double* l = lines[rng() % 3];
        const double u = t(rng);
        double x = l[0] + u * (l[2] - l[0]), y = l[1] + u * (l[3] - l[1]);
        for (int s = ulps(rng); s != 0; s += s > 0 ? -1 : 1)
          x = std::nextafter(x, s > 0 ? 2.0 : -2.0);
        for (int s = ulps(rng); s != 0; s += s > 0 ? -1 : 1)
          y = std::nextafter(y, s > 0 ? 2.0 : -2.0);
        contour.push_back({{x, y, 0}});
      }
    }
    for (GLenum rule : kRules) {
      check_coverage(c, rule, rng, 0, 1, 40, "nearly collinear " + std::to_string(i));
      if (HasFatalFailure()) return;
    }
  }
}

TEST(Tessellator, MixedScalesNeverBreak) {
  // Coordinates from 1e-12 to 1e12 in one polygon, and polygons out of plane with a computed
  // normal: whatever comes out must be well formed.
  std::mt19937 rng(808);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 500; ++i) {
    Contours c(1 + i % 3);
    for (auto& contour : c) {
      const int n = 3 + static_cast<int>(rng() % 8);
      for (int k = 0; k < n; ++k) {
        const double scale = std::pow(10.0, static_cast<int>(rng() % 25) - 12);
        contour.push_back({{u(rng) * scale, u(rng) * scale, i % 2 ? u(rng) * scale : 0.0}});
      }
    }
    for (GLenum rule : kRules) {
      for (int boundary = 0; boundary < 2; ++boundary) {
        Contours copy = c;
        Recording r;
        Tess t;
        gluTessProperty(t.t, GLU_TESS_WINDING_RULE, rule);
        gluTessProperty(t.t, GLU_TESS_BOUNDARY_ONLY, boundary);
        run(t.t, copy, r);
        ASSERT_FALSE(r.nested);
        ASSERT_FALSE(r.in_primitive);
        ASSERT_TRUE(r.errors.empty());
        for (const Tri& tri : r.triangles)
          for (const Vtx* v : tri.v)
            ASSERT_NE(v, nullptr);
      }
    }
  }
}

TEST(Tessellator, NestedStarsWithHolesEveryRule) {
  std::mt19937 rng(99);
  std::bernoulli_distribution coin(0.5);
  for (int i = 0; i < 800; ++i) {
    Contours c;
    c.push_back(star(rng, 50, 50, 30, 48, 5 + i % 20, true));
    c.push_back(star(rng, 50, 50, 12, 25, 3 + i % 11, coin(rng)));
    if (i % 2) c.push_back(star(rng, 50, 50, 2, 9, 3 + i % 7, coin(rng)));
    if (i % 3 == 0) c.push_back(star(rng, 20 + i % 50, 40, 5, 30, 4 + i % 9, coin(rng)));
    for (GLenum rule : kRules) {
      check_coverage(c, rule, rng, 0, 100, 60, "stars " + std::to_string(i));
      if (HasFatalFailure()) return;
    }
  }
}

// Twice the signed area, exactly (integer coordinates).
std::int64_t twice_area(const std::vector<Vtx>& c) {
  std::int64_t a = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto& p = c[i].xyz;
    const auto& q = c[(i + 1) % c.size()].xyz;
    a += static_cast<std::int64_t>(p[0]) * static_cast<std::int64_t>(q[1]) -
         static_cast<std::int64_t>(q[0]) * static_cast<std::int64_t>(p[1]);
  }
  return a;
}

TEST(Tessellator, AreaOfPolygonsWithHolesIsExact) {
  // A star-shaped outer contour and disjoint holes inside it: the region's area is the
  // outer's less the holes', whatever their orientation (odd rule).
  std::mt19937 rng(5);
  for (int i = 0; i < 1000; ++i) {
    Contours c;
    c.push_back(star(rng, 0, 0, 900, 1000, 6 + i % 40, i % 2 == 0));
    std::int64_t expected = std::llabs(twice_area(c[0]));
    const int holes = i % 4;
    for (int h = 0; h < holes; ++h) {
      // Squares on a diagonal, far from the outer contour and from each other.
      const int x0 = -500 + 300 * h;
      std::vector<Vtx> sq = {{{double(x0), double(x0), 0}},
                             {{double(x0 + 200), double(x0), 0}},
                             {{double(x0 + 200), double(x0 + 150), 0}},
                             {{double(x0), double(x0 + 150), 0}}};
      if (rng() % 2) std::reverse(sq.begin(), sq.end());
      expected -= std::llabs(twice_area(sq));
      c.push_back(sq);
    }
    Recording r;
    Tess t;
    gluTessNormal(t.t, 0, 0, 1);
    run(t.t, c, r);
    long double sum = 0;
    for (const Tri& tri : r.triangles)
      sum += cross3(tri.v[0]->xyz, tri.v[1]->xyz, tri.v[2]->xyz[0], tri.v[2]->xyz[1]);
    ASSERT_EQ(static_cast<std::int64_t>(std::llround(sum)), expected) << i;
    ASSERT_EQ(r.combines, 0);
    ASSERT_TRUE(r.errors.empty());
    // Every triangle corner is an input vertex.
    for (const Tri& tri : r.triangles)
      for (const Vtx* v : tri.v)
        ASSERT_TRUE(r.made.empty() || v != &r.made.front());
  }
}

TEST(Tessellator, EdgeFlagsMarkTheBoundary) {
  // An edge is flagged as boundary exactly when no other triangle shares it, and then the
  // region lies on its left and not on its right.
  std::mt19937 rng(77);
  int checked = 0;
  for (int i = 0; i < 600; ++i) {
    Contours c = random_grid_polygon(rng, 10);
    for (GLenum rule : kRules) {
      Contours copy = c;
      Recording r;
      Tess t;
      gluTessCallback(t.t, GLU_TESS_EDGE_FLAG, fn(on_edge_flag));
      gluTessNormal(t.t, 0, 0, 1);
      gluTessProperty(t.t, GLU_TESS_WINDING_RULE, rule);
      run(t.t, copy, r);
      for (GLenum type : r.types)
        ASSERT_EQ(type, static_cast<GLenum>(GL_TRIANGLES));
      std::map<std::pair<const Vtx*, const Vtx*>, int> edges;
      for (const Tri& tri : r.triangles)
        for (int k = 0; k < 3; ++k)
          ++edges[{tri.v[k], tri.v[(k + 1) % 3]}];
      for (const Tri& tri : r.triangles) {
        for (int k = 0; k < 3; ++k) {
          const Vtx* a = tri.v[k];
          const Vtx* b = tri.v[(k + 1) % 3];
          ASSERT_EQ(edges[std::make_pair(a, b)], 1) << i;
          const bool shared = edges.count(std::make_pair(b, a)) != 0;
          ASSERT_EQ(tri.flag[k], !shared) << "polygon " << i << " rule " << rule;
          if (shared) continue;
          // Just left and right of the middle, by much less than the triangle's height.
          const double* o = tri.v[(k + 2) % 3]->xyz;
          const double len = std::hypot(b->xyz[0] - a->xyz[0], b->xyz[1] - a->xyz[1]);
          const double height = static_cast<double>(cross3(a->xyz, b->xyz, o[0], o[1])) / len;
          const double eps = std::min(1e-6, height / 8);
          if (eps < 1e-9) continue;
          const double nx = -(b->xyz[1] - a->xyz[1]) / len * eps;
          const double ny = (b->xyz[0] - a->xyz[0]) / len * eps;
          const double mx = (a->xyz[0] + b->xyz[0]) / 2, my = (a->xyz[1] + b->xyz[1]) / 2;
          if (near_edges(c, {}, mx + nx, my + ny, eps / 4) ||
              near_edges(c, {}, mx - nx, my - ny, eps / 4))
            continue;
          EXPECT_TRUE(rule_inside(rule, winding(c, mx + nx, my + ny))) << i;
          EXPECT_FALSE(rule_inside(rule, winding(c, mx - nx, my - ny))) << i;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 10000);
}

TEST(Tessellator, CombineReportsCrossingsWithWeights) {
  // A bow tie: the one crossing is at (1, 1).
  Contours c = {{{{0, 0, 0}}, {{2, 2, 0}}, {{2, 0, 0}}, {{0, 2, 0}}}};
  Recording r;
  Tess t;
  run(t.t, c, r);
  ASSERT_EQ(r.combines, 1);
  ASSERT_EQ(r.made.size(), 1u);
  EXPECT_DOUBLE_EQ(r.made[0].xyz[0], 1);
  EXPECT_DOUBLE_EQ(r.made[0].xyz[1], 1);
  EXPECT_EQ(r.triangles.size(), 2u);
  EXPECT_LT(r.worst_combine, 1e-12);
}

TEST(Tessellator, PentagramCrossesFiveTimes) {
  Contours c(1);
  for (int i = 0; i < 5; ++i) {
    const double a = M_PI / 2 + 2 * M_PI * (2 * i) / 5;
    c[0].push_back({{std::cos(a), std::sin(a), 0}});
  }
  for (GLenum rule : kRules) {
    Contours copy = c;
    Recording r;
    Tess t;
    gluTessProperty(t.t, GLU_TESS_WINDING_RULE, rule);
    run(t.t, copy, r);
    EXPECT_EQ(r.combines, 5);
    // Odd: five points; nonzero and positive: the points and the middle pentagon; negative:
    // nothing; abs_geq_two: the pentagon.
    const std::size_t expected = rule == GLU_TESS_WINDING_ODD           ? 5
                                 : rule == GLU_TESS_WINDING_NEGATIVE    ? 0
                                 : rule == GLU_TESS_WINDING_ABS_GEQ_TWO ? 3
                                                                        : 8;
    EXPECT_EQ(r.triangles.size(), expected) << rule;
  }
}

TEST(Tessellator, CombineInThreeDimensionsUsesTheWeights) {
  // A bow tie in the plane z = x + y: the weights give the crossing's z as well.
  Contours c = {{{{0, 0, 0}}, {{2, 2, 4}}, {{2, 0, 2}}, {{0, 2, 2}}}};
  Recording r;
  Tess t;
  run(t.t, c, r);
  ASSERT_EQ(r.made.size(), 1u);
  EXPECT_NEAR(r.made[0].xyz[2], 2, 1e-12);
}

TEST(Tessellator, MissingCombineCallbackIsAnError) {
  Contours c = {{{{0, 0, 0}}, {{2, 2, 0}}, {{2, 0, 0}}, {{0, 2, 0}}}};
  Recording r;
  Tess t;
  gluTessCallback(t.t, GLU_TESS_COMBINE, nullptr);
  run(t.t, c, r);
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0], static_cast<GLenum>(GLU_TESS_NEED_COMBINE_CALLBACK));
  EXPECT_TRUE(r.triangles.empty());
  // A combine callback that makes nothing is the same.
  Recording r2;
  r2.provide_combine = false;
  gluTessCallback(t.t, GLU_TESS_COMBINE, fn(on_combine));
  run(t.t, c, r2);
  ASSERT_EQ(r2.errors.size(), 1u);
  EXPECT_EQ(r2.errors[0], static_cast<GLenum>(GLU_TESS_NEED_COMBINE_CALLBACK));
  // No crossing, no callback needed.
  Contours square = {{{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}}};
  Recording r3;
  gluTessCallback(t.t, GLU_TESS_COMBINE, nullptr);
  run(t.t, square, r3);
  EXPECT_TRUE(r3.errors.empty());
  EXPECT_EQ(r3.triangles.size(), 2u);
}

TEST(Tessellator, DataCallbacksGetThePolygonData) {
  Contours c = {{{{0, 0, 0}}, {{2, 2, 0}}, {{2, 0, 0}}, {{0, 2, 0}}}};
  int token = 0;
  Recording r;
  GLUtesselator* t = gluNewTess();
  gluTessCallback(t, GLU_TESS_BEGIN_DATA, fn(on_begin_data));
  gluTessCallback(t, GLU_TESS_VERTEX_DATA, fn(on_vertex_data));
  gluTessCallback(t, GLU_TESS_END_DATA, fn(on_end_data));
  gluTessCallback(t, GLU_TESS_COMBINE_DATA, fn(on_combine_data));
  gluTessCallback(t, GLU_TESS_ERROR_DATA, fn(on_error_data));
  // Plain forms too: the _DATA ones win.
  gluTessCallback(t, GLU_TESS_VERTEX, fn(+[](void*) { FAIL(); }));
  run(t, c, r, &token);
  EXPECT_FALSE(r.data_mismatch);
  EXPECT_EQ(r.triangles.size(), 2u);
  EXPECT_EQ(r.combines, 1);
  // Out of place: the missing begin is reported with the last polygon's data, the missing
  // contour with that of the polygon begun for it (none).
  gluTessEndContour(t);
  ASSERT_EQ(r.errors.size(), 2u);
  gluDeleteTess(t);
}

TEST(Tessellator, BadCallSequencesAreReported) {
  Recording r;
  rec = &r;
  Tess t;
  double p[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  Vtx v[3] = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}};
  // A vertex out of any polygon: begin polygon and contour are supplied.
  gluTessVertex(t.t, p[0], &v[0]);
  ASSERT_EQ(r.errors.size(), 2u);
  EXPECT_EQ(r.errors[0], static_cast<GLenum>(GLU_TESS_MISSING_BEGIN_POLYGON));
  EXPECT_EQ(r.errors[1], static_cast<GLenum>(GLU_TESS_MISSING_BEGIN_CONTOUR));
  gluTessVertex(t.t, p[1], &v[1]);
  gluTessVertex(t.t, p[2], &v[2]);
  // End polygon inside a contour: the contour is ended for it.
  gluTessEndPolygon(t.t);
  ASSERT_EQ(r.errors.size(), 3u);
  EXPECT_EQ(r.errors[2], static_cast<GLenum>(GLU_TESS_MISSING_END_CONTOUR));
  EXPECT_EQ(r.triangles.size(), 1u);
  // Begin polygon twice: the first is discarded.
  gluTessBeginPolygon(t.t, nullptr);
  gluTessBeginContour(t.t);
  gluTessVertex(t.t, p[0], &v[0]);
  gluTessBeginPolygon(t.t, nullptr);
  ASSERT_EQ(r.errors.size(), 5u);
  EXPECT_EQ(r.errors[3], static_cast<GLenum>(GLU_TESS_MISSING_END_CONTOUR));
  EXPECT_EQ(r.errors[4], static_cast<GLenum>(GLU_TESS_MISSING_END_POLYGON));
  gluTessEndPolygon(t.t);
  EXPECT_EQ(r.triangles.size(), 1u);
  // End contour and end polygon with nothing begun.
  gluTessEndContour(t.t);
  EXPECT_EQ(r.errors[5], static_cast<GLenum>(GLU_TESS_MISSING_BEGIN_POLYGON));
  EXPECT_EQ(r.errors[6], static_cast<GLenum>(GLU_TESS_MISSING_BEGIN_CONTOUR));
  gluTessEndPolygon(t.t);
  EXPECT_EQ(r.errors.size(), 7u);
  // Begin contour inside a contour.
  gluTessBeginPolygon(t.t, nullptr);
  gluTessBeginContour(t.t);
  gluTessBeginContour(t.t);
  EXPECT_EQ(r.errors.back(), static_cast<GLenum>(GLU_TESS_MISSING_END_CONTOUR));
  gluTessEndContour(t.t);
  gluTessEndPolygon(t.t);
  // Null objects are ignored.
  gluTessBeginPolygon(nullptr, nullptr);
  gluTessVertex(nullptr, p[0], nullptr);
  gluDeleteTess(nullptr);
}

TEST(Tessellator, PropertiesAndBadValues) {
  Recording r;
  rec = &r;
  Tess t;
  double value = -1;
  gluGetTessProperty(t.t, GLU_TESS_WINDING_RULE, &value);
  EXPECT_EQ(value, GLU_TESS_WINDING_ODD);
  gluGetTessProperty(t.t, GLU_TESS_BOUNDARY_ONLY, &value);
  EXPECT_EQ(value, GL_FALSE);
  gluGetTessProperty(t.t, GLU_TESS_TOLERANCE, &value);
  EXPECT_EQ(value, 0);
  for (GLenum rule : kRules) {
    gluTessProperty(t.t, GLU_TESS_WINDING_RULE, rule);
    gluGetTessProperty(t.t, GLU_TESS_WINDING_RULE, &value);
    EXPECT_EQ(value, rule);
  }
  EXPECT_TRUE(r.errors.empty());
  gluTessProperty(t.t, GLU_TESS_WINDING_RULE, 5);
  gluTessProperty(t.t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD + 0.5);
  gluTessProperty(t.t, GLU_TESS_TOLERANCE, 2);
  gluTessProperty(t.t, GLU_TESS_TOLERANCE, std::nan(""));
  ASSERT_EQ(r.errors.size(), 4u);
  for (GLenum e : r.errors)
    EXPECT_EQ(e, static_cast<GLenum>(GLU_INVALID_VALUE));
  gluGetTessProperty(t.t, GLU_TESS_WINDING_RULE, &value);
  EXPECT_EQ(value, GLU_TESS_WINDING_ABS_GEQ_TWO);
  gluTessProperty(t.t, GLU_TESS_TOLERANCE, 0.25);
  gluGetTessProperty(t.t, GLU_TESS_TOLERANCE, &value);
  EXPECT_EQ(value, 0.25);
  gluTessProperty(t.t, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
  gluGetTessProperty(t.t, GLU_TESS_BOUNDARY_ONLY, &value);
  EXPECT_EQ(value, GL_TRUE);
  gluTessProperty(t.t, 12345, 1);
  gluGetTessProperty(t.t, 12345, &value);
  gluTessCallback(t.t, 12345, nullptr);
  ASSERT_EQ(r.errors.size(), 7u);
  for (int i = 4; i < 7; ++i)
    EXPECT_EQ(r.errors[i], static_cast<GLenum>(GLU_INVALID_ENUM));
  EXPECT_EQ(value, 0);
}

TEST(Tessellator, NormalChoosesPlaneAndSign) {
  Contours ccw = {{{{0, 0, 0}}, {{4, 0, 0}}, {{4, 4, 0}}, {{0, 4, 0}}}};
  for (double nz : {1.0, -1.0}) {
    for (GLenum rule : {GLU_TESS_WINDING_POSITIVE, GLU_TESS_WINDING_NEGATIVE}) {
      Contours c = ccw;
      Recording r;
      Tess t;
      gluTessNormal(t.t, 0, 0, nz);
      gluTessProperty(t.t, GLU_TESS_WINDING_RULE, rule);
      run(t.t, c, r);
      // About -z the counter-clockwise square winds -1.
      const bool filled = (nz > 0) == (rule == GLU_TESS_WINDING_POSITIVE);
      EXPECT_EQ(r.triangles.size(), filled ? 2u : 0u);
    }
  }
  // Computed normal: a clockwise contour is still filled under the positive rule, and the
  // triangles keep its orientation.
  Contours cw = {{{{0, 0, 0}}, {{0, 4, 0}}, {{4, 4, 0}}, {{4, 0, 0}}}};
  Recording r;
  Tess t;
  gluTessProperty(t.t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE);
  run(t.t, cw, r);
  ASSERT_EQ(r.triangles.size(), 2u);
  for (const Tri& tri : r.triangles)
    EXPECT_LT(cross3(tri.v[0]->xyz, tri.v[1]->xyz, tri.v[2]->xyz[0], tri.v[2]->xyz[1]), 0);
}

TEST(Tessellator, PolygonsInOtherPlanes) {
  // A square with a square hole in the plane x = 3 and in a tilted plane: the triangles'
  // area (in 3D) is 16 - 4.
  for (int plane = 0; plane < 2; ++plane) {
    auto pt = [&](double a, double b) {
      return plane == 0 ? Vtx{{3, a, b}} : Vtx{{a, b, 0.5 * a + 2 * b}};
    };
    Contours c = {{pt(0, 0), pt(4, 0), pt(4, 4), pt(0, 4)},
                  {pt(1, 1), pt(3, 1), pt(3, 3), pt(1, 3)}};
    Recording r;
    Tess t;
    run(t.t, c, r);
    double area = 0;
    for (const Tri& tri : r.triangles) {
      double u[3], v[3];
      for (int k = 0; k < 3; ++k)
        u[k] = tri.v[1]->xyz[k] - tri.v[0]->xyz[k], v[k] = tri.v[2]->xyz[k] - tri.v[0]->xyz[k];
      const double cx = u[1] * v[2] - u[2] * v[1], cy = u[2] * v[0] - u[0] * v[2],
                   cz = u[0] * v[1] - u[1] * v[0];
      area += 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
    }
    const double scale = plane == 0 ? 1 : std::sqrt(1 + 0.25 + 4);
    EXPECT_NEAR(area, 12 * scale, 1e-9) << plane;
  }
}

TEST(Tessellator, DegenerateInputNeverCrashes) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Contours> cases = {
      {},
      {{}},
      {{{{1, 1, 0}}}},
      {{{{1, 1, 0}}, {{2, 2, 0}}}},
      {{{{0, 0, 0}}, {{1, 1, 0}}, {{2, 2, 0}}}},               // collinear
      {{{{0, 0, 0}}, {{0, 0, 0}}, {{0, 0, 0}}, {{0, 0, 0}}}},  // one point
      {{{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}}, {{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}}},
      {{{{0, 0, 0}}, {{1e300, 0, 0}}, {{0, 1e300, 0}}}},
      {{{{0, 0, 0}}, {{inf, 0, 0}}, {{0, 1, 0}}}},
      {{{{0, 0, 0}}, {{nan, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}}},
      {{{{0, 0, 0}}, {{1e-300, 0, 0}}, {{0, 1e-300, 0}}}},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    for (GLenum rule : kRules) {
      for (int boundary = 0; boundary < 2; ++boundary) {
        Contours c = cases[i];
        Recording r;
        Tess t;
        gluTessProperty(t.t, GLU_TESS_WINDING_RULE, rule);
        gluTessProperty(t.t, GLU_TESS_BOUNDARY_ONLY, boundary);
        run(t.t, c, r);
        EXPECT_FALSE(r.nested);
        for (const GLenum e : r.errors)
          EXPECT_EQ(e, static_cast<GLenum>(GLU_TESS_COORD_TOO_LARGE));
      }
    }
  }
  // Coordinates beyond the limit are reported, NaN included.
  Contours c = {{{{0, 0, 0}}, {{1e200, 0, 0}}, {{nan, 1, 0}}, {{0, 1, 0}}}};
  Recording r;
  Tess t;
  run(t.t, c, r);
  ASSERT_EQ(r.errors.size(), 2u);
  EXPECT_EQ(r.errors[0], static_cast<GLenum>(GLU_TESS_COORD_TOO_LARGE));
}

TEST(Tessellator, ObsoleteCallsMakeContours) {
  Recording r;
  rec = &r;
  Tess t;
  Vtx v[8] = {{{0, 0, 0}}, {{4, 0, 0}}, {{4, 4, 0}}, {{0, 4, 0}},
              {{1, 1, 0}}, {{3, 1, 0}}, {{3, 3, 0}}, {{1, 3, 0}}};
  gluBeginPolygon(t.t);
  for (int i = 0; i < 4; ++i)
    gluTessVertex(t.t, v[i].xyz, &v[i]);
  gluNextContour(t.t, GLU_INTERIOR);
  for (int i = 4; i < 8; ++i)
    gluTessVertex(t.t, v[i].xyz, &v[i]);
  gluEndPolygon(t.t);
  EXPECT_TRUE(r.errors.empty());
  long double area = 0;
  for (const Tri& tri : r.triangles)
    area += cross3(tri.v[0]->xyz, tri.v[1]->xyz, tri.v[2]->xyz[0], tri.v[2]->xyz[1]);
  EXPECT_EQ(area, 2 * 12);
}

TEST(Tessellator, ManyVerticesFinish) {
  // A 2000-gon with a 500-gon hole: quadratic work, but well within a test's time.
  Contours c(2);
  for (int i = 0; i < 2000; ++i) {
    const double a = 2 * M_PI * i / 2000;
    c[0].push_back({{1000 * std::cos(a), 1000 * std::sin(a), 0}});
  }
  for (int i = 0; i < 500; ++i) {
    const double a = -2 * M_PI * i / 500;
    c[1].push_back({{300 * std::cos(a), 300 * std::sin(a), 0}});
  }
  Recording r;
  Tess t;
  run(t.t, c, r);
  EXPECT_EQ(r.triangles.size(), 2500u);
}

}  // namespace

namespace {

// --- against Mesa's libGLU --------------------------------------------------------------

struct MesaResult {
  std::vector<std::array<double, 6>> triangles;
  std::vector<std::vector<double>> loops;  // x, y pairs
  std::vector<unsigned> errors;
};

std::string hex(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", v);
  return buffer;
}

std::vector<MesaResult> run_mesa(const std::vector<Contours>& cases, GLenum rule, bool boundary,
                                 std::string& error) {
  std::ostringstream input;
  for (const Contours& c : cases) {
    input << "poly " << rule << ' ' << (boundary ? 1 : 0) << ' ' << c.size();
    for (const auto& contour : c) {
      input << ' ' << contour.size();
      for (const Vtx& v : contour)
        input << ' ' << hex(v.xyz[0]) << ' ' << hex(v.xyz[1]);
    }
    input << '\n';
  }
  const std::string output = glu_test::run_reference(GLU_REFERENCE_TESS, input.str(), error);
  std::vector<MesaResult> results(1);
  std::istringstream in(output);
  std::string word;
  while (in >> word) {
    if (word == "end") {
      results.emplace_back();
    } else if (word == "tri") {
      std::array<double, 6> t{};
      for (double& v : t) {
        std::string s;
        in >> s;
        v = std::strtod(s.c_str(), nullptr);
      }
      results.back().triangles.push_back(t);
    } else if (word == "loop") {
      std::size_t n = 0;
      in >> n;
      std::vector<double> loop(2 * n);
      for (double& v : loop) {
        std::string s;
        in >> s;
        v = std::strtod(s.c_str(), nullptr);
      }
      results.back().loops.push_back(loop);
    } else if (word == "error") {
      unsigned e = 0;
      in >> e;
      results.back().errors.push_back(e);
    }
  }
  results.pop_back();
  return results;
}

int mesa_covering(const MesaResult& m, double x, double y) {
  int n = 0;
  for (const auto& t : m.triangles) {
    const double a[2] = {t[0], t[1]}, b[2] = {t[2], t[3]}, c[2] = {t[4], t[5]};
    if (cross3(a, b, x, y) > 0 && cross3(b, c, x, y) > 0 && cross3(c, a, x, y) > 0) ++n;
  }
  return n;
}

bool near_mesa_edges(const MesaResult& m, double x, double y, double eps) {
  for (const auto& t : m.triangles) {
    const double p[3][2] = {{t[0], t[1]}, {t[2], t[3]}, {t[4], t[5]}};
    for (int i = 0; i < 3; ++i)
      if (line_distance(p[i], p[(i + 1) % 3], x, y) < eps) return true;
  }
  return false;
}

long long mesa_loops_winding(const MesaResult& m, double x, double y) {
  Contours c;
  for (const auto& loop : m.loops) {
    c.emplace_back();
    for (std::size_t i = 0; i + 1 < loop.size(); i += 2)
      c.back().push_back({{loop[i], loop[i + 1], 0}});
  }
  return winding(c, x, y);
}

// The same polygons through both libraries: the regions covered (and the boundary loops'
// winding) must agree at sample points away from edges. Where they do not, rastrum's must
// be the one the winding number computed from the contours gives; Mesa's own output is
// allowed to be wrong at a few points (it overlaps itself on some tangled polygons).
void compare_with_mesa(const std::vector<Contours>& cases, double lo, double hi, int samples,
                       const std::string& what) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(lo, hi);
  int compared = 0, mesa_wrong = 0;
  for (GLenum rule : kRules) {
    for (bool boundary : {false, true}) {
      std::string error;
      const std::vector<MesaResult> mesa = run_mesa(cases, rule, boundary, error);
      ASSERT_TRUE(error.empty()) << error;
      ASSERT_EQ(mesa.size(), cases.size());
      for (std::size_t i = 0; i < cases.size(); ++i) {
        Contours c = cases[i];
        Recording r;
        Tess t;
        gluTessNormal(t.t, 0, 0, 1);
        gluTessProperty(t.t, GLU_TESS_WINDING_RULE, rule);
        gluTessProperty(t.t, GLU_TESS_BOUNDARY_ONLY, boundary);
        run(t.t, c, r);
        ASSERT_EQ(r.errors.size(), mesa[i].errors.size()) << what << " " << i;
        for (int s = 0; s < samples; ++s) {
          const double x = coord(rng), y = coord(rng);
          if (near_edges(c, r.triangles, x, y, 1e-7) || near_mesa_edges(mesa[i], x, y, 1e-7))
            continue;
          const long long ours =
              boundary ? loops_winding(r.loops, x, y) : covering(r.triangles, x, y);
          const long long theirs =
              boundary ? mesa_loops_winding(mesa[i], x, y) : mesa_covering(mesa[i], x, y);
          ++compared;
          if (ours == theirs) continue;
          const bool inside = rule_inside(rule, winding(c, x, y));
          ASSERT_EQ(ours, inside ? 1 : 0)
              << what << " " << i << " rule " << rule << " at " << x << ", " << y;
          ++mesa_wrong;
        }
      }
    }
  }
  EXPECT_GT(compared, samples * static_cast<int>(cases.size()) * 5);
  EXPECT_LE(mesa_wrong * 1000, compared) << what;
  std::printf("%s: %d points compared, Mesa's output wrong at %d\n", what.c_str(), compared,
              mesa_wrong);
}

TEST(TessellatorAgainstMesa, RandomGridPolygons) {
  std::mt19937 rng(8080);
  std::vector<Contours> cases;
  for (int i = 0; i < 400; ++i)
    cases.push_back(random_grid_polygon(rng, i % 2 ? 12 : 5));
  compare_with_mesa(cases, -0.5, 12.5, 50, "grid polygon");
}

TEST(TessellatorAgainstMesa, RandomRealPolygons) {
  std::mt19937 rng(9090);
  std::uniform_real_distribution<double> coord(0, 1);
  std::vector<Contours> cases;
  for (int i = 0; i < 300; ++i) {
    Contours c(1 + i % 3);
    for (auto& contour : c) {
      const int n = 3 + static_cast<int>(rng() % 15);
      for (int k = 0; k < n; ++k)
        contour.push_back({{coord(rng), coord(rng), 0}});
    }
    cases.push_back(c);
  }
  compare_with_mesa(cases, 0, 1, 50, "real polygon");
}

TEST(TessellatorAgainstMesa, NestedStars) {
  std::mt19937 rng(6060);
  std::bernoulli_distribution coin(0.5);
  std::vector<Contours> cases;
  for (int i = 0; i < 200; ++i) {
    Contours c;
    c.push_back(star(rng, 50, 50, 30, 48, 5 + i % 20, true));
    c.push_back(star(rng, 50, 50, 12, 25, 3 + i % 11, coin(rng)));
    if (i % 2) c.push_back(star(rng, 35 + i % 30, 45, 5, 30, 4 + i % 9, coin(rng)));
    cases.push_back(c);
  }
  compare_with_mesa(cases, 0, 100, 50, "stars");
}

}  // namespace
