// Evaluators (GL 1.5 section 5.1): the Bernstein evaluation against the closed form in
// exact rationals and against de Casteljau in long double, automatic normals against
// finite differences, glEvalMesh and glEvalPoint against the specification's loops of
// glEvalCoord, current values, every error, display lists and the attribute stack.
#include <GL/gl.h>
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <array>
#include <climits>
#include <cmath>
#include <limits>
#include <vector>

#include "gl/eval_p.hpp"
#include "rastrum/gl/context.hpp"
#include "support/splitmix.hpp"

namespace {

using rastrum::RgbaF;
using rastrum::Vec3d;
using rastrum::gl::Context;
using rastrum::gl::EvalAttribs;
using rastrum::gl::EvalMap;
using rastrum::gl::EvalMaps;
using rastrum::gl::Evaluated;
using rastrum::gl::kEvalComponents;
using rastrum::gl::kMaxEvalOrder;
using rastrum::test_support::Rng;
namespace gl = rastrum::gl;

std::unique_ptr<Context> make(int w = 64, int h = 64) {
  auto c = Context::create(w, h);
  EXPECT_TRUE(c.ok());
  return std::move(*c);
}

std::vector<std::uint8_t> bytes_of(const Context& c) {
  const auto& img = c.framebuffer().color();
  std::vector<std::uint8_t> out;
  for (int j = 0; j < img.height(); ++j) {
    for (int i = 0; i < img.width(); ++i) {
      const auto p = img.at(i, j);
      out.insert(out.end(), {p.r, p.g, p.b, p.a});
    }
  }
  return out;
}

int lit_pixels(const Context& c) {
  const auto& img = c.framebuffer().color();
  int n = 0;
  for (int j = 0; j < img.height(); ++j)
    for (int i = 0; i < img.width(); ++i)
      n += (img.at(i, j).r | img.at(i, j).g | img.at(i, j).b) != 0 ? 1 : 0;
  return n;
}

// The first lit pixel of the four around window point (x, y).
rastrum::Rgba8 lit_near(const Context& c, int x, int y) {
  const auto& img = c.framebuffer().color();
  for (int j = y - 1; j <= y; ++j)
    for (int i = x - 1; i <= x; ++i)
      if ((img.at(i, j).r | img.at(i, j).g | img.at(i, j).b) != 0) return img.at(i, j);
  return img.at(x, y);
}

void pixel_projection(Context& c, int w, int h) {
  c.MatrixMode(GL_PROJECTION);
  c.LoadIdentity();
  c.Ortho(0, w, 0, h, -1, 1);
  c.MatrixMode(GL_MODELVIEW);
  c.LoadIdentity();
}

EvalMap random_map(Rng& rng, int k, int uorder, int vorder, double lo, double hi) {
  EvalMap m;
  m.uorder = uorder;
  m.vorder = vorder;
  m.u1 = rng.uniform(-4, 4);
  m.u2 = m.u1 + (rng.below(2) ? 1 : -1) * rng.uniform(0.25, 6);
  m.v1 = rng.uniform(-4, 4);
  m.v2 = m.v1 + (rng.below(2) ? 1 : -1) * rng.uniform(0.25, 6);
  m.points.resize(std::size_t(uorder * vorder * k));
  for (double& p : m.points)
    p = rng.uniform(lo, hi);
  return m;
}

// The closed form sum of C(n, i) t^i (1 - t)^(n - i) P_i, in exact rationals: every double
// is a rational, so t = (u - u1) / (u2 - u1) and the sum are exact.
mpq_class closed_form_1d(const EvalMap& m, int k, int c, double u) {
  const mpq_class t = (mpq_class(u) - mpq_class(m.u1)) / (mpq_class(m.u2) - mpq_class(m.u1));
  const mpq_class s = 1 - t;
  const int n = m.uorder - 1;
  mpq_class sum = 0;
  for (int i = 0; i <= n; ++i) {
    mpz_class binomial;
    mpz_bin_uiui(binomial.get_mpz_t(), unsigned(n), unsigned(i));
    mpq_class term = mpq_class(binomial);
    for (int a = 0; a < i; ++a)
      term *= t;
    for (int a = 0; a < n - i; ++a)
      term *= s;
    sum += term * mpq_class(m.points[std::size_t(i * k + c)]);
  }
  return sum;
}

// de Casteljau's repeated linear interpolation in long double, along u in every row and
// then along v; `du` and `dv` give the partial derivatives by u and v instead.
long double de_casteljau(const std::vector<long double>& points, int order, long double t,
                         bool derivative) {
  std::vector<long double> p = points;
  const int n = order - 1;
  if (derivative && n == 0) return 0;
  for (int level = n; level > (derivative ? 1 : 0); --level)
    for (int i = 0; i < level; ++i)
      p[std::size_t(i)] = (1 - t) * p[std::size_t(i)] + t * p[std::size_t(i + 1)];
  return derivative ? n * (p[1] - p[0]) : p[0];
}

long double de_casteljau_2d(const EvalMap& m, int k, int c, double u, double v, int which) {
  const long double tu = ((long double)u - m.u1) / ((long double)m.u2 - m.u1);
  const long double tv = ((long double)v - m.v1) / ((long double)m.v2 - m.v1);
  std::vector<long double> column(std::size_t(m.vorder));
  for (int j = 0; j < m.vorder; ++j) {
    std::vector<long double> row(std::size_t(m.uorder));
    for (int i = 0; i < m.uorder; ++i)
      row[std::size_t(i)] = m.points[std::size_t((j * m.uorder + i) * k + c)];
    column[std::size_t(j)] = de_casteljau(row, m.uorder, tu, which == 1);
  }
  long double r = de_casteljau(column, m.vorder, tv, which == 2);
  if (which == 1) r /= (long double)m.u2 - m.u1;
  if (which == 2) r /= (long double)m.v2 - m.v1;
  return r;
}

double magnitude_bound(const EvalMap& m) {
  double b = 0;
  for (double p : m.points)
    b = std::max(b, std::abs(p));
  return b;
}

TEST(GlEval, BernsteinMatchesTheExactClosedFormForEveryOrder) {
  Rng rng{501};
  int checked = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int order = 1 + trial % 8;
    const int kind = int(rng.below(gl::kEvalKinds));
    const int k = kEvalComponents[std::size_t(kind)];
    const EvalMap m = random_map(rng, k, order, 1, -100, 100);
    // Inside the domain mostly, a little beyond it too (GL extrapolates).
    const double t = rng.uniform(-0.25, 1.25);
    const double u = m.u1 + t * (m.u2 - m.u1);
    const Evaluated e = gl::evaluate_map(m, k, u, 0, false);
    for (int c = 0; c < k; ++c) {
      const double exact = closed_form_1d(m, k, c, u).get_d();
      // t carries one rounding and each term a few more; the basis sums to at most
      // (|t| + |1 - t|)^n <= 1.5^7 outside [0, 1].
      const double bound = 1e-13 * magnitude_bound(m) * std::pow(1.5, order);
      ASSERT_NEAR(e.value[std::size_t(c)], exact, bound) << "order " << order << " trial " << trial;
      ++checked;
    }
  }
  EXPECT_GT(checked, 4000);
}

