// Lines against an exact rational oracle (GMP), written independently of the library's
// remainder arithmetic: for every major coordinate in the clip window, the minor
// coordinate is the nearest integer to the ideal line, ties to the smaller one.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

#include "rastrum/raster/line.hpp"

namespace rastrum::raster {
namespace {

using i64 = std::int64_t;

// Nearest integer to n / d (d > 0), ties toward -infinity.
i64 nearest_ties_down(const mpz_class& n, const mpz_class& d) {
  mpz_class twice_n = 2 * n - d;  // ceil((2n - d) / 2d) == ceil(n/d - 1/2)
  mpz_class two_d = 2 * d;
  mpz_class q;
  mpz_cdiv_q(q.get_mpz_t(), twice_n.get_mpz_t(), two_d.get_mpz_t());
  return q.get_si();
}

std::vector<Point2i> oracle(Point2i a, Point2i b, PixelRect clip, bool draw_a = true,
                            bool draw_b = true) {
  std::vector<Point2i> out;
  const i64 dx = b.x - a.x, dy = b.y - a.y;
  if (dx == 0 && dy == 0) {
    if (draw_a && draw_b && clip.contains(a.x, a.y)) out.push_back(a);
    return out;
  }
  const bool x_major = std::abs(dx) >= std::abs(dy);
  // Walk the major coordinate over the clip window only (the line may be 2^32 long).
  i64 u_a = x_major ? a.x : a.y, u_b = x_major ? b.x : b.y;
  i64 v_a = x_major ? a.y : a.x;
  i64 du = u_b - u_a, dv = x_major ? dy : dx;
  i64 u_lo = std::max(std::min(u_a, u_b), x_major ? clip.xmin : clip.ymin);
  i64 u_hi = std::min(std::max(u_a, u_b), x_major ? clip.xmax : clip.ymax);
  for (i64 u = u_lo; u <= u_hi; ++u) {
    if (u == u_a && !draw_a) continue;
    if (u == u_b && !draw_b) continue;
    // v = v_a + (u - u_a) dv / du, exactly.
    mpz_class n = mpz_class(std::to_string(u - u_a)) * mpz_class(std::to_string(dv));
    mpz_class d = mpz_class(std::to_string(du));
    if (d < 0) n = -n, d = -d;
    i64 v = v_a + nearest_ties_down(n, d);
    Point2i p = x_major ? Point2i{u, v} : Point2i{v, u};
    if (clip.contains(p.x, p.y)) out.push_back(p);
  }
  return out;
}

std::vector<Point2i> sorted(std::vector<Point2i> v) {
  std::sort(v.begin(), v.end(),
            [](Point2i p, Point2i q) { return p.x != q.x ? p.x < q.x : p.y < q.y; });
  return v;
}

std::vector<Point2i> pixels(Point2i a, Point2i b, PixelRect clip, LineOptions o = {}) {
  auto r = line_pixels(a, b, clip, o);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? *r : std::vector<Point2i>{};
}

const PixelRect kWide{-100, -100, 100, 100};
const PixelRect kBig{-1000, -1000, 1000, 1000};

TEST(LineMidpoint, MatchesOracleInEveryOctantAndBothDirections) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<i64> coord(-40, 40);
  for (int t = 0; t < 20000; ++t) {
    Point2i a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
    auto expect = sorted(oracle(a, b, kWide));
    ASSERT_EQ(sorted(pixels(a, b, kWide)), expect) << a.x << "," << a.y << " " << b.x << "," << b.y;
    ASSERT_EQ(sorted(pixels(b, a, kWide)), expect);
  }
}

TEST(LineMidpoint, OnePixelPerMajorStepAndBothEnds) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<i64> coord(-50, 50);
  for (int t = 0; t < 5000; ++t) {
    Point2i a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
    auto px = pixels(a, b, kWide);
    i64 steps = std::max(std::abs(b.x - a.x), std::abs(b.y - a.y));
    ASSERT_EQ(i64(px.size()), steps + 1);
    ASSERT_EQ(px.front(), (px.front() == a ? a : b));
    std::set<std::pair<i64, i64>> s;
    for (auto p : px)
      s.insert({p.x, p.y});
    ASSERT_TRUE(s.count({a.x, a.y}) && s.count({b.x, b.y}));
    // 8-connected: consecutive pixels are neighbours.
    for (std::size_t k = 1; k < px.size(); ++k) {
      ASSERT_LE(std::abs(px[k].x - px[k - 1].x), 1);
      ASSERT_LE(std::abs(px[k].y - px[k - 1].y), 1);
    }
  }
}

