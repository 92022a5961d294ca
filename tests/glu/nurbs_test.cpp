// GLU NURBS: the evaluator against the Cox-de Boor definition (in exact rationals) and
// Bernstein's closed forms; every emitted vertex against an independent evaluation; the
// sampling tolerances; trimmed coverage against a brute-force classification of domain
// points; the errors; and the callback stream of GLU_NURBS_TESSELLATOR, which GL mode must
// repeat call for call.
#include <GL/glu.h>
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "gl_recorder.hpp"
#include "glu/nurbs_eval.hpp"

namespace {

namespace ev = rastrum_glu_nurbs;

// --- an independent oracle: the Cox-de Boor recursion, as a table -------------------------

// N_{i,order-1}(u) for every i, and the table one degree lower (for derivatives). At the end
// of the valid range the last non-empty interval is closed, as GLU evaluates the end point.
template <class T>
void cox_de_boor(const std::vector<T>& t, int order, int count, const T& u, std::vector<T>& n,
                 std::vector<T>& lower) {
  const int m = int(t.size()) - 1;
  n.assign(std::size_t(m), T(0));
  if (u >= t[std::size_t(count)]) {
    int j = count - 1;
    while (!(t[j] < t[j + 1]))
      --j;
    n[std::size_t(j)] = T(1);
  } else {
    for (int i = 0; i < m; ++i)
      if (t[i] <= u && u < t[i + 1]) n[std::size_t(i)] = T(1);
  }
  lower = n;
  for (int p = 1; p < order; ++p) {
    lower = n;
    for (int i = 0; i + p < m; ++i) {
      T value(0);
      if (t[i + p] != t[i]) value += (u - t[i]) / (t[i + p] - t[i]) * lower[i];
      if (t[i + p + 1] != t[i + 1])
        value += (t[i + p + 1] - u) / (t[i + p + 1] - t[i + 1]) * lower[i + 1];
      n[std::size_t(i)] = value;
    }
  }
  n.resize(std::size_t(count));
}

// The oracle's point (dim values, not divided) and derivative of a spline.
void oracle_curve(const std::vector<double>& t, int order, int dim, const std::vector<double>& pts,
                  double u, double* value, double* deriv) {
  const int count = int(t.size()) - order;
  std::vector<double> n, lower;
  cox_de_boor(t, order, count, u, n, lower);
  const int p = order - 1;
  for (int e = 0; e < dim; ++e) {
    value[e] = 0.0;
    if (deriv) deriv[e] = 0.0;
  }
  for (int i = 0; i < count; ++i) {
    double d = 0.0;
    if (p > 0) {
      if (t[i + p] != t[i]) d += p * lower[i] / (t[i + p] - t[i]);
      if (t[i + p + 1] != t[i + 1]) d -= p * lower[i + 1] / (t[i + p + 1] - t[i + 1]);
    }
    for (int e = 0; e < dim; ++e) {
      value[e] += n[i] * pts[std::size_t(i) * dim + e];
      if (deriv) deriv[e] += d * pts[std::size_t(i) * dim + e];
    }
  }
}

// --- random splines ----------------------------------------------------------------------

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
int uniform_int(Rng& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

// A knot vector of small integers (exact in float), non-decreasing, multiplicities at most
// the order (inside the valid range at most `inner`, so that the curve is continuous when
// that is below the order), clamped or not, with a non-empty valid range.
std::vector<double> random_knots(Rng& rng, int order, int count, bool clamped, int inner = 99) {
  for (;;) {
    std::vector<double> t;
    double value = uniform_int(rng, -3, 3);
    int run = 0;
    const int total = count + order;
    for (int i = 0; i < total; ++i) {
      bool advance;
      if (i == 0 || (clamped && (i < order || i > total - order)))
        advance = false;
      else if (clamped && i == total - order)
        advance = true;
      else
        advance = run >= std::min(order, i > order && i < count ? inner : order) ||
                  uniform_int(rng, 0, 2) != 0;
      if (advance) {
        value += uniform_int(rng, 1, 3);
        run = 0;
      }
      t.push_back(value);
      ++run;
    }
    if (ev::knot_vector_error(t.data(), int(t.size()), order) == 0) return t;
  }
}

// Greville abscissae: control values that make a spline of these knots equal its parameter.
std::vector<double> greville(const std::vector<double>& t, int order) {
  const int count = int(t.size()) - order;
  std::vector<double> g(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    double sum = 0.0;
    for (int k = 1; k < order; ++k)
      sum += t[i + k];
    g[i] = sum / (order - 1);
  }
  return g;
}

std::vector<float> to_float(const std::vector<double>& v) {
  return std::vector<float>(v.begin(), v.end());
}
std::vector<double> to_double(const std::vector<float>& v) {
  return std::vector<double>(v.begin(), v.end());
}

// --- capturing GLU_NURBS_TESSELLATOR's callbacks ----------------------------------------

struct Vtx {
  float pos[3] = {0, 0, 0}, normal[3] = {0, 0, 0}, color[4] = {0, 0, 0, 0}, tex[4] = {0, 0, 0, 0};
  bool has_normal = false, has_color = false, has_tex = false;
};
struct Prim {
  GLenum type = 0;
  std::vector<Vtx> v;
};
struct Capture {
  std::vector<Prim> prims;
  Vtx pending;
  int unbalanced = 0;  // callbacks outside a begin/end pair, or nested begins
  int tex_dim = 2;
  bool open = false;
};

std::vector<GLenum>& errors() {
  static std::vector<GLenum> e;
  return e;
}

void GLAPIENTRY on_error(GLenum code) {
  errors().push_back(code);
}
void GLAPIENTRY on_begin(GLenum type, void* data) {
  Capture* c = static_cast<Capture*>(data);
  if (c->open) ++c->unbalanced;
  c->open = true;
  c->prims.push_back(Prim{type, {}});
}
void GLAPIENTRY on_vertex(GLfloat* v, void* data) {
  Capture* c = static_cast<Capture*>(data);
  if (!c->open) ++c->unbalanced;
  std::copy(v, v + 3, c->pending.pos);
  if (!c->prims.empty()) c->prims.back().v.push_back(c->pending);
  c->pending = Vtx{};
}
void GLAPIENTRY on_normal(GLfloat* v, void* data) {
  Capture* c = static_cast<Capture*>(data);
  std::copy(v, v + 3, c->pending.normal);
  c->pending.has_normal = true;
}
void GLAPIENTRY on_color(GLfloat* v, void* data) {
  Capture* c = static_cast<Capture*>(data);
  std::copy(v, v + 4, c->pending.color);
  c->pending.has_color = true;
}
void GLAPIENTRY on_tex(GLfloat* v, void* data) {
  Capture* c = static_cast<Capture*>(data);
  std::copy(v, v + c->tex_dim, c->pending.tex);
  c->pending.has_tex = true;
}
void GLAPIENTRY on_end(void* data) {
  Capture* c = static_cast<Capture*>(data);
  if (!c->open) ++c->unbalanced;
  c->open = false;
}

_GLUfuncptr fn(auto f) {
  return reinterpret_cast<_GLUfuncptr>(f);
}

// A tessellator-mode object sending everything to `c`.
GLUnurbs* tessellator(Capture* c) {
  GLUnurbs* n = gluNewNurbsRenderer();
  gluNurbsProperty(n, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
  gluNurbsProperty(n, GLU_AUTO_LOAD_MATRIX, GL_FALSE);
  gluNurbsCallback(n, GLU_NURBS_ERROR, fn(on_error));
  gluNurbsCallback(n, GLU_NURBS_BEGIN_DATA, fn(on_begin));
  gluNurbsCallback(n, GLU_NURBS_VERTEX_DATA, fn(on_vertex));
  gluNurbsCallback(n, GLU_NURBS_NORMAL_DATA, fn(on_normal));
  gluNurbsCallback(n, GLU_NURBS_COLOR_DATA, fn(on_color));
  gluNurbsCallback(n, GLU_NURBS_TEXTURE_COORD_DATA, fn(on_tex));
  gluNurbsCallback(n, GLU_NURBS_END_DATA, fn(on_end));
  gluNurbsCallbackData(n, c);
  errors().clear();
  return n;
}

// --- the evaluator against the definition ------------------------------------------------

TEST(NurbsBasis, MatchesCoxDeBoorInExactRationals) {
  Rng rng(1);
  for (int trial = 0; trial < 1500; ++trial) {
    const int order = uniform_int(rng, 1, 7);
    const int count = order + uniform_int(rng, 0, 5);
    const std::vector<double> t = random_knots(rng, order, count, trial % 2 == 0);
    const std::vector<mpq_class> tq(t.begin(), t.end());
    for (int sample = 0; sample < 4; ++sample) {
      // A rational parameter in the valid range, exactly representable in double.
      const double lo = t[order - 1], hi = t[count];
      const int steps = 64;
      const double u = sample == 3 ? hi : lo + (hi - lo) * uniform_int(rng, 0, steps - 1) / steps;
      std::vector<mpq_class> nq, lower;
      cox_de_boor(tq, order, count, mpq_class(u), nq, lower);
      mpq_class sum = 0;
      ev::Spline s;
      s.order = order;
      s.dim = 1;
      s.knots = t;
      for (int i = 0; i < count; ++i) {
        s.points.assign(std::size_t(count), 0.0);
        s.points[i] = 1.0;
        double value;
        ev::evaluate(s, u, &value, nullptr);
        EXPECT_NEAR(value, nq[i].get_d(), 1e-12)
            << "trial " << trial << " i " << i << " order " << order << " u " << u;
        sum += nq[i];
      }
      EXPECT_EQ(sum, 1) << "the definition's partition of unity, trial " << trial;
    }
  }
}

TEST(NurbsBasis, PartitionOfUnityAndConstantDerivative) {
  Rng rng(2);
  for (int trial = 0; trial < 3000; ++trial) {
    const int order = uniform_int(rng, 1, ev::kMaxOrder);
    const int count = order + uniform_int(rng, 0, 6);
    ev::Spline s;
    s.order = order;
    s.dim = 1;
    s.knots = random_knots(rng, order, count, trial % 3 == 0);
    s.points.assign(std::size_t(count), 1.0);
    const double u = uniform(rng, s.lo(), s.hi());
    double value, deriv;
    ev::evaluate(s, u, &value, &deriv);
    EXPECT_NEAR(value, 1.0, 1e-12) << trial;
    EXPECT_NEAR(deriv, 0.0, 1e-9) << trial;
  }
}

double binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i)
    r = r * (n - k + i) / i;
  return r;
}

TEST(NurbsBasis, BezierSpansAreBernsteinPolynomials) {
  Rng rng(3);
  for (int trial = 0; trial < 3000; ++trial) {
    const int order = uniform_int(rng, 1, 12);
    const int deg = order - 1;
    const double a = uniform(rng, -5, 5), b = a + uniform(rng, 0.1, 4);
    ev::Spline s;
    s.order = order;
    s.dim = 3;
    s.knots.assign(std::size_t(order), a);
    s.knots.insert(s.knots.end(), std::size_t(order), b);
    for (int i = 0; i < order * 3; ++i)
      s.points.push_back(uniform(rng, -10, 10));
    const double x = uniform(rng, 0, 1), u = a + (b - a) * x;
    double value[3], deriv[3];
    ev::evaluate(s, u, value, deriv);
    for (int e = 0; e < 3; ++e) {
      double expect = 0.0, dexpect = 0.0;
      for (int i = 0; i <= deg; ++i)
        expect +=
            binomial(deg, i) * std::pow(x, i) * std::pow(1 - x, deg - i) * s.points[i * 3 + e];
      for (int i = 0; i < deg; ++i)
        dexpect += deg * binomial(deg - 1, i) * std::pow(x, i) * std::pow(1 - x, deg - 1 - i) *
                   (s.points[(i + 1) * 3 + e] - s.points[i * 3 + e]) / (b - a);
      EXPECT_NEAR(value[e], expect, 1e-9) << trial;
      EXPECT_NEAR(deriv[e], dexpect, 1e-7 * (1 + std::fabs(dexpect))) << trial;
    }
  }
}

TEST(NurbsBasis, SurfaceDerivativesMatchTheDefinition) {
  Rng rng(4);
  for (int trial = 0; trial < 1000; ++trial) {
    ev::Patch s;
    s.order_u = uniform_int(rng, 1, 5);
    s.order_v = uniform_int(rng, 1, 5);
    s.dim = 2;
    const int cu = s.order_u + uniform_int(rng, 0, 3), cv = s.order_v + uniform_int(rng, 0, 3);
    s.knots_u = random_knots(rng, s.order_u, cu, trial % 2);
    s.knots_v = random_knots(rng, s.order_v, cv, trial % 3);
    for (int i = 0; i < cu * cv * 2; ++i)
      s.points.push_back(uniform(rng, -3, 3));
    const double u = uniform(rng, s.knots_u[s.order_u - 1], s.knots_u[cu]);
    const double v = uniform(rng, s.knots_v[s.order_v - 1], s.knots_v[cv]);
    double value[2], du[2], dv[2];
    ev::evaluate(s, u, v, value, du, dv);
    // The oracle: each row's curve in u, then the curve of those values in v.
    std::vector<double> col, col_du;
    for (int j = 0; j < cv; ++j) {
      std::vector<double> row;
      for (int i = 0; i < cu; ++i)
        row.insert(row.end(), s.point(i, j), s.point(i, j) + 2);
      double r[2], rd[2];
      oracle_curve(s.knots_u, s.order_u, 2, row, u, r, rd);
      col.insert(col.end(), r, r + 2);
      col_du.insert(col_du.end(), rd, rd + 2);
    }
    double ov[2], odv[2], odu[2];
    oracle_curve(s.knots_v, s.order_v, 2, col, v, ov, odv);
    oracle_curve(s.knots_v, s.order_v, 2, col_du, v, odu, nullptr);
    for (int e = 0; e < 2; ++e) {
      EXPECT_NEAR(value[e], ov[e], 1e-9) << trial;
      EXPECT_NEAR(du[e], odu[e], 1e-8 * (1 + std::fabs(odu[e]))) << trial;
      EXPECT_NEAR(dv[e], odv[e], 1e-8 * (1 + std::fabs(odv[e]))) << trial;
    }
  }
}

TEST(NurbsBasis, KnotVectorChecks) {
  const double good[] = {0, 0, 1, 2, 2};
  EXPECT_EQ(ev::knot_vector_error(good, 5, 2), 0);
  EXPECT_EQ(ev::knot_vector_error(good, 5, 0), 1);
  EXPECT_EQ(ev::knot_vector_error(good, 5, ev::kMaxOrder + 1), 1);
  EXPECT_EQ(ev::knot_vector_error(good, 5, 3), 2);
  const double decreasing[] = {0, 0, 2, 1, 3, 3};
  EXPECT_EQ(ev::knot_vector_error(decreasing, 6, 2), 4);
  const double repeated[] = {0, 1, 1, 1, 2, 3};
  EXPECT_EQ(ev::knot_vector_error(repeated, 6, 2), 5);
  const double empty[] = {0, 1, 1, 1, 1, 2};
  EXPECT_EQ(ev::knot_vector_error(empty, 6, 3), 5);
  const double flat[] = {0, 1, 1, 2};
  EXPECT_EQ(ev::knot_vector_error(flat, 4, 2), 3);
  const double nan[] = {0, 0, NAN, 1};
  EXPECT_EQ(ev::knot_vector_error(nan, 4, 2), 4);
}

// --- emitted vertices lie on the exact curve and surface ----------------------------------

struct CurveCase {
  int order;
  std::vector<double> knots;
  int dim;  // 3 or 4 (rational)
  std::vector<double> pts;
};

// Continuous unless `jumps`: knots inside the range repeat fewer times than the order.
CurveCase random_curve(Rng& rng, bool rational, bool jumps = false) {
  CurveCase c;
  c.order = uniform_int(rng, 2, 6);
  const int count = c.order + uniform_int(rng, 0, 5);
  c.knots =
      random_knots(rng, c.order, count, uniform_int(rng, 0, 1), jumps ? c.order : c.order - 1);
  c.dim = rational ? 4 : 3;
  for (int i = 0; i < count; ++i) {
    const double w = rational ? uniform(rng, 0.3, 3.0) : 1.0;
    for (int e = 0; e < 3; ++e)
      c.pts.push_back(w * uniform(rng, -5, 5));
    if (rational) c.pts.push_back(w);
  }
  return c;
}

// Draws the curve with a GL_MAP1_TEXTURE_COORD_1 map that carries the parameter.
void draw_with_parameter(GLUnurbs* n, const CurveCase& c) {
  std::vector<float> knots = to_float(c.knots), pts = to_float(c.pts);
  std::vector<float> param = to_float(greville(c.knots, c.order));
  gluBeginCurve(n);
  gluNurbsCurve(n, GLint(knots.size()), knots.data(), c.dim, pts.data(), c.order,
                c.dim == 4 ? GL_MAP1_VERTEX_4 : GL_MAP1_VERTEX_3);
  gluNurbsCurve(n, GLint(knots.size()), knots.data(), 1, param.data(), c.order,
                GL_MAP1_TEXTURE_COORD_1);
  gluEndCurve(n);
}

void oracle_point(const CurveCase& c, double u, double* p) {
  std::vector<double> knots = to_double(to_float(c.knots)), pts = to_double(to_float(c.pts));
  double v[4];
  oracle_curve(knots, c.order, c.dim, pts, u, v, nullptr);
  const double w = c.dim == 4 ? v[3] : 1.0;
  for (int e = 0; e < 3; ++e)
    p[e] = v[e] / w;
}

TEST(NurbsCurve, EveryVertexLiesOnTheCurve) {
  Rng rng(5);
  for (int trial = 0; trial < 2000; ++trial) {
    const CurveCase c = random_curve(rng, trial % 2 == 1, true);
    Capture cap;
    cap.tex_dim = 1;
    GLUnurbs* n = tessellator(&cap);
    if (trial % 3 == 0) {
      gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
      gluNurbsProperty(n, GLU_U_STEP, float(uniform_int(rng, 1, 20)));
    } else {
      gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_OBJECT_PATH_LENGTH);
      gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, float(uniform(rng, 0.2, 3)));
    }
    draw_with_parameter(n, c);
    gluDeleteNurbsRenderer(n);
    ASSERT_TRUE(errors().empty()) << trial;
    ASSERT_EQ(cap.prims.size(), 1u) << trial;
    EXPECT_EQ(cap.prims[0].type, GLenum(GL_LINE_STRIP));
    EXPECT_EQ(cap.unbalanced, 0);
    const std::vector<Vtx>& vs = cap.prims[0].v;
    ASSERT_GE(vs.size(), 2u);
    EXPECT_NEAR(vs.front().tex[0], c.knots[c.order - 1], 1e-5) << trial;
    EXPECT_NEAR(vs.back().tex[0], c.knots[c.knots.size() - c.order], 1e-5) << trial;
    for (std::size_t i = 0; i < vs.size(); ++i) {
      ASSERT_TRUE(vs[i].has_tex);
      EXPECT_FALSE(vs[i].has_normal);
      if (i > 0) {
        EXPECT_GE(vs[i].tex[0], vs[i - 1].tex[0]);
      }
      double p[3];
      oracle_point(c, vs[i].tex[0], p);
      for (int e = 0; e < 3; ++e)
        ASSERT_NEAR(vs[i].pos[e], p[e], 1e-3 * (1 + std::fabs(p[e])))
            << "trial " << trial << " vertex " << i;
    }
  }
}