TEST(GlEval, EndPointsAreTheEndControlPointsExactly) {
  Rng rng{502};
  for (int trial = 0; trial < 1000; ++trial) {
    const int order = 1 + trial % 8;
    const EvalMap m = random_map(rng, 3, order, 1, -10, 10);
    const Evaluated a = gl::evaluate_map(m, 3, m.u1, 0, false);
    const Evaluated b = gl::evaluate_map(m, 3, m.u2, 0, false);
    for (std::size_t c = 0; c < 3; ++c) {
      ASSERT_EQ(a.value[c], m.points[c]);
      ASSERT_EQ(b.value[c], m.points[std::size_t((order - 1) * 3) + c]);
    }
  }
}

TEST(GlEval, SurfacesAndTheirDerivativesMatchDeCasteljau) {
  Rng rng{503};
  for (int trial = 0; trial < 3000; ++trial) {
    const int uorder = 1 + trial % 8, vorder = 1 + (trial / 8) % 8;
    const int kind = int(rng.below(gl::kEvalKinds));
    const int k = kEvalComponents[std::size_t(kind)];
    const EvalMap m = random_map(rng, k, uorder, vorder, -50, 50);
    const double u = m.u1 + rng.uniform(-0.2, 1.2) * (m.u2 - m.u1);
    const double v = m.v1 + rng.uniform(-0.2, 1.2) * (m.v2 - m.v1);
    const Evaluated e = gl::evaluate_map(m, k, u, v, true);
    const double scale = magnitude_bound(m) * std::pow(1.4, uorder + vorder);
    for (int c = 0; c < k; ++c) {
      const std::size_t i = std::size_t(c);
      ASSERT_NEAR(e.value[i], double(de_casteljau_2d(m, k, c, u, v, 0)), 1e-12 * scale)
          << uorder << "x" << vorder << " trial " << trial;
      const double du_scale = scale * 64 / std::abs(m.u2 - m.u1);
      const double dv_scale = scale * 64 / std::abs(m.v2 - m.v1);
      ASSERT_NEAR(e.du[i], double(de_casteljau_2d(m, k, c, u, v, 1)), 1e-12 * du_scale);
      ASSERT_NEAR(e.dv[i], double(de_casteljau_2d(m, k, c, u, v, 2)), 1e-12 * dv_scale);
    }
  }
}

TEST(GlEval, TheBasisSumsToOneAndItsDerivativesToZero) {
  Rng rng{504};
  for (int trial = 0; trial < 2000; ++trial) {
    const int order = 1 + int(rng.below(std::size_t(kMaxEvalOrder)));
    const double t = rng.uniform(0, 1);
    std::array<double, kMaxEvalOrder> b{}, d{};
    gl::bernstein(order, t, b.data(), d.data());
    double sum = 0, dsum = 0;
    for (int i = 0; i < order; ++i) {
      ASSERT_GE(b[std::size_t(i)], 0);
      sum += b[std::size_t(i)];
      dsum += d[std::size_t(i)];
    }
    ASSERT_NEAR(sum, 1, 1e-13);
    ASSERT_NEAR(dsum, 0, 1e-9 * order * order);
  }
}

TEST(GlEval, GridValuesFollowTheSpecificationAndEndExactly) {
  Rng rng{505};
  for (int trial = 0; trial < 5000; ++trial) {
    const int n = 1 + int(rng.below(1000));
    const double a = rng.uniform(-100, 100), b = rng.uniform(-100, 100);
    const long long i = (long long)rng.below(std::size_t(n) + 1);
    const double expected = i == n ? b : double(i) * ((b - a) / n) + a;
    ASSERT_EQ(gl::grid_value(i, n, a, b), expected);
    ASSERT_EQ(gl::grid_value(n, n, a, b), b);
    ASSERT_EQ(gl::grid_value(0, n, a, b), a);
  }
}

// The normal of glEvalCoord2 with GL_AUTO_NORMAL against the cross product of central
// differences of the evaluated surface, for polynomial and rational vertex maps.
TEST(GlEval, AutomaticNormalsAreTheCrossProductOfThePartialDerivatives) {
  Rng rng{506};
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const bool rational = trial % 2 == 1;
    const int kind = rational ? gl::kEvalVertex4 : gl::kEvalVertex3;
    const int k = kEvalComponents[std::size_t(kind)];
    EvalMaps maps;
    EvalMap& m = maps.map2[std::size_t(kind)];
    m = random_map(rng, k, 2 + trial % 7, 2 + (trial / 7) % 7, -3, 3);
    if (rational) {
      for (std::size_t p = 3; p < m.points.size(); p += 4)
        m.points[p] = rng.uniform(0.5, 2);  // positive weights: no pole
    }
    EvalAttribs attribs;
    attribs.map2_enabled[std::size_t(kind)] = true;
    const double u = m.u1 + rng.uniform(0.1, 0.9) * (m.u2 - m.u1);
    const double v = m.v1 + rng.uniform(0.1, 0.9) * (m.v2 - m.v1);
    const auto e =
        gl::evaluate_vertex(attribs, true, maps, 2, u, v, {0, 0, 1}, {1, 1, 1, 1}, {0, 0, 0, 1});
    ASSERT_TRUE(e.sent);
    auto position = [&](double uu, double vv) {
      std::array<long double, 3> p{};
      std::array<long double, 4> h{};
      for (int c = 0; c < k; ++c)
        h[std::size_t(c)] = de_casteljau_2d(m, k, c, uu, vv, 0);
      const long double w = rational ? h[3] : 1;
      for (std::size_t c = 0; c < 3; ++c)
        p[c] = h[c] / w;
      return p;
    };
    const double hu = 1e-5 * (m.u2 - m.u1), hv = 1e-5 * (m.v2 - m.v1);
    std::array<long double, 3> a{}, b{};
    const auto pu1 = position(u + hu, v), pu0 = position(u - hu, v);
    const auto pv1 = position(u, v + hv), pv0 = position(u, v - hv);
    for (std::size_t c = 0; c < 3; ++c) {
      a[c] = (pu1[c] - pu0[c]) / (2 * hu);
      b[c] = (pv1[c] - pv0[c]) / (2 * hv);
    }
    const long double nx = a[1] * b[2] - a[2] * b[1], ny = a[2] * b[0] - a[0] * b[2],
                      nz = a[0] * b[1] - a[1] * b[0];
    const long double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    // Skip near-degenerate points, where the difference quotient says little.
    const long double scale = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) *
                              std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    if (len < 1e-3 * scale) continue;
    ASSERT_NEAR(e.normal.x, double(nx / len), 1e-5) << "trial " << trial;
    ASSERT_NEAR(e.normal.y, double(ny / len), 1e-5) << "trial " << trial;
    ASSERT_NEAR(e.normal.z, double(nz / len), 1e-5) << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 2500);
}