TEST(LineMidpoint, ExactTiesGoToTheSmallerMinorCoordinate) {
  // (0,0)-(2,1): at x = 1 the line is at y = 1/2 exactly.
  EXPECT_EQ(sorted(pixels({0, 0}, {2, 1}, kWide)), (std::vector<Point2i>{{0, 0}, {1, 0}, {2, 1}}));
  EXPECT_EQ(sorted(pixels({2, 1}, {0, 0}, kWide)), (std::vector<Point2i>{{0, 0}, {1, 0}, {2, 1}}));
  // Negative slope: (0,1)-(2,0), y = 1/2 at x = 1 -> 0.
  EXPECT_EQ(sorted(pixels({0, 1}, {2, 0}, kWide)), (std::vector<Point2i>{{0, 1}, {1, 0}, {2, 0}}));
  // Steep: (0,0)-(1,2), x = 1/2 at y = 1 -> 0.
  EXPECT_EQ(sorted(pixels({0, 0}, {1, 2}, kWide)), (std::vector<Point2i>{{0, 0}, {0, 1}, {1, 2}}));
  EXPECT_EQ(sorted(pixels({1, 0}, {0, 2}, kWide)), (std::vector<Point2i>{{0, 1}, {0, 2}, {1, 0}}));
}

TEST(LineMidpoint, DegenerateLines) {
  EXPECT_EQ(pixels({3, 4}, {3, 4}, kWide), (std::vector<Point2i>{{3, 4}}));
  EXPECT_EQ(pixels({5, 2}, {1, 2}, kWide),
            (std::vector<Point2i>{{1, 2}, {2, 2}, {3, 2}, {4, 2}, {5, 2}}));
  EXPECT_EQ(pixels({0, 3}, {0, -1}, kWide),
            (std::vector<Point2i>{{0, -1}, {0, 0}, {0, 1}, {0, 2}, {0, 3}}));
  EXPECT_EQ(pixels({0, 0}, {-3, 3}, kWide),
            (std::vector<Point2i>{{-3, 3}, {-2, 2}, {-1, 1}, {0, 0}}));
  // Zero-length lines are drawn only when both end points are.
  EXPECT_TRUE(pixels({1, 1}, {1, 1}, kWide, {LineAlgorithm::midpoint, false, true}).empty());
}

TEST(LineMidpoint, EndPointFlags) {
  auto all = pixels({0, 0}, {5, 2}, kWide);
  auto no_from = pixels({0, 0}, {5, 2}, kWide, {LineAlgorithm::midpoint, false, true});
  auto no_to = pixels({0, 0}, {5, 2}, kWide, {LineAlgorithm::midpoint, true, false});
  EXPECT_EQ(no_from, std::vector<Point2i>(all.begin() + 1, all.end()));
  EXPECT_EQ(no_to, std::vector<Point2i>(all.begin(), all.end() - 1));
  // Flags follow the end points, not the walking direction.
  auto rev = pixels({5, 2}, {0, 0}, kWide, {LineAlgorithm::midpoint, false, true});
  EXPECT_EQ(rev, std::vector<Point2i>(all.begin(), all.end() - 1));
}

TEST(LineMidpoint, ClippingKeepsExactlyTheVisiblePixels) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<i64> coord(-60, 90);
  const PixelRect clip{0, 5, 29, 24};
  for (int t = 0; t < 20000; ++t) {
    Point2i a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
    auto full = oracle(a, b, kWide);
    std::vector<Point2i> visible;
    for (auto p : full)
      if (clip.contains(p.x, p.y)) visible.push_back(p);
    ASSERT_EQ(sorted(pixels(a, b, clip)), sorted(visible))
        << a.x << "," << a.y << " " << b.x << "," << b.y;
  }
}

