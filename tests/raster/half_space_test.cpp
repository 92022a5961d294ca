// The half-space rasterizer against the scanline algorithm (fast and exact paths) and
// against a brute-force rational oracle: same spans, span for span, for thousands of
// seeded random polygons, near-degenerate and extreme coordinates, edge pieces with
// their own supports, several contours, self-intersections and tilings.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "raster/polygon_oracle.hpp"
#include "rastrum/raster/polygon.hpp"

namespace rastrum::raster {
namespace {

using oracle::Mask;
using oracle::Polygon;

// Random numbers from the raw generator only, so every platform draws the same inputs.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : r_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * double(r_() >> 11) * 0x1p-53; }
  int integer(int lo, int hi) { return lo + int(r_() % std::uint64_t(hi - lo + 1)); }
  bool chance(int percent) { return integer(0, 99) < percent; }

 private:
  std::mt19937_64 r_;
};

PolygonOptions options(FillRule rule, PolygonAlgorithm algorithm, bool exact_only = false) {
  PolygonOptions o;
  o.rule = rule;
  o.algorithm = algorithm;
  o.exact_only = exact_only;
  return o;
}

// Collects the spans and checks the output contract on the way: inside the clip,
// non-empty, rows bottom to top, left to right, maximal.
struct SpanCollector {
  PixelRect clip;
  std::vector<Span> spans;
  void operator()(Span s) {
    EXPECT_GE(s.y, clip.ymin);
    EXPECT_LE(s.y, clip.ymax);
    EXPECT_GE(s.x0, clip.xmin);
    EXPECT_LE(s.x1, clip.xmax + 1);
    EXPECT_LT(s.x0, s.x1);
    if (!spans.empty()) {
      const Span& last = spans.back();
      EXPECT_GE(s.y, last.y);
      if (s.y == last.y) {
        EXPECT_GT(s.x0, last.x1);  // disjoint and not touching
      }
    }
    spans.push_back(s);
  }
};

std::vector<Span> scan(const Polygon& contours, PixelRect clip, const PolygonOptions& o,
                       ScanStats* stats = nullptr) {
  std::vector<Contour> views(contours.begin(), contours.end());
  SpanCollector out{clip, {}};
  const Status s = scan_polygon(
      views, clip, o, [&out](Span span) { out(span); }, stats);
  EXPECT_TRUE(s.ok()) << s.message();
  return out.spans;
}

std::vector<Span> scan(const std::vector<EdgePiece>& pieces, PixelRect clip,
                       const PolygonOptions& o, ScanStats* stats = nullptr) {
  SpanCollector out{clip, {}};
  const Status s = scan_edges(
      pieces, clip, o, [&out](Span span) { out(span); }, stats);
  EXPECT_TRUE(s.ok()) << s.message();
  return out.spans;
}

std::string describe(const Polygon& contours) {
  std::ostringstream s;
  s.precision(17);
  for (const auto& c : contours) {
    s << "[";
    for (Point2d p : c)
      s << "(" << p.x << "," << p.y << ") ";
    s << "] ";
  }
  return s.str();
}

enum class Kind {
  integer,       // vertices on sample points: crossings exactly on pixels
  half_integer,  // crossings exactly halfway
  arbitrary,     // generic doubles
  ulps,          // a few ulps or 1e-12 off the grid lines
  collinear,     // runs of collinear vertices and edges through each other
  horizontal,    // many horizontal edges, some on rows
  spikes,        // zero-area spikes: out to a point and back along the same edge
  huge,          // some vertices at 1e9, 1e15 or 1e300
  tiny,          // coordinates near 1e-300 (subnormal products) and tiny offsets
};

Point2d random_point(Rng& rng, Kind kind, double lo, double hi) {
  double x = rng.uniform(lo, hi), y = rng.uniform(lo, hi);
  switch (kind) {
    case Kind::integer:
      return {std::round(x), std::round(y)};
    case Kind::half_integer:
      return {std::round(2 * x) / 2, std::round(2 * y) / 2};
    case Kind::ulps: {
      x = std::round(x), y = std::round(y);
      const int steps = rng.integer(-3, 3);
      for (int k = 0; k < std::abs(steps); ++k)
        x = std::nextafter(x, steps > 0 ? 1e300 : -1e300);
      if (rng.chance(30)) y = std::nextafter(y, rng.chance(50) ? 1e300 : -1e300);
      if (rng.chance(20)) x += 1e-12 * rng.integer(-2, 2);
      return {x, y};
    }
    case Kind::huge:
      if (rng.chance(25)) {
        const double scale =
            std::array<double, 3>{1e9, 1e15, 1e300}[std::size_t(rng.integer(0, 2))];
        return {rng.chance(50) ? scale : -scale, y * (rng.chance(50) ? 1.0 : scale / 1e3)};
      }
      return {x, y};
    case Kind::tiny:
      if (rng.chance(40)) return {rng.uniform(-1, 1) * 1e-300, rng.uniform(-1, 1) * 1e-300};
      if (rng.chance(30)) return {std::round(x) + rng.uniform(-1, 1) * 1e-15, std::round(y)};
      return {x, y};
    default:
      return {x, y};
  }
}

std::vector<Point2d> random_contour(Rng& rng, Kind kind, int n, double lo, double hi) {
  std::vector<Point2d> p;
  while (int(p.size()) < n) {
    switch (kind) {
      case Kind::collinear: {
        // A run of points on one line, some beyond its ends (edges that fold back).
        const Point2d a = random_point(rng, Kind::half_integer, lo, hi);
        const Point2d b = random_point(rng, Kind::half_integer, lo, hi);
        const int run = rng.integer(2, 4);
        for (int k = 0; k < run; ++k) {
          const double t = rng.integer(-2, 6) / 4.0;
          p.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
        }
        break;
      }
      case Kind::horizontal: {
        Point2d a = random_point(rng, rng.chance(50) ? Kind::integer : Kind::arbitrary, lo, hi);
        p.push_back(a);
        p.push_back({rng.uniform(lo, hi), a.y});
        break;
      }
      case Kind::spikes: {
        const Point2d a = random_point(rng, Kind::arbitrary, lo, hi);
        p.push_back(a);
        if (rng.chance(50)) {
          p.push_back(random_point(rng, rng.chance(50) ? Kind::integer : Kind::arbitrary, lo, hi));
          p.push_back(a);
        }
        break;
      }
      default:
        p.push_back(random_point(rng, kind, lo, hi));
    }
  }
  p.resize(std::size_t(n));
  return p;
}

const Kind kAllKinds[] = {Kind::integer, Kind::half_integer, Kind::arbitrary,
                          Kind::ulps,    Kind::collinear,    Kind::horizontal,
                          Kind::spikes,  Kind::huge,         Kind::tiny};

class HalfSpaceRandom : public ::testing::TestWithParam<Kind> {};

TEST_P(HalfSpaceRandom, SameSpansAsScanlineAndTheOracle) {
  Rng rng(1000 + std::uint64_t(GetParam()));
  const PixelRect clips[] = {{0, 0, 23, 19}, {-5, 3, 9, 30}, {7, -4, 7, 25}, {-2, 10, 30, 10}};
  for (int t = 0; t < 300; ++t) {
    const Polygon poly{random_contour(rng, GetParam(), rng.integer(3, 40), -4, 27)};
    const PixelRect clip = clips[t % 4];
    for (FillRule rule : {FillRule::even_odd, FillRule::nonzero}) {
      const std::vector<Span> hs = scan(poly, clip, options(rule, PolygonAlgorithm::half_space));
      const std::vector<Span> sl = scan(poly, clip, options(rule, PolygonAlgorithm::scanline));
      ASSERT_EQ(hs, sl) << describe(poly);
      ASSERT_EQ(hs, scan(poly, clip, options(rule, PolygonAlgorithm::scanline, true)))
          << describe(poly);
      if (t % 3 == 0) {
        ASSERT_EQ(hs, scan(poly, clip, options(rule, PolygonAlgorithm::half_space, true)))
            << describe(poly);
      }
      ASSERT_EQ(oracle::mask_of_spans(hs, clip), oracle::mask_of(poly, clip, rule))
          << describe(poly);
    }
  }
}

TEST_P(HalfSpaceRandom, SameSpansAsScanlineOnLargerCanvases) {
  // Many tiles and bands, polygons inside and across the clip.
  Rng rng(2000 + std::uint64_t(GetParam()));
  const PixelRect clips[] = {{0, 0, 199, 149}, {-37, 11, 100, 211}};
  for (int t = 0; t < 60; ++t) {
    const Polygon poly{random_contour(rng, GetParam(), rng.integer(3, 40), -30, 230)};
    const PixelRect clip = clips[t % 2];
    for (FillRule rule : {FillRule::even_odd, FillRule::nonzero}) {
      ASSERT_EQ(scan(poly, clip, options(rule, PolygonAlgorithm::half_space)),
                scan(poly, clip, options(rule, PolygonAlgorithm::scanline)))
          << describe(poly);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Coordinates, HalfSpaceRandom, ::testing::ValuesIn(kAllKinds));

TEST(HalfSpace, EdgePiecesWithTheirOwnSupports) {
  // Every edge split at a rounded point: the pieces' end points are off the supporting
  // segment by a rounding error, the crossings come from the segment.
  Rng rng(7);
  const PixelRect clip{-3, -2, 25, 22};
  for (int t = 0; t < 600; ++t) {
    const Kind kind = kAllKinds[std::size_t(t) % std::size(kAllKinds)];
    const std::vector<Point2d> c = random_contour(rng, kind, rng.integer(3, 20), -5, 28);
    std::vector<EdgePiece> pieces;
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Point2d a = c[k], b = c[(k + 1) % c.size()];
      Point2d from = a;
      for (int cut = rng.integer(0, 3); cut > 0; --cut) {
        const double s = rng.uniform(0, 1);
        Point2d p{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)};
        if (rng.chance(30)) p = {std::round(p.x * 4) / 4, std::round(p.y * 4) / 4};
        if (rng.chance(50)) p.y = std::round(p.y);      // a piece ending on a row
        if ((a.y == b.y) != (from.y == p.y)) continue;  // sloped pieces need sloped supports
        pieces.push_back({from, p, a, b});
        from = p;
      }
      if ((a.y == b.y) != (from.y == b.y)) {
        pieces.back().to = b;  // rejoin without a sloped piece on a horizontal support
      } else {
        pieces.push_back({from, b, a, b});
      }
    }
    for (FillRule rule : {FillRule::even_odd, FillRule::nonzero}) {
      const std::vector<Span> hs = scan(pieces, clip, options(rule, PolygonAlgorithm::half_space));
      ASSERT_EQ(hs, scan(pieces, clip, options(rule, PolygonAlgorithm::scanline))) << t;
      ASSERT_EQ(hs, scan(pieces, clip, options(rule, PolygonAlgorithm::scanline, true))) << t;
      ASSERT_EQ(oracle::mask_of_spans(hs, clip), oracle::mask_of(pieces, clip, rule)) << t;
    }
  }
}

TEST(HalfSpace, SeveralContoursHolesAndOverlaps) {
  Rng rng(11);
  const PixelRect clip{-4, -4, 35, 35};
  for (int t = 0; t < 300; ++t) {
    Polygon contours;
    for (int k = rng.integer(2, 4); k > 0; --k) {
      contours.push_back(random_contour(rng, kAllKinds[std::size_t(rng.integer(0, 8))],
                                        rng.integer(3, 12), -6, 38));
    }
    for (FillRule rule : {FillRule::even_odd, FillRule::nonzero}) {
      const std::vector<Span> hs =
          scan(contours, clip, options(rule, PolygonAlgorithm::half_space));
      ASSERT_EQ(hs, scan(contours, clip, options(rule, PolygonAlgorithm::scanline)))
          << describe(contours);
      ASSERT_EQ(oracle::mask_of_spans(hs, clip), oracle::mask_of(contours, clip, rule))
          << describe(contours);
    }
  }
}

std::vector<Point2d> star(int points, int step, Point2d centre, double radius) {
  std::vector<Point2d> s;
  for (int k = 0; k < points; ++k) {
    const double a = M_PI / 2 + k * step * 2 * M_PI / points;
    s.push_back({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)});
  }
  return s;
}

