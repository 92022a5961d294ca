// Cohen-Sutherland and Liang-Barsky against an exact rational oracle (GMP): the oracle
// clips the parametric segment with exact arithmetic; the clippers must make the same
// accept or reject decision always, and place each end point within a few units in the
// last place of the largest input coordinate, on the boundary exactly, inside the window.
#include "rastrum/geometry/clip_line.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <vector>

namespace rastrum::geometry {
namespace {

struct Exact {
  bool visible = false;
  mpq_class ax, ay, bx, by;  // the visible part, from a toward b
};

// Liang-Barsky over the rationals, written out directly.
Exact exact_clip(const Segment& s, const Window& w) {
  const mpq_class ax(s.a.x), ay(s.a.y), bx(s.b.x), by(s.b.y);
  const mpq_class dx = bx - ax, dy = by - ay;
  mpq_class t0 = 0, t1 = 1;
  const mpq_class p[4] = {-dx, dx, -dy, dy};
  const mpq_class q[4] = {ax - mpq_class(w.xmin), mpq_class(w.xmax) - ax, ay - mpq_class(w.ymin),
                          mpq_class(w.ymax) - ay};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return {};
      continue;
    }
    const mpq_class t = q[k] / p[k];
    if (p[k] < 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
  }
  if (t0 > t1) return {};
  return {true, ax + t0 * dx, ay + t0 * dy, ax + t1 * dx, ay + t1 * dy};
}

double magnitude(const Segment& s, const Window& w) {
  double m = 0;
  for (double v : {s.a.x, s.a.y, s.b.x, s.b.y, w.xmin, w.ymin, w.xmax, w.ymax})
    m = std::max(m, std::abs(v));
  return m;
}

using Clipper = Result<std::optional<Segment>> (*)(Segment, const Window&, ClipLineStats*);

Result<std::optional<Segment>> cohen_sutherland(Segment s, const Window& w, ClipLineStats* st) {
  return clip_line_cohen_sutherland(s, w, st);
}

// Checks one clipper's answer against the oracle; returns the clipped segment.
std::optional<Segment> check(Clipper clip, const Segment& s, const Window& w) {
  auto r = clip(s, w, nullptr);
  EXPECT_TRUE(r.ok());
  if (!r.ok()) return std::nullopt;
  const Exact e = exact_clip(s, w);
  EXPECT_EQ(r->has_value(), e.visible)
      << s.a.x << "," << s.a.y << " " << s.b.x << "," << s.b.y << " window " << w.xmin << ","
      << w.ymin << "," << w.xmax << "," << w.ymax;
  if (!r->has_value() || !e.visible) return *r;
  const Segment out = **r;
  const double tolerance = 8 * std::numeric_limits<double>::epsilon() * magnitude(s, w);
  auto near = [&](double got, const mpq_class& want) {
    const mpq_class diff = mpq_class(got) - want;
    return std::abs(diff.get_d()) <= tolerance;
  };
  EXPECT_TRUE(near(out.a.x, e.ax) && near(out.a.y, e.ay) && near(out.b.x, e.bx) &&
              near(out.b.y, e.by))
      << s.a.x << "," << s.a.y << " " << s.b.x << "," << s.b.y << " -> " << out.a.x << ","
      << out.a.y << " " << out.b.x << "," << out.b.y << " exact " << e.ax.get_d() << ","
      << e.ay.get_d() << " " << e.bx.get_d() << "," << e.by.get_d();
  for (Point2d p : {out.a, out.b}) {
    EXPECT_TRUE(p.x >= w.xmin && p.x <= w.xmax && p.y >= w.ymin && p.y <= w.ymax);
  }
  // End points inside are kept as they are; moved ones lie exactly on a boundary.
  for (auto [got, given] : {std::pair{out.a, s.a}, std::pair{out.b, s.b}}) {
    if (outcode(given, w) == 0) {
      EXPECT_EQ(got, given);
    } else {
      EXPECT_TRUE(got.x == w.xmin || got.x == w.xmax || got.y == w.ymin || got.y == w.ymax);
    }
  }
  return out;
}

void check_both(const Segment& s, const Window& w) {
  const auto cs = check(cohen_sutherland, s, w);
  const auto lb = check(clip_line_liang_barsky, s, w);
  ASSERT_EQ(cs.has_value(), lb.has_value());
  if (cs && lb) {
    const double tolerance = 16 * std::numeric_limits<double>::epsilon() * magnitude(s, w);
    EXPECT_NEAR(cs->a.x, lb->a.x, tolerance);
    EXPECT_NEAR(cs->a.y, lb->a.y, tolerance);
    EXPECT_NEAR(cs->b.x, lb->b.x, tolerance);
    EXPECT_NEAR(cs->b.y, lb->b.y, tolerance);
  }
}

class Random {
 public:
  explicit Random(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * double(rng_() >> 11) * 0x1p-53; }
  int integer(int lo, int hi) { return lo + int(rng_() % std::uint64_t(hi - lo + 1)); }