TEST(LineMidpoint, EndPointsAtTheLimitsOfThe32BitRange) {
  std::mt19937_64 rng(5);
  const i64 L = kMaxLineCoordinate;
  std::uniform_int_distribution<i64> far(-L, L), near(0, 63);
  const PixelRect clip{0, 0, 63, 63};
  int nonempty = 0;
  for (int t = 0; t < 4000; ++t) {
    // A line through an in-canvas point P: the end points are A and 2P - A.
    Point2i p{near(rng), near(rng)};
    Point2i a{far(rng), far(rng)};
    if (t % 4 == 0) a.x = (t & 8) ? L : -L;
    if (t % 4 == 1) a.y = (t & 8) ? L : -L;
    Point2i b{2 * p.x - a.x, 2 * p.y - a.y};
    if (std::abs(b.x) > L || std::abs(b.y) > L) continue;
    auto expect = sorted(oracle(a, b, clip));
    nonempty += !expect.empty();
    ASSERT_EQ(sorted(pixels(a, b, clip)), expect) << a.x << "," << a.y << " " << b.x << "," << b.y;
    ASSERT_EQ(sorted(pixels(b, a, clip)), expect);
  }
  EXPECT_GT(nonempty, 1000);
  // Corner to corner of the whole range.
  EXPECT_EQ(sorted(pixels({-L, -L}, {L, L}, clip)), sorted(oracle({-L, -L}, {L, L}, clip)));
  EXPECT_EQ(sorted(pixels({-L, L}, {L, -L}, clip)), sorted(oracle({-L, L}, {L, -L}, clip)));
  EXPECT_FALSE(line_pixels({-L - 1, 0}, {0, 0}, clip).ok());
  EXPECT_FALSE(line_pixels({0, 0}, {0, L + 1}, clip).ok());
}

TEST(LineDda, WithinOnePixelOfMidpointAndSameMajorSteps) {
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<i64> coord(-200, 200);
  LineOptions dda{LineAlgorithm::dda};
  int differing = 0;
  for (int t = 0; t < 20000; ++t) {
    Point2i a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
    auto m = pixels(a, b, kBig);
    auto d = pixels(a, b, kBig, dda);
    ASSERT_EQ(m.size(), d.size());
    bool x_major = std::abs(b.x - a.x) >= std::abs(b.y - a.y);
    for (std::size_t k = 0; k < m.size(); ++k) {
      if (x_major) {
        ASSERT_EQ(m[k].x, d[k].x);
        ASSERT_LE(std::abs(m[k].y - d[k].y), 1);
        differing += m[k].y != d[k].y;
      } else {
        ASSERT_EQ(m[k].y, d[k].y);
        ASSERT_LE(std::abs(m[k].x - d[k].x), 1);
        differing += m[k].x != d[k].x;
      }
    }
    ASSERT_EQ(sorted(pixels(b, a, kBig, dda)), sorted(d));
  }
  // The two algorithms are not secretly the same one.
  EXPECT_GT(differing, 0);
}

TEST(LineDda, FollowsTheNotesAlgorithm) {
  // y starts at y0 and grows by m = dy/dx per step, rounded half up.
  std::mt19937_64 rng(13);
  std::uniform_int_distribution<i64> coord(0, 300);
  for (int t = 0; t < 2000; ++t) {
    Point2i a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
    if (a.x > b.x) std::swap(a, b);
    if (b.x - a.x < std::abs(b.y - a.y)) continue;
    auto d = pixels(a, b, kBig, {LineAlgorithm::dda});
    double m = double(b.y - a.y) / double(b.x - a.x);
    double y = double(a.y);
    for (std::size_t k = 0; k < d.size(); ++k, y += m) {
      ASSERT_EQ(d[k].x, a.x + i64(k));
      ASSERT_EQ(d[k].y, i64(std::floor(y + 0.5)));
    }
  }
}