struct SurfaceCase {
  int order_u, order_v;
  std::vector<double> ku, kv;
  int dim;
  std::vector<double> pts;  // (i * count_v + j) * dim
  int count_u() const { return int(ku.size()) - order_u; }
  int count_v() const { return int(kv.size()) - order_v; }
};

SurfaceCase random_surface(Rng& rng, bool rational) {
  SurfaceCase s;
  s.order_u = uniform_int(rng, 2, 5);
  s.order_v = uniform_int(rng, 2, 5);
  s.ku = random_knots(rng, s.order_u, s.order_u + uniform_int(rng, 0, 3), uniform_int(rng, 0, 1),
                      s.order_u - 1);
  s.kv = random_knots(rng, s.order_v, s.order_v + uniform_int(rng, 0, 3), uniform_int(rng, 0, 1),
                      s.order_v - 1);
  s.dim = rational ? 4 : 3;
  for (int i = 0; i < s.count_u() * s.count_v(); ++i) {
    const double w = rational ? uniform(rng, 0.3, 3.0) : 1.0;
    for (int e = 0; e < 3; ++e)
      s.pts.push_back(w * uniform(rng, -5, 5));
    if (rational) s.pts.push_back(w);
  }
  return s;
}

// The surface with a GL_MAP2_TEXTURE_COORD_2 map that carries (u, v).
void draw_surface_with_parameter(GLUnurbs* n, const SurfaceCase& s, bool begin_end = true) {
  std::vector<float> ku = to_float(s.ku), kv = to_float(s.kv), pts = to_float(s.pts);
  const std::vector<double> gu = greville(s.ku, s.order_u), gv = greville(s.kv, s.order_v);
  std::vector<float> param;
  for (int i = 0; i < s.count_u(); ++i)
    for (int j = 0; j < s.count_v(); ++j) {
      param.push_back(float(gu[i]));
      param.push_back(float(gv[j]));
    }
  if (begin_end) gluBeginSurface(n);
  gluNurbsSurface(n, GLint(ku.size()), ku.data(), GLint(kv.size()), kv.data(), s.count_v() * s.dim,
                  s.dim, pts.data(), s.order_u, s.order_v,
                  s.dim == 4 ? GL_MAP2_VERTEX_4 : GL_MAP2_VERTEX_3);
  // Outside gluBeginSurface each call is a surface by itself: then only the vertices.
  if (!begin_end) return;
  gluNurbsSurface(n, GLint(ku.size()), ku.data(), GLint(kv.size()), kv.data(), s.count_v() * 2, 2,
                  param.data(), s.order_u, s.order_v, GL_MAP2_TEXTURE_COORD_2);
  gluEndSurface(n);
}