 private:
  std::mt19937_64 rng_;
};

TEST(ClipLine, RandomSegmentsMatchTheExactOracle) {
  Random r(31);
  for (int t = 0; t < 20000; ++t) {
    const double x0 = r.uniform(-10, 10), y0 = r.uniform(-10, 10);
    const Window w{x0, y0, x0 + r.uniform(0, 8), y0 + r.uniform(0, 8)};
    const Segment s{{r.uniform(-20, 20), r.uniform(-20, 20)},
                    {r.uniform(-20, 20), r.uniform(-20, 20)}};
    check_both(s, w);
  }
}

TEST(ClipLine, DegenerateAndBoundaryCases) {
  Random r(37);
  const Window w{1.5, -2, 7.25, 3};
  const double xs[] = {w.xmin, w.xmax}, ys[] = {w.ymin, w.ymax};
  for (int t = 0; t < 20000; ++t) {
    const double cx = xs[t % 2], cy = ys[(t / 2) % 2];
    const double k = r.integer(1, 9), j = r.integer(1, 9), s = r.integer(1, 5);
    Segment seg;
    switch (t % 8) {
      case 0:  // through a corner, touching only it, or crossing the window
        seg = {{cx - k, cy - j}, {cx + s * k, cy + s * j}};
        break;
      case 1:
        seg = {{cx - k, cy + j}, {cx + s * k, cy - s * j}};
        break;
      case 2:  // along an edge, partly or wholly
        seg = {{cx, r.uniform(-6, 6)}, {cx, r.uniform(-6, 6)}};
        break;
      case 3:
        seg = {{r.uniform(-2, 10), cy}, {r.uniform(-2, 10), cy}};
        break;
      case 4: {  // a point, inside, on the boundary or outside
        const Point2d p{t % 3 ? cx : r.uniform(-2, 10), t % 5 ? r.uniform(-5, 6) : cy};
        seg = {p, p};
        break;
      }
      case 5: {  // vertical and horizontal
        const double x = double(r.integer(-2, 10));
        seg = {{x, r.uniform(-9, 9)}, {x, r.uniform(-9, 9)}};
        break;
      }
      case 6:
        seg = {{r.uniform(-9, 12), double(r.integer(-4, 5))}, {r.uniform(-9, 12), 0}};
        seg.b.y = seg.a.y;
        break;
      default:  // end points on the boundary lines
        seg = {{cx, r.uniform(-6, 6)}, {r.uniform(-2, 10), cy}};
        break;
    }
    check_both(seg, w);
    check_both({seg.b, seg.a}, w);
  }
  // A degenerate window: a single point, and a segment.
  check_both({{0, 0}, {2, 2}}, {1, 1, 1, 1});
  check_both({{0, 0}, {2, 3}}, {1, 1, 1, 1});
  check_both({{0, 0}, {2, 2}}, {1, -5, 1, 5});
}

TEST(ClipLine, HugeCoordinates) {
  Random r(41);
  const double big = std::numeric_limits<double>::max();
  for (int t = 0; t < 5000; ++t) {
    const double scale = t % 3 == 0 ? big : t % 3 == 1 ? 1e300 : 1e20;
    const Segment s{{r.uniform(-1, 1) * scale, r.uniform(-1, 1) * scale},
                    {r.uniform(-1, 1) * scale, r.uniform(-1, 1) * scale}};
    const double ws = t % 2 ? scale : 1;
    const Window w{-r.uniform(0, 0.5) * ws, -r.uniform(0, 0.5) * ws, r.uniform(0, 0.5) * ws,
                   r.uniform(0, 0.5) * ws};
    check_both(s, w);
  }
  // Corner to corner of the double range through a small window.
  check_both({{-big, -big}, {big, big}}, {-1, -1, 1, 1});
  check_both({{-big, big}, {big, -big}}, {0, 0, 0, 0});
}

TEST(ClipLine, KeepsTheDirectionAndTrivialCases) {
  const Window w{0, 0, 10, 10};
  for (Clipper clip : {cohen_sutherland, Clipper(clip_line_liang_barsky)}) {
    auto r = clip({{-5, 5}, {15, 5}}, w, nullptr);
    ASSERT_TRUE(r.ok() && r->has_value());
    EXPECT_EQ(**r, (Segment{{0, 5}, {10, 5}}));
    r = clip({{15, 5}, {-5, 5}}, w, nullptr);
    EXPECT_EQ(**r, (Segment{{10, 5}, {0, 5}}));
    r = clip({{1, 2}, {3, 4}}, w, nullptr);
    EXPECT_EQ(**r, (Segment{{1, 2}, {3, 4}}));
    r = clip({{-1, -1}, {-1, 20}}, w, nullptr);
    EXPECT_FALSE(r->has_value());
    // Touching a corner: the corner, twice.
    r = clip({{-1, 9}, {1, 11}}, w, nullptr);
    ASSERT_TRUE(r->has_value());
    EXPECT_EQ(**r, (Segment{{0, 10}, {0, 10}}));
    // A point: visible when inside or on the boundary.
    EXPECT_TRUE(clip({{10, 3}, {10, 3}}, w, nullptr)->has_value());
    EXPECT_FALSE(clip({{10.5, 3}, {10.5, 3}}, w, nullptr)->has_value());
  }
}

TEST(ClipLine, InvalidInputIsAnError) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Window w{0, 0, 1, 1};
  for (Clipper clip : {cohen_sutherland, Clipper(clip_line_liang_barsky)}) {
    EXPECT_FALSE(clip({{nan, 0}, {1, 1}}, w, nullptr).ok());
    EXPECT_FALSE(clip({{0, 0}, {inf, 1}}, w, nullptr).ok());
    EXPECT_FALSE(clip({{0, 0}, {1, 1}}, {0, 0, inf, 1}, nullptr).ok());
    EXPECT_FALSE(clip({{0, 0}, {1, 1}}, {2, 0, 1, 1}, nullptr).ok());
    EXPECT_FALSE(clip({{0, 0}, {1, 1}}, {0, 2, 1, 1}, nullptr).ok());
  }
  const BoundaryOrder repeated{Boundary::left, Boundary::left, Boundary::top, Boundary::bottom};
  EXPECT_FALSE(clip_line_cohen_sutherland({{0, 0}, {1, 1}}, w, nullptr, repeated).ok());
}