// A rational quadratic with the middle weight cos(theta / 2) is an exact circular arc of
// angle theta: every evaluated point, divided by w, lies on the circle.
TEST(GlEval, RationalMapsDrawExactCircularArcs) {
  Rng rng{508};
  for (int trial = 0; trial < 2000; ++trial) {
    const double r = rng.uniform(0.1, 10), theta = rng.uniform(0.1, 3.0);
    const double cx = rng.uniform(-5, 5), cy = rng.uniform(-5, 5);
    const double w = std::cos(theta / 2);
    // End points at angles 0 and theta; the corner where their tangents meet.
    const double corner = r / w;
    EvalMaps maps;
    EvalMap& m = maps.map1[gl::kEvalVertex4];
    m.uorder = 3;
    m.points = {cx + r,
                cy,
                0,
                1,
                w * (cx + corner * std::cos(theta / 2)),
                w * (cy + corner * std::sin(theta / 2)),
                0,
                w,
                cx + r * std::cos(theta),
                cy + r * std::sin(theta),
                0,
                1};
    EvalAttribs a;
    a.map1_enabled[gl::kEvalVertex4] = true;
    const double u = rng.uniform(0, 1);
    const auto e =
        gl::evaluate_vertex(a, false, maps, 1, u, 0, {0, 0, 1}, {1, 1, 1, 1}, {0, 0, 0, 1});
    const double x = double(e.position[0]) / e.position[3] - cx;
    const double y = double(e.position[1]) / e.position[3] - cy;
    // Float positions: a few float roundings of coordinates up to 15.
    ASSERT_NEAR(std::hypot(x, y), r, 1e-5 * (r + std::abs(cx) + std::abs(cy))) << "trial " << trial;
  }
}

TEST(GlEval, PrecedenceAmongTheMaps) {
  EvalMaps maps;
  EvalAttribs a;
  const Vec3d normal{0.25, 0.5, 0.75};
  const RgbaF color{0.5, 0.25, 0.125, 1};
  const rastrum::render3d::Vec4 tex{0.5, 0.5, 0.5, 0.5};
  // No vertex map: nothing is sent, whatever else is enabled.
  a.map1_enabled[gl::kEvalColor4] = true;
  EXPECT_FALSE(gl::evaluate_vertex(a, false, maps, 1, 0.5, 0, normal, color, tex).sent);
  // The defaults: VERTEX_3 is the origin with w = 1, VERTEX_4 (0, 0, 0, 1) too.
  maps.map1[gl::kEvalVertex3].points = {1, 2, 3};
  maps.map1[gl::kEvalVertex4].points = {4, 5, 6, 2};
  a.map1_enabled[gl::kEvalVertex3] = true;
  auto e = gl::evaluate_vertex(a, false, maps, 1, 0.5, 0, normal, color, tex);
  ASSERT_TRUE(e.sent);
  EXPECT_EQ(e.position, (std::array<float, 4>{1, 2, 3, 1}));
  EXPECT_EQ(e.color.r, 1.0f);  // the colour map's default control point, white
  EXPECT_EQ(e.normal.x, normal.x);
  EXPECT_EQ(e.texcoord.w, tex.w);
  a.map1_enabled[gl::kEvalVertex4] = true;
  e = gl::evaluate_vertex(a, false, maps, 1, 0.5, 0, normal, color, tex);
  EXPECT_EQ(e.position, (std::array<float, 4>{4, 5, 6, 2}));
  // The texture map with the most coordinates wins; missing ones are t = r = 0, q = 1.
  maps.map1[gl::kEvalTexture1].points = {7};
  maps.map1[gl::kEvalTexture2].points = {8, 9};
  a.map1_enabled[gl::kEvalTexture1] = true;
  e = gl::evaluate_vertex(a, false, maps, 1, 0.5, 0, normal, color, tex);
  EXPECT_EQ(e.texcoord.x, 7);
  EXPECT_EQ(e.texcoord.y, 0);
  EXPECT_EQ(e.texcoord.w, 1);
  a.map1_enabled[gl::kEvalTexture2] = true;
  e = gl::evaluate_vertex(a, false, maps, 1, 0.5, 0, normal, color, tex);
  EXPECT_EQ(e.texcoord.x, 8);
  EXPECT_EQ(e.texcoord.y, 9);
  EXPECT_EQ(e.texcoord.z, 0);
  EXPECT_EQ(e.texcoord.w, 1);
  // Two-dimensional maps do not answer glEvalCoord1, nor one-dimensional ones glEvalCoord2.
  EXPECT_FALSE(gl::evaluate_vertex(a, false, maps, 2, 0.5, 0.5, normal, color, tex).sent);
  // GL_AUTO_NORMAL overrides the normal map; without it the normal map is used.
  EvalAttribs b;
  maps.map2[gl::kEvalVertex3].uorder = 2;
  maps.map2[gl::kEvalVertex3].vorder = 2;
  maps.map2[gl::kEvalVertex3].points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};  // the z = 0 square
  maps.map2[gl::kEvalNormal].points = {1, 0, 0};
  b.map2_enabled[gl::kEvalVertex3] = true;
  b.map2_enabled[gl::kEvalNormal] = true;
  e = gl::evaluate_vertex(b, false, maps, 2, 0.5, 0.5, normal, color, tex);
  EXPECT_EQ(e.normal.x, 1);
  e = gl::evaluate_vertex(b, true, maps, 2, 0.5, 0.5, normal, color, tex);
  EXPECT_EQ(e.normal.x, 0);
  EXPECT_EQ(e.normal.z, 1);
  // A collapsed patch has no normal: (0, 0, 0).
  maps.map2[gl::kEvalVertex3].points = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
  e = gl::evaluate_vertex(b, true, maps, 2, 0.5, 0.5, normal, color, tex);
  EXPECT_EQ(e.normal.x, 0);
  EXPECT_EQ(e.normal.y, 0);
  EXPECT_EQ(e.normal.z, 0);
  // A reversed domain turns the derivative round, and the normal with it.
  maps.map2[gl::kEvalVertex3].points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  maps.map2[gl::kEvalVertex3].u1 = 1;
  maps.map2[gl::kEvalVertex3].u2 = 0;
  e = gl::evaluate_vertex(b, true, maps, 2, 0.5, 0.5, normal, color, tex);
  EXPECT_EQ(e.normal.z, -1);
}

// ---- Through the Context --------------------------------------------------------------

