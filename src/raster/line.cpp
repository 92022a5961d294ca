// Line scan conversion. Both algorithms first reduce a line to a canonical form: walk along
// the major axis in the increasing direction, with the minor coordinate going up (the
// other case is reflected). The canonical form makes the pixel set independent of the
// direction the line was given in.
//
// Midpoint, in remainder form: at step k (0 <= k <= dx) the minor offset is
//   q(k) = floor((2 k ady + bias) / (2 dx)),   bias = dx - 1 (ties down) or dx (ties up),
// the integer nearest to k ady / dx. Stepping k -> k + 1 adds 2 ady to the numerator, so
// the remainder r = (2 k ady + bias) mod 2 dx is the notes' decision variable shifted by a
// constant: when r passes 2 dx the minor coordinate steps. Because q(k) has a closed form,
// the walk can start at any k exactly: clipping computes the first and last visible k with
// 128-bit integers and never walks the invisible part (this is also how the notes' warning
// about round-off after clipping is answered: no clipped end point is ever rounded).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

#include "rastrum/raster/line.hpp"

namespace rastrum::raster {
namespace {

using i64 = std::int64_t;
__extension__ typedef __int128 i128;  // GCC and Clang both provide it

i128 floor_div(i128 a, i128 b) {  // b > 0
  i128 q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}
i128 ceil_div(i128 a, i128 b) {  // b > 0
  i128 q = a / b;
  return (a % b != 0 && a > 0) ? q + 1 : q;
}

// A line in canonical form: major coordinate u, minor coordinate v, u0 + k for
// k in [0, du], v = v0 + vsign * q(k).
struct Canonical {
  bool swapped_axes;  // true when y is the major axis
  i64 u0, v0, du, adv;
  int vsign;
  bool draw_first, draw_last;
  // The clip rectangle in (u, v) coordinates.
  i64 umin, umax, vmin, vmax;
};

Canonical canonicalize(Point2i from, Point2i to, PixelRect clip, const LineOptions& options) {
  Canonical c{};
  i64 dx = to.x - from.x, dy = to.y - from.y;
  c.swapped_axes = std::abs(dy) > std::abs(dx);
  if (c.swapped_axes) {
    std::swap(from.x, from.y);
    std::swap(to.x, to.y);
    std::swap(dx, dy);
    c.umin = clip.ymin, c.umax = clip.ymax, c.vmin = clip.xmin, c.vmax = clip.xmax;
  } else {
    c.umin = clip.xmin, c.umax = clip.xmax, c.vmin = clip.ymin, c.vmax = clip.ymax;
  }
  c.draw_first = options.draw_from;
  c.draw_last = options.draw_to;
  if (dx < 0) {
    std::swap(from, to);
    std::swap(c.draw_first, c.draw_last);
    dx = -dx;
    dy = -dy;
  }
  c.u0 = from.x;
  c.v0 = from.y;
  c.du = dx;
  c.adv = std::abs(dy);
  c.vsign = dy < 0 ? -1 : 1;
  return c;
}

// The visible step range [k_begin, k_end] of a canonical midpoint line, and the walk's
// starting state. Empty when k_begin > k_end.
struct MidpointWalk {
  i64 k_begin = 0, k_end = -1;
  i64 q = 0;  // minor offset at k_begin
  i64 r = 0;  // remainder at k_begin, 0 <= r < 2 du
};

MidpointWalk plan_midpoint(const Canonical& c) {
  MidpointWalk w;
  if (c.du == 0) {  // a single point
    if (c.draw_first && c.draw_last && c.u0 >= c.umin && c.u0 <= c.umax && c.v0 >= c.vmin &&
        c.v0 <= c.vmax) {
      w.k_begin = w.k_end = 0;
    }
    return w;
  }
  const i64 v_end = c.v0 + c.vsign * c.adv;
  if (c.u0 >= c.umin && c.u0 + c.du <= c.umax && std::min(c.v0, v_end) >= c.vmin &&
      std::max(c.v0, v_end) <= c.vmax) {
    // Entirely visible (the common case): no clipping arithmetic.
    const i64 bias = c.vsign > 0 ? c.du - 1 : c.du;
    w.k_begin = c.draw_first ? 0 : 1;
    w.k_end = c.draw_last ? c.du : c.du - 1;
    const i64 n0 = 2 * c.adv * w.k_begin + bias;
    const bool one_step = n0 >= 2 * c.du;  // only possible from k = 1; avoids a division
    w.q = one_step ? 1 : 0;
    w.r = one_step ? n0 - 2 * c.du : n0;
    return w;
  }
  const i128 two_du = 2 * i128(c.du), two_adv = 2 * i128(c.adv);
  // Ties toward the smaller minor coordinate: in reflected form that is the larger q.
  const i128 bias = c.vsign > 0 ? c.du - 1 : c.du;
  i128 k_lo = std::max<i128>(c.draw_first ? 0 : 1, i128(c.umin) - c.u0);
  i128 k_hi = std::min<i128>(c.draw_last ? c.du : c.du - 1, i128(c.umax) - c.u0);
  // Allowed range of q for the minor coordinate to lie inside the clip rectangle.
  i128 q_lo, q_hi;
  if (c.vsign > 0) {
    q_lo = i128(c.vmin) - c.v0, q_hi = i128(c.vmax) - c.v0;
  } else {
    q_lo = i128(c.v0) - c.vmax, q_hi = i128(c.v0) - c.vmin;
  }
  if (q_lo > q_hi) return w;
  if (c.adv == 0) {
    if (q_lo > 0 || q_hi < 0) return w;  // q is 0 all along
  } else {
    // q(k) >= q_lo  <=>  2 k adv + bias >= 2 du q_lo.
    k_lo = std::max(k_lo, ceil_div(two_du * q_lo - bias, two_adv));
    // q(k) <= q_hi  <=>  2 k adv + bias <= 2 du (q_hi + 1) - 1.
    k_hi = std::min(k_hi, floor_div(two_du * (q_hi + 1) - bias - 1, two_adv));
  }
  if (k_lo > k_hi) return w;
  const i128 n0 = two_adv * k_lo + bias;
  w.k_begin = i64(k_lo);
  w.k_end = i64(k_hi);
  w.q = i64(floor_div(n0, two_du));
  w.r = i64(n0 - i128(w.q) * two_du);
  return w;
}

// The floating-point DDA: v(k) = v0 + k m, pixel floor(v + 1/2). Its visible range is
// found with a one-pixel margin and each pixel is then checked, so the walk is still
// proportional to the visible part.
struct DdaWalk {
  i64 k_begin = 0, k_end = -1;
  double m = 0;
};

DdaWalk plan_dda(const Canonical& c) {
  DdaWalk w;
  if (c.du == 0) {
    MidpointWalk p = plan_midpoint(c);
    w.k_begin = p.k_begin, w.k_end = p.k_end;
    return w;
  }
  i64 k_lo = std::max<i64>(c.draw_first ? 0 : 1, c.umin - c.u0);
  i64 k_hi = std::min<i64>(c.draw_last ? c.du : c.du - 1, c.umax - c.u0);
  w.m = double(c.vsign * c.adv) / double(c.du);
  if (c.adv != 0 && k_lo <= k_hi) {
    // v(k) in [vmin - 1, vmax + 1] bounds every visible step (rounding moves v by <= 1/2,
    // floating-point error by far less).
    double ka = (double(c.vmin - 1) - double(c.v0)) / w.m;
    double kb = (double(c.vmax + 1) - double(c.v0)) / w.m;
    if (ka > kb) std::swap(ka, kb);
    ka = std::floor(ka) - 1, kb = std::ceil(kb) + 1;
    if (ka > double(k_lo)) k_lo = ka > double(k_hi) ? k_hi + 1 : i64(ka);
    if (kb < double(k_hi)) k_hi = kb < double(k_lo) ? k_lo - 1 : i64(kb);
  }
  w.k_begin = k_lo, w.k_end = k_hi;
  return w;
}

// Walks the visible pixels of a canonical line, calling visit(u, v) in canonical order.
template <class Visit>
void walk(const Canonical& c, LineAlgorithm algorithm, Visit&& visit) {
  if (algorithm == LineAlgorithm::midpoint) {
    MidpointWalk w = plan_midpoint(c);
    const i64 two_du = 2 * c.du, two_adv = 2 * c.adv;
    i64 q = w.q, r = w.r;
    for (i64 k = w.k_begin; k <= w.k_end; ++k) {
      visit(c.u0 + k, c.v0 + c.vsign * q);
      r += two_adv;
      if (r >= two_du) r -= two_du, ++q;
    }
  } else {
    DdaWalk w = plan_dda(c);
    double v = double(c.v0) + double(w.k_begin) * w.m;
    for (i64 k = w.k_begin; k <= w.k_end; ++k, v += w.m) {
      i64 vi = i64(std::floor(v + 0.5));
      if (vi >= c.vmin && vi <= c.vmax) visit(c.u0 + k, vi);
    }
  }
}

bool in_range(i64 v) {
  return v >= -kMaxLineCoordinate && v <= kMaxLineCoordinate;
}

Status check_point(Point2i p) {
  if (in_range(p.x) && in_range(p.y)) return {};
  return make_error("line end point (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                    ") is outside [-2^31, 2^31]");
}

}  // namespace

Status check_line(Point2i from, Point2i to) {
  if (Status s = check_point(from); !s) return s;
  return check_point(to);
}

Result<std::vector<Point2i>> line_pixels(Point2i from, Point2i to, PixelRect clip,
                                         const LineOptions& options) {
  if (Status s = check_line(from, to); !s) return s.error();
  std::vector<Point2i> pixels;
  if (clip.empty()) return pixels;
  Canonical c = canonicalize(from, to, clip, options);
  walk(c, options.algorithm, [&](i64 u, i64 v) {
    pixels.push_back(c.swapped_axes ? Point2i{v, u} : Point2i{u, v});
  });
  return pixels;
}

Status draw_line(Image& image, Point2i from, Point2i to, Rgba8 color, const LineOptions& options) {
  if (Status s = check_line(from, to); !s) return s;
  Canonical c = canonicalize(from, to, image.bounds(), options);
  Rgba8* const base = image.pixels().data();
  const std::ptrdiff_t stride = image.stride();
  // Pointer steps along the major axis and per minor step, in pixels.
  const std::ptrdiff_t major_step = c.swapped_axes ? stride : 1;
  const std::ptrdiff_t minor_step = (c.swapped_axes ? 1 : stride) * c.vsign;
  auto address = [&](i64 u, i64 v) {
    return c.swapped_axes ? base + v + u * stride : base + u + v * stride;
  };
  if (options.algorithm == LineAlgorithm::midpoint) {
    MidpointWalk w = plan_midpoint(c);
    if (w.k_begin > w.k_end) return {};
    Rgba8* p = address(c.u0 + w.k_begin, c.v0 + c.vsign * w.q);
    const i64 two_du = 2 * c.du, two_adv = 2 * c.adv;
    i64 r = w.r, n = w.k_end - w.k_begin + 1;
    // One loop, instantiated for replacing and for blending writes.
    auto run = [&](auto write) {
      for (; n > 0; --n) {
        write(*p);
        p += major_step;
        r += two_adv;
        if (r >= two_du) r -= two_du, p += minor_step;
      }
    };
    if (color.opaque()) {
      run([color](Rgba8& px) { px = color; });
    } else {
      run([color](Rgba8& px) { put_pixel(px, color); });
    }
    return {};
  }
  walk(c, options.algorithm, [&](i64 u, i64 v) { put_pixel(*address(u, v), color); });
  return {};
}

Status draw_polyline(Image& image, const std::vector<Point2i>& points, bool closed, Rgba8 color,
                     LineAlgorithm algorithm) {
  for (Point2i p : points) {
    if (Status s = check_point(p); !s) return s;
  }
  if (points.empty()) return {};
  if (points.size() == 1) {
    return draw_line(image, points[0], points[0], color, {algorithm, true, true});
  }
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    (void)draw_line(image, points[i], points[i + 1], color, {algorithm, i == 0, true});
  }
  // Closing a two-point polyline would retrace its only segment.
  if (closed && points.size() > 2) {
    (void)draw_line(image, points.back(), points.front(), color, {algorithm, false, false});
  }
  return {};
}

}  // namespace rastrum::raster