TEST(HalfSpace, SelfIntersectingStarsWindTwiceAndMore) {
  // {5/2} winds twice around its centre (a hole under even-odd), {7/3} three times
  // (filled under both rules), and two copies of a square wind twice.
  const PixelRect clip{0, 0, 63, 63};
  const Polygon pentagram{star(5, 2, {31.3, 30.7}, 29)};
  const Polygon heptagram{star(7, 3, {31.3, 30.7}, 29)};
  const std::vector<Point2d> square{{10, 10}, {50, 10}, {50, 50}, {10, 50}};
  const Polygon doubled{square, square};
  auto at = [&](const Polygon& p, FillRule rule, int i, int j) {
    return oracle::mask_of_spans(scan(p, clip, options(rule, PolygonAlgorithm::half_space)),
                                 clip)[std::size_t(j)][std::size_t(i)];
  };
  EXPECT_EQ(at(pentagram, FillRule::even_odd, 31, 31), 0);
  EXPECT_EQ(at(pentagram, FillRule::nonzero, 31, 31), 1);
  EXPECT_EQ(at(heptagram, FillRule::even_odd, 31, 31), 1);
  EXPECT_EQ(at(heptagram, FillRule::nonzero, 31, 31), 1);
  EXPECT_EQ(at(doubled, FillRule::even_odd, 30, 30), 0);
  EXPECT_EQ(at(doubled, FillRule::nonzero, 30, 30), 1);
  for (const Polygon* p : {&pentagram, &heptagram, &doubled})
    for (FillRule rule : {FillRule::even_odd, FillRule::nonzero}) {
      const std::vector<Span> hs = scan(*p, clip, options(rule, PolygonAlgorithm::half_space));
      EXPECT_EQ(hs, scan(*p, clip, options(rule, PolygonAlgorithm::scanline)));
      EXPECT_EQ(oracle::mask_of_spans(hs, clip), oracle::mask_of(*p, clip, rule));
    }
}