// The notes ask whether the outcode bit order matters. The answer does not depend on it
// (every order gives the oracle's segment); the work can: the end point moved first to a
// boundary it is outside of may still be outside another one.
TEST(ClipLine, BitOrderChangesTheSplitsButNotTheResult) {
  BoundaryOrder order = {Boundary::left, Boundary::right, Boundary::bottom, Boundary::top};
  std::sort(order.begin(), order.end());
  Random r(43);
  std::vector<Segment> segments;
  for (int t = 0; t < 2000; ++t) {
    segments.push_back(
        {{r.uniform(-8, 18), r.uniform(-8, 18)}, {r.uniform(-8, 18), r.uniform(-8, 18)}});
  }
  const Window w{0, 0, 10, 10};
  int orders = 0;
  do {
    ++orders;
    for (const Segment& s : segments) {
      auto a = clip_line_cohen_sutherland(s, w, nullptr, order);
      auto b = clip_line_cohen_sutherland(s, w, nullptr, kNotesBoundaryOrder);
      ASSERT_TRUE(a.ok() && b.ok());
      ASSERT_EQ(a->has_value(), b->has_value());
      if (a->has_value()) {
        EXPECT_NEAR((*a)->a.x, (*b)->a.x, 1e-14);
        EXPECT_NEAR((*a)->a.y, (*b)->a.y, 1e-14);
        EXPECT_NEAR((*a)->b.x, (*b)->b.x, 1e-14);
        EXPECT_NEAR((*a)->b.y, (*b)->b.y, 1e-14);
      }
    }
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_EQ(orders, 24);

  // From above-left, steeply down into the window: left first needs two splits at that
  // end (the crossing of x = 0 is still above the window), top first one.
  const Segment steep{{-2, 14}, {5, 5}};
  ClipLineStats left_first, top_first;
  auto a = clip_line_cohen_sutherland(steep, w, &left_first, kNotesBoundaryOrder);
  auto b = clip_line_cohen_sutherland(
      steep, w, &top_first, {Boundary::top, Boundary::bottom, Boundary::right, Boundary::left});
  ASSERT_TRUE(a.ok() && b.ok() && a->has_value() && b->has_value());
  EXPECT_EQ(left_first.splits, 2u);
  EXPECT_EQ(top_first.splits, 1u);
  EXPECT_EQ(**a, **b);
  EXPECT_EQ((*a)->a.y, 10);
}

TEST(ClipLine, StatsShowRepeatedSplittingAndOneDivisionPerBoundary) {
  const Window w{0, 0, 10, 10};
  // Both ends outside two boundaries, each moved twice.
  const Segment s{{-1, 12}, {12, -3}};
  ClipLineStats cs, lb;
  ASSERT_TRUE(clip_line_cohen_sutherland(s, w, &cs).ok());
  ASSERT_TRUE(clip_line_liang_barsky(s, w, &lb).ok());
  EXPECT_EQ(cs.splits, 4u);
  EXPECT_EQ(cs.divisions, 4u);
  EXPECT_EQ(cs.outcodes, 6u);
  EXPECT_EQ(lb.divisions, 4u);
  // A trivially accepted segment costs Cohen-Sutherland two outcodes and nothing else;
  // Liang-Barsky still divides once per boundary it is not parallel to.
  ClipLineStats cs2, lb2;
  ASSERT_TRUE(clip_line_cohen_sutherland({{1, 1}, {2, 1}}, w, &cs2).ok());
  ASSERT_TRUE(clip_line_liang_barsky({{1, 1}, {2, 1}}, w, &lb2).ok());
  EXPECT_EQ(cs2.outcodes, 2u);
  EXPECT_EQ(cs2.splits + cs2.divisions, 0u);
  EXPECT_EQ(lb2.divisions, 2u);
  // Over many random segments Liang-Barsky never divides more than four times per call.
  Random r(47);
  for (int t = 0; t < 5000; ++t) {
    ClipLineStats one;
    const Segment seg{{r.uniform(-20, 30), r.uniform(-20, 30)},
                      {r.uniform(-20, 30), r.uniform(-20, 30)}};
    ASSERT_TRUE(clip_line_liang_barsky(seg, w, &one).ok());
    EXPECT_LE(one.divisions, 4u);
    ClipLineStats two;
    ASSERT_TRUE(clip_line_cohen_sutherland(seg, w, &two).ok());
    EXPECT_EQ(two.divisions, two.splits);
    EXPECT_LE(two.splits, 4u);
  }
}

}  // namespace
}  // namespace rastrum::geometry