TEST(GlEval, DefaultsAndQueries) {
  auto c = make();
  GLint i[4] = {};
  c->GetIntegerv(GL_MAX_EVAL_ORDER, i);
  EXPECT_EQ(i[0], kMaxEvalOrder);
  EXPECT_GE(i[0], 8);
  GLfloat f[4] = {};
  c->GetFloatv(GL_MAP1_GRID_DOMAIN, f);
  EXPECT_EQ(f[0], 0);
  EXPECT_EQ(f[1], 1);
  c->GetIntegerv(GL_MAP1_GRID_SEGMENTS, i);
  EXPECT_EQ(i[0], 1);
  c->GetFloatv(GL_MAP2_GRID_DOMAIN, f);
  EXPECT_EQ(f[0], 0);
  EXPECT_EQ(f[1], 1);
  EXPECT_EQ(f[2], 0);
  EXPECT_EQ(f[3], 1);
  c->GetIntegerv(GL_MAP2_GRID_SEGMENTS, i);
  EXPECT_EQ(i[0], 1);
  EXPECT_EQ(i[1], 1);
  EXPECT_EQ(c->IsEnabled(GL_AUTO_NORMAL), GL_FALSE);
  const double defaults[9][4] = {{1, 1, 1, 1}, {1},          {0, 0, 1}, {0},         {0, 0},
                                 {0, 0, 0},    {0, 0, 0, 1}, {0, 0, 0}, {0, 0, 0, 1}};
  for (GLenum base : {GLenum(GL_MAP1_COLOR_4), GLenum(GL_MAP2_COLOR_4)}) {
    for (int kind = 0; kind < 9; ++kind) {
      const GLenum target = base + GLenum(kind);
      EXPECT_EQ(c->IsEnabled(target), GL_FALSE);
      GLboolean b = GL_TRUE;
      c->GetBooleanv(target, &b);
      EXPECT_EQ(b, GL_FALSE);
      GLdouble d[4] = {-7, -7, -7, -7};
      c->GetMap(target, GL_COEFF, d);
      for (int k = 0; k < kEvalComponents[std::size_t(kind)]; ++k)
        EXPECT_EQ(d[k], defaults[kind][k]) << target;
      GLint order[2] = {0, 0};
      c->GetMap(target, GL_ORDER, order);
      EXPECT_EQ(order[0], 1);
      if (base == GL_MAP2_COLOR_4) {
        EXPECT_EQ(order[1], 1);
      }
      GLfloat domain[4] = {};
      c->GetMap(target, GL_DOMAIN, domain);
      EXPECT_EQ(domain[0], 0);
      EXPECT_EQ(domain[1], 1);
      if (base == GL_MAP2_COLOR_4) {
        EXPECT_EQ(domain[2], 0);
        EXPECT_EQ(domain[3], 1);
      }
    }
  }
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
}

TEST(GlEval, MapsReadTheirStridesAndReturnThePointsInOrder) {
  auto c = make();
  // Three colour points with two values of padding each.
  const float strided[18] = {0.1f, 0.2f, 0.3f, 0.4f, 9,     9,    0.5f,  0.6f, 0.7f,
                             0.8f, 9,    9,    1.5f, -2.5f, 3.5f, 4.25f, 9,    9};
  c->Map1(GL_MAP1_COLOR_4, 2.0, 5.0, 6, 3, strided);
  GLfloat f[12] = {};
  c->GetMap(GL_MAP1_COLOR_4, GL_COEFF, f);
  const float expected[12] = {0.1f, 0.2f, 0.3f, 0.4f,  0.5f, 0.6f,
                              0.7f, 0.8f, 1.5f, -2.5f, 3.5f, 4.25f};
  for (int i = 0; i < 12; ++i)
    EXPECT_EQ(f[i], expected[i]);
  GLint n[12] = {};
  c->GetMap(GL_MAP1_COLOR_4, GL_COEFF, n);  // rounded to the nearest integer
  EXPECT_EQ(n[8], 2);
  EXPECT_EQ(n[9], -2);
  EXPECT_EQ(n[11], 4);
  GLdouble domain[2] = {};
  c->GetMap(GL_MAP1_COLOR_4, GL_DOMAIN, domain);
  EXPECT_EQ(domain[0], 2);
  EXPECT_EQ(domain[1], 5);
  // A 3 x 2 surface laid out with v fastest in memory (ustride 2 * 3, vstride 3) comes
  // back with u fastest.
  std::vector<double> pts;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j)
      pts.insert(pts.end(), {double(i), double(j), double(10 * i + j)});
  c->Map2(GL_MAP2_VERTEX_3, 0.0, 1.0, 6, 3, -1.0, 1.0, 3, 2, pts.data());
  GLdouble d[18] = {};
  c->GetMap(GL_MAP2_VERTEX_3, GL_COEFF, d);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) {
      const int at = (j * 3 + i) * 3;
      EXPECT_EQ(d[at], i);
      EXPECT_EQ(d[at + 1], j);
      EXPECT_EQ(d[at + 2], 10 * i + j);
    }
  GLint order[2] = {};
  c->GetMap(GL_MAP2_VERTEX_3, GL_ORDER, order);
  EXPECT_EQ(order[0], 3);
  EXPECT_EQ(order[1], 2);
  GLfloat dom[4] = {};
  c->GetMap(GL_MAP2_VERTEX_3, GL_DOMAIN, dom);
  EXPECT_EQ(dom[2], -1);
  EXPECT_EQ(dom[3], 1);
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
}

