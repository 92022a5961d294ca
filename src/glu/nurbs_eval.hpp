// B-spline evaluation for GLU's NURBS: knot vector checks, span search, de Boor's algorithm
// with the first derivative, tensor-product surfaces, and bounds on a span's first and second
// derivatives from its control points (which the sampling methods turn into step counts).
// Private to librastrum-glu; the tests include it to check it against independent oracles.
#pragma once

#include <cmath>
#include <vector>

namespace rastrum_glu_nurbs {

// Classic GLU's largest order; it bounds the work arrays of one evaluation.
constexpr int kMaxOrder = 24;
// Values per control point: at most homogeneous x, y, z, w (or RGBA, or s, t, r, q).
constexpr int kMaxDim = 4;

// The n of GLU_NURBS_ERRORn that a knot vector earns, 0 when it is usable.
inline int knot_vector_error(const double* knots, int count, int order) {
  if (order < 1 || order > kMaxOrder) return 1;  // order unsupported
  if (count < 2 * order) return 2;               // fewer control points than the order
  for (int i = 0; i < count; ++i)
    if (!std::isfinite(knots[i])) return 4;
  for (int i = 0; i + 1 < count; ++i)
    if (knots[i + 1] < knots[i]) return 4;  // decreasing
  int run = 1;
  for (int i = 1; i < count; ++i) {
    run = knots[i] == knots[i - 1] ? run + 1 : 1;
    if (run > order) return 5;  // multiplicity above the order
  }
  if (!(knots[order - 1] < knots[count - order])) return 3;  // empty valid range
  return 0;
}

// One B-spline function of a parameter: order, knots and control points (dim values each).
struct Spline {
  int order = 0;
  int dim = 0;
  std::vector<double> knots;
  std::vector<double> points;  // count() * dim values
  int count() const { return int(knots.size()) - order; }
  double lo() const { return knots[order - 1]; }
  double hi() const { return knots[count()]; }
  const double* point(int i) const { return &points[std::size_t(i) * dim]; }
};

// The span k (order - 1 <= k < count) with knots[k] <= u < knots[k + 1], never an empty
// one: a parameter at or beyond an end falls in the first or last non-empty span.
inline int find_span(const double* knots, int order, int count, double u) {
  const int p = order - 1;
  if (u >= knots[count]) {
    int k = count - 1;
    while (knots[k] == knots[k + 1])
      --k;
    return k;
  }
  if (!(u > knots[p])) {  // also NaN
    int k = p;
    while (knots[k + 1] == knots[k])
      ++k;
    return k;
  }
  int lo = p, hi = count;  // knots[lo] <= u < knots[hi]
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    if (knots[mid] <= u)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

// de Boor's algorithm on span k: the value at u and, when deriv is not null, the first
// derivative, of the spline whose control point i is ctrl(i) (dim values).
template <class Ctrl>
void de_boor(const double* t, int order, int dim, int k, double u, Ctrl ctrl, double* value,
             double* deriv) {
  const int p = order - 1;
  double d[kMaxOrder][kMaxDim];
  for (int j = 0; j <= p; ++j) {
    const double* c = ctrl(j + k - p);
    for (int e = 0; e < dim; ++e)
      d[j][e] = c[e];
  }
  if (deriv)
    for (int e = 0; e < dim; ++e)
      deriv[e] = 0.0;
  for (int r = 1; r <= p; ++r) {
    // The two points left before the last step span the derivative (the blossom's
    // difference between its knots).
    if (r == p && deriv)
      for (int e = 0; e < dim; ++e)
        deriv[e] = p * (d[p][e] - d[p - 1][e]) / (t[k + 1] - t[k]);
    for (int j = p; j >= r; --j) {
      const double a = (u - t[j + k - p]) / (t[j + 1 + k - r] - t[j + k - p]);
      for (int e = 0; e < dim; ++e)
        d[j][e] = (1.0 - a) * d[j - 1][e] + a * d[j][e];
    }
  }
  for (int e = 0; e < dim; ++e)
    value[e] = d[p][e];
}

inline void evaluate(const Spline& s, double u, double* value, double* deriv) {
  const int k = find_span(s.knots.data(), s.order, s.count(), u);
  de_boor(
      s.knots.data(), s.order, s.dim, k, u, [&](int i) { return s.point(i); }, value, deriv);
}

// A tensor-product B-spline function of (u, v); control point (i, j) is the i-th along u.
struct Patch {
  int order_u = 0, order_v = 0, dim = 0;
  std::vector<double> knots_u, knots_v;
  std::vector<double> points;  // (i * count_v() + j) * dim
  int count_u() const { return int(knots_u.size()) - order_u; }
  int count_v() const { return int(knots_v.size()) - order_v; }
  const double* point(int i, int j) const {
    return &points[(std::size_t(i) * std::size_t(count_v()) + std::size_t(j)) * dim];
  }
};

// S(u, v) and, when du and dv are not null, its partial derivatives.
inline void evaluate(const Patch& s, double u, double v, double* value, double* du, double* dv) {
  const int ku = find_span(s.knots_u.data(), s.order_u, s.count_u(), u);
  const int kv = find_span(s.knots_v.data(), s.order_v, s.count_v(), v);
  const int q = s.order_v - 1;
  double rows[kMaxOrder][kMaxDim], rows_du[kMaxOrder][kMaxDim];
  for (int j = 0; j <= q; ++j)
    de_boor(
        s.knots_u.data(), s.order_u, s.dim, ku, u, [&](int i) { return s.point(i, j + kv - q); },
        rows[j], du ? rows_du[j] : nullptr);
  const double* tv = s.knots_v.data();
  de_boor(
      tv, s.order_v, s.dim, kv, v, [&](int j) { return rows[j - (kv - q)]; }, value, dv);
  if (du)
    de_boor(
        tv, s.order_v, s.dim, kv, v, [&](int j) { return rows_du[j - (kv - q)]; }, du, nullptr);
}

// Bounds on |C'| and |C''| over span k of a curve whose control points, as seen by the
// sampling (in object or window space), are pts(i) (3 values): the derivatives are splines
// whose control points are scaled differences, and a spline stays in their convex hull.
struct SpanBounds {
  double speed = 0.0;  // max |C'|
  double accel = 0.0;  // max |C''|
};

template <class Pts>
SpanBounds span_bounds(const double* t, int order, int k, Pts pts) {
  SpanBounds b;
  const int p = order - 1;
  if (p == 0) return b;
  double q[kMaxOrder][3];
  for (int i = k - p; i < k; ++i) {
    const double* a = pts(i);
    const double* c = pts(i + 1);
    const double scale = p / (t[i + p + 1] - t[i + 1]);
    double len2 = 0.0;
    for (int e = 0; e < 3; ++e) {
      q[i - (k - p)][e] = scale * (c[e] - a[e]);
      len2 += q[i - (k - p)][e] * q[i - (k - p)][e];
    }
    b.speed = std::fmax(b.speed, std::sqrt(len2));
  }
  for (int j = k - p; j + 1 < k; ++j) {
    const double scale = (p - 1) / (t[j + p + 1] - t[j + 2]);
    double len2 = 0.0;
    for (int e = 0; e < 3; ++e) {
      const double r = scale * (q[j + 1 - (k - p)][e] - q[j - (k - p)][e]);
      len2 += r * r;
    }
    b.accel = std::fmax(b.accel, std::sqrt(len2));
  }
  return b;
}

}  // namespace rastrum_glu_nurbs
