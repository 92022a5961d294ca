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
// the walk can start at any k exactly (the Bresenham state at the entry pixel is set up
// in closed form): clipping finds the first and last visible k with 128-bit integers and
// never walks the invisible part, and no clipped end point is ever rounded, which is how
// the notes' warning about round-off after clipping is answered.
//
// Clipping works in step space. q(k) never decreases, and neither does the major
// coordinate, so the visible steps form one interval, bounded by where the line enters and
// leaves each boundary of the clip rectangle; Cohen-Sutherland and Liang-Barsky are two
// ways of finding that interval (see line.hpp).
#include "rastrum/raster/line.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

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

// Clip bounds beyond this are equivalent to it: end points lie within 2^31, and the minor
// offsets of either algorithm stay far below it, so differences never overflow.
constexpr i64 kFarBound = i64(1) << 40;
i64 saturate(i64 v) {
  return std::clamp(v, -kFarBound, kFarBound);
}

// A line in canonical form: major coordinate u, minor coordinate v, u0 + k for
// k in [0, du], v = v0 + vsign * q(k).
struct Canonical {
  bool swapped_axes;  // true when y is the major axis
  i64 u0, v0, du, adv;
  int vsign;
  bool draw_first, draw_last;
  // The clip rectangle in (u, v) coordinates, saturated to kFarBound.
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
  c.umin = saturate(c.umin), c.umax = saturate(c.umax);
  c.vmin = saturate(c.vmin), c.vmax = saturate(c.vmax);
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

// The range of minor offsets q whose pixels lie inside the clip rectangle.
struct OffsetBounds {
  i64 q_lo, q_hi;
};
OffsetBounds offset_bounds(const Canonical& c) {
  if (c.vsign > 0) return {c.vmin - c.v0, c.vmax - c.v0};
  return {c.v0 - c.vmax, c.v0 - c.vmin};
}

// The midpoint algorithm's minor offsets as a function of the step, with the two
// searches a clipper needs, each one exact integer division.
class MidpointSteps {
 public:
  explicit MidpointSteps(const Canonical& c)
      : two_du_(2 * i128(c.du)), two_adv_(2 * i128(c.adv)), bias_(c.vsign > 0 ? c.du - 1 : c.du) {}
  // Ties toward the smaller minor coordinate: in reflected form that is the larger q.
  i64 offset_at(i64 k) const {
    return two_du_ == 0 ? 0 : i64(floor_div(two_adv_ * k + bias_, two_du_));  // 0: a point
  }
  // The first k in [lo, hi] with q(k) >= bound (hi + 1 when none).
  i64 first_at_least(i64 bound, i64 lo, i64 hi) const {
    if (two_adv_ == 0) return bound <= 0 ? lo : hi + 1;
    // q(k) >= bound  <=>  2 k adv + bias >= 2 du bound.
    const i128 k = ceil_div(two_du_ * bound - bias_, two_adv_);
    return i64(std::clamp<i128>(k, lo, i128(hi) + 1));
  }
  // The last k in [lo, hi] with q(k) <= bound (lo - 1 when none).
  i64 last_at_most(i64 bound, i64 lo, i64 hi) const {
    if (two_adv_ == 0) return bound >= 0 ? hi : lo - 1;
    // q(k) <= bound  <=>  2 k adv + bias <= 2 du (bound + 1) - 1.
    const i128 k = floor_div(two_du_ * (i128(bound) + 1) - bias_ - 1, two_adv_);
    return i64(std::clamp<i128>(k, i128(lo) - 1, hi));
  }
  i64 remainder_at(i64 k, i64 q) const { return i64(two_adv_ * k + bias_ - two_du_ * q); }
  // q(du) without a division: the midpoint line ends exactly at its end point.
  i64 last_offset(const Canonical& c) const { return c.adv; }

