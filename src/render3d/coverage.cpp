#include "render3d/coverage_p.hpp"

#include <algorithm>
#include <cmath>

namespace rastrum::render3d::detail {

double triangle_pixel_coverage(const std::array<std::int32_t, 3>& x,
                               const std::array<std::int32_t, 3>& y, std::int64_t i, std::int64_t j,
                               std::int32_t subpixel_one) {
  // Exact integer edge functions at the four corners decide the common cases: a square
  // inside every edge is covered, one outside any edge is not.
  const std::int64_t x0 = i * subpixel_one, y0 = j * subpixel_one;
  const std::int64_t cx[4] = {x0, x0 + subpixel_one, x0 + subpixel_one, x0};
  const std::int64_t cy[4] = {y0, y0, y0 + subpixel_one, y0 + subpixel_one};
  bool inside_all = true;
  for (int k = 0; k < 3; ++k) {
    const std::int64_t ax = x[std::size_t(k)], ay = y[std::size_t(k)];
    const std::int64_t dx = x[std::size_t((k + 1) % 3)] - ax;
    const std::int64_t dy = y[std::size_t((k + 1) % 3)] - ay;
    int inside = 0;
    for (int c = 0; c < 4; ++c) {
      if (dx * (cy[c] - ay) - dy * (cx[c] - ax) >= 0) ++inside;
    }
    // All four corners on or beyond the edge's line: the square is outside, but for a
    // sliver of zero area.
    bool outside = true;
    for (int c = 0; c < 4 && outside; ++c) {
      outside = dx * (cy[c] - ay) - dy * (cx[c] - ax) <= 0;
    }
    if (outside) return 0;
    inside_all = inside_all && inside == 4;
  }
  if (inside_all) return 1;
  // The square clipped by the three edges (Sutherland-Hodgman; at most 7 vertices), in
  // fixed-point units relative to the square's lower-left corner.
  double px[8] = {0, double(subpixel_one), double(subpixel_one), 0};
  double py[8] = {0, 0, double(subpixel_one), double(subpixel_one)};
  int n = 4;
  for (int k = 0; k < 3 && n > 0; ++k) {
    const double ax = double(x[std::size_t(k)] - x0), ay = double(y[std::size_t(k)] - y0);
    const double dx = double(x[std::size_t((k + 1) % 3)] - x[std::size_t(k)]);
    const double dy = double(y[std::size_t((k + 1) % 3)] - y[std::size_t(k)]);
    double qx[8], qy[8];
    int m = 0;
    for (int v = 0; v < n; ++v) {
      const int w = (v + 1) % n;
      const double fv = dx * (py[v] - ay) - dy * (px[v] - ax);
      const double fw = dx * (py[w] - ay) - dy * (px[w] - ax);
      if (fv >= 0) {
        qx[m] = px[v];
        qy[m] = py[v];
        ++m;
      }
      if ((fv >= 0) != (fw >= 0)) {
        const double t = fv / (fv - fw);
        qx[m] = px[v] + t * (px[w] - px[v]);
        qy[m] = py[v] + t * (py[w] - py[v]);
        ++m;
      }
    }
    n = m;
    std::copy(qx, qx + m, px);
    std::copy(qy, qy + m, py);
  }
  double twice_area = 0;
  for (int v = 0; v < n; ++v) {
    const int w = (v + 1) % n;
    twice_area += px[v] * py[w] - px[w] * py[v];
  }
  const double unit = double(subpixel_one) * double(subpixel_one);
  return std::clamp(twice_area / (2 * unit), 0.0, 1.0);
}

namespace {

// Integral of sqrt(r^2 - X^2) from 0 to X, for |X| <= r.
double half_chord_integral(double X, double r) {
  const double h = std::sqrt(std::max(0.0, r * r - X * X));
  return 0.5 * (X * h + r * r * std::asin(std::clamp(X / r, -1.0, 1.0)));
}

}  // namespace

double disc_pixel_coverage(double cx, double cy, double r, std::int64_t i, std::int64_t j) {
  if (!(r > 0)) return 0;
  // The square relative to the centre; the area is the integral over X of the length of
  // [y0, y1] within the chord [-h(X), h(X)], h(X) = sqrt(r^2 - X^2).
  const double x0 = std::max(double(i) - cx, -r), x1 = std::min(double(i) + 1 - cx, r);
  const double y0 = double(j) - cy, y1 = double(j) + 1 - cy;
  if (x0 >= x1 || y0 >= r || y1 <= -r) return 0;
  // The integrand changes form only where h(X) = |y0| or |y1|.
  double cuts[6] = {x0, x1};
  int n = 2;
  for (const double yy : {y0, y1}) {
    if (std::abs(yy) < r) {
      const double s = std::sqrt(r * r - yy * yy);
      for (const double c : {-s, s}) {
        if (c > x0 && c < x1) cuts[n++] = c;
      }
    }
  }
  for (int k = 1; k < n; ++k) {  // insertion sort: at most six values
    for (int m = k; m > 0 && cuts[m - 1] > cuts[m]; --m)
      std::swap(cuts[m - 1], cuts[m]);
  }
  double area = 0;
  for (int k = 0; k + 1 < n; ++k) {
    const double a = cuts[k], b = cuts[k + 1];
    if (b <= a) continue;
    const double mid = 0.5 * (a + b);
    const double h = std::sqrt(std::max(0.0, r * r - mid * mid));
    const bool top_is_chord = h<y1, bottom_is_chord = -h> y0;
    const double top = top_is_chord ? h : y1, bottom = bottom_is_chord ? -h : y0;
    if (top <= bottom) continue;
    const double chord = half_chord_integral(b, r) - half_chord_integral(a, r);
    area += (top_is_chord ? chord : y1 * (b - a)) - (bottom_is_chord ? -chord : y0 * (b - a));
  }
  return std::clamp(area, 0.0, 1.0);
}

}  // namespace rastrum::render3d::detail
