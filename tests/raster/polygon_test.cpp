// Polygons against a brute-force point-sampling oracle in exact rational arithmetic: for
// every pixel, count the edges that cross its scanline at or left of it, exactly as the
// scene format defines the pixel set.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "rastrum/raster/polygon.hpp"

namespace rastrum::raster {
namespace {

using Mask = std::vector<std::vector<int>>;  // [j][i], 1 inside

Mask oracle(const std::vector<std::vector<Point2d>>& contours, PixelRect clip, FillRule rule) {
  const int w = int(clip.xmax - clip.xmin + 1), h = int(clip.ymax - clip.ymin + 1);
  Mask m(std::size_t(h), std::vector<int>(std::size_t(w), 0));
  struct E {
    mpq_class xl, yl, xh, yh;
    int dir;
    double ylo, yhi;
  };
  std::vector<E> edges;
  for (const auto& c : contours)
    for (std::size_t k = 0; k < c.size(); ++k) {
      Point2d a = c[k], b = c[(k + 1) % c.size()];
      if (a.y == b.y) continue;
      int dir = a.y < b.y ? 1 : -1;
      if (b.y < a.y) std::swap(a, b);
      edges.push_back(
          {mpq_class(a.x), mpq_class(a.y), mpq_class(b.x), mpq_class(b.y), dir, a.y, b.y});
    }
  for (int jj = 0; jj < h; ++jj) {
    const double j = double(clip.ymin + jj);
    for (int ii = 0; ii < w; ++ii) {
      const mpq_class i(double(clip.xmin + ii));
      int count = 0, winding = 0;
      for (const E& e : edges) {
        if (!(e.ylo <= j && j < e.yhi)) continue;
        // Crossing x <= i  <=>  (i - xl)(yh - yl) >= (j - yl)(xh - xl).
        if ((i - e.xl) * (e.yh - e.yl) >= (mpq_class(j) - e.yl) * (e.xh - e.xl)) {
          ++count;
          winding += e.dir;
        }
      }
      m[std::size_t(jj)][std::size_t(ii)] = rule == FillRule::even_odd ? (count & 1) : winding != 0;
    }
  }
  return m;
}

Mask scan_mask(const std::vector<std::vector<Point2d>>& contours, PixelRect clip,
               PolygonOptions options, ScanStats* stats = nullptr) {
  const int w = int(clip.xmax - clip.xmin + 1), h = int(clip.ymax - clip.ymin + 1);
  Mask m(std::size_t(h), std::vector<int>(std::size_t(w), 0));
  std::vector<Contour> views(contours.begin(), contours.end());
  int last_row = std::numeric_limits<int>::min(), last_end = 0;
  Status s = scan_polygon(
      views, clip, options,
      [&](Span sp) {
        EXPECT_GE(sp.y, clip.ymin);
        EXPECT_LE(sp.y, clip.ymax);
        EXPECT_GE(sp.x0, clip.xmin);
        EXPECT_LE(sp.x1, clip.xmax + 1);
        EXPECT_LT(sp.x0, sp.x1);
        // Rows bottom to top, disjoint spans left to right.
        EXPECT_GE(sp.y, last_row);
        if (sp.y == last_row) {
          EXPECT_GT(sp.x0, last_end);  // maximal spans: never touching
        }
        last_row = sp.y, last_end = sp.x1;
        for (int i = sp.x0; i < sp.x1; ++i)
          m[std::size_t(sp.y - clip.ymin)][std::size_t(i - clip.xmin)] += 1;
      },
      stats);
  EXPECT_TRUE(s.ok()) << s.message();
  return m;
}

enum class Kind { integer, half_integer, arbitrary, near_integer, huge };

std::vector<Point2d> random_polygon(std::mt19937_64& rng, Kind kind, int n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  std::uniform_int_distribution<int> tiny(-3, 3);
  std::vector<Point2d> p{std::size_t(n), Point2d{}};
  for (auto& v : p) {
    double x = u(rng), y = u(rng);
    switch (kind) {
      case Kind::integer:
        x = std::round(x), y = std::round(y);
        break;
      case Kind::half_integer:
        x = std::round(2 * x) / 2, y = std::round(2 * y) / 2;
        break;
      case Kind::arbitrary:
        break;
      case Kind::near_integer:
        // A few ulps or 1e-12 from a sample point: the crossings land a hair from pixels.
        x = std::round(x) + tiny(rng) * 1e-12, y = std::round(y);
        if (tiny(rng) > 0) x = std::nextafter(std::round(x), 1e9);
        break;
      case Kind::huge:
        if (tiny(rng) == 0) x = x > 0 ? 1e300 : -1e17, y *= 1e3;
        break;
    }
    v = {x, y};
  }
  return p;
}

void expect_same(const Mask& got, const Mask& want, const std::vector<Point2d>& poly,
                 const char* what) {
  for (std::size_t j = 0; j < want.size(); ++j)
    for (std::size_t i = 0; i < want[j].size(); ++i)
      if (got[j][i] != want[j][i]) {
        std::ostringstream s;
        s.precision(17);
        for (auto p : poly)
          s << "(" << p.x << "," << p.y << ") ";
        FAIL() << what << " pixel (" << i << "," << j << ") got " << got[j][i] << " want "
               << want[j][i] << " polygon " << s.str();
      }
}

class PolygonOracle : public ::testing::TestWithParam<Kind> {};

TEST_P(PolygonOracle, MatchesBruteForceUnderBothRules) {
  std::mt19937_64 rng(100 + int(GetParam()));
  std::uniform_int_distribution<int> vertices(3, 9);
  const PixelRect clip{0, 0, 19, 19};
  for (int t = 0; t < 700; ++t) {
    auto poly = random_polygon(rng, GetParam(), vertices(rng), -3, 23);
    for (FillRule rule : {FillRule::even_odd, FillRule::nonzero}) {
      Mask want = oracle({poly}, clip, rule);
      expect_same(scan_mask({poly}, clip, {rule, false}), want, poly, "fast");
      if (t % 4 == 0) expect_same(scan_mask({poly}, clip, {rule, true}), want, poly, "exact");
      if (HasFatalFailure()) return;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Coordinates, PolygonOracle,
                         ::testing::Values(Kind::integer, Kind::half_integer, Kind::arbitrary,
                                           Kind::near_integer, Kind::huge));

TEST(Polygon, PolygonsInsideTheClipMatchBruteForce) {
  // Vertices at least half a pixel inside the clip take the unclamped span path.
  std::mt19937_64 rng(29);
  const PixelRect clip{0, 0, 23, 23};
  for (int t = 0; t < 600; ++t) {
    auto poly = random_polygon(rng, Kind(t % 4), 3 + t % 7, -0.5, 23.5);
    for (FillRule rule : {FillRule::even_odd, FillRule::nonzero}) {
      expect_same(scan_mask({poly}, clip, {rule, false}), oracle({poly}, clip, rule), poly,
                  "inside");
      if (HasFatalFailure()) return;
    }
  }
}

TEST(Polygon, SeveralContoursAndClipOffset) {
  std::mt19937_64 rng(31);
  const PixelRect clip{-7, 3, 12, 17};
  for (int t = 0; t < 300; ++t) {
    std::vector<std::vector<Point2d>> contours{random_polygon(rng, Kind::arbitrary, 5, -10, 20),
                                               random_polygon(rng, Kind::half_integer, 4, -10, 20)};
    for (FillRule rule : {FillRule::even_odd, FillRule::nonzero}) {
      expect_same(scan_mask(contours, clip, {rule, false}), oracle(contours, clip, rule),
                  contours[0], "multi");
      if (HasFatalFailure()) return;
    }
  }
}

TEST(Polygon, FastPathMatchesExactPathOnLargePolygons) {
  std::mt19937_64 rng(37);
  const PixelRect clip{0, 0, 255, 255};
  ScanStats stats;
  for (int t = 0; t < 40; ++t) {
    auto poly = random_polygon(rng, t % 2 ? Kind::arbitrary : Kind::integer, 60, -20, 280);
    for (FillRule rule : {FillRule::even_odd, FillRule::nonzero}) {
      Mask fast = scan_mask({poly}, clip, {rule, false}, &stats);
      Mask exact = scan_mask({poly}, clip, {rule, true});
      ASSERT_EQ(fast, exact);
      // The span lists too, not only the pixels.
      std::vector<Contour> views{poly};
      std::vector<Span> fast_spans, exact_spans;
      ASSERT_TRUE(
          scan_polygon(views, clip, {rule, false}, [&](Span s) { fast_spans.push_back(s); }).ok());
      ASSERT_TRUE(
          scan_polygon(views, clip, {rule, true}, [&](Span s) { exact_spans.push_back(s); }).ok());
      ASSERT_EQ(fast_spans, exact_spans);
    }
  }
  // For these inputs the fast path rarely needs rationals.
  EXPECT_LT(stats.rational_calls * 1000, stats.crossings);
}

TEST(Polygon, DoNotDrawTheTopAndRight) {
  // The square [2, 6] x [1, 4] covers i in 2..5 and j in 1..3.
  std::vector<Point2d> sq{{2, 1}, {6, 1}, {6, 4}, {2, 4}};
  Mask m = scan_mask({sq}, {0, 0, 9, 9}, {});
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i)
      EXPECT_EQ(m[j][i], (i >= 2 && i <= 5 && j >= 1 && j <= 3) ? 1 : 0) << i << "," << j;
}

TEST(Polygon, SelfIntersectingStarDiffersBetweenRules) {
  // A pentagram: the centre pentagon is a hole under even-odd and filled under nonzero.
  std::vector<Point2d> star;
  for (int k = 0; k < 5; ++k) {
    double a = M_PI / 2 + k * 4 * M_PI / 5;
    star.push_back({20 + 18 * std::cos(a), 20 + 18 * std::sin(a)});
  }
  Mask eo = scan_mask({star}, {0, 0, 39, 39}, {FillRule::even_odd});
  Mask nz = scan_mask({star}, {0, 0, 39, 39}, {FillRule::nonzero});
  EXPECT_EQ(eo[20][20], 0);
  EXPECT_EQ(nz[20][20], 1);
  EXPECT_EQ(eo[35][20], 1);
  EXPECT_EQ(nz[35][20], 1);
}

TEST(Polygon, JitteredTriangulatedSquareCoversEachPixelOnce) {
  // A 64 x 64 square split into a jittered grid of triangles (alternating diagonals and
  // orientations; small enough jitter keeps every cell convex): every pixel of the square
  // is filled exactly once, none outside.
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  const int n = 16;
  const double cell = 4.0, x0 = 3.25, y0 = 2.75;
  std::vector<std::vector<Point2d>> grid(n + 1, std::vector<Point2d>(n + 1));
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b) {
      bool border_x = a == 0 || a == n, border_y = b == 0 || b == n;
      grid[a][b] = {x0 + a * cell + (border_x ? 0 : jitter(rng) * cell),
                    y0 + b * cell + (border_y ? 0 : jitter(rng) * cell)};
    }
  const PixelRect clip{0, 0, 71, 71};
  Mask hits(72, std::vector<int>(72, 0));
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      Point2d p = grid[a][b], q = grid[a + 1][b], r = grid[a + 1][b + 1], s = grid[a][b + 1];
      std::vector<std::vector<Point2d>> tris =
          (a + b) % 2 ? std::vector<std::vector<Point2d>>{{p, q, r}, {p, r, s}}
                      : std::vector<std::vector<Point2d>>{{p, q, s}, {s, r, q}};  // mixed turns
      for (auto& tri : tris) {
        Mask m = scan_mask({tri}, clip, {FillRule::even_odd});
        for (int j = 0; j < 72; ++j)
          for (int i = 0; i < 72; ++i)
            hits[j][i] += m[j][i];
      }
    }
  for (int j = 0; j < 72; ++j)
    for (int i = 0; i < 72; ++i) {
      // The square [3.25, 67.25) x [2.75, 66.75) holds the samples i in 4..67, j in 3..66.
      bool inside = i >= 4 && i <= 67 && j >= 3 && j <= 66;
      ASSERT_EQ(hits[j][i], inside ? 1 : 0) << i << "," << j;
    }
}

TEST(Polygon, FillMatchesSpansForRandomPolygons) {
  // The image writers (an opaque one that writes a span's first pixel without a branch,
  // and the blending one) against the span list, inside and across the canvas edges.
  std::mt19937_64 rng(43);
  auto image = Image::create(33, 21);
  ASSERT_TRUE(image.ok());
  for (int t = 0; t < 400; ++t) {
    auto poly = random_polygon(rng, Kind(t % 4), 3 + t % 9, t % 2 ? -0.5 : -6, t % 2 ? 20.5 : 40);
    const FillRule rule = t % 3 ? FillRule::even_odd : FillRule::nonzero;
    const Rgba8 background{1, 2, 3, 255};
    image->clear(background);
    const Rgba8 color = t % 5 ? Rgba8{250, 40, 90, 255} : Rgba8{250, 40, 90, 100};
    ASSERT_TRUE(fill_polygon(*image, poly, color, {rule}).ok());
    Mask m = scan_mask({poly}, image->bounds(), {rule});
    for (int j = 0; j < 21; ++j)
      for (int i = 0; i < 33; ++i)
        ASSERT_EQ(image->at(i, j), m[j][i] ? blend_over(color, background) : background)
            << i << "," << j << " polygon " << t;
  }
}

TEST(Polygon, DegenerateAndInvalidInput) {
  const PixelRect clip{0, 0, 9, 9};
  // Zero area: collinear points and a repeated point fill nothing.
  EXPECT_EQ(scan_mask({{{1, 1}, {5, 5}, {8, 8}}}, clip, {}), Mask(10, std::vector<int>(10, 0)));
  EXPECT_EQ(scan_mask({{{1, 1}, {1, 1}, {1, 1}}}, clip, {}), Mask(10, std::vector<int>(10, 0)));
  // Entirely off canvas, and one covering it with enormous coordinates.
  EXPECT_EQ(scan_mask({{{-50, -50}, {-40, -50}, {-45, -40}}}, clip, {}),
            Mask(10, std::vector<int>(10, 0)));
  EXPECT_EQ(scan_mask({{{-1e300, -1e300}, {1e300, -1e300}, {0, 1e300}}}, clip, {}),
            Mask(10, std::vector<int>(10, 1)));
  std::vector<Point2d> bad{{0, 0}, {1, std::nan("")}, {2, 0}};
  std::vector<Contour> views{bad};
  EXPECT_FALSE(scan_polygon(views, clip, {}, [](Span) {}).ok());
  std::vector<Point2d> two{{0, 0}, {1, 1}};
  views = {two};
  EXPECT_FALSE(scan_polygon(views, clip, {}, [](Span) {}).ok());
  std::vector<Point2d> inf{{0, 0}, {INFINITY, 1}, {2, 0}};
  views = {inf};
  EXPECT_FALSE(scan_polygon(views, clip, {}, [](Span) {}).ok());
}

TEST(Polygon, FillMatchesSpansAndBlends) {
  auto image = Image::create(40, 30, {10, 20, 30, 255});
  ASSERT_TRUE(image.ok());
  std::vector<Point2d> tri{{-5.5, 2.25}, {38.7, 11.1}, {12.3, 33.9}};
  ASSERT_TRUE(fill_polygon(*image, tri, {200, 100, 50, 255}).ok());
  Mask m = scan_mask({tri}, image->bounds(), {});
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 40; ++i)
      ASSERT_EQ(image->at(i, j) == (Rgba8{200, 100, 50, 255}), m[j][i] == 1);
  ASSERT_TRUE(fill_polygon(*image, tri, {0, 0, 0, 128}).ok());
  Rgba8 expect = blend_over({0, 0, 0, 128}, {200, 100, 50, 255});
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 40; ++i)
      if (m[j][i]) {
        ASSERT_EQ(image->at(i, j), expect);
      }
}

}  // namespace
}  // namespace rastrum::raster