 private:
  i128 two_du_, two_adv_, bias_;
};

bool same_binade(double a, double b) {
  if (a == 0 || b == 0 || (a < 0) != (b < 0)) return false;
  int ea = 0, eb = 0;
  (void)std::frexp(a, &ea);
  (void)std::frexp(b, &eb);
  return ea == eb && ea >= -1020;  // normal numbers, so the spacing below is exact
}

// s after `steps` iterations of s = s + m in double arithmetic (round to nearest even),
// equal to running that loop, in time proportional to the binades the sum crosses
// (at most a few hundred) rather than to `steps`. Inside one binade the spacing u of
// doubles is fixed and s is a multiple of it, so every addition rounds m to the same
// multiple of u; the one exception is a tie, where the first in-binade result is even
// and every later addition rounds the same way. So after one step that stays inside a
// binade, the increment is constant until the sum nears the binade's edge.
double accumulate(double s, double m, i64 steps) {
  if (m < 0) return -accumulate(-s, -m, steps);  // rounding to nearest is symmetric
  while (steps > 0) {
    const double before = s;
    s += m;
    --steps;
    if (steps == 0 || !same_binade(before, s)) continue;
    const double next = s + m;
    if (!same_binade(s, next)) continue;
    const double increment = next - s;  // exact: both are multiples of u in one binade
    if (increment == 0) return s;       // m is below half a spacing: s never moves again
    int exponent = 0;
    (void)std::frexp(s, &exponent);
    const double spacing = std::ldexp(1.0, exponent - 53);
    const i64 units = i64(std::abs(s) / spacing);  // in [2^52, 2^53)
    const i64 step_units = i64(increment / spacing);
    // Steps whose exact sums stay inside the binade, with a margin of one spacing.
    const i64 room = s > 0 ? (i64(1) << 53) - 2 - units : units - (i64(1) << 52) - 1;
    const i64 jump = std::min(steps, std::max<i64>(room / step_units, 0));
    s += double(jump) * increment;  // exact: a multiple of u inside the binade
    steps -= jump;
  }
  return s;
}

// The DDA's sum: v0 + m + ... + m in double, as the notes' loop takes it, restarted from
// the closed form v0 + k m every kDdaRestartSteps steps, so the pixel at step k is a
// function of k alone (a clipped walk can start anywhere) and rounding cannot drift far.
class DdaSum {
 public:
  explicit DdaSum(const Canonical& c)
      : v0_(double(c.v0)), m_(c.du == 0 ? 0 : double(c.vsign * c.adv) / double(c.du)) {}
  double slope() const { return m_; }
  double restart_value(i64 k) const { return v0_ + double(k) * m_; }
  double at(i64 k) const {
    const i64 restart = k - k % kDdaRestartSteps;
    return accumulate(restart_value(restart), m_, k - restart);
  }
  static i64 pixel_of(double v) { return i64(std::floor(v + 0.5)); }