TEST(LineDda, FarEndPointsAreClippedAndStayClose) {
  std::mt19937_64 rng(17);
  const i64 L = kMaxLineCoordinate;
  std::uniform_int_distribution<i64> far(-L, L), near(0, 63);
  const PixelRect clip{0, 0, 63, 63};
  int drawn = 0;
  for (int t = 0; t < 3000; ++t) {
    Point2i p{near(rng), near(rng)}, a{far(rng), far(rng)};
    Point2i b{2 * p.x - a.x, 2 * p.y - a.y};
    if (std::abs(b.x) > L || std::abs(b.y) > L) continue;
    const bool x_major = std::abs(b.x - a.x) >= std::abs(b.y - a.y);
    auto d = pixels(a, b, clip, {LineAlgorithm::dda});
    drawn += !d.empty();
    // Each DDA pixel is inside the window and within one pixel of the exact line's pixel
    // on the same major step; every major step visible for the exact line appears once.
    std::set<i64> majors;
    for (auto q : d) {
      ASSERT_TRUE(clip.contains(q.x, q.y));
      PixelRect column = x_major ? PixelRect{q.x, -L, q.x, L} : PixelRect{-L, q.y, L, q.y};
      auto exact = oracle(a, b, column);
      ASSERT_EQ(exact.size(), 1u);
      ASSERT_LE(std::abs(x_major ? exact[0].y - q.y : exact[0].x - q.x), 1);
      ASSERT_TRUE(majors.insert(x_major ? q.x : q.y).second);
    }
    for (auto q : oracle(a, b, PixelRect{1, 1, 62, 62})) {
      ASSERT_TRUE(majors.count(x_major ? q.x : q.y)) << a.x << "," << a.y << " " << b.x;
    }
  }
  EXPECT_GT(drawn, 1000);
}

TEST(LineDraw, ImageMatchesPixelList) {
  auto image = Image::create(64, 48);
  ASSERT_TRUE(image.ok());
  std::mt19937_64 rng(19);
  std::uniform_int_distribution<i64> coord(-80, 140);
  for (int t = 0; t < 3000; ++t) {
    Point2i a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
    for (LineAlgorithm alg : {LineAlgorithm::midpoint, LineAlgorithm::dda}) {
      image->clear({0, 0, 0, 255});
      ASSERT_TRUE(draw_line(*image, a, b, {255, 0, 0, 255}, {alg}).ok());
      std::set<std::pair<i64, i64>> expect;
      for (auto p : pixels(a, b, image->bounds(), {alg}))
        expect.insert({p.x, p.y});
      for (int j = 0; j < 48; ++j)
        for (int i = 0; i < 64; ++i)
          ASSERT_EQ(image->at(i, j).r == 255, expect.count({i, j}) == 1) << i << "," << j;
    }
  }
}

TEST(LineDraw, PolylineDrawsSharedVerticesOnce) {
  auto image = Image::create(32, 32, {0, 0, 0, 255});
  ASSERT_TRUE(image.ok());
  // Half-transparent white: a pixel blended twice would come out brighter.
  const Rgba8 half{255, 255, 255, 128};
  std::vector<Point2i> square{{2, 2}, {20, 2}, {20, 20}, {2, 20}};
  ASSERT_TRUE(draw_polyline(*image, square, true, half).ok());
  const Rgba8 once = blend_over(half, {0, 0, 0, 255});
  int lit = 0;
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i) {
      Rgba8 p = image->at(i, j);
      if (p.r != 0) {
        ++lit;
        ASSERT_EQ(p, once) << i << "," << j;
      }
    }
  EXPECT_EQ(lit, 4 * 18);
  EXPECT_FALSE(draw_polyline(*image, {{0, 0}, {0, kMaxLineCoordinate + 1}}, false, half).ok());
}

TEST(LineDraw, HugeLinesCostTheirVisiblePixelsOnly) {
  auto image = Image::create(16, 16);
  ASSERT_TRUE(image.ok());
  // 2^32 steps long; must return at once and draw exactly the visible pixels.
  const i64 L = kMaxLineCoordinate;
  for (int t = 0; t < 20000; ++t) {
    ASSERT_TRUE(draw_line(*image, {-L, 3}, {L, 7}, {255, 255, 255, 255}).ok());
    ASSERT_TRUE(draw_line(*image, {-L, -L + 1}, {L, L}, {255, 255, 255, 255}).ok());
  }
  EXPECT_EQ(sorted(pixels({-L, 3}, {L, 7}, image->bounds())),
            sorted(oracle({-L, 3}, {L, 7}, image->bounds())));
}

}  // namespace
}  // namespace rastrum::raster
