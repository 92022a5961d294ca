// Clipped lines draw exactly the pixels of the unclipped line inside the clip rectangle,
// for both clippers, both line algorithms and every end point flag: exhaustively for
// short lines around real windows, and at random for end points anywhere in the 32-bit
// range, against an independent per-step oracle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "rastrum/raster/line.hpp"

namespace rastrum::raster {
namespace {

using i64 = std::int64_t;
__extension__ typedef __int128 i128;

const i64 L = kMaxLineCoordinate;
const PixelRect kEverything{-4 * L, -4 * L, 4 * L, 4 * L};
constexpr LineClipper kClippers[] = {LineClipper::cohen_sutherland, LineClipper::liang_barsky};
constexpr LineAlgorithm kAlgorithms[] = {LineAlgorithm::midpoint, LineAlgorithm::dda};

std::vector<Point2i> pixels(Point2i a, Point2i b, PixelRect clip, const LineOptions& o) {
  auto r = line_pixels(a, b, clip, o);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? *r : std::vector<Point2i>{};
}

std::vector<Point2i> inside(const std::vector<Point2i>& all, PixelRect clip) {
  std::vector<Point2i> out;
  for (Point2i p : all)
    if (clip.contains(p.x, p.y)) out.push_back(p);
  return out;
}

PixelRect window(double xmin, double ymin, double xmax, double ymax) {
  auto r = window_pixels(xmin, ymin, xmax, ymax);
  EXPECT_TRUE(r.ok());
  return r.ok() ? *r : PixelRect{};
}

TEST(WindowPixels, RealBoundsSelectTheIntegersInside) {
  EXPECT_EQ(window(2.5, 1.2, 8.7, 9.0), (PixelRect{3, 2, 8, 9}));
  EXPECT_EQ(window(0, 0, 9, 9), (PixelRect{0, 0, 9, 9}));
  EXPECT_EQ(window(-2.5, -0.0, -0.5, 0.25), (PixelRect{-2, 0, -1, 0}));
  // No integer between the bounds, or the bounds the wrong way round: empty.
  EXPECT_TRUE(window(4.2, 1, 4.8, 9).empty());
  EXPECT_TRUE(window(5, 1, 4, 9).empty());
  // Infinite and huge bounds saturate beyond every line's reach.
  const double inf = std::numeric_limits<double>::infinity();
  PixelRect all = window(-inf, -1e300, inf, 1e300);
  EXPECT_LT(all.xmin, -4 * L);
  EXPECT_GT(all.ymax, 4 * L);
  EXPECT_TRUE(window(inf, 0, inf, 1).empty());
  EXPECT_TRUE(window(-inf, 0, -inf, 1).empty());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(window_pixels(nan, 0, 1, 1).ok());
  EXPECT_FALSE(window_pixels(0, 0, 1, nan).ok());
}

// Every line with both end points in [-3, 12]^2 against windows around, across and
// beside that box, including non-integer and one-row or one-column ones.
TEST(LineClipExhaustive, EveryShortLineKeepsExactlyItsVisiblePixels) {
  const std::vector<PixelRect> windows = {window(2.5, 1.2, 8.7, 9.0),  window(0, 0, 9, 9),
                                          window(-3, 4, 12, 4.5),      window(5, -3, 5.9, 12),
                                          window(3, 3, 3, 3),          window(-10.5, -7, 3.2, 0.5),
                                          window(11.1, -20, 40, 11.9), window(4.2, 1, 4.8, 9)};
  long compared = 0, nonempty = 0;
  for (i64 ax = -3; ax <= 12; ++ax)
    for (i64 ay = -3; ay <= 12; ++ay)
      for (i64 bx = -3; bx <= 12; ++bx)
        for (i64 by = -3; by <= 12; ++by)
          for (LineAlgorithm algorithm : kAlgorithms)
            for (int flags = 0; flags < 4; ++flags) {
              LineOptions o;
              o.algorithm = algorithm;
              o.draw_from = (flags & 1) != 0;
              o.draw_to = (flags & 2) != 0;
              const Point2i a{ax, ay}, b{bx, by};
              const auto full = pixels(a, b, kEverything, o);
              for (const PixelRect& w : windows) {
                const auto expect = inside(full, w);
                nonempty += !expect.empty();
                for (LineClipper clipper : kClippers) {
                  o.clipper = clipper;
                  ASSERT_EQ(pixels(a, b, w, o), expect)
                      << ax << "," << ay << " " << bx << "," << by << " window " << w.xmin << ","
                      << w.ymin << "," << w.xmax << "," << w.ymax << " alg " << int(algorithm)
                      << " clipper " << int(clipper) << " flags " << flags;
                  ++compared;
                }
              }
            }
  EXPECT_EQ(compared, 65536L * 2 * 4 * 8 * 2);
  EXPECT_GT(nonempty, 100000);
}

// The midpoint pixel at major coordinate u, from the original end points: the nearest
// integer to v_a + (u - u_a) dv / du, ties to the smaller one, i.e. ceil(v - 1/2).
i64 midpoint_minor_at(i64 u, i64 u_a, i64 v_a, i64 du, i64 dv) {
  if (du < 0) du = -du, dv = -dv;
  const i128 num = 2 * i128(v_a) * du + 2 * i128(u - u_a) * dv - du, den = 2 * i128(du);
  i128 q = num / den;
  if (num % den != 0 && num > 0) ++q;
  return i64(q);
}

std::vector<Point2i> midpoint_oracle(Point2i a, Point2i b, PixelRect clip) {
  std::vector<Point2i> out;
  const i64 dx = b.x - a.x, dy = b.y - a.y;
  if (dx == 0 && dy == 0) {
    if (clip.contains(a.x, a.y)) out.push_back(a);
    return out;
  }
  const bool x_major = std::abs(dx) >= std::abs(dy);
  const i64 u_a = x_major ? a.x : a.y, u_b = x_major ? b.x : b.y, v_a = x_major ? a.y : a.x;
  const i64 lo = std::max(std::min(u_a, u_b), x_major ? clip.xmin : clip.ymin);
  const i64 hi = std::min(std::max(u_a, u_b), x_major ? clip.xmax : clip.ymax);
  for (i64 u = lo; u <= hi; ++u) {
    const i64 v = midpoint_minor_at(u, u_a, v_a, u_b - u_a, x_major ? dy : dx);
    const Point2i p = x_major ? Point2i{u, v} : Point2i{v, u};
    if (clip.contains(p.x, p.y)) out.push_back(p);
  }
  return out;
}

std::vector<Point2i> sorted(std::vector<Point2i> v) {
  std::sort(v.begin(), v.end(),
            [](Point2i p, Point2i q) { return p.x != q.x ? p.x < q.x : p.y < q.y; });
  return v;
}

TEST(LineClipRandom, MidpointAnywhereInThe32BitRangeMatchesThePerStepOracle) {
  std::mt19937_64 rng(21);
  auto uniform = [&](i64 lo, i64 hi) { return lo + i64(rng() % std::uint64_t(hi - lo + 1)); };
  long nonempty = 0;
  for (int t = 0; t < 40000; ++t) {
    // A window of up to 64 x 64 pixels, with real bounds, somewhere in the range.
    const double cx = double(uniform(-L, L)), cy = double(uniform(-L, L));
    const double w = double(uniform(0, 64)) + 0.37 * double(t % 3),
                 h = double(uniform(0, 64)) + 0.61 * double(t % 2);
    const double x0 = cx - 0.25 * double(t % 4), y0 = cy + 0.5 * double(t % 5 == 0);
    const PixelRect clip = window(x0, y0, x0 + w, y0 + h);
    // Most lines pass through the window: A = P - D and B = P + D for a point P inside
    // it, with D as long as the range allows; others end anywhere, or are short.
    const Point2i p{std::clamp<i64>(i64(cx) + uniform(0, 64), -L, L),
                    std::clamp<i64>(i64(cy) + uniform(0, 64), -L, L)};
    const i64 rx = L - std::abs(p.x), ry = L - std::abs(p.y);
    Point2i d{uniform(-rx, rx), uniform(-ry, ry)};
    if (t % 8 == 0) d.x = (t & 16) ? rx : -rx;
    if (t % 8 == 1) d.y = (t & 16) ? ry : -ry;
    Point2i a{p.x - d.x, p.y - d.y}, b{p.x + d.x, p.y + d.y};
    if (t % 7 == 0) b = {uniform(-L, L), uniform(-L, L)};
    if (t % 11 == 0) b = {a.x + uniform(-70, 70), a.y + uniform(-70, 70)};
    b = {std::clamp(b.x, -L, L), std::clamp(b.y, -L, L)};
    const auto expect = sorted(midpoint_oracle(a, b, clip));
    nonempty += !expect.empty();
    for (LineClipper clipper : kClippers) {
      LineOptions o;
      o.clipper = clipper;
      ASSERT_EQ(sorted(pixels(a, b, clip, o)), expect)
          << a.x << "," << a.y << " " << b.x << "," << b.y << " clipper " << int(clipper);
      ASSERT_EQ(sorted(pixels(b, a, clip, o)), expect);
    }
  }
  EXPECT_GT(nonempty, 15000);
}

// The DDA has no closed form (its sum is rounded at every step), so clipped DDA lines are
// compared with the unclipped walk, on lines up to 2^18 steps long with large coordinates.
TEST(LineClipRandom, DdaMatchesTheUnclippedWalk) {
  std::mt19937_64 rng(23);
  auto uniform = [&](i64 lo, i64 hi) { return lo + i64(rng() % std::uint64_t(hi - lo + 1)); };
  long nonempty = 0;
  for (int t = 0; t < 300; ++t) {
    // Short and long lines, far out or crossing zero (where the sum changes binade most).
    const i64 reach = t < 200 ? 2000 : (i64(1) << 18);
    const Point2i a = t % 3 == 0 ? Point2i{uniform(-reach, 0), uniform(-reach, 0)}
                                 : Point2i{uniform(-L, L - reach), uniform(-L, L - reach)};
    const Point2i b{a.x + uniform(0, reach), a.y + uniform(0, reach)};
    const Point2i from = t % 2 ? a : b, to = t % 2 ? b : a;
    LineOptions o;
    o.algorithm = LineAlgorithm::dda;
    o.draw_from = t % 3 != 0;
    const auto full = pixels(from, to, kEverything, o);
    for (int k = 0; k < 6; ++k) {
      // A window around a pixel of the line, or straddling one of its ends.
      const Point2i c = full.empty() ? a : full[std::size_t(uniform(0, i64(full.size()) - 1))];
      const Point2i centre = k == 0 ? from : k == 1 ? to : c;
      const i64 size = uniform(0, 40);
      const PixelRect clip{centre.x - uniform(0, size), centre.y - uniform(0, size),
                           centre.x + uniform(0, size), centre.y + uniform(0, size)};
      const auto expect = inside(full, clip);
      nonempty += !expect.empty();
      for (LineClipper clipper : kClippers) {
        o.clipper = clipper;
        ASSERT_EQ(pixels(from, to, clip, o), expect)
            << from.x << "," << from.y << " " << to.x << "," << to.y << " clipper " << int(clipper);
      }
    }
  }
  EXPECT_GT(nonempty, 1000);
}

// The DDA pixel at step k, by its definition: restart at the last multiple R of
// kDdaRestartSteps with v0 + R m, then the notes' loop, one addition per step.
i64 dda_minor_at(i64 k, i64 v0, double m) {
  const i64 restart = k - k % kDdaRestartSteps;
  double v = double(v0) + double(restart) * m;
  for (i64 i = restart; i < k; ++i)
    v += m;
  return i64(std::floor(v + 0.5));
}

TEST(LineClipRandom, DdaAnywhereInThe32BitRangeMatchesThePerStepOracle) {
  std::mt19937_64 rng(27);
  auto uniform = [&](i64 lo, i64 hi) { return lo + i64(rng() % std::uint64_t(hi - lo + 1)); };
  long nonempty = 0;
  for (int t = 0; t < 600; ++t) {
    // Long lines through a small window; t % 4 == 0: slopes so shallow that the loop's
    // additions round away (the sum moves only at restarts).
    const Point2i p{uniform(-L / 2, L / 2), uniform(-L / 2, L / 2)};
    Point2i d{uniform(-L / 2, L / 2), uniform(-L / 2, L / 2)};
    if (t % 4 == 0) d.y = uniform(-3, 3);
    if (t % 8 == 1) std::swap(d.x, d.y);
    const Point2i a{p.x - d.x, p.y - d.y}, b{p.x + d.x, p.y + d.y};
    const PixelRect clip{p.x - uniform(0, 20), p.y - uniform(0, 20), p.x + uniform(0, 20),
                         p.y + uniform(0, 20)};
    // The oracle walks the major coordinate over the window, from the end with the smaller
    // major coordinate.
    const bool x_major = std::abs(b.x - a.x) >= std::abs(b.y - a.y);
    Point2i s = a, e = b;
    if ((x_major ? e.x - s.x : e.y - s.y) < 0) std::swap(s, e);
    const i64 u0 = x_major ? s.x : s.y, du = x_major ? e.x - s.x : e.y - s.y;
    const i64 v0 = x_major ? s.y : s.x, dv = x_major ? e.y - s.y : e.x - s.x;
    const double m = double(dv) / double(du);
    std::vector<Point2i> expect;
    const i64 lo = std::max(u0, x_major ? clip.xmin : clip.ymin);
    const i64 hi = std::min(u0 + du, x_major ? clip.xmax : clip.ymax);
    for (i64 u = lo; u <= hi; ++u) {
      const i64 v = dda_minor_at(u - u0, v0, m);
      const Point2i q = x_major ? Point2i{u, v} : Point2i{v, u};
      if (clip.contains(q.x, q.y)) expect.push_back(q);
    }
    nonempty += !expect.empty();
    for (LineClipper clipper : kClippers) {
      LineOptions o;
      o.algorithm = LineAlgorithm::dda;
      o.clipper = clipper;
      ASSERT_EQ(sorted(pixels(a, b, clip, o)), sorted(expect))
          << a.x << "," << a.y << " " << b.x << "," << b.y << " clipper " << int(clipper);
    }
  }
  EXPECT_GT(nonempty, 400);
}

TEST(LineClipDraw, ImageMatchesThePixelListInsideClipAndImage) {
  auto image = Image::create(40, 30);
  ASSERT_TRUE(image.ok());
  std::mt19937_64 rng(29);
  auto uniform = [&](i64 lo, i64 hi) { return lo + i64(rng() % std::uint64_t(hi - lo + 1)); };
  for (int t = 0; t < 3000; ++t) {
    const Point2i a{uniform(-30, 70), uniform(-30, 60)}, b{uniform(-30, 70), uniform(-30, 60)};
    const PixelRect clip = window(double(uniform(-10, 45)) - 0.5, double(uniform(-10, 35)) + 0.3,
                                  double(uniform(-10, 45)) + 0.9, double(uniform(-10, 35)));
    LineOptions o;
    o.algorithm = kAlgorithms[t % 2];
    o.clipper = kClippers[(t / 2) % 2];
    image->clear({0, 0, 0, 255});
    ASSERT_TRUE(draw_line(*image, a, b, {255, 0, 0, 255}, o, clip).ok());
    const PixelRect both{std::max<i64>(clip.xmin, 0), std::max<i64>(clip.ymin, 0),
                         std::min<i64>(clip.xmax, 39), std::min<i64>(clip.ymax, 29)};
    const auto expect = inside(pixels(a, b, kEverything, o), both);
    int lit = 0;
    for (int j = 0; j < 30; ++j)
      for (int i = 0; i < 40; ++i)
        lit += image->at(i, j).r != 0;
    ASSERT_EQ(lit, int(expect.size()));
    for (Point2i p : expect)
      ASSERT_EQ(image->at(int(p.x), int(p.y)).r, 255);
  }
}

TEST(LineClipDraw, ClippedPolylineDrawsItsVisibleVerticesOnce) {
  auto image = Image::create(32, 32);
  ASSERT_TRUE(image.ok());
  const std::vector<Point2i> square{{-5, -5}, {40, -5}, {40, 40}, {-5, 40}};
  const std::vector<Point2i> zigzag{{0, 0}, {31, 10}, {0, 20}, {31, 31}};
  const Rgba8 half{255, 255, 255, 128};
  for (LineClipper clipper : kClippers) {
    LineOptions o;
    o.clipper = clipper;
    image->clear({0, 0, 0, 255});
    // The square lies outside the clip: nothing is drawn.
    ASSERT_TRUE(draw_polyline(*image, square, true, half, o, {0, 0, 31, 31}).ok());
    ASSERT_TRUE(draw_polyline(*image, zigzag, false, half, o, window(2.5, 2.5, 28.5, 28.5)).ok());
    // Blending shows double hits: every lit pixel is hit exactly once.
    std::vector<Point2i> expect;
    for (std::size_t k = 0; k + 1 < zigzag.size(); ++k) {
      LineOptions s = o;
      s.draw_from = k == 0;
      for (Point2i p : pixels(zigzag[k], zigzag[k + 1], {3, 3, 28, 28}, s))
        expect.push_back(p);
    }
    int lit = 0;
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i) {
        const Rgba8 px = image->at(i, j);
        if (px.r == 0) continue;
        ++lit;
        EXPECT_EQ(px.r, 128) << i << "," << j;
      }
    EXPECT_EQ(lit, int(expect.size()));
  }
}

TEST(LineClipDraw, EndPointsOutsideTheRangeAreErrors) {
  auto image = Image::create(8, 8);
  ASSERT_TRUE(image.ok());
  EXPECT_FALSE(draw_line(*image, {0, 0}, {L + 1, 0}, {255, 0, 0, 255}, {}, {0, 0, 3, 3}).ok());
  EXPECT_FALSE(draw_polyline(*image, {{0, 0}, {0, -L - 1}}, false, {255, 0, 0, 255}, {}, {}).ok());
}

}  // namespace
}  // namespace rastrum::raster