// The oracle's point and partial derivatives (Cartesian) of a surface case.
void oracle_surface(const SurfaceCase& s, double u, double v, double* p, double* pu, double* pv) {
  const std::vector<double> ku = to_double(to_float(s.ku)), kv = to_double(to_float(s.kv));
  const std::vector<double> pts = to_double(to_float(s.pts));
  std::vector<double> col, col_du;
  for (int j = 0; j < s.count_v(); ++j) {
    std::vector<double> row;
    for (int i = 0; i < s.count_u(); ++i)
      for (int e = 0; e < s.dim; ++e)
        row.push_back(pts[(std::size_t(i) * s.count_v() + j) * s.dim + e]);
    double r[4], rd[4];
    oracle_curve(ku, s.order_u, s.dim, row, u, r, rd);
    col.insert(col.end(), r, r + s.dim);
    col_du.insert(col_du.end(), rd, rd + s.dim);
  }
  double h[4], hu[4], hv[4];
  oracle_curve(kv, s.order_v, s.dim, col, v, h, hv);
  oracle_curve(kv, s.order_v, s.dim, col_du, v, hu, nullptr);
  const bool rational = s.dim == 4;
  const double w = rational ? h[3] : 1.0;
  for (int e = 0; e < 3; ++e) {
    p[e] = h[e] / w;
    pu[e] = rational ? (hu[e] - p[e] * hu[3]) / w : hu[e];
    pv[e] = rational ? (hv[e] - p[e] * hv[3]) / w : hv[e];
  }
}

TEST(NurbsSurface, EveryVertexAndNormalLieOnTheSurface) {
  Rng rng(6);
  for (int trial = 0; trial < 1000; ++trial) {
    const SurfaceCase s = random_surface(rng, trial % 2 == 1);
    Capture cap;
    GLUnurbs* n = tessellator(&cap);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(n, GLU_U_STEP, float(uniform_int(rng, 1, 6)));
    gluNurbsProperty(n, GLU_V_STEP, float(uniform_int(rng, 1, 6)));
    draw_surface_with_parameter(n, s);
    gluDeleteNurbsRenderer(n);
    ASSERT_TRUE(errors().empty()) << trial;
    ASSERT_FALSE(cap.prims.empty());
    EXPECT_EQ(cap.unbalanced, 0);
    for (const Prim& prim : cap.prims) {
      EXPECT_EQ(prim.type, GLenum(GL_TRIANGLE_STRIP));
      for (const Vtx& vx : prim.v) {
        ASSERT_TRUE(vx.has_tex && vx.has_normal);
        double p[3], pu[3], pv[3];
        oracle_surface(s, vx.tex[0], vx.tex[1], p, pu, pv);
        for (int e = 0; e < 3; ++e)
          ASSERT_NEAR(vx.pos[e], p[e], 1e-3 * (1 + std::fabs(p[e]))) << trial;
        const double nn[3] = {pu[1] * pv[2] - pu[2] * pv[1], pu[2] * pv[0] - pu[0] * pv[2],
                              pu[0] * pv[1] - pu[1] * pv[0]};
        const double len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
        if (len < 1e-2) continue;  // a degenerate point: the direction is ill-conditioned
        for (int e = 0; e < 3; ++e)
          ASSERT_NEAR(vx.normal[e], nn[e], 1e-3 * len) << trial;
      }
    }
  }
}

// --- sampling tolerances -----------------------------------------------------------------

double distance_to_segment(const double* p, const float* a, const float* b) {
  double ab[3], ap[3], len2 = 0.0, dot = 0.0;
  for (int e = 0; e < 3; ++e) {
    ab[e] = double(b[e]) - a[e];
    ap[e] = p[e] - a[e];
    len2 += ab[e] * ab[e];
    dot += ab[e] * ap[e];
  }
  const double t = len2 > 0 ? std::clamp(dot / len2, 0.0, 1.0) : 0.0;
  double d2 = 0.0;
  for (int e = 0; e < 3; ++e)
    d2 += (ap[e] - t * ab[e]) * (ap[e] - t * ab[e]);
  return std::sqrt(d2);
}

double chord(const Vtx& a, const Vtx& b) {
  double d2 = 0.0;
  for (int e = 0; e < 3; ++e)
    d2 += (double(a.pos[e]) - b.pos[e]) * (double(a.pos[e]) - b.pos[e]);
  return std::sqrt(d2);
}

TEST(NurbsSampling, ObjectPathLengthBoundsEverySegment) {
  Rng rng(7);
  for (int trial = 0; trial < 1000; ++trial) {
    const CurveCase c = random_curve(rng, false);
    // Tolerances that stay clear of the step limit per span.
    const float tol = float(uniform(rng, 2, 8));
    std::size_t counts[2];
    for (int half = 0; half < 2; ++half) {
      Capture cap;
      cap.tex_dim = 1;
      GLUnurbs* n = tessellator(&cap);
      gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_OBJECT_PATH_LENGTH);
      gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, half ? tol / 2 : tol);
      draw_with_parameter(n, c);
      gluDeleteNurbsRenderer(n);
      const std::vector<Vtx>& vs = cap.prims.at(0).v;
      counts[half] = vs.size();
      for (std::size_t i = 0; i + 1 < vs.size(); ++i)
        EXPECT_LE(chord(vs[i], vs[i + 1]), (half ? tol / 2 : tol) * (1 + 1e-5) + 1e-5) << trial;
    }
    EXPECT_GE(counts[1], counts[0]) << trial;
  }
}

TEST(NurbsSampling, ObjectParametricErrorBoundsTheDistanceToTheCurve) {
  Rng rng(8);
  for (int trial = 0; trial < 1000; ++trial) {
    const CurveCase c = random_curve(rng, false);
    const float tol = float(uniform(rng, 0.02, 0.5));
    std::size_t counts[2];
    for (int half = 0; half < 2; ++half) {
      const float t = half ? tol / 2 : tol;
      Capture cap;
      cap.tex_dim = 1;
      GLUnurbs* n = tessellator(&cap);
      gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_OBJECT_PARAMETRIC_ERROR);
      gluNurbsProperty(n, GLU_PARAMETRIC_TOLERANCE, t);
      draw_with_parameter(n, c);
      gluDeleteNurbsRenderer(n);
      const std::vector<Vtx>& vs = cap.prims.at(0).v;
      counts[half] = vs.size();
      for (std::size_t i = 0; i + 1 < vs.size(); ++i)
        for (int k = 1; k < 8; ++k) {
          const double u = vs[i].tex[0] + (vs[i + 1].tex[0] - vs[i].tex[0]) * k / 8.0;
          double p[3];
          oracle_point(c, u, p);
          EXPECT_LE(distance_to_segment(p, vs[i].pos, vs[i + 1].pos), t * 1.001 + 1e-4) << trial;
        }
    }
    EXPECT_GE(counts[1], counts[0]) << trial;
  }
}