 private:
  double v0_, m_;
};

// A visible step range; empty when k_begin > k_end.
struct StepRange {
  i64 k_begin = 0, k_end = -1;
  bool empty() const { return k_begin > k_end; }
};

// The steps the end point flags allow, before any clipping.
StepRange drawn_steps(const Canonical& c) {
  if (c.du == 0) return c.draw_first && c.draw_last ? StepRange{0, 0} : StepRange{};
  return {c.draw_first ? 0 : 1, c.draw_last ? c.du : c.du - 1};
}

// Outcode bits of a pixel in step space. Both coordinates grow with k, so the first pixel
// of a range can only be left of or below the rectangle and the last only right or above.
enum : unsigned { kLeft = 1, kRight = 2, kBelow = 4, kAbove = 8 };

template <class Steps>
StepRange clip_cohen_sutherland(const Canonical& c, const Steps& steps, const OffsetBounds& b,
                                StepRange r) {
  auto outcode = [&](i64 k, i64 q) {
    const i64 u = c.u0 + k;
    return (u < c.umin ? kLeft : 0u) | (u > c.umax ? kRight : 0u) | (q < b.q_lo ? kBelow : 0u) |
           (q > b.q_hi ? kAbove : 0u);
  };
  i64 q_begin = steps.offset_at(r.k_begin), q_end = steps.offset_at(r.k_end);
  // Each move clears one bit for good (k_begin only grows, k_end only shrinks), so this
  // runs at most five times.
  for (;;) {
    const unsigned code_begin = outcode(r.k_begin, q_begin);
    const unsigned code_end = outcode(r.k_end, q_end);
    if ((code_begin | code_end) == 0) return r;   // trivial accept
    if ((code_begin & code_end) != 0) return {};  // trivial reject
    if (code_begin != 0) {
      r.k_begin =
          (code_begin & kLeft) ? c.umin - c.u0 : steps.first_at_least(b.q_lo, r.k_begin, r.k_end);
      if (r.empty()) return {};
      q_begin = steps.offset_at(r.k_begin);
    } else {
      r.k_end =
          (code_end & kRight) ? c.umax - c.u0 : steps.last_at_most(b.q_hi, r.k_begin, r.k_end);
      if (r.empty()) return {};
      q_end = steps.offset_at(r.k_end);
    }
  }
}

template <class Steps>
StepRange clip_liang_barsky(const Canonical& c, const Steps& steps, const OffsetBounds& b,
                            StepRange r) {
  // Entering: the left boundary (no division) and the lower one; leaving: right and upper.
  i64 enter = std::max(r.k_begin, c.umin - c.u0);
  i64 leave = std::min(r.k_end, c.umax - c.u0);
  if (enter > leave) return {};
  enter = std::max(enter, steps.first_at_least(b.q_lo, enter, leave));
  if (enter > leave) return {};
  leave = std::min(leave, steps.last_at_most(b.q_hi, enter, leave));
  return {enter, leave};
}

// The steps whose offsets lie in `b`, by the chosen clipper.
template <class Steps>
StepRange visible_steps(const Canonical& c, const Steps& steps, const OffsetBounds& b,
                        LineClipper clipper) {
  StepRange r = drawn_steps(c);
  if (r.empty() || c.umin > c.umax || b.q_lo > b.q_hi) return {};
  if (c.u0 >= c.umin && c.u0 + c.du <= c.umax && b.q_lo <= 0 && steps.last_offset(c) <= b.q_hi) {
    // Entirely inside (the common case): no clipping arithmetic.
    return r;
  }
  return clipper == LineClipper::cohen_sutherland ? clip_cohen_sutherland(c, steps, b, r)
                                                  : clip_liang_barsky(c, steps, b, r);
}

// The midpoint walk's range and its state at the first visible step.
struct MidpointWalk {
  StepRange range;
  i64 q = 0;  // minor offset at k_begin
  i64 r = 0;  // remainder at k_begin, 0 <= r < 2 du
};

MidpointWalk plan_midpoint(const Canonical& c, LineClipper clipper) {
  MidpointWalk w;
  const MidpointSteps steps(c);
  w.range = visible_steps(c, steps, offset_bounds(c), clipper);
  if (w.range.empty()) return w;
  if (w.range.k_begin <= 1 && c.du > 0) {
    // Avoids a division at the start of an unclipped line: q(1) is 0 or 1.
    const i64 n0 = 2 * c.adv * w.range.k_begin + (c.vsign > 0 ? c.du - 1 : c.du);
    w.q = n0 >= 2 * c.du ? 1 : 0;
    w.r = n0 - 2 * c.du * w.q;
    return w;
  }
  w.q = steps.offset_at(w.range.k_begin);
  w.r = c.du == 0 ? 0 : steps.remainder_at(w.range.k_begin, w.q);
  return w;
}

// Walks the visible pixels of a canonical line, calling visit(u, v) in canonical order.
template <class Visit>
void walk(const Canonical& c, const LineOptions& options, Visit&& visit) {
  if (options.algorithm == LineAlgorithm::midpoint) {
    const MidpointWalk w = plan_midpoint(c, options.clipper);
    const i64 two_du = 2 * c.du, two_adv = 2 * c.adv;
    i64 q = w.q, r = w.r;
    for (i64 k = w.range.k_begin; k <= w.range.k_end; ++k) {
      visit(c.u0 + k, c.v0 + c.vsign * q);
      r += two_adv;
      if (r >= two_du) r -= two_du, ++q;
    }
  } else {
    // The DDA's pixel is within one of the midpoint pixel at every step (its sum is within
    // 1/16 of the exact line, see kDdaRestartSteps), so the midpoint steps with offsets one
    // wider than the rectangle hold every visible DDA step; each is then checked.
    OffsetBounds wide = offset_bounds(c);
    wide.q_lo -= 1, wide.q_hi += 1;
    const StepRange range = visible_steps(c, MidpointSteps(c), wide, options.clipper);
    if (range.empty()) return;
    const DdaSum sum(c);
    // The sum at the first visible step is the one the unclipped walk reaches there.
    double v = sum.at(range.k_begin);
    for (i64 k = range.k_begin; k <= range.k_end; ++k) {
      const i64 pixel = DdaSum::pixel_of(v);
      if (pixel >= c.vmin && pixel <= c.vmax) visit(c.u0 + k, pixel);
      v = (k + 1) % kDdaRestartSteps == 0 ? sum.restart_value(k + 1) : v + sum.slope();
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

PixelRect intersect(PixelRect a, PixelRect b) {
  return {std::max(a.xmin, b.xmin), std::max(a.ymin, b.ymin), std::min(a.xmax, b.xmax),
          std::min(a.ymax, b.ymax)};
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
  const Canonical c = canonicalize(from, to, clip, options);
  walk(c, options, [&](i64 u, i64 v) {
    pixels.push_back(c.swapped_axes ? Point2i{v, u} : Point2i{u, v});
  });
  return pixels;
}

Status draw_line(Image& image, Point2i from, Point2i to, Rgba8 color, const LineOptions& options,
                 PixelRect clip) {
  if (Status s = check_line(from, to); !s) return s;
  clip = intersect(clip, image.bounds());
  if (clip.empty()) return {};
  const Canonical c = canonicalize(from, to, clip, options);
  Rgba8* const base = image.pixels().data();
  const std::ptrdiff_t stride = image.stride();
  // Pointer steps along the major axis and per minor step, in pixels.
  const std::ptrdiff_t major_step = c.swapped_axes ? stride : 1;
  const std::ptrdiff_t minor_step = (c.swapped_axes ? 1 : stride) * c.vsign;
  auto address = [&](i64 u, i64 v) {
    return c.swapped_axes ? base + v + u * stride : base + u + v * stride;
  };
  if (options.algorithm == LineAlgorithm::midpoint) {
    const MidpointWalk w = plan_midpoint(c, options.clipper);
    if (w.range.empty()) return {};
    Rgba8* p = address(c.u0 + w.range.k_begin, c.v0 + c.vsign * w.q);
    const i64 two_du = 2 * c.du, two_adv = 2 * c.adv;
    i64 r = w.r, n = w.range.k_end - w.range.k_begin + 1;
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
  walk(c, options, [&](i64 u, i64 v) { put_pixel(*address(u, v), color); });
  return {};
}

Status draw_line(Image& image, Point2i from, Point2i to, Rgba8 color, const LineOptions& options) {
  return draw_line(image, from, to, color, options, image.bounds());
}

Status draw_polyline(Image& image, const std::vector<Point2i>& points, bool closed, Rgba8 color,
                     const LineOptions& options, PixelRect clip) {
  for (Point2i p : points) {
    if (Status s = check_point(p); !s) return s;
  }
  if (points.empty()) return {};
  LineOptions segment = options;
  if (points.size() == 1) {
    segment.draw_from = segment.draw_to = true;
    return draw_line(image, points[0], points[0], color, segment, clip);
  }
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    segment.draw_from = i == 0;
    segment.draw_to = true;
    (void)draw_line(image, points[i], points[i + 1], color, segment, clip);
  }
  // Closing a two-point polyline would retrace its only segment.
  if (closed && points.size() > 2) {
    segment.draw_from = segment.draw_to = false;
    (void)draw_line(image, points.back(), points.front(), color, segment, clip);
  }
  return {};
}

Status draw_polyline(Image& image, const std::vector<Point2i>& points, bool closed, Rgba8 color,
                     LineAlgorithm algorithm) {
  LineOptions options;
  options.algorithm = algorithm;
  return draw_polyline(image, points, closed, color, options, image.bounds());
}

Result<PixelRect> window_pixels(double xmin, double ymin, double xmax, double ymax) {
  if (std::isnan(xmin) || std::isnan(ymin) || std::isnan(xmax) || std::isnan(ymax))
    return make_error("clip window has a NaN bound");
  // Saturating first makes the conversions safe; the saturated bound is far outside every
  // line, so it selects the same pixels as the real one.
  // A window entirely beyond the far bound comes out empty.
  auto lower = [](double v) { return i64(std::clamp(std::ceil(v), -0x1p40, 0x1p40 + 1)); };
  auto upper = [](double v) { return i64(std::clamp(std::floor(v), -0x1p40 - 1, 0x1p40)); };
  PixelRect r{lower(xmin), lower(ymin), upper(xmax), upper(ymax)};
  if (r.empty()) return PixelRect{};
  return r;
}

}  // namespace rastrum::raster
