// Cohen-Sutherland and Liang-Barsky on real segments. The decisions are exact: every one
// reduces to comparing two coordinates or to the side of a window corner relative to the
// original segment (orient2d). The arithmetic only places the output points, always from
// the original end points, so rounding never feeds back into a decision.
#include "rastrum/geometry/clip_line.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rastrum/core/predicates.hpp"

namespace rastrum::geometry {
namespace {

unsigned bit(Boundary b) {
  return 1u << unsigned(b);
}

int sign(double v) {
  return (v > 0) - (v < 0);
}

Status check_input(const Segment& s, const Window& w) {
  for (double v : {s.a.x, s.a.y, s.b.x, s.b.y}) {
    if (!std::isfinite(v))
      return make_error("segment coordinate " + std::to_string(v) + " is not a finite number");
  }
  for (double v : {w.xmin, w.ymin, w.xmax, w.ymax}) {
    if (!std::isfinite(v))
      return make_error("window bound " + std::to_string(v) + " is not a finite number");
  }
  if (w.xmin > w.xmax || w.ymin > w.ymax) {
    return make_error("window has xmin > xmax or ymin > ymax");
  }
  return {};
}

// (p - q) / (r - s), taking the differences at half scale when they would overflow.
double ratio(double p, double q, double r, double s, ClipLineStats* stats) {
  double num = p - q, den = r - s;
  if (!std::isfinite(num) || !std::isfinite(den)) {
    num = 0.5 * p - 0.5 * q;
    den = 0.5 * r - 0.5 * s;
  }
  if (stats) ++stats->divisions;
  return num / den;
}

// from + t (to - from) for t in [0, 1], without overflow.
double interpolate(double from, double to, double t) {
  const double d = to - from;
  if (std::isfinite(d)) return from + t * d;
  const double half = t * (0.5 * to - 0.5 * from);
  return (from + half) + half;
}

// The side of the segment's line at x = xb relative to y = yc: the sign of
// y_line(xb) - yc (the segment is not vertical).
int line_y_versus(const Segment& s, double xb, double yc) {
  return -orient2d(s.a, s.b, {xb, yc}) * sign(s.b.x - s.a.x);
}
// The sign of x_line(yb) - xc (the segment is not horizontal).
int line_x_versus(const Segment& s, double yb, double xc) {
  return orient2d(s.a, s.b, {xc, yb}) * sign(s.b.y - s.a.y);
}

// Where the segment crosses a boundary line: the boundary coordinate exact, the other
// interpolated from the original end points.
Point2d crossing(const Segment& s, const Window& w, Boundary b, ClipLineStats* stats) {
  switch (b) {
    case Boundary::left:
    case Boundary::right: {
      const double x = b == Boundary::left ? w.xmin : w.xmax;
      return {x, interpolate(s.a.y, s.b.y, ratio(x, s.a.x, s.b.x, s.a.x, stats))};
    }
    case Boundary::bottom:
    case Boundary::top: {
      const double y = b == Boundary::bottom ? w.ymin : w.ymax;
      return {interpolate(s.a.x, s.b.x, ratio(y, s.a.y, s.b.y, s.a.y, stats)), y};
    }
  }
  return s.a;
}

// The exact outcode of the true crossing of the segment with boundary b.
unsigned crossing_outcode(const Segment& s, const Window& w, Boundary b) {
  if (b == Boundary::left || b == Boundary::right) {
    const double x = b == Boundary::left ? w.xmin : w.xmax;
    return (line_y_versus(s, x, w.ymin) < 0 ? bit(Boundary::bottom) : 0u) |
           (line_y_versus(s, x, w.ymax) > 0 ? bit(Boundary::top) : 0u);
  }
  const double y = b == Boundary::bottom ? w.ymin : w.ymax;
  return (line_x_versus(s, y, w.xmin) < 0 ? bit(Boundary::left) : 0u) |
         (line_x_versus(s, y, w.xmax) > 0 ? bit(Boundary::right) : 0u);
}

// A computed point whose true position is inside: rounding must not take it outside.
Point2d clamp_into(Point2d p, const Window& w) {
  return {std::clamp(p.x, w.xmin, w.xmax), std::clamp(p.y, w.ymin, w.ymax)};
}

// A Liang-Barsky parameter value: the start (t = 0), the end (t = 1), or where the segment
// crosses a vertical or horizontal boundary line at `value`.
struct Parameter {
  enum Kind { start, end, vertical, horizontal } kind;
  double value = 0;  // the boundary coordinate
  double t = 0;      // the rounded parameter, used only to place the point
};

bool is_fixed(const Parameter& p) {
  return p.kind == Parameter::start || p.kind == Parameter::end;
}

// The exact sign of t(c) - t(f) for a boundary crossing c and the start or end f.
int crossing_versus_fixed(const Parameter& c, const Parameter& f, const Segment& s) {
  const Point2d at = f.kind == Parameter::start ? s.a : s.b;
  return c.kind == Parameter::vertical ? sign(c.value - at.x) * sign(s.b.x - s.a.x)
                                       : sign(c.value - at.y) * sign(s.b.y - s.a.y);
}

// The exact sign of t(p) - t(q).
int compare(const Parameter& p, const Parameter& q, const Segment& s) {
  if (is_fixed(p) && is_fixed(q))
    return int(p.kind == Parameter::end) - int(q.kind == Parameter::end);
  if (is_fixed(p)) return -crossing_versus_fixed(q, p, s);
  if (is_fixed(q)) return crossing_versus_fixed(p, q, s);
  if (p.kind == q.kind) {
    const double d = p.kind == Parameter::vertical ? s.b.x - s.a.x : s.b.y - s.a.y;
    return sign(p.value - q.value) * (d > 0 ? 1 : -1);
  }
  // One vertical, one horizontal: the side of their common corner.
  const Parameter& v = p.kind == Parameter::vertical ? p : q;
  const Parameter& h = p.kind == Parameter::vertical ? q : p;
  const int vertical_minus_horizontal =
      -orient2d(s.a, s.b, {v.value, h.value}) * sign(s.b.x - s.a.x) * sign(s.b.y - s.a.y);
  return p.kind == Parameter::vertical ? vertical_minus_horizontal : -vertical_minus_horizontal;
}

Point2d point_at(const Parameter& p, const Segment& s, const Window& w) {
  switch (p.kind) {
    case Parameter::start:
      return s.a;
    case Parameter::end:
      return s.b;
    case Parameter::vertical:
      return clamp_into({p.value, interpolate(s.a.y, s.b.y, p.t)}, w);
    case Parameter::horizontal:
      return clamp_into({interpolate(s.a.x, s.b.x, p.t), p.value}, w);
  }
  return s.a;
}

}  // namespace

unsigned outcode(Point2d p, const Window& w) {
  return (p.x < w.xmin ? bit(Boundary::left) : 0u) | (p.x > w.xmax ? bit(Boundary::right) : 0u) |
         (p.y < w.ymin ? bit(Boundary::bottom) : 0u) | (p.y > w.ymax ? bit(Boundary::top) : 0u);
}

Result<std::optional<Segment>> clip_line_cohen_sutherland(Segment segment, const Window& window,
                                                          ClipLineStats* stats,
                                                          const BoundaryOrder& order) {
  if (Status s = check_input(segment, window); !s) return s.error();
  unsigned seen = 0;
  for (Boundary b : order)
    seen |= bit(b);
  if (seen != 0xFu) return make_error("boundary order is not a permutation of the four sides");

  Point2d end[2] = {segment.a, segment.b};
  unsigned code[2] = {outcode(segment.a, window), outcode(segment.b, window)};
  bool moved[2] = {false, false};
  if (stats) stats->outcodes += 2;
  // A split clears a bit of one end for good (the end moves toward the other one, which is
  // inside that boundary), so there are at most eight.
  for (int split = 0; split <= 8; ++split) {
    if ((code[0] | code[1]) == 0) break;                            // trivial accept
    if ((code[0] & code[1]) != 0) return std::optional<Segment>{};  // trivial reject
    const int e = code[0] != 0 ? 0 : 1;
    Boundary b = order[0];
    for (Boundary candidate : order) {
      if (code[e] & bit(candidate)) {
        b = candidate;
        break;
      }
    }
    end[e] = crossing(segment, window, b, stats);
    code[e] = crossing_outcode(segment, window, b);
    moved[e] = true;
    if (stats) ++stats->splits, ++stats->outcodes;
  }
  for (int e = 0; e < 2; ++e)
    if (moved[e]) end[e] = clamp_into(end[e], window);
  return std::optional<Segment>{Segment{end[0], end[1]}};
}

Result<std::optional<Segment>> clip_line_liang_barsky(Segment segment, const Window& window,
                                                      ClipLineStats* stats) {
  if (Status s = check_input(segment, window); !s) return s.error();
  const Segment& s = segment;
  Parameter enter{Parameter::start}, leave{Parameter::end};
  // Per boundary: the direction of travel says entering or leaving; a segment parallel to
  // a boundary is either wholly outside it or never crosses it.
  struct Side {
    Parameter::Kind kind;
    double value, from, to;
    bool lower;  // the left or bottom boundary
  };
  const Side sides[4] = {{Parameter::vertical, window.xmin, s.a.x, s.b.x, true},
                         {Parameter::vertical, window.xmax, s.a.x, s.b.x, false},
                         {Parameter::horizontal, window.ymin, s.a.y, s.b.y, true},
                         {Parameter::horizontal, window.ymax, s.a.y, s.b.y, false}};
  for (const Side& side : sides) {
    if (side.from == side.to) {
      const bool outside = side.lower ? side.from < side.value : side.from > side.value;
      if (outside) return std::optional<Segment>{};
      continue;
    }
    Parameter p{side.kind, side.value, ratio(side.value, side.from, side.to, side.from, stats)};
    const bool entering = (side.to > side.from) == side.lower;
    if (entering) {
      if (compare(p, leave, s) > 0) return std::optional<Segment>{};
      if (compare(p, enter, s) > 0) enter = p;
    } else {
      if (compare(p, enter, s) < 0) return std::optional<Segment>{};
      if (compare(p, leave, s) < 0) leave = p;
    }
  }
  return std::optional<Segment>{Segment{point_at(enter, s, window), point_at(leave, s, window)}};
}

}  // namespace rastrum::geometry