TEST(NurbsSampling, WindowPathLengthUsesTheSamplingMatrices) {
  Rng rng(9);
  for (int trial = 0; trial < 500; ++trial) {
    const CurveCase c = random_curve(rng, false);
    const float tol = float(uniform(rng, 20, 80));
    // An orthographic view of [-10, 10]^2 onto 400 x 300 pixels: window x = 20 (x + 10).
    const GLfloat model[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    const GLfloat proj[16] = {0.1f, 0, 0, 0, 0, 0.1f, 0, 0, 0, 0, 0.1f, 0, 0, 0, 0, 1};
    const GLint view[4] = {0, 0, 400, 300};
    Capture cap;
    cap.tex_dim = 1;
    GLUnurbs* n = tessellator(&cap);
    gluLoadSamplingMatrices(n, model, proj, view);
    gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, tol);
    draw_with_parameter(n, c);
    gluDeleteNurbsRenderer(n);
    const std::vector<Vtx>& vs = cap.prims.at(0).v;
    for (std::size_t i = 0; i + 1 < vs.size(); ++i) {
      const double dx = (double(vs[i + 1].pos[0]) - vs[i].pos[0]) * 20.0;
      const double dy = (double(vs[i + 1].pos[1]) - vs[i].pos[1]) * 15.0;
      EXPECT_LE(std::hypot(dx, dy), tol * 1.0001 + 1e-3) << trial;
    }
  }
}

TEST(NurbsSampling, DomainDistanceStepsPerSpan) {
  Rng rng(10);
  for (int trial = 0; trial < 1000; ++trial) {
    const CurveCase c = random_curve(rng, trial % 2);
    const int step = uniform_int(rng, 1, 30);
    Capture cap;
    cap.tex_dim = 1;
    GLUnurbs* n = tessellator(&cap);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(n, GLU_U_STEP, float(step));
    draw_with_parameter(n, c);
    gluDeleteNurbsRenderer(n);
    std::size_t expect = 1;
    const int count = int(c.knots.size()) - c.order;
    for (int k = c.order - 1; k < count; ++k)
      expect += std::size_t(std::ceil(step * (c.knots[k + 1] - c.knots[k])));
    EXPECT_EQ(cap.prims.at(0).v.size(), expect) << trial;
  }
}

TEST(NurbsSampling, SurfacePathLengthBoundsGridEdges) {
  Rng rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const SurfaceCase s = random_surface(rng, false);
    const float tol = float(uniform(rng, 1, 4));
    Capture cap;
    GLUnurbs* n = tessellator(&cap);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_OBJECT_PATH_LENGTH);
    gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, tol);
    draw_surface_with_parameter(n, s);
    gluDeleteNurbsRenderer(n);
    // In a strip the vertices alternate upper, lower: the rungs are v edges, every other
    // pair along the strip is a u edge.
    for (const Prim& prim : cap.prims)
      for (std::size_t i = 0; i + 2 < prim.v.size(); ++i) {
        EXPECT_LE(chord(prim.v[i], prim.v[i + 2]), tol * (1 + 1e-5) + 1e-4) << trial;
        if (i % 2 == 0) {
          EXPECT_LE(chord(prim.v[i], prim.v[i + 1]), tol * (1 + 1e-5) + 1e-4) << trial;
        }
      }
  }
}

// --- trimming ----------------------------------------------------------------------------

struct Loop {
  std::vector<double> pts;  // u, v pairs, closed (the last equals the first)
};

// A star-shaped loop about (cu, cv): radii in [r0, r1] at equal angle steps.
Loop star(Rng& rng, double cu, double cv, double r0, double r1, int count, bool clockwise) {
  Loop l;
  for (int i = 0; i < count; ++i) {
    const double a = 2 * M_PI * i / count * (clockwise ? -1 : 1);
    const double r = uniform(rng, r0, r1);
    l.pts.push_back(float(cu + r * std::cos(a)));
    l.pts.push_back(float(cv + r * std::sin(a)));
  }
  l.pts.push_back(l.pts[0]);
  l.pts.push_back(l.pts[1]);
  return l;
}

// The winding number of the loops about (u, v): the independent classification.
int winding(const std::vector<Loop>& loops, double u, double v) {
  int w = 0;
  for (const Loop& l : loops)
    for (std::size_t i = 0; i + 3 < l.pts.size(); i += 2) {
      const double au = l.pts[i], av = l.pts[i + 1], bu = l.pts[i + 2], bv = l.pts[i + 3];
      const double side = (bu - au) * (v - av) - (bv - av) * (u - au);
      if (av <= v && bv > v && side > 0) ++w;
      if (av > v && bv <= v && side < 0) --w;
    }
  return w;
}

double min_distance_to_loops(const std::vector<Loop>& loops, double u, double v) {
  double best = 1e9;
  for (const Loop& l : loops)
    for (std::size_t i = 0; i + 3 < l.pts.size(); i += 2) {
      const float a[3] = {float(l.pts[i]), float(l.pts[i + 1]), 0};
      const float b[3] = {float(l.pts[i + 2]), float(l.pts[i + 3]), 0};
      const double p[3] = {u, v, 0};
      best = std::min(best, distance_to_segment(p, a, b));
    }
  return best;
}

// Triangles of a capture as (u, v) corners, from GL_TRIANGLES and GL_TRIANGLE_STRIP.
std::vector<std::array<double, 6>> triangles(const Capture& cap) {
  std::vector<std::array<double, 6>> tris;
  for (const Prim& p : cap.prims) {
    auto add = [&](const Vtx& a, const Vtx& b, const Vtx& c) {
      tris.push_back({a.pos[0], a.pos[1], b.pos[0], b.pos[1], c.pos[0], c.pos[1]});
    };
    if (p.type == GL_TRIANGLES)
      for (std::size_t i = 0; i + 2 < p.v.size(); i += 3)
        add(p.v[i], p.v[i + 1], p.v[i + 2]);
    if (p.type == GL_TRIANGLE_STRIP)
      for (std::size_t i = 0; i + 2 < p.v.size(); ++i)
        i % 2 ? add(p.v[i + 1], p.v[i], p.v[i + 2]) : add(p.v[i], p.v[i + 1], p.v[i + 2]);
  }
  return tris;
}

// 1 inside, 0 outside, -1 too near an edge to tell.
int inside(const std::array<double, 6>& t, double u, double v, double eps) {
  int sign = 1;
  for (int k = 0; k < 3; ++k) {
    const double au = t[2 * k], av = t[2 * k + 1];
    const double bu = t[(2 * k + 2) % 6], bv = t[(2 * k + 3) % 6];
    const double len = std::hypot(bu - au, bv - av);
    if (len == 0) return 0;
    const double d = ((bu - au) * (v - av) - (bv - av) * (u - au)) / len;
    if (d < -eps) return 0;
    if (d <= eps) sign = -1;
  }
  return sign;
}

// A plane x = u, y = v over [0, 1]^2 as a cubic B-spline (Greville control points), so
// that the emitted vertices are their own domain coordinates.
void plane(GLUnurbs* n, const std::vector<double>& knots) {
  const std::vector<double> g = greville(knots, 4);
  const int count = int(g.size());
  std::vector<float> pts;
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < count; ++j)
      pts.insert(pts.end(), {float(g[i]), float(g[j]), 0.0f});
  std::vector<float> k = to_float(knots);
  gluNurbsSurface(n, GLint(k.size()), k.data(), GLint(k.size()), k.data(), count * 3, 3, pts.data(),
                  4, 4, GL_MAP2_VERTEX_3);
}

TEST(NurbsTrim, TrianglesCoverExactlyTheKeptRegion) {
  Rng rng(12);
  const std::vector<double> knots = {0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1};
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<Loop> loops;
    // An outer star, larger than the domain now and then (the domain clips it), and up to
    // two clockwise holes that cannot meet it or each other.
    const bool big = trial % 4 == 0;
    loops.push_back(
        star(rng, 0.5, 0.5, big ? 0.6 : 0.35, big ? 0.9 : 0.48, uniform_int(rng, 8, 40), false));
    const int holes = uniform_int(rng, 0, 2);
    for (int h = 0; h < holes; ++h)
      loops.push_back(star(rng, h ? 0.35 : 0.65, 0.5, 0.03, 0.1, uniform_int(rng, 3, 20), true));
    Capture cap;
    GLUnurbs* n = tessellator(&cap);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(n, GLU_U_STEP, float(uniform_int(rng, 1, 40)));
    gluNurbsProperty(n, GLU_V_STEP, float(uniform_int(rng, 1, 40)));
    gluBeginSurface(n);
    plane(n, knots);
    for (const Loop& l : loops) {
      std::vector<float> pts = to_float(l.pts);
      gluBeginTrim(n);
      // Split each loop into two polylines now and then: the pieces must join.
      const int points = int(pts.size() / 2);
      const int split = trial % 2 ? uniform_int(rng, 1, points - 2) : points - 1;
      gluPwlCurve(n, split + 1, pts.data(), 2, GLU_MAP1_TRIM_2);
      if (split < points - 1)
        gluPwlCurve(n, points - split, pts.data() + 2 * split, 2, GLU_MAP1_TRIM_2);
      gluEndTrim(n);
    }
    gluEndSurface(n);
    gluDeleteNurbsRenderer(n);
    ASSERT_TRUE(errors().empty()) << trial;
    EXPECT_EQ(cap.unbalanced, 0);
    const auto tris = triangles(cap);
    double area = 0.0;
    for (const auto& t : tris) {
      const double a = (t[2] - t[0]) * (t[5] - t[1]) - (t[3] - t[1]) * (t[4] - t[0]);
      EXPECT_GE(a, -1e-9) << "a triangle turned clockwise, trial " << trial;
      area += 0.5 * a;
    }
    if (!big) {
      double expect = 0.0;
      for (const Loop& l : loops)
        for (std::size_t i = 0; i + 3 < l.pts.size(); i += 2)
          expect += 0.5 * (float(l.pts[i]) * float(l.pts[i + 3]) -
                           float(l.pts[i + 2]) * float(l.pts[i + 1]));
      EXPECT_NEAR(area, expect, 1e-5) << trial;
    }
    for (int sample = 0; sample < 300; ++sample) {
      const double u = uniform(rng, 0, 1), v = uniform(rng, 0, 1);
      if (min_distance_to_loops(loops, u, v) < 1e-5) continue;
      int covered = 0;
      bool unsure = false;
      for (const auto& t : tris) {
        const int in = inside(t, u, v, 1e-6);
        if (in < 0) unsure = true;
        covered += in > 0;
      }
      if (unsure) continue;
      ASSERT_EQ(covered, winding(loops, u, v) > 0 ? 1 : 0)
          << "trial " << trial << " at " << u << ", " << v;
    }
  }
}