TEST(HalfSpace, GridOfSharedEdgesCoversEveryPixelOnce) {
  // Jittered quadrilaterals sharing their edges, half of them clockwise: every pixel of
  // the covered square is filled exactly once.
  Rng rng(13);
  const int n = 12;
  const double cell = 5.0, x0 = 2.25, y0 = 3.5;
  std::vector<std::vector<Point2d>> grid(n + 1, std::vector<Point2d>(n + 1));
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b) {
      const bool border_x = a == 0 || a == n, border_y = b == 0 || b == n;
      Point2d p{x0 + a * cell, y0 + b * cell};
      if (!border_x) p.x += rng.chance(30) ? std::round(rng.uniform(-1, 1)) : rng.uniform(-1, 1);
      if (!border_y) p.y += rng.chance(30) ? std::round(rng.uniform(-1, 1)) : rng.uniform(-1, 1);
      grid[std::size_t(a)][std::size_t(b)] = p;
    }
  const PixelRect clip{0, 0, 69, 69};
  Mask hits(70, std::vector<int>(70, 0));
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const auto ua = std::size_t(a), ub = std::size_t(b);
      std::vector<Point2d> quad{grid[ua][ub], grid[ua + 1][ub], grid[ua + 1][ub + 1],
                                grid[ua][ub + 1]};
      if ((a + b) % 2) std::reverse(quad.begin(), quad.end());
      const FillRule rule = (a * n + b) % 3 ? FillRule::even_odd : FillRule::nonzero;
      for (const Span& s : scan(Polygon{quad}, clip, options(rule, PolygonAlgorithm::half_space)))
        for (int i = s.x0; i < s.x1; ++i)
          ++hits[std::size_t(s.y)][std::size_t(i)];
    }
  for (int j = 0; j < 70; ++j)
    for (int i = 0; i < 70; ++i) {
      // [2.25, 62.25) x [3.5, 63.5) holds the samples i in 3..62, j in 4..63.
      const bool inside = i >= 3 && i <= 62 && j >= 4 && j <= 63;
      ASSERT_EQ(hits[std::size_t(j)][std::size_t(i)], inside ? 1 : 0) << i << "," << j;
    }
}