TEST(GlEval, EveryErrorTheSpecificationNames) {
  auto c = make();
  const float p[8 * 8 * 4] = {};
  auto expect = [&](GLenum e, const char* what) { EXPECT_EQ(c->GetError(), e) << what; };
  c->Map1(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 2, p);
  expect(GL_INVALID_ENUM, "a two-dimensional target to Map1");
  c->Map1(GL_TEXTURE_2D, 0.0, 1.0, 3, 2, p);
  expect(GL_INVALID_ENUM, "not a map");
  c->Map2(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, p);
  expect(GL_INVALID_ENUM, "a one-dimensional target to Map2");
  c->Map1(GL_MAP1_VERTEX_3, 1.0, 1.0, 3, 2, p);
  expect(GL_INVALID_VALUE, "u1 == u2");
  c->Map1(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 0, p);
  expect(GL_INVALID_VALUE, "order 0");
  c->Map1(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, kMaxEvalOrder + 1, p);
  expect(GL_INVALID_VALUE, "order above the maximum");
  c->Map1(GL_MAP1_VERTEX_3, 0.0, 1.0, 2, 2, p);
  expect(GL_INVALID_VALUE, "stride below 3");
  c->Map1(GL_MAP1_COLOR_4, 0.0, 1.0, 3, 2, p);
  expect(GL_INVALID_VALUE, "stride below 4");
  c->Map1(GL_MAP1_INDEX, 0.0, 1.0, 0, 2, p);
  expect(GL_INVALID_VALUE, "stride 0");
  c->Map2(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.5, 0.5, 6, 2, p);
  expect(GL_INVALID_VALUE, "v1 == v2");
  c->Map2(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 0, p);
  expect(GL_INVALID_VALUE, "vorder 0");
  c->Map2(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, -1, 0.0, 1.0, 6, 2, p);
  expect(GL_INVALID_VALUE, "uorder negative");
  c->Map2(GL_MAP2_VERTEX_4, 0.0, 1.0, 4, 2, 0.0, 1.0, 3, 2, p);
  expect(GL_INVALID_VALUE, "vstride below 4");
  c->Map2(GL_MAP2_VERTEX_4, 0.0, 1.0, 3, 2, 0.0, 1.0, 8, 2, p);
  expect(GL_INVALID_VALUE, "ustride below 4");
  c->Map2(GL_MAP2_VERTEX_4, 0.0, 1.0, 4, 2, 0.0, 1.0, 8, kMaxEvalOrder + 1, p);
  expect(GL_INVALID_VALUE, "vorder above the maximum");
  // A failed call changes nothing.
  GLint order[2] = {};
  c->GetMap(GL_MAP1_VERTEX_3, GL_ORDER, order);
  EXPECT_EQ(order[0], 1);
  c->GetMap(GL_MAP2_VERTEX_4, GL_ORDER, order);
  EXPECT_EQ(order[0], 1);
  EXPECT_EQ(order[1], 1);
  c->MapGrid1(0, 0.0, 1.0);
  expect(GL_INVALID_VALUE, "MapGrid1 n = 0");
  c->MapGrid1(-3, 0.0, 1.0);
  expect(GL_INVALID_VALUE, "MapGrid1 n < 0");
  c->MapGrid2(4, 0.0, 1.0, 0, 0.0, 1.0);
  expect(GL_INVALID_VALUE, "MapGrid2 nv = 0");
  c->MapGrid2(-1, 0.0, 1.0, 4, 0.0, 1.0);
  expect(GL_INVALID_VALUE, "MapGrid2 nu < 0");
  GLint segments[2] = {};
  c->GetIntegerv(GL_MAP2_GRID_SEGMENTS, segments);
  EXPECT_EQ(segments[0], 1);
  EXPECT_EQ(segments[1], 1);
  c->MapGrid1(5, 1.0, 1.0);  // u1 == u2 is allowed for a grid
  expect(GL_NO_ERROR, "a grid of one point");
  c->EvalMesh1(GL_FILL, 0, 1);
  expect(GL_INVALID_ENUM, "EvalMesh1 GL_FILL");
  c->EvalMesh1(GL_TRIANGLES, 0, 1);
  expect(GL_INVALID_ENUM, "EvalMesh1 bad mode");
  c->EvalMesh2(GL_LINES, 0, 1, 0, 1);
  expect(GL_INVALID_ENUM, "EvalMesh2 bad mode");
  GLdouble d[4] = {};
  c->GetMap(GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_3, d);
  expect(GL_INVALID_ENUM, "GetMap bad query");
  c->GetMap(GL_LIGHT0, GL_ORDER, d);
  expect(GL_INVALID_ENUM, "GetMap bad target");
  c->Enable(GL_MAP1_VERTEX_3 + 2);  // between the two ranges
  expect(GL_INVALID_ENUM, "not a map capability");
  // Between glBegin and glEnd: the map, grid, mesh and query commands are errors;
  // glEvalCoord and glEvalPoint are allowed.
  c->Begin(GL_POINTS);
  c->Map1(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, p);
  c->End();
  expect(GL_INVALID_OPERATION, "Map1 inside Begin/End");
  c->Begin(GL_POINTS);
  c->Map2(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, p);
  c->End();
  expect(GL_INVALID_OPERATION, "Map2 inside Begin/End");
  c->Begin(GL_POINTS);
  c->MapGrid1(4, 0.0, 1.0);
  c->End();
  expect(GL_INVALID_OPERATION, "MapGrid1 inside Begin/End");
  c->Begin(GL_POINTS);
  c->MapGrid2(4, 0.0, 1.0, 4, 0.0, 1.0);
  c->End();
  expect(GL_INVALID_OPERATION, "MapGrid2 inside Begin/End");
  c->Begin(GL_POINTS);
  c->EvalMesh1(GL_POINT, 0, 1);
  c->End();
  expect(GL_INVALID_OPERATION, "EvalMesh1 inside Begin/End");
  c->Begin(GL_POINTS);
  c->EvalMesh2(GL_FILL, 0, 1, 0, 1);
  c->End();
  expect(GL_INVALID_OPERATION, "EvalMesh2 inside Begin/End");
  c->Begin(GL_POINTS);
  c->GetMap(GL_MAP1_VERTEX_3, GL_ORDER, d);
  c->End();
  expect(GL_INVALID_OPERATION, "GetMap inside Begin/End");
  c->Begin(GL_POINTS);
  c->EvalCoord1(0.5);
  c->EvalCoord2(0.5, 0.5);
  c->EvalPoint1(0);
  c->EvalPoint2(0, 0);
  c->End();
  expect(GL_NO_ERROR, "EvalCoord and EvalPoint inside Begin/End");
  GLint grid = 0;
  c->GetIntegerv(GL_MAP1_GRID_SEGMENTS, &grid);
  EXPECT_EQ(grid, 5);
  // Degenerate but valid: empty and reversed index ranges draw nothing.
  c->EvalMesh1(GL_LINE, 3, 1);
  c->EvalMesh2(GL_FILL, 2, 1, 5, 4);
  c->EvalMesh2(GL_LINE, 0, -1, 0, -1);
  c->EvalMesh2(GL_FILL, INT_MIN, INT_MAX, 3, 3);  // one row: no quad
  c->EvalMesh2(GL_FILL, INT_MIN, INT_MAX, INT_MIN, INT_MIN);
  expect(GL_NO_ERROR, "empty meshes");
  // Meshes of more than 2^24 vertices are refused rather than taking gigabytes.
  c->EvalMesh1(GL_POINT, INT_MIN, INT_MAX);
  expect(GL_OUT_OF_MEMORY, "a mesh of 2^32 points");
  c->EvalMesh2(GL_LINE, 0, 1 << 20, 0, 1 << 20);
  expect(GL_OUT_OF_MEMORY, "a mesh of 2^40 points");
  c->EvalMesh2(GL_FILL, INT_MIN, INT_MAX, INT_MIN, INT_MAX);
  expect(GL_OUT_OF_MEMORY, "a mesh of 2^64 points");
  c->EvalMesh1(GL_POINT, 0, (1 << 24) - 1);  // exactly the most, with no vertex map: quick
  expect(GL_NO_ERROR, "a mesh of 2^24 points");
}