// Loops whose edges and corners lie on the grid lines: the degenerate case of the cutting.
TEST(NurbsTrim, EdgesOnGridLines) {
  Rng rng(20);
  const std::vector<double> knots = {0, 0, 0, 0, 0.5, 1, 1, 1, 1};
  auto rectangle = [](double u0, double v0, double u1, double v1, bool clockwise) {
    Loop l;
    l.pts = clockwise ? std::vector<double>{u0, v0, u0, v1, u1, v1, u1, v0, u0, v0}
                      : std::vector<double>{u0, v0, u1, v0, u1, v1, u0, v1, u0, v0};
    return l;
  };
  for (int trial = 0; trial < 300; ++trial) {
    const int grid = 8 * uniform_int(rng, 1, 3);  // cells of 1/8, 1/16 or 1/24
    auto lattice = [&](int lo, int hi) { return uniform_int(rng, lo, hi) / 8.0; };
    std::vector<Loop> loops;
    loops.push_back(rectangle(lattice(0, 1), lattice(0, 1), lattice(7, 8), lattice(7, 8), false));
    loops.push_back(rectangle(lattice(2, 3), lattice(2, 3), lattice(4, 5), lattice(4, 5), true));
    Capture cap;
    GLUnurbs* n = tessellator(&cap);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(n, GLU_U_STEP, float(grid));
    gluNurbsProperty(n, GLU_V_STEP, float(grid));
    gluBeginSurface(n);
    plane(n, knots);
    for (const Loop& l : loops) {
      std::vector<float> pts = to_float(l.pts);
      gluBeginTrim(n);
      gluPwlCurve(n, 5, pts.data(), 2, GLU_MAP1_TRIM_2);
      gluEndTrim(n);
    }
    gluEndSurface(n);
    gluDeleteNurbsRenderer(n);
    ASSERT_TRUE(errors().empty());
    double area = 0.0, expect = 0.0;
    for (const auto& t : triangles(cap))
      area += 0.5 * ((t[2] - t[0]) * (t[5] - t[1]) - (t[3] - t[1]) * (t[4] - t[0]));
    for (const Loop& l : loops)
      for (std::size_t i = 0; i + 3 < l.pts.size(); i += 2)
        expect += 0.5 * (l.pts[i] * l.pts[i + 3] - l.pts[i + 2] * l.pts[i + 1]);
    EXPECT_NEAR(area, expect, 1e-6) << trial;
    const auto tris = triangles(cap);
    for (int sample = 0; sample < 200; ++sample) {
      const double u = uniform(rng, 0, 1), v = uniform(rng, 0, 1);
      if (min_distance_to_loops(loops, u, v) < 1e-5) continue;
      int covered = 0;
      bool unsure = false;
      for (const auto& t : tris) {
        const int in = inside(t, u, v, 1e-6);
        unsure |= in < 0;
        covered += in > 0;
      }
      if (unsure) continue;
      ASSERT_EQ(covered, winding(loops, u, v) > 0 ? 1 : 0) << trial;
    }
  }
}