TEST(HalfSpace, FanOfSignedTrianglesAddsUpToThePolygon) {
  // Stencil then cover: the winding counts of the fan triangles (anchor, v_k, v_k+1) of
  // any polygon add up to the polygon's own count, pixel for pixel.
  Rng rng(17);
  const PixelRect clip{0, 0, 39, 39};
  for (int t = 0; t < 100; ++t) {
    const Kind kind = kAllKinds[std::size_t(t) % 4];
    const std::vector<Point2d> c = random_contour(rng, kind, rng.integer(3, 15), -3, 42);
    const Point2d anchor = random_point(rng, kind, 0, 39);
    Polygon fan;
    for (std::size_t k = 0; k < c.size(); ++k)
      fan.push_back({anchor, c[k], c[(k + 1) % c.size()]});
    for (FillRule rule : {FillRule::even_odd, FillRule::nonzero}) {
      ASSERT_EQ(scan(fan, clip, options(rule, PolygonAlgorithm::half_space)),
                scan(Polygon{c}, clip, options(rule, PolygonAlgorithm::half_space)))
          << describe({c});
    }
  }
}

TEST(HalfSpace, WideClipsAndFlatEdges) {
  // Clips up to the +-2^30 limit with slivers and flat edges that sweep millions of
  // columns in a row or a band, and polygons wider than one window of tiles.
  Rng rng(19);
  const std::int64_t big = (std::int64_t(1) << 30) - 1;
  const PixelRect clips[] = {{-big, -50, big, 50}, {-20000, 0, 20000, 40}, {0, 0, 12999, 63}};
  for (int t = 0; t < 90; ++t) {
    const PixelRect clip = clips[t % 3];
    const double w = double(clip.xmax - clip.xmin) * 1.1, h = double(clip.ymax - clip.ymin);
    std::vector<Point2d> c;
    for (int k = rng.integer(3, 12); k > 0; --k) {
      Point2d p{double(clip.xmin) + rng.uniform(-0.05, 1) * w,
                double(clip.ymin) + rng.uniform(-0.2, 1.2) * h};
      if (rng.chance(50)) p = {std::round(p.x), std::round(p.y)};
      c.push_back(p);
    }
    for (FillRule rule : {FillRule::even_odd, FillRule::nonzero}) {
      const std::vector<Span> hs =
          scan(Polygon{c}, clip, options(rule, PolygonAlgorithm::half_space));
      ASSERT_EQ(hs, scan(Polygon{c}, clip, options(rule, PolygonAlgorithm::scanline)))
          << describe({c});
    }
  }
}