// NaN and infinite control points, domains and grids draw what they draw and never fail.
TEST(GlEval, NonFiniteInputsAreHarmless) {
  auto c = make();
  pixel_projection(*c, 64, 64);
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double pts[4][4] = {{1, 2, 0, 1}, {nan, 3, 0, 1}, {inf, -inf, 0, 0}, {60, 60, 0, 1}};
  c->Map1(GL_MAP1_VERTEX_4, 0.0, 1.0, 4, 4, &pts[0][0]);
  c->Map2(GL_MAP2_VERTEX_4, -inf, inf, 4, 2, nan, 1.0, 8, 2, &pts[0][0]);
  c->Enable(GL_MAP1_VERTEX_4);
  c->Enable(GL_MAP2_VERTEX_4);
  c->Enable(GL_AUTO_NORMAL);
  c->Enable(GL_LIGHTING);
  for (double a : {0.0, nan, inf, -inf}) {
    c->MapGrid1(8, a, 1.0);
    c->MapGrid2(8, a, 1.0, 8, 0.0, a);
    c->EvalMesh1(GL_LINE, 0, 8);
    c->EvalMesh2(GL_FILL, 0, 8, 0, 8);
    c->EvalMesh2(GL_LINE, 0, 8, 0, 8);
    c->Begin(GL_TRIANGLES);
    c->EvalCoord1(a);
    c->EvalCoord2(a, 0.5);
    c->EvalCoord2(0.5, a);
    c->End();
  }
  (void)bytes_of(*c);
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
}

// A cubic's control points on integers and parameters that are multiples of 1/8 keep
// every Bernstein product exact, so the closed form gives the very vertices.
constexpr float kCurve[4][3] = {{4, 4, 0}, {12, 60, 0}, {52, 60, 0}, {60, 8, 0}};

std::array<float, 3> cubic_at(double t) {
  const double s = 1 - t;
  const double b[4] = {s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t};
  std::array<float, 3> p{};
  for (int c = 0; c < 3; ++c) {
    double sum = 0;
    for (int i = 0; i < 4; ++i)
      sum += b[i] * kCurve[i][c];
    p[std::size_t(c)] = float(sum);
  }
  return p;
}

TEST(GlEval, EvalCoord1DrawsTheClosedFormsVertices) {
  for (GLenum mode : {GLenum(GL_POINTS), GLenum(GL_LINE_STRIP)}) {
    auto a = make(), b = make();
    pixel_projection(*a, 64, 64);
    pixel_projection(*b, 64, 64);
    a->Map1(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &kCurve[0][0]);
    a->Enable(GL_MAP1_VERTEX_3);
    a->Begin(mode);
    b->Begin(mode);
    for (int i = 0; i <= 64; ++i) {
      a->EvalCoord1(i / 64.0);
      const auto p = cubic_at(i / 64.0);
      b->Vertex(p[0], p[1], p[2], 1);
    }
    a->End();
    b->End();
    EXPECT_GT(lit_pixels(*a), 60);
    EXPECT_EQ(bytes_of(*a), bytes_of(*b)) << mode;
  }
}

// A bicubic surface given through glMap2 with padded strides, evaluated by glEvalCoord2
// at multiples of 1/16, where de Casteljau on integer points is exact: the same pixels as
// glVertex at de Casteljau's points.
TEST(GlEval, EvalCoord2DrawsDeCasteljausVertices) {
  Rng rng{509};
  for (int trial = 0; trial < 20; ++trial) {
    const int uorder = 2 + trial % 3, vorder = 2 + (trial / 3) % 3;
    // v fastest in memory, one value of padding after each point.
    const int vstride = 4, ustride = vorder * vstride;
    std::vector<float> given(std::size_t(uorder * ustride), 99);
    EvalMap oracle;
    oracle.uorder = uorder;
    oracle.vorder = vorder;
    oracle.points.resize(std::size_t(uorder * vorder * 3));
    for (int i = 0; i < uorder; ++i)
      for (int j = 0; j < vorder; ++j)
        for (int c = 0; c < 3; ++c) {
          const double value = c == 2 ? 0 : double(4 + rng.below(56));
          given[std::size_t(i * ustride + j * vstride + c)] = float(value);
          oracle.points[std::size_t((j * uorder + i) * 3 + c)] = value;
        }
    auto a = make(), b = make();
    pixel_projection(*a, 64, 64);
    pixel_projection(*b, 64, 64);
    a->Map2(GL_MAP2_VERTEX_3, 0.0, 1.0, ustride, uorder, 0.0, 1.0, vstride, vorder, given.data());
    a->Enable(GL_MAP2_VERTEX_3);
    a->Begin(GL_POINTS);
    b->Begin(GL_POINTS);
    for (int i = 0; i <= 16; ++i)
      for (int j = 0; j <= 16; ++j) {
        a->EvalCoord2(i / 16.0, j / 16.0);
        b->Vertex(float(de_casteljau_2d(oracle, 3, 0, i / 16.0, j / 16.0, 0)),
                  float(de_casteljau_2d(oracle, 3, 1, i / 16.0, j / 16.0, 0)), 0, 1);
      }
    a->End();
    b->End();
    EXPECT_GT(lit_pixels(*a), 0);
    ASSERT_EQ(bytes_of(*a), bytes_of(*b)) << "trial " << trial;
  }
}

TEST(GlEval, EvaluatedColoursNormalsAndTexCoordsLeaveTheCurrentOnesAlone) {
  auto c = make();
  pixel_projection(*c, 64, 64);
  const float colors[2][4] = {{1, 0, 0, 1}, {0, 0, 1, 1}};
  const float normals[2][3] = {{1, 0, 0}, {0, 1, 0}};
  const float tex[2][4] = {{0, 0, 0, 1}, {1, 1, 1, 1}};
  c->Map1(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &kCurve[0][0]);
  c->Map1(GL_MAP1_COLOR_4, 0.0, 1.0, 4, 2, &colors[0][0]);
  c->Map1(GL_MAP1_NORMAL, 0.0, 1.0, 3, 2, &normals[0][0]);
  c->Map1(GL_MAP1_TEXTURE_COORD_4, 0.0, 1.0, 4, 2, &tex[0][0]);
  for (GLenum e : {GL_MAP1_VERTEX_3, GL_MAP1_COLOR_4, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_4})
    c->Enable(e);
  c->Color(0.25f, 0.5f, 0.75f, 1);
  c->Normal(0, 0, -1);
  c->TexCoord(0.5f, 0.25f, 0.125f, 2);
  c->Begin(GL_POINTS);
  for (int i = 0; i <= 8; ++i)
    c->EvalCoord1(i / 8.0);
  c->End();
  GLfloat f[4] = {};
  c->GetFloatv(GL_CURRENT_COLOR, f);
  EXPECT_EQ(f[0], 0.25f);
  EXPECT_EQ(f[1], 0.5f);
  EXPECT_EQ(f[2], 0.75f);
  c->GetFloatv(GL_CURRENT_NORMAL, f);
  EXPECT_EQ(f[2], -1.0f);
  c->GetFloatv(GL_CURRENT_TEXTURE_COORDS, f);
  EXPECT_EQ(f[0], 0.5f);
  EXPECT_EQ(f[3], 2.0f);
  // The points took the evaluated colours: red at u = 0, blue at u = 1.
  const auto first = lit_near(*c, 4, 4), last = lit_near(*c, 60, 8);
  EXPECT_EQ(first.r, 255);
  EXPECT_EQ(first.b, 0);
  EXPECT_EQ(last.r, 0);
  EXPECT_EQ(last.b, 255);
  // The colour evaluation also feeds GL_COLOR_MATERIAL per vertex without changing the
  // material in the state.
  c->Enable(GL_COLOR_MATERIAL);
  c->Begin(GL_POINTS);
  c->EvalCoord1(0.5);
  c->End();
  GLfloat diffuse[4] = {};
  c->GetMaterial(GL_FRONT, GL_DIFFUSE, diffuse);
  EXPECT_EQ(diffuse[0], 0.25f);
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
}

