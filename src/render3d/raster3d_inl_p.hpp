// Exact coverage rules shared by the tile rasterizer and the tests (included by
// raster3d_p.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

namespace rastrum::render3d::detail {

inline std::int64_t floor_div(std::int64_t n, std::int64_t m) {  // m > 0
  const std::int64_t q = n / m;
  return (n % m != 0 && n < 0) ? q - 1 : q;
}
inline std::int64_t ceil_div(std::int64_t n, std::int64_t m) {  // m > 0
  return -floor_div(-n, m);
}

// Pixels whose centres 256 i + 128 lie in [lo, hi] (fixed point).
// (Arithmetic shifts are floor divisions by 256.)
inline std::int64_t first_centre(std::int64_t lo) {
  return -((kSubpixelHalf - lo) >> kSubpixelBits);
}
inline std::int64_t last_centre(std::int64_t hi) {
  return (hi - kSubpixelHalf) >> kSubpixelBits;
}

// Edge k of a counter-clockwise triangle as F_k(i, j) = a i + b j + c at the centre of
// pixel (i, j); the pixel is inside when F_k >= 0 for all k (the tie rule is folded into
// c: an edge that does not own its points subtracts 1 from the exact edge function).
struct TriangleEdges {
  std::array<std::int64_t, 3> a, b, c;
};

inline TriangleEdges triangle_edges(const std::array<std::int32_t, 3>& x,
                                    const std::array<std::int32_t, 3>& y) {
  TriangleEdges e{};
  for (int k = 0; k < 3; ++k) {
    const std::int64_t x0 = x[k], y0 = y[k];
    const std::int64_t dx = x[(k + 1) % 3] - x0, dy = y[(k + 1) % 3] - y0;
    const bool owns_points = dy < 0 || (dy == 0 && dx > 0);  // left or bottom edge
    e.a[k] = -dy * kSubpixelOne;
    e.b[k] = dx * kSubpixelOne;
    e.c[k] = dx * (kSubpixelHalf - y0) - dy * (kSubpixelHalf - x0) - (owns_points ? 0 : 1);
  }
  return e;
}

// Calls emit(j, i0, i1) for every row j0..j1 with the inside pixels i0..i1 (clipped to
// columns lo..hi). Small boxes test pixels one by one; larger ones step each edge's
// boundary from row to row exactly (quotient and remainder), without a division per row.
template <class Emit>
void edge_spans(const TriangleEdges& e, std::int64_t j0, std::int64_t j1, std::int64_t lo,
                std::int64_t hi, Emit&& emit) {
  if (j0 > j1 || lo > hi) return;
  if ((hi - lo + 1) * (j1 - j0 + 1) <= 24) {
    for (std::int64_t j = j0; j <= j1; ++j) {
      std::int64_t f0 = e.a[0] * lo + e.b[0] * j + e.c[0];
      std::int64_t f1 = e.a[1] * lo + e.b[1] * j + e.c[1];
      std::int64_t f2 = e.a[2] * lo + e.b[2] * j + e.c[2];
      std::int64_t first = -1, last = -2;
      for (std::int64_t i = lo; i <= hi; ++i) {
        if ((f0 | f1 | f2) >= 0) {
          if (first < 0 || last < i - 1) first = i;
          last = i;
        }
        f0 += e.a[0];
        f1 += e.a[1];
        f2 += e.a[2];
      }
      if (first <= last && first >= 0) emit(j, first, last);
    }
    return;
  }
  // An edge whose function is >= 0 at all four corner centres of the block is >= 0 in all
  // of it (it is linear): it bounds nothing here and is dropped. One that is < 0 at all
  // four leaves nothing. Blocks deep inside a large triangle thus fill whole rows.
  // side: +1 bounds from the left (a > 0), -1 from the right (a < 0), 0 horizontal,
  // 2 dropped.
  std::array<int, 3> side{};
  for (int k = 0; k < 3; ++k) {
    const std::int64_t c00 = e.a[k] * lo + e.b[k] * j0 + e.c[k];
    const std::int64_t c10 = c00 + e.a[k] * (hi - lo), c01 = c00 + e.b[k] * (j1 - j0);
    const std::int64_t c11 = c10 + e.b[k] * (j1 - j0);
    if ((c00 | c10 | c01 | c11) >= 0) {
      side[k] = 2;
    } else if (c00 < 0 && c10 < 0 && c01 < 0 && c11 < 0) {
      return;
    }
  }
  if (side[0] == 2 && side[1] == 2 && side[2] == 2) {
    for (std::int64_t j = j0; j <= j1; ++j)
      emit(j, lo, hi);
    return;
  }
  std::array<std::int64_t, 3> m{}, q{}, r{}, sq{}, sr{}, g{};
  for (int k = 0; k < 3; ++k) {
    g[k] = e.b[k] * j0 + e.c[k];
    if (side[k] == 2 || e.a[k] == 0) continue;
    side[k] = e.a[k] > 0 ? 1 : -1;
    m[k] = e.a[k] > 0 ? e.a[k] : -e.a[k];
    q[k] = floor_div(g[k], m[k]);
    r[k] = g[k] - q[k] * m[k];
    sq[k] = floor_div(e.b[k], m[k]);
    sr[k] = e.b[k] - sq[k] * m[k];
  }
  for (std::int64_t j = j0; j <= j1; ++j) {
    std::int64_t i0 = lo, i1 = hi;
    bool empty = false;
    for (int k = 0; k < 3; ++k) {
      if (side[k] == 1) {
        i0 = std::max(i0, -q[k]);  // a i + g >= 0  <=>  i >= ceil(-g / a)
      } else if (side[k] == -1) {
        i1 = std::min(i1, q[k]);  // i <= floor(g / -a)
      } else if (side[k] == 0 && g[k] < 0) {
        empty = true;
      }
    }
    if (!empty && i0 <= i1) emit(j, i0, i1);
    for (int k = 0; k < 3; ++k) {
      g[k] += e.b[k];
      // Branch-free carry of the remainder into the quotient.
      q[k] += sq[k];
      r[k] += sr[k];
      const std::int64_t carry = r[k] >= m[k] && side[k] != 0 && side[k] != 2 ? 1 : 0;
      q[k] += carry;
      r[k] -= carry * m[k];
    }
  }
}

template <class Emit>
void triangle_spans(std::array<std::int32_t, 3> x, std::array<std::int32_t, 3> y, PixelRect clip,
                    Emit&& emit) {
  const std::int64_t area2 = (std::int64_t(x[1]) - x[0]) * (std::int64_t(y[2]) - y[0]) -
                             (std::int64_t(x[2]) - x[0]) * (std::int64_t(y[1]) - y[0]);
  if (area2 == 0) return;
  if (area2 < 0) {
    std::swap(x[1], x[2]);
    std::swap(y[1], y[2]);
  }
  const TriangleEdges e = triangle_edges(x, y);
  const std::int64_t i0 = std::max(clip.xmin, first_centre(std::min({x[0], x[1], x[2]})));
  const std::int64_t i1 = std::min(clip.xmax, last_centre(std::max({x[0], x[1], x[2]})));
  const std::int64_t j0 = std::max(clip.ymin, first_centre(std::min({y[0], y[1], y[2]})));
  const std::int64_t j1 = std::min(clip.ymax, last_centre(std::max({y[0], y[1], y[2]})));
  edge_spans(e, j0, j1, i0, i1, emit);
}

// Whether the point p, perturbed by (eps, eps^2) as GL's diamond-exit rule allows, lies in
// the open diamond |x - cx| + |y - cy| < 1/2 of the pixel centred at (cx, cy).
inline bool in_diamond(std::int64_t px, std::int64_t py, std::int64_t cx, std::int64_t cy) {
  const std::int64_t d1 = px - cx, d2 = py - cy;
  const std::int64_t s = (d1 < 0 ? -d1 : d1) + (d2 < 0 ? -d2 : d2);
  if (s != kSubpixelHalf) return s < kSubpixelHalf;
  return d1 < 0;  // on the boundary: the eps term decides
}

template <class Emit>
void line_fragments(std::int32_t xa, std::int32_t ya, std::int32_t xb, std::int32_t yb,
                    PixelRect clip, Emit&& emit) {
  const std::int64_t dx = std::int64_t(xb) - xa, dy = std::int64_t(yb) - ya;
  if (dx == 0 && dy == 0) return;
  const bool x_major = (dx < 0 ? -dx : dx) >= (dy < 0 ? -dy : dy);
  auto centre = [](std::int64_t i) { return i * kSubpixelOne + kSubpixelHalf; };
  auto emit_unless_end = [&](std::int64_t i, std::int64_t j) {
    if (!clip.contains(i, j)) return;
    if (in_diamond(xb, yb, centre(i), centre(j))) return;
    emit(i, j);
  };
  // The diamond the segment starts in, when it starts inside one past its axis (the axis
  // crossings below do not see it).
  const std::int64_t ia = floor_div(xa, kSubpixelOne), ja = floor_div(ya, kSubpixelOne);
  const bool starts_in_diamond = in_diamond(xa, ya, centre(ia), centre(ja));
  // Major-axis crossings at pixel centres strictly after the start, up to the end.
  const std::int64_t ua = x_major ? xa : ya, ub = x_major ? xb : yb;
  const std::int64_t va = x_major ? ya : xa;
  const std::int64_t du = x_major ? dx : dy, dv = x_major ? dy : dx;
  const std::int64_t umin = std::min(ua, ub), umax = std::max(ua, ub);
  std::int64_t k0 = ceil_div(umin - kSubpixelHalf + 1, kSubpixelOne);  // centre > umin
  std::int64_t k1 = floor_div(umax - kSubpixelHalf, kSubpixelOne);     // centre <= umax
  const PixelRect& c = clip;
  k0 = std::max(k0, x_major ? c.xmin : c.ymin);
  k1 = std::min(k1, x_major ? c.xmax : c.ymax);
  const std::int64_t den = du < 0 ? -du : du;
  bool start_done = !starts_in_diamond;
  for (std::int64_t k = k0; k <= k1; ++k) {
    // v at the crossing: (va du + (centre - ua) dv) / du.
    std::int64_t num = va * du + (centre(k) - ua) * dv;
    if (du < 0) num = -num;
    const std::int64_t cell = den * kSubpixelOne;
    std::int64_t minor = floor_div(num, cell);
    // On a pixel boundary: x-major lines move by eps^2 - eps dy/dx there, so a rising line
    // falls into the pixel below; y-major lines move right by eps, which floor already
    // picks.
    if (x_major && num - minor * cell == 0 && dx * dy > 0) --minor;
    const std::int64_t i = x_major ? k : minor, j = x_major ? minor : k;
    if (!start_done && i == ia && j == ja) start_done = true;
    emit_unless_end(i, j);
  }
  if (!start_done) emit_unless_end(ia, ja);
}

}  // namespace rastrum::render3d::detail