namespace rastrum::raster {
namespace {

// A clip rectangle as tall as the limit costs nothing for rows without edges: two small
// triangles a billion rows apart scan at once, with the same spans as small clips give.
TEST(PolygonScan, TallClipRectanglesCostOnlyTheRowsWithEdges) {
  const std::vector<Point2d> low = {{0, -1e9}, {8, -1e9}, {0, -1e9 + 8}};
  const std::vector<Point2d> high = {{0, 1e9}, {8, 1e9}, {0, 1e9 + 8}};
  const Contour contours[] = {low, high};
  const std::int64_t limit = (std::int64_t(1) << 30) - 1;
  for (PolygonAlgorithm algorithm : {PolygonAlgorithm::scanline, PolygonAlgorithm::half_space}) {
    PolygonOptions options;
    options.algorithm = algorithm;
    std::vector<Span> spans;
    ASSERT_TRUE(
        scan_polygon(contours, PixelRect{-limit, -limit, limit, limit}, options, [&](Span s) {
          spans.push_back(s);
        }).ok());
    ASSERT_EQ(spans.size(), 16u);
    EXPECT_EQ(spans[0], (Span{-1000000000, 0, 8}));
    EXPECT_EQ(spans[8], (Span{1000000000, 0, 8}));
  }
}

}  // namespace
}  // namespace rastrum::raster