// Draws a lit, coloured test surface with auto normals in `draw` and returns the bytes.
template <class Draw>
std::vector<std::uint8_t> surface_frame(Draw draw, bool lit) {
  auto c = make(72, 64);
  c->MatrixMode(GL_PROJECTION);
  c->LoadIdentity();
  c->Ortho(-1.2, 1.2, -1.2, 1.2, -4, 4);
  c->MatrixMode(GL_MODELVIEW);
  c->LoadIdentity();
  c->Rotate(-50, 1, 0.3, 0);
  float pts[4][4][3];
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      pts[j][i][0] = -1 + i * 2 / 3.0f;
      pts[j][i][1] = -1 + j * 2 / 3.0f;
      pts[j][i][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 1.5f : -0.25f * float(i - j);
    }
  const float colors[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 0, 1}}};
  c->Map2(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 4, 0.0, 1.0, 12, 4, &pts[0][0][0]);
  c->Map2(GL_MAP2_COLOR_4, 0.0, 1.0, 4, 2, 0.0, 1.0, 8, 2, &colors[0][0][0]);
  c->Enable(GL_MAP2_VERTEX_3);
  c->Enable(GL_MAP2_COLOR_4);
  c->Enable(GL_DEPTH_TEST);
  c->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (lit) {
    c->Enable(GL_AUTO_NORMAL);
    c->Enable(GL_LIGHTING);
    c->Enable(GL_LIGHT0);
    c->Enable(GL_COLOR_MATERIAL);
    c->LightModel(GL_LIGHT_MODEL_TWO_SIDE, 1.0f);
  }
  draw(*c);
  return bytes_of(*c);
}

TEST(GlEval, EvalMesh2IsTheSpecificationsLoopsOfEvalCoord2) {
  Rng rng{507};
  for (int trial = 0; trial < 36; ++trial) {
    const GLenum mode = trial % 3 == 0 ? GL_FILL : trial % 3 == 1 ? GL_LINE : GL_POINT;
    const bool lit = trial % 2 == 0;
    const int nu = 3 + int(rng.below(10)), nv = 3 + int(rng.below(10));
    const double u1 = rng.uniform(-0.2, 0.3), u2 = rng.uniform(0.7, 1.2);
    const double v1 = rng.uniform(-0.2, 0.3), v2 = rng.uniform(0.7, 1.2);
    const int i1 = int(rng.below(2)), i2 = nu - int(rng.below(2));
    const int j1 = int(rng.below(2)), j2 = nv - int(rng.below(2));
    // 0: smooth and filled, 1: flat, 2: polygons outlined.
    const int variant = (trial / 3) % 3;
    auto style = [&](Context& c) {
      if (variant == 1) c.ShadeModel(GL_FLAT);
      if (variant == 2) c.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    };
    auto mesh = [&](Context& c) {
      style(c);
      c.MapGrid2(nu, u1, u2, nv, v1, v2);
      c.EvalMesh2(mode, i1, i2, j1, j2);
    };
    auto u_at = [&](int i) { return i == nu ? u2 : i * ((u2 - u1) / nu) + u1; };
    auto v_at = [&](int j) { return j == nv ? v2 : j * ((v2 - v1) / nv) + v1; };
    auto loops = [&](Context& c) {
      style(c);
      if (mode == GL_FILL) {
        for (int j = j1; j < j2; ++j) {
          // Smooth filled quads split as a triangle strip does, flat or outlined ones stay
          // quads.
          c.Begin(variant == 0 ? GL_TRIANGLE_STRIP : GL_QUAD_STRIP);
          for (int i = i1; i <= i2; ++i) {
            c.EvalCoord2(u_at(i), v_at(j));
            c.EvalCoord2(u_at(i), v_at(j + 1));
          }
          c.End();
        }
      } else if (mode == GL_LINE) {
        for (int j = j1; j <= j2; ++j) {
          c.Begin(GL_LINE_STRIP);
          for (int i = i1; i <= i2; ++i)
            c.EvalCoord2(u_at(i), v_at(j));
          c.End();
        }
        for (int i = i1; i <= i2; ++i) {
          c.Begin(GL_LINE_STRIP);
          for (int j = j1; j <= j2; ++j)
            c.EvalCoord2(u_at(i), v_at(j));
          c.End();
        }
      } else {
        c.Begin(GL_POINTS);
        for (int j = j1; j <= j2; ++j)
          for (int i = i1; i <= i2; ++i)
            c.EvalCoord2(u_at(i), v_at(j));
        c.End();
      }
    };
    // glEvalPoint2 is glEvalCoord2 at the grid value.
    auto points = [&](Context& c) {
      style(c);
      c.MapGrid2(nu, u1, u2, nv, v1, v2);
      c.Begin(GL_POINTS);
      for (int j = j1; j <= j2; ++j)
        for (int i = i1; i <= i2; ++i)
          c.EvalPoint2(i, j);
      c.End();
    };
    const auto a = surface_frame(mesh, lit);
    const auto b = surface_frame(loops, lit);
    ASSERT_EQ(a, b) << "trial " << trial << " mode " << mode;
    if (mode == GL_POINT) {
      ASSERT_EQ(surface_frame(points, lit), a) << "trial " << trial;
    }
    ASSERT_NE(a, surface_frame([](Context&) {}, lit)) << "the mesh drew nothing";
  }
}

TEST(GlEval, EvalMesh1AndEvalPoint1AreTheSpecificationsLoops) {
  for (GLenum mode : {GLenum(GL_POINT), GLenum(GL_LINE)}) {
    for (int n : {1, 3, 7, 40, 129}) {
      auto a = make(), b = make(), e = make();
      for (Context* c : {a.get(), b.get(), e.get()}) {
        pixel_projection(*c, 64, 64);
        c->Map1(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &kCurve[0][0]);
        c->Enable(GL_MAP1_VERTEX_3);
        c->MapGrid1(n, 0.1f, 0.95f);
      }
      a->EvalMesh1(mode, 0, n);
      const double u1 = double(0.1f), u2 = double(0.95f);
      const GLenum prim = mode == GL_POINT ? GL_POINTS : GL_LINE_STRIP;
      b->Begin(prim);
      e->Begin(prim);
      for (int i = 0; i <= n; ++i) {
        b->EvalCoord1(i == n ? u2 : i * ((u2 - u1) / n) + u1);
        e->EvalPoint1(i);
      }
      b->End();
      e->End();
      ASSERT_EQ(bytes_of(*a), bytes_of(*b)) << mode << " n " << n;
      ASSERT_EQ(bytes_of(*e), bytes_of(*b)) << mode << " n " << n;
      EXPECT_GT(lit_pixels(*a), 0);
    }
  }
}