TEST(HalfSpace, HugeClipSmallPolygonAndPolygonCoveringTheClip) {
  // (The scanline path's edge table holds one entry per clip row, so the clip is only
  // as tall as that stays cheap.)
  const std::int64_t big = (std::int64_t(1) << 30) - 1;
  const PixelRect clip{-big, -100000, big, 100000};
  const Polygon tri{{{-2.5, 1}, {10, 3.25}, {1, 12}}};
  ScanStats stats;
  EXPECT_EQ(scan(tri, {-big, -big, big, big},
                 options(FillRule::nonzero, PolygonAlgorithm::half_space), &stats),
            scan(tri, clip, options(FillRule::nonzero, PolygonAlgorithm::half_space)));
  EXPECT_LT(stats.crossings, 2000u);  // the work is the polygon's, not the clip's
  for (FillRule rule : {FillRule::even_odd, FillRule::nonzero}) {
    EXPECT_EQ(scan(tri, clip, options(rule, PolygonAlgorithm::half_space)),
              scan(tri, clip, options(rule, PolygonAlgorithm::scanline)));
  }
  // Enormous coordinates cover a small canvas completely.
  const PixelRect small{0, 0, 9, 9};
  const Polygon cover{{{-1e300, -1e300}, {1e300, -1e300}, {0, 1e300}}};
  std::vector<Span> full;
  for (int j = 0; j < 10; ++j)
    full.push_back({j, 0, 10});
  EXPECT_EQ(scan(cover, small, options(FillRule::nonzero, PolygonAlgorithm::half_space)), full);
  const Polygon off{{{-50, -50}, {-40, -50}, {-45, -40}}};
  EXPECT_TRUE(scan(off, small, options(FillRule::nonzero, PolygonAlgorithm::half_space)).empty());
  const Polygon flat{{{1, 1}, {5, 5}, {8, 8}}};
  EXPECT_TRUE(scan(flat, small, options(FillRule::nonzero, PolygonAlgorithm::half_space)).empty());
}