TEST(NurbsTrim, NurbsCircleHole) {
  Rng rng(13);
  const std::vector<double> knots = {0, 0, 0, 0, 1, 1, 1, 1};
  for (int trial = 0; trial < 200; ++trial) {
    const double cu = uniform(rng, 0.3, 0.7), cv = uniform(rng, 0.3, 0.7);
    const double r = uniform(rng, 0.05, 0.25);
    const int step = uniform_int(rng, 2, 30);
    const float h = float(std::sqrt(0.5));
    // Clockwise: right, bottom, left, top, with the corners weighted 1/sqrt 2.
    const double corner[9][2] = {{1, 0},  {1, -1}, {0, -1}, {-1, -1}, {-1, 0},
                                 {-1, 1}, {0, 1},  {1, 1},  {1, 0}};
    std::vector<float> circle;
    for (int i = 0; i < 9; ++i) {
      const float w = i % 2 ? h : 1.0f;
      circle.insert(circle.end(),
                    {float((cu + r * corner[i][0]) * w), float((cv + r * corner[i][1]) * w), w});
    }
    GLfloat circle_knots[12] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    GLfloat outer[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
    Capture cap;
    GLUnurbs* n = tessellator(&cap);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(n, GLU_U_STEP, float(step));
    gluNurbsProperty(n, GLU_V_STEP, float(step));
    gluBeginSurface(n);
    plane(n, knots);
    gluBeginTrim(n);
    gluPwlCurve(n, 5, &outer[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(n);
    gluBeginTrim(n);
    gluNurbsCurve(n, 12, circle_knots, 3, circle.data(), 3, GLU_MAP1_TRIM_3);
    gluEndTrim(n);
    gluEndSurface(n);
    gluDeleteNurbsRenderer(n);
    ASSERT_TRUE(errors().empty()) << trial;
    const auto tris = triangles(cap);
    // The trim is sampled to a quarter of a grid cell: farther than that from the circle,
    // every point is classified exactly.
    // The bound is exact for polynomial trims; a rational arc's speed varies, so allow twice.
    const double margin = 0.5 / step + 1e-4;
    for (int sample = 0; sample < 400; ++sample) {
      const double u = uniform(rng, 0, 1), v = uniform(rng, 0, 1);
      const double d = std::hypot(u - cu, v - cv);
      if (std::fabs(d - r) < margin) continue;
      int covered = 0;
      bool unsure = false;
      for (const auto& t : tris) {
        const int in = inside(t, u, v, 1e-6);
        if (in < 0) unsure = true;
        covered += in > 0;
      }
      if (unsure) continue;
      ASSERT_EQ(covered, d > r ? 1 : 0) << "trial " << trial << " at " << u << ", " << v;
    }
  }
}

// --- errors ------------------------------------------------------------------------------

GLenum nurbs_error(int k) {
  return GLenum(GLU_NURBS_ERROR1 + k - 1);
}

TEST(NurbsErrors, BadCurvesAreReportedAndNotDrawn) {
  GLfloat knots[] = {0, 0, 0, 1, 1, 1};
  GLfloat pts[] = {0, 0, 0, 1, 1, 0, 2, 0, 0};
  GLfloat decreasing[] = {0, 0, 1, 0.5f, 1, 1};
  GLfloat multiple[] = {0, 0.5f, 0.5f, 0.5f, 0.5f, 1};
  struct Case {
    const char* what;
    GLint knot_count;
    GLfloat* knots;
    GLint stride;
    GLfloat* pts;
    GLint order;
    GLenum type;
    int error;
  } cases[] = {
      {"order 0", 6, knots, 3, pts, 0, GL_MAP1_VERTEX_3, 1},
      {"order 25", 6, knots, 3, pts, 25, GL_MAP1_VERTEX_3, 1},
      {"too few knots", 5, knots, 3, pts, 3, GL_MAP1_VERTEX_3, 2},
      {"decreasing knots", 6, decreasing, 3, pts, 3, GL_MAP1_VERTEX_3, 4},
      {"multiplicity above the order", 6, multiple, 3, pts, 2, GL_MAP1_VERTEX_3, 5},
      {"negative count", -6, knots, 3, pts, 3, GL_MAP1_VERTEX_3, 33},
      {"stride too small", 6, knots, 2, pts, 3, GL_MAP1_VERTEX_3, 34},
      {"unknown type", 6, knots, 3, pts, 3, GL_MAP2_VERTEX_3, 35},
      {"null knots", 6, nullptr, 3, pts, 3, GL_MAP1_VERTEX_3, 36},
      {"null control points", 6, knots, 3, nullptr, 3, GL_MAP1_VERTEX_3, 36},
      {"trimming type outside a trim", 6, knots, 3, pts, 3, GLU_MAP1_TRIM_3, 22},
  };
  for (const Case& c : cases) {
    for (int explicit_begin = 0; explicit_begin < 2; ++explicit_begin) {
      Capture cap;
      GLUnurbs* n = tessellator(&cap);
      if (explicit_begin) gluBeginCurve(n);
      gluNurbsCurve(n, c.knot_count, c.knots, c.stride, c.pts, c.order, c.type);
      if (explicit_begin) gluEndCurve(n);
      gluDeleteNurbsRenderer(n);
      EXPECT_EQ(errors(), std::vector<GLenum>{nurbs_error(c.error)}) << c.what;
      EXPECT_TRUE(cap.prims.empty()) << c.what;
    }
  }
}

TEST(NurbsErrors, BeginEndMistakes) {
  GLfloat knots[] = {0, 0, 1, 1};
  GLfloat pts[] = {0, 0, 0, 1, 1, 0, 0, 1, 0, 1, 1, 1};
  GLfloat line[] = {0, 0, 1, 1};
  struct Case {
    const char* what;
    void (*calls)(GLUnurbs*, GLfloat*, GLfloat*, GLfloat*);
    std::vector<int> expect;
  } cases[] = {
      {"end curve without begin",
       [](GLUnurbs* n, GLfloat*, GLfloat*, GLfloat*) { gluEndCurve(n); },
       {7}},
      {"begin curve twice",
       [](GLUnurbs* n, GLfloat*, GLfloat*, GLfloat*) {
         gluBeginCurve(n);
         gluBeginCurve(n);
         gluEndCurve(n);
       },
       {6}},
      {"end surface without begin",
       [](GLUnurbs* n, GLfloat*, GLfloat*, GLfloat*) { gluEndSurface(n); },
       {13}},
      {"begin surface twice",
       [](GLUnurbs* n, GLfloat*, GLfloat*, GLfloat*) {
         gluBeginSurface(n);
         gluBeginSurface(n);
         gluEndSurface(n);
       },
       {27}},
      {"begin trim outside a surface",
       [](GLUnurbs* n, GLfloat*, GLfloat*, GLfloat*) { gluBeginTrim(n); },
       {15}},
      {"end trim without begin",
       [](GLUnurbs* n, GLfloat*, GLfloat*, GLfloat*) {
         gluBeginSurface(n);
         gluEndTrim(n);
         gluEndSurface(n);
       },
       {17}},
      {"end surface inside a trim",
       [](GLUnurbs* n, GLfloat*, GLfloat*, GLfloat*) {
         gluBeginSurface(n);
         gluBeginTrim(n);
         gluEndSurface(n);
         gluEndTrim(n);
         gluEndSurface(n);
       },
       {12, 18}},
      {"nested trims",
       [](GLUnurbs* n, GLfloat*, GLfloat*, GLfloat*) {
         gluBeginSurface(n);
         gluBeginTrim(n);
         gluBeginTrim(n);
       },
       {16}},
      {"polyline outside a trim",
       [](GLUnurbs* n, GLfloat*, GLfloat*, GLfloat* line) {
         gluPwlCurve(n, 2, line, 2, GLU_MAP1_TRIM_2);
       },
       {19}},
      {"curve inside a surface",
       [](GLUnurbs* n, GLfloat* knots, GLfloat* pts, GLfloat*) {
         gluBeginSurface(n);
         gluNurbsCurve(n, 4, knots, 3, pts, 2, GL_MAP1_VERTEX_3);
         gluEndSurface(n);
       },
       {27}},
      {"surface inside a curve",
       [](GLUnurbs* n, GLfloat* knots, GLfloat* pts, GLfloat*) {
         gluBeginCurve(n);
         gluNurbsSurface(n, 4, knots, 4, knots, 6, 3, pts, 2, 2, GL_MAP2_VERTEX_3);
         gluEndCurve(n);
       },
       {6}},
      {"vertex curve as a trim",
       [](GLUnurbs* n, GLfloat* knots, GLfloat* pts, GLfloat*) {
         gluBeginSurface(n);
         gluNurbsSurface(n, 4, knots, 4, knots, 6, 3, pts, 2, 2, GL_MAP2_VERTEX_3);
         gluBeginTrim(n);
         gluNurbsCurve(n, 4, knots, 3, pts, 2, GL_MAP1_VERTEX_3);
         gluEndTrim(n);
         gluEndSurface(n);
       },
       {14, 18}},
      {"a trim that does not close",
       [](GLUnurbs* n, GLfloat* knots, GLfloat* pts, GLfloat* line) {
         gluBeginSurface(n);
         gluNurbsSurface(n, 4, knots, 4, knots, 6, 3, pts, 2, 2, GL_MAP2_VERTEX_3);
         gluBeginTrim(n);
         gluPwlCurve(n, 2, line, 2, GLU_MAP1_TRIM_2);
         gluEndTrim(n);
         gluEndSurface(n);
       },
       {31}},
      {"trim pieces that do not join",
       [](GLUnurbs* n, GLfloat* knots, GLfloat* pts, GLfloat*) {
         static GLfloat a[] = {0, 0, 1, 0, 1, 1};
         static GLfloat b[] = {0.5f, 1, 0, 0};
         gluBeginSurface(n);
         gluNurbsSurface(n, 4, knots, 4, knots, 6, 3, pts, 2, 2, GL_MAP2_VERTEX_3);
         gluBeginTrim(n);
         gluPwlCurve(n, 3, a, 2, GLU_MAP1_TRIM_2);
         gluPwlCurve(n, 2, b, 2, GLU_MAP1_TRIM_2);
         gluEndTrim(n);
         gluEndSurface(n);
       },
       {31}},
      {"two vertex maps",
       [](GLUnurbs* n, GLfloat* knots, GLfloat* pts, GLfloat*) {
         gluBeginCurve(n);
         gluNurbsCurve(n, 4, knots, 3, pts, 2, GL_MAP1_VERTEX_3);
         gluNurbsCurve(n, 4, knots, 3, pts, 2, GL_MAP1_VERTEX_3);
         gluEndCurve(n);
       },
       {8}},
      {"a trimming curve through NaN",
       [](GLUnurbs* n, GLfloat* knots, GLfloat* pts, GLfloat*) {
         static GLfloat arc[] = {0, 0, 1, NAN, 0, 1, 0, 0, 1};
         static GLfloat arc_knots[] = {0, 0, 0, 1, 1, 1};
         gluBeginSurface(n);
         gluNurbsSurface(n, 4, knots, 4, knots, 6, 3, pts, 2, 2, GL_MAP2_VERTEX_3);
         gluBeginTrim(n);
         gluNurbsCurve(n, 6, arc_knots, 3, arc, 3, GLU_MAP1_TRIM_3);
         gluEndTrim(n);
         gluEndSurface(n);
       },
       {18}},
      {"only a clockwise loop",
       [](GLUnurbs* n, GLfloat* knots, GLfloat* pts, GLfloat*) {
         static GLfloat hole[] = {0.2f, 0.2f, 0.2f, 0.8f, 0.8f, 0.8f, 0.8f, 0.2f, 0.2f, 0.2f};
         gluBeginSurface(n);
         gluNurbsSurface(n, 4, knots, 4, knots, 6, 3, pts, 2, 2, GL_MAP2_VERTEX_3);
         gluBeginTrim(n);
         gluPwlCurve(n, 5, hole, 2, GLU_MAP1_TRIM_2);
         gluEndTrim(n);
         gluEndSurface(n);
       },
       {28}},
      {"no vertex map",
       [](GLUnurbs* n, GLfloat* knots, GLfloat* pts, GLfloat*) {
         gluBeginSurface(n);
         gluNurbsSurface(n, 4, knots, 4, knots, 6, 3, pts, 2, 2, GL_MAP2_NORMAL);
         gluEndSurface(n);
       },
       {8}},
  };
  for (const Case& c : cases) {
    Capture cap;
    GLUnurbs* n = tessellator(&cap);
    c.calls(n, knots, pts, line);
    gluDeleteNurbsRenderer(n);
    std::vector<GLenum> expect;
    for (int k : c.expect)
      expect.push_back(nurbs_error(k));
    EXPECT_EQ(errors(), expect) << c.what;
    EXPECT_TRUE(cap.prims.empty()) << c.what;
  }
}

TEST(NurbsErrors, PropertiesAndCallbacks) {
  GLUnurbs* n = gluNewNurbsRenderer();
  gluNurbsCallback(n, GLU_NURBS_ERROR, fn(on_error));
  errors().clear();
  GLfloat value = -1;
  const std::pair<GLenum, float> defaults[] = {{GLU_SAMPLING_TOLERANCE, 50.0f},
                                               {GLU_PARAMETRIC_TOLERANCE, 0.5f},
                                               {GLU_SAMPLING_METHOD, float(GLU_PATH_LENGTH)},
                                               {GLU_U_STEP, 100.0f},
                                               {GLU_V_STEP, 100.0f},
                                               {GLU_DISPLAY_MODE, float(GLU_FILL)},
                                               {GLU_CULLING, 0.0f},
                                               {GLU_AUTO_LOAD_MATRIX, 1.0f},
                                               {GLU_NURBS_MODE, float(GLU_NURBS_RENDERER)}};
  for (const auto& [property, expect] : defaults) {
    gluGetNurbsProperty(n, property, &value);
    EXPECT_EQ(value, expect) << property;
  }
  gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 0.0f);
  gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, NAN);
  gluNurbsProperty(n, GLU_U_STEP, -3.0f);
  gluNurbsProperty(n, GLU_DISPLAY_MODE, float(GLU_FILL + 7));
  gluNurbsProperty(n, GLU_SAMPLING_METHOD, float(GLU_FILL));
  gluNurbsProperty(n, GLU_CULLING, 0.5f);
  EXPECT_EQ(errors(), std::vector<GLenum>(6, GLU_INVALID_VALUE));
  gluGetNurbsProperty(n, GLU_SAMPLING_TOLERANCE, &value);
  EXPECT_EQ(value, 50.0f);
  errors().clear();
  gluNurbsProperty(n, GLU_OUTLINE_PATCH, 1.0f);
  gluGetNurbsProperty(n, GLU_FILL, &value);
  gluNurbsCallback(n, GLU_FILL, fn(on_error));
  EXPECT_EQ(errors(), std::vector<GLenum>(3, GLU_INVALID_ENUM));
  gluNurbsProperty(n, GLU_DISPLAY_MODE, float(GLU_OUTLINE_PATCH));
  gluGetNurbsProperty(n, GLU_DISPLAY_MODE, &value);
  EXPECT_EQ(value, float(GLU_OUTLINE_PATCH));
  gluDeleteNurbsRenderer(n);
  // A null object is ignored everywhere.
  gluNurbsProperty(nullptr, GLU_U_STEP, 1.0f);
  gluBeginCurve(nullptr);
  gluEndSurface(nullptr);
  gluDeleteNurbsRenderer(nullptr);
  for (int k = 1; k <= 37; ++k)
    EXPECT_NE(gluErrorString(nurbs_error(k)), nullptr) << k;
}

TEST(NurbsErrors, RandomInputNeverCrashes) {
  Rng rng(14);
  std::vector<float> data(4096);
  for (float& f : data)
    f = float(uniform(rng, -4, 4));
  const GLenum types[] = {GL_MAP1_VERTEX_3,
                          GL_MAP1_VERTEX_4,
                          GL_MAP1_COLOR_4,
                          GL_MAP2_VERTEX_3,
                          GLU_MAP1_TRIM_2,
                          GL_MAP1_TEXTURE_COORD_3,
                          0};
  for (int trial = 0; trial < 3000; ++trial) {
    Capture cap;
    GLUnurbs* n = tessellator(&cap);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(n, GLU_U_STEP, 5);
    // Sorted prefixes make valid knot vectors sometimes, random ones bad ones.
    std::vector<float> knots(data.begin(), data.begin() + 64);
    if (trial % 2) std::sort(knots.begin(), knots.end());
    if (trial % 7 == 0) knots[uniform_int(rng, 0, 63)] = NAN;
    const int order = uniform_int(rng, -1, 8);
    const int count = uniform_int(rng, -2, 24);
    const int stride = uniform_int(rng, -1, 5);
    const int op = uniform_int(rng, 0, 3);
    const GLenum type = types[uniform_int(rng, 0, 6)];
    if (op == 0) {
      gluNurbsCurve(n, count, knots.data(), stride, data.data() + 64, order, type);
    } else if (op == 1) {
      gluNurbsSurface(n, count, knots.data(), count, knots.data(), stride * 8, stride,
                      data.data() + 64, order, order, type);
    } else {
      gluBeginSurface(n);
      gluNurbsSurface(n, 8, knots.data(), 8, knots.data(), 12, 3, data.data() + 64, 4, 4,
                      GL_MAP2_VERTEX_3);
      gluBeginTrim(n);
      if (op == 2)
        gluPwlCurve(n, count, data.data() + 128, stride, type);
      else
        gluNurbsCurve(n, count, knots.data(), stride, data.data() + 128, order, type);
      gluEndTrim(n);
      gluEndSurface(n);
    }
    gluDeleteNurbsRenderer(n);
    EXPECT_EQ(cap.unbalanced, 0);
    EXPECT_TRUE(!errors().empty() || !cap.prims.empty())
        << trial << " op " << op << " type " << type << " count " << count << " order " << order
        << " stride " << stride;
  }
}

TEST(NurbsTrim, OutlineModes) {
  Rng rng(17);
  const std::vector<double> knots = {0, 0, 0, 0, 0.5, 1, 1, 1, 1};
  for (int trial = 0; trial < 100; ++trial) {
    const std::vector<Loop> loops = {star(rng, 0.5, 0.5, 0.35, 0.48, 12, false),
                                     star(rng, 0.5, 0.5, 0.05, 0.15, 7, true)};
    std::size_t fill = 0;
    const float u_step = float(uniform_int(rng, 2, 12)), v_step = float(uniform_int(rng, 2, 12));
    for (GLenum mode : {GLU_FILL, GLU_OUTLINE_POLYGON, GLU_OUTLINE_PATCH}) {
      Capture cap;
      GLUnurbs* n = tessellator(&cap);
      gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
      gluNurbsProperty(n, GLU_U_STEP, u_step);
      gluNurbsProperty(n, GLU_V_STEP, v_step);
      gluNurbsProperty(n, GLU_DISPLAY_MODE, float(mode));
      gluBeginSurface(n);
      plane(n, knots);
      for (const Loop& l : loops) {
        std::vector<float> pts = to_float(l.pts);
        gluBeginTrim(n);
        gluPwlCurve(n, GLint(pts.size() / 2), pts.data(), 2, GLU_MAP1_TRIM_2);
        gluEndTrim(n);
      }
      gluEndSurface(n);
      gluDeleteNurbsRenderer(n);
      ASSERT_TRUE(errors().empty());
      if (mode == GLU_FILL) {
        fill = triangles(cap).size();
      } else if (mode == GLU_OUTLINE_POLYGON) {
        // The outlines of the cells and trapezoids that FILL cuts into triangles.
        std::size_t fan_triangles = 0;
        for (const Prim& p : cap.prims) {
          EXPECT_EQ(p.type, GLenum(GL_LINE_LOOP));
          EXPECT_TRUE(p.v.size() == 3 || p.v.size() == 4);
          fan_triangles += p.v.size() - 2;
        }
        EXPECT_EQ(fan_triangles, fill);
      } else {
        // The trimming loops themselves, one closed line strip each.
        ASSERT_EQ(cap.prims.size(), loops.size());
        for (std::size_t k = 0; k < loops.size(); ++k) {
          const Prim& p = cap.prims[k];
          EXPECT_EQ(p.type, GLenum(GL_LINE_STRIP));
          ASSERT_EQ(p.v.size(), loops[k].pts.size() / 2);
          for (std::size_t i = 0; i < p.v.size(); ++i) {
            EXPECT_NEAR(p.v[i].pos[0], loops[k].pts[2 * i], 1e-6);
            EXPECT_NEAR(p.v[i].pos[1], loops[k].pts[2 * i + 1], 1e-6);
          }
        }
      }
    }
  }
}

TEST(NurbsSurface, NormalAndColourMapsReplaceTheDefaults) {
  Rng rng(18);
  for (int trial = 0; trial < 300; ++trial) {
    const SurfaceCase s = random_surface(rng, trial % 2);
    // Constant maps: partition of unity gives back the constant at every vertex.
    const float normal[3] = {float(uniform(rng, -1, 1)), float(uniform(rng, -1, 1)), 1.0f};
    const float colour[4] = {float(uniform(rng, 0, 1)), float(uniform(rng, 0, 1)),
                             float(uniform(rng, 0, 1)), 0.5f};
    std::vector<float> normals, colours;
    for (int i = 0; i < s.count_u() * s.count_v(); ++i) {
      normals.insert(normals.end(), normal, normal + 3);
      colours.insert(colours.end(), colour, colour + 4);
    }
    std::vector<float> ku = to_float(s.ku), kv = to_float(s.kv), pts = to_float(s.pts);
    Capture cap;
    GLUnurbs* n = tessellator(&cap);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(n, GLU_U_STEP, 3);
    gluNurbsProperty(n, GLU_V_STEP, 3);
    gluBeginSurface(n);
    gluNurbsSurface(n, GLint(ku.size()), ku.data(), GLint(kv.size()), kv.data(),
                    s.count_v() * s.dim, s.dim, pts.data(), s.order_u, s.order_v,
                    s.dim == 4 ? GL_MAP2_VERTEX_4 : GL_MAP2_VERTEX_3);
    gluNurbsSurface(n, GLint(ku.size()), ku.data(), GLint(kv.size()), kv.data(), s.count_v() * 3, 3,
                    normals.data(), s.order_u, s.order_v, GL_MAP2_NORMAL);
    gluNurbsSurface(n, GLint(ku.size()), ku.data(), GLint(kv.size()), kv.data(), s.count_v() * 4, 4,
                    colours.data(), s.order_u, s.order_v, GL_MAP2_COLOR_4);
    gluEndSurface(n);
    gluDeleteNurbsRenderer(n);
    ASSERT_TRUE(errors().empty());
    ASSERT_FALSE(cap.prims.empty());
    for (const Prim& p : cap.prims)
      for (const Vtx& v : p.v) {
        ASSERT_TRUE(v.has_normal && v.has_color);
        for (int e = 0; e < 3; ++e)
          EXPECT_NEAR(v.normal[e], normal[e], 1e-5);
        for (int e = 0; e < 4; ++e)
          EXPECT_NEAR(v.color[e], colour[e], 1e-5);
      }
  }
}

TEST(NurbsSampling, WindowParametricErrorBoundsTheDistanceInPixels) {
  Rng rng(19);
  const GLfloat model[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const GLfloat proj[16] = {0.1f, 0, 0, 0, 0, 0.1f, 0, 0, 0, 0, 0.1f, 0, 0, 0, 0, 1};
  const GLint view[4] = {0, 0, 400, 300};
  for (int trial = 0; trial < 500; ++trial) {
    const CurveCase c = random_curve(rng, false);
    const float tol = float(uniform(rng, 0.5, 4));
    Capture cap;
    cap.tex_dim = 1;
    GLUnurbs* n = tessellator(&cap);
    gluLoadSamplingMatrices(n, model, proj, view);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR);
    gluNurbsProperty(n, GLU_PARAMETRIC_TOLERANCE, tol);
    draw_with_parameter(n, c);
    gluDeleteNurbsRenderer(n);
    const std::vector<Vtx>& vs = cap.prims.at(0).v;
    // Window x = 20 (x + 10), y = 15 (y + 10): scale before measuring.
    auto window = [](const double* p, double* w) {
      w[0] = 20 * p[0];
      w[1] = 15 * p[1];
      w[2] = 0;
    };
    for (std::size_t i = 0; i + 1 < vs.size(); ++i) {
      const double a[3] = {vs[i].pos[0], vs[i].pos[1], 0};
      const double b[3] = {vs[i + 1].pos[0], vs[i + 1].pos[1], 0};
      double wa[3], wb[3];
      window(a, wa);
      window(b, wb);
      const float fa[3] = {float(wa[0]), float(wa[1]), 0}, fb[3] = {float(wb[0]), float(wb[1]), 0};
      for (int k = 1; k < 8; ++k) {
        const double u = vs[i].tex[0] + (vs[i + 1].tex[0] - vs[i].tex[0]) * k / 8.0;
        double p[3], wp[3];
        oracle_point(c, u, p);
        window(p, wp);
        EXPECT_LE(distance_to_segment(wp, fa, fb), tol * 1.001 + 1e-2) << trial;
      }
    }
  }
}

// --- the callback stream, and GL mode against it ----------------------------------------

struct Plain {
  static inline std::vector<std::string> log;
};
void GLAPIENTRY plain_begin(GLenum) {
  Plain::log.push_back("begin");
}
void GLAPIENTRY plain_vertex(GLfloat*) {
  Plain::log.push_back("vertex");
}
void GLAPIENTRY plain_normal(GLfloat*) {
  Plain::log.push_back("normal");
}
void GLAPIENTRY plain_color(GLfloat*) {
  Plain::log.push_back("color");
}
void GLAPIENTRY plain_tex(GLfloat*) {
  Plain::log.push_back("tex");
}
void GLAPIENTRY plain_end() {
  Plain::log.push_back("end");
}

TEST(NurbsCallbacks, PlainCallbacksAndAttributeOrder) {
  GLfloat knots[] = {0, 0, 1, 1};
  GLfloat pts[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  GLfloat colors[] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1};
  GLfloat tex[] = {0, 0, 0, 1, 1, 0, 1, 1};
  GLUnurbs* n = gluNewNurbsRenderer();
  gluNurbsProperty(n, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
  gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
  gluNurbsProperty(n, GLU_U_STEP, 1);
  gluNurbsProperty(n, GLU_V_STEP, 1);
  gluNurbsCallback(n, GLU_NURBS_BEGIN, fn(plain_begin));
  gluNurbsCallback(n, GLU_NURBS_VERTEX, fn(plain_vertex));
  gluNurbsCallback(n, GLU_NURBS_NORMAL, fn(plain_normal));
  gluNurbsCallback(n, GLU_NURBS_COLOR, fn(plain_color));
  gluNurbsCallback(n, GLU_NURBS_TEXTURE_COORD, fn(plain_tex));
  gluNurbsCallback(n, GLU_NURBS_END, fn(plain_end));
  Plain::log.clear();
  gluBeginSurface(n);
  gluNurbsSurface(n, 4, knots, 4, knots, 6, 3, pts, 2, 2, GL_MAP2_VERTEX_3);
  gluNurbsSurface(n, 4, knots, 4, knots, 8, 4, colors, 2, 2, GL_MAP2_COLOR_4);
  gluNurbsSurface(n, 4, knots, 4, knots, 4, 2, tex, 2, 2, GL_MAP2_TEXTURE_COORD_2);
  gluEndSurface(n);
  std::vector<std::string> expect = {"begin"};
  for (int i = 0; i < 4; ++i)
    expect.insert(expect.end(), {"normal", "color", "tex", "vertex"});
  expect.push_back("end");
  EXPECT_EQ(Plain::log, expect);
  // The _DATA variants take precedence once set.
  Capture cap;
  gluNurbsCallback(n, GLU_NURBS_BEGIN_DATA, fn(on_begin));
  gluNurbsCallback(n, GLU_NURBS_VERTEX_DATA, fn(on_vertex));
  gluNurbsCallback(n, GLU_NURBS_END_DATA, fn(on_end));
  gluNurbsCallbackDataEXT(n, &cap);
  Plain::log.clear();
  gluNurbsCurve(n, 4, knots, 3, pts, 2, GL_MAP1_VERTEX_3);
  EXPECT_TRUE(Plain::log.empty());
  ASSERT_EQ(cap.prims.size(), 1u);
  EXPECT_EQ(cap.prims[0].type, GLenum(GL_LINE_STRIP));
  EXPECT_EQ(cap.prims[0].v.size(), 2u);
  EXPECT_EQ(cap.prims[0].v[1].pos[0], 1.0f);
  gluDeleteNurbsRenderer(n);
}

TEST(NurbsCallbacks, DisplayModes) {
  Rng rng(15);
  for (int trial = 0; trial < 200; ++trial) {
    const SurfaceCase s = random_surface(rng, trial % 2);
    std::size_t rows = 0, columns = 0;
    for (GLenum mode : {GLU_FILL, GLU_OUTLINE_POLYGON, GLU_OUTLINE_PATCH}) {
      Capture cap;
      GLUnurbs* n = tessellator(&cap);
      gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
      gluNurbsProperty(n, GLU_U_STEP, 3);
      gluNurbsProperty(n, GLU_V_STEP, 2);
      gluNurbsProperty(n, GLU_DISPLAY_MODE, float(mode));
      draw_surface_with_parameter(n, s, trial % 3 != 0);  // implicit begin/end sometimes
      gluDeleteNurbsRenderer(n);
      ASSERT_TRUE(errors().empty());
      EXPECT_EQ(cap.unbalanced, 0);
      if (mode == GLU_FILL) {
        // One strip per row of cells, two vertices per grid column.
        rows = cap.prims.size();
        columns = cap.prims.at(0).v.size() / 2 - 1;
      } else if (mode == GLU_OUTLINE_POLYGON) {
        // The grid's lines: every row and every column of vertices, as GL_LINE meshes draw.
        ASSERT_EQ(cap.prims.size(), rows + 1 + columns + 1);
        for (std::size_t k = 0; k < cap.prims.size(); ++k) {
          EXPECT_EQ(cap.prims[k].type, GLenum(GL_LINE_STRIP));
          EXPECT_EQ(cap.prims[k].v.size(), k <= rows ? columns + 1 : rows + 1);
        }
      } else {
        // One line strip per distinct knot of each direction in the valid range.
        auto distinct = [](const std::vector<double>& t, int order) {
          std::vector<double> k(t.begin() + order - 1, t.end() - order + 1);
          return std::size_t(std::unique(k.begin(), k.end()) - k.begin());
        };
        EXPECT_EQ(cap.prims.size(), distinct(s.ku, s.order_u) + distinct(s.kv, s.order_v));
        for (const Prim& p : cap.prims)
          EXPECT_EQ(p.type, GLenum(GL_LINE_STRIP));
      }
    }
  }
}

// GL mode sends the same primitives and vertices through GL calls.
TEST(NurbsRenderer, GlCallsRepeatTheTessellatorStream) {
  Rng rng(16);
  const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const float proj[16] = {0.1f, 0, 0, 0, 0, 0.1f, 0, 0, 0, 0, 0.1f, 0, 0, 0, 0, 1};
  const int view[4] = {0, 0, 200, 200};
  for (int trial = 0; trial < 300; ++trial) {
    const SurfaceCase s = random_surface(rng, trial % 2);
    const bool auto_normal = trial % 3 != 0;
    glu_test::set_queries(identity, proj, view, auto_normal);
    Capture cap;
    GLUnurbs* n = tessellator(&cap);
    GLfloat model[16], p[16];
    std::copy(identity, identity + 16, model);
    std::copy(proj, proj + 16, p);
    gluLoadSamplingMatrices(n, model, p, view);
    draw_surface_with_parameter(n, s);
    gluDeleteNurbsRenderer(n);
    glu_test::take_calls();
    GLUnurbs* gl = gluNewNurbsRenderer();  // GL mode, matrices loaded from GL
    draw_surface_with_parameter(gl, s);
    gluDeleteNurbsRenderer(gl);
    const std::vector<glu_test::GlCall> calls = glu_test::take_calls();
    std::size_t c = 0;
    for (const Prim& prim : cap.prims) {
      ASSERT_LT(c, calls.size());
      ASSERT_EQ(calls[c].name, "begin");
      EXPECT_EQ(calls[c].args[0], double(prim.type));
      ++c;
      for (const Vtx& vx : prim.v) {
        if (auto_normal) {
          ASSERT_EQ(calls[c].name, "normal") << trial;
          for (int e = 0; e < 3; ++e)
            EXPECT_EQ(calls[c].args[e], vx.normal[e]);
          ++c;
        }
        ASSERT_EQ(calls[c].name, "texcoord");
        EXPECT_EQ(calls[c].args[0], vx.tex[0]);
        ++c;
        ASSERT_EQ(calls[c].name, "vertex");
        for (int e = 0; e < 3; ++e)
          EXPECT_EQ(calls[c].args[e], vx.pos[e]);
        ++c;
      }
      ASSERT_EQ(calls[c].name, "end");
      ++c;
    }
    // Then GL's current normal (when one was sent) and texture coordinates come back.
    std::vector<std::vector<double>> restored;
    if (auto_normal) restored.push_back({0, 0, 1});
    restored.push_back({0, 0, 0, 1});
    for (const std::vector<double>& args : restored) {
      ASSERT_LT(c, calls.size());
      EXPECT_EQ(calls[c].name, args.size() == 3 ? "normal" : "texcoord");
      EXPECT_EQ(calls[c].args, args);
      ++c;
    }
    EXPECT_EQ(c, calls.size()) << trial;
  }
}

TEST(NurbsRenderer, CullingDropsWhatLiesOutsideTheView) {
  GLfloat knots[] = {0, 0, 1, 1};
  GLfloat inside_pts[] = {0, 0, 0, 0.5f, 0, 0, 0, 0.5f, 0, 0.5f, 0.5f, 0};
  GLfloat outside_pts[] = {2, 0, 0, 3, 0, 0, 2, 1, 0, 3, 1, 0};
  const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const int view[4] = {0, 0, 100, 100};
  glu_test::set_queries(identity, identity, view, false);
  GLUnurbs* n = gluNewNurbsRenderer();
  gluNurbsProperty(n, GLU_CULLING, GL_TRUE);
  glu_test::take_calls();
  gluNurbsSurface(n, 4, knots, 4, knots, 6, 3, outside_pts, 2, 2, GL_MAP2_VERTEX_3);
  gluNurbsCurve(n, 4, knots, 3, outside_pts, 2, GL_MAP1_VERTEX_3);
  EXPECT_TRUE(glu_test::take_calls().empty());
  gluNurbsSurface(n, 4, knots, 4, knots, 6, 3, inside_pts, 2, 2, GL_MAP2_VERTEX_3);
  EXPECT_FALSE(glu_test::take_calls().empty());
  gluDeleteNurbsRenderer(n);
}

}  // namespace