TEST(GlEval, NoVertexMapDrawsNothing) {
  auto c = make();
  pixel_projection(*c, 64, 64);
  c->Map1(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &kCurve[0][0]);
  c->Enable(GL_MAP1_COLOR_4);
  c->MapGrid1(16, 0.0, 1.0);
  c->EvalMesh1(GL_LINE, 0, 16);
  c->Begin(GL_POINTS);
  c->EvalCoord1(0.5);
  c->End();
  EXPECT_EQ(lit_pixels(*c), 0);
  // Outside glBegin/glEnd glEvalCoord sends a vertex nowhere, as glVertex.
  c->Enable(GL_MAP1_VERTEX_3);
  c->EvalCoord1(0.5);
  c->EvalPoint1(3);
  EXPECT_EQ(lit_pixels(*c), 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
}

// Additive blending shows any command that a list would replay twice.
void additive(Context& c) {
  pixel_projection(c, 64, 64);
  c.Enable(GL_BLEND);
  c.BlendFunc(GL_ONE, GL_ONE);
  c.Color(0.25f, 0.25f, 0.25f, 1);
}

TEST(GlEval, DisplayListsCopyTheMapsAndReplayTheEvaluations) {
  float curve[4][3];
  std::copy(&kCurve[0][0], &kCurve[0][0] + 12, &curve[0][0]);
  auto immediate = make();
  additive(*immediate);
  immediate->Map1(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &curve[0][0]);
  immediate->Enable(GL_MAP1_VERTEX_3);
  immediate->MapGrid1(20, 0.0, 1.0);
  immediate->EvalMesh1(GL_LINE, 0, 20);
  immediate->Begin(GL_POINTS);
  immediate->EvalCoord1(0.3);
  immediate->EvalPoint1(7);
  immediate->End();
  const auto expected = bytes_of(*immediate);

  for (GLenum list_mode : {GLenum(GL_COMPILE), GLenum(GL_COMPILE_AND_EXECUTE)}) {
    auto c = make();
    additive(*c);
    c->NewList(1, list_mode);
    c->Map1(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &curve[0][0]);
    c->Enable(GL_MAP1_VERTEX_3);
    c->MapGrid1(20, 0.0, 1.0);
    c->EvalMesh1(GL_LINE, 0, 20);
    c->Begin(GL_POINTS);
    c->EvalCoord1(0.3);
    c->EvalPoint1(7);
    c->End();
    c->EndList();
    if (list_mode == GL_COMPILE) {
      EXPECT_EQ(lit_pixels(*c), 0);
      GLint order = 0;
      c->GetMap(GL_MAP1_VERTEX_3, GL_ORDER, &order);
      EXPECT_EQ(order, 1) << "GL_COMPILE executes nothing";
    } else {
      EXPECT_EQ(bytes_of(*c), expected) << "compile-and-execute ran each command once";
      c->Clear(GL_COLOR_BUFFER_BIT);
      c->Disable(GL_MAP1_VERTEX_3);
    }
    // The list holds a copy of the points: changing the array after compiling is not seen.
    curve[1][1] = -100;
    c->CallList(1);
    EXPECT_EQ(bytes_of(*c), expected);
    curve[1][1] = kCurve[1][1];
  }
}

TEST(GlEval, CompiledErrorsAreRecordedWhenTheListExecutes) {
  auto c = make();
  const float p[12] = {};
  c->NewList(2, GL_COMPILE);
  c->Map1(GL_MAP1_VERTEX_3, 0.0, 1.0, 1, 4, p);  // stride too small
  c->MapGrid2(0, 0.0, 1.0, 1, 0.0, 1.0);
  c->EndList();
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
  c->CallList(2);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  // GetMap is never compiled: it answers at once.
  c->NewList(3, GL_COMPILE);
  GLint order = 0;
  c->GetMap(GL_MAP1_VERTEX_3, GL_ORDER, &order);
  c->EndList();
  EXPECT_EQ(order, 1);
}

TEST(GlEval, PushAttribSavesTheEvalAndEnableGroups) {
  auto c = make();
  const float p[6] = {0, 0, 0, 1, 1, 1};
  auto state = [&]() {
    GLint n[2] = {};
    GLfloat d[4] = {};
    std::vector<double> s;
    s.push_back(c->IsEnabled(GL_MAP1_VERTEX_3));
    s.push_back(c->IsEnabled(GL_MAP2_TEXTURE_COORD_2));
    s.push_back(c->IsEnabled(GL_AUTO_NORMAL));
    c->GetIntegerv(GL_MAP1_GRID_SEGMENTS, n);
    s.push_back(n[0]);
    c->GetIntegerv(GL_MAP2_GRID_SEGMENTS, n);
    s.insert(s.end(), {double(n[0]), double(n[1])});
    c->GetFloatv(GL_MAP1_GRID_DOMAIN, d);
    s.insert(s.end(), {d[0], d[1]});
    c->GetFloatv(GL_MAP2_GRID_DOMAIN, d);
    s.insert(s.end(), {d[0], d[1], d[2], d[3]});
    return s;
  };
  auto change = [&]() {
    c->Enable(GL_MAP1_VERTEX_3);
    c->Enable(GL_MAP2_TEXTURE_COORD_2);
    c->Enable(GL_AUTO_NORMAL);
    c->MapGrid1(7, 0.25, 0.5);
    c->MapGrid2(3, -1.0, 2.0, 9, 4.0, 5.0);
    c->Map1(GL_MAP1_VERTEX_3, 0.0, 2.0, 3, 2, p);
  };
  const auto initial = state();
  change();
  const auto changed = state();
  ASSERT_NE(initial, changed);

  c->PushAttrib(GL_ALL_ATTRIB_BITS);
  c->PopAttrib();
  EXPECT_EQ(state(), changed);

  c = make();
  c->PushAttrib(GL_EVAL_BIT);
  change();
  c->PopAttrib();
  EXPECT_EQ(state(), initial);
  // The maps themselves belong to no attribute group.
  GLint order = 0;
  c->GetMap(GL_MAP1_VERTEX_3, GL_ORDER, &order);
  EXPECT_EQ(order, 2);

  c = make();
  c->PushAttrib(GL_ENABLE_BIT);
  change();
  c->PopAttrib();
  auto after = state();
  EXPECT_EQ(after[0], 0);  // map enables and GL_AUTO_NORMAL restored
  EXPECT_EQ(after[1], 0);
  EXPECT_EQ(after[2], 0);
  EXPECT_EQ(after[3], 7);  // the grids are not in GL_ENABLE_BIT
  EXPECT_EQ(after[5], 9);
  EXPECT_EQ(c->GetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