TEST(HalfSpace, DoNotDrawTheTopAndRight) {
  const Polygon sq{{{2, 1}, {6, 1}, {6, 4}, {2, 4}}};
  const std::vector<Span> want{{1, 2, 6}, {2, 2, 6}, {3, 2, 6}};
  EXPECT_EQ(scan(sq, {0, 0, 9, 9}, options(FillRule::even_odd, PolygonAlgorithm::half_space)),
            want);
}

TEST(HalfSpace, FillsTheSameImagesAsScanline) {
  Rng rng(23);
  auto a = Image::create(45, 29), b = Image::create(45, 29);
  ASSERT_TRUE(a.ok() && b.ok());
  for (int t = 0; t < 200; ++t) {
    const std::vector<Point2d> c =
        random_contour(rng, kAllKinds[std::size_t(t) % 9], rng.integer(3, 20), -8, 50);
    const FillRule rule = t % 2 ? FillRule::even_odd : FillRule::nonzero;
    const Rgba8 color = t % 3 ? Rgba8{250, 40, 90, 255} : Rgba8{250, 40, 90, 100};
    a->clear({1, 2, 3, 255});
    b->clear({1, 2, 3, 255});
    ASSERT_TRUE(fill_polygon(*a, c, color, options(rule, PolygonAlgorithm::half_space)).ok());
    ASSERT_TRUE(fill_polygon(*b, c, color, options(rule, PolygonAlgorithm::scanline)).ok());
    ASSERT_TRUE(*a == *b) << describe({c});
    const std::vector<EdgePiece> pieces = oracle::pieces_of({c});
    a->clear({1, 2, 3, 255});
    ASSERT_TRUE(fill_edges(*a, pieces, color, options(rule, PolygonAlgorithm::half_space)).ok());
    ASSERT_TRUE(*a == *b) << describe({c});
  }
}

TEST(HalfSpace, StatisticsCountEvaluationsAndExactDecisions) {
  // Generic coordinates almost never need the exact predicate; integer ones do (edges
  // through sample points), settled without rationals.
  Rng rng(29);
  const PixelRect clip{0, 0, 127, 127};
  ScanStats generic, grid;
  for (int t = 0; t < 20; ++t) {
    const Polygon g{random_contour(rng, Kind::arbitrary, 30, -5, 133)};
    const Polygon i{random_contour(rng, Kind::integer, 30, -5, 133)};
    scan(g, clip, options(FillRule::nonzero, PolygonAlgorithm::half_space), &generic);
    scan(i, clip, options(FillRule::nonzero, PolygonAlgorithm::half_space), &grid);
  }
  EXPECT_GT(generic.crossings, 100000u);
  EXPECT_LT(generic.exact_calls * 1000, generic.crossings);
  EXPECT_GT(grid.exact_calls, 0u);
  EXPECT_EQ(grid.rational_calls, 0u);
  // The reference path decides everything exactly.
  ScanStats reference;
  scan(Polygon{random_contour(rng, Kind::arbitrary, 10, 0, 127)}, clip,
       options(FillRule::nonzero, PolygonAlgorithm::half_space, true), &reference);
  EXPECT_GT(reference.exact_calls, reference.crossings);
}

TEST(HalfSpace, InvalidInputIsRefused) {
  const PixelRect clip{0, 0, 9, 9};
  const PolygonOptions o = options(FillRule::even_odd, PolygonAlgorithm::half_space);
  std::vector<Point2d> bad{{0, 0}, {1, std::nan("")}, {2, 0}};
  std::vector<Contour> views{bad};
  EXPECT_FALSE(scan_polygon(views, clip, o, [](Span) {}).ok());
  std::vector<EdgePiece> flat_support{{{0, 0}, {1, 5}, {0, 0}, {1, 0}}};
  EXPECT_FALSE(scan_edges(flat_support, clip, o, [](Span) {}).ok());
  EXPECT_FALSE(
      scan_edges(std::span<const EdgePiece>(), {0, 0, std::int64_t(1) << 31, 5}, o, [](Span) {
      }).ok());
}

}  // namespace
}  // namespace rastrum::raster
