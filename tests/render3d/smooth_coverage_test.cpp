// Antialiased (smooth) polygons and points: the exact pixel coverage against closed forms
// (a primitive's coverage summed over all pixels is its area; a pixel split between two
// triangles is covered once; a disc's pixels sum to pi r^2), against brute-force
// supersampling, and the renderer's alpha against the area it covers.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "rastrum/render3d/pipeline.hpp"
#include "rastrum/render3d/transform3d.hpp"
#include "render3d/coverage_p.hpp"
#include "support/splitmix.hpp"

namespace rastrum::render3d {
namespace {

using detail::disc_pixel_coverage;
using detail::triangle_pixel_coverage;
using test_support::Rng;

constexpr std::int32_t kOne = 256;  // fixed-point units per pixel, as the rasterizer's

struct Tri {
  std::array<std::int32_t, 3> x, y;
  double area() const {  // pixels^2
    return 0.5 *
           double((std::int64_t(x[1]) - x[0]) * (std::int64_t(y[2]) - y[0]) -
                  (std::int64_t(x[2]) - x[0]) * (std::int64_t(y[1]) - y[0])) /
           (double(kOne) * kOne);
  }
};

// A counter-clockwise triangle with vertices within [lo, hi) pixels, not degenerate.
Tri random_triangle(Rng& rng, double lo, double hi) {
  for (;;) {
    Tri t;
    for (int k = 0; k < 3; ++k) {
      t.x[std::size_t(k)] = std::int32_t(std::floor(rng.uniform(lo, hi) * kOne));
      t.y[std::size_t(k)] = std::int32_t(std::floor(rng.uniform(lo, hi) * kOne));
    }
    const double a = t.area();
    if (a == 0) continue;
    if (a < 0) {
      std::swap(t.x[1], t.x[2]);
      std::swap(t.y[1], t.y[2]);
    }
    return t;
  }
}

// The pixels [i0, i1] x [j0, j1] of a triangle's bounding box.
struct Box {
  std::int64_t i0, j0, i1, j1;
};
Box box_of(const Tri& t) {
  const auto lo = [](std::int32_t v) { return std::int64_t(std::floor(double(v) / kOne)); };
  return {lo(std::min({t.x[0], t.x[1], t.x[2]})), lo(std::min({t.y[0], t.y[1], t.y[2]})),
          lo(std::max({t.x[0], t.x[1], t.x[2]})), lo(std::max({t.y[0], t.y[1], t.y[2]}))};
}

double coverage(const Tri& t, std::int64_t i, std::int64_t j) {
  return triangle_pixel_coverage(t.x, t.y, i, j, kOne);
}

// The fraction of an n x n grid of sample points (cell centres) of pixel (i, j) inside
// the triangle, by exact integer edge functions on a grid scaled by 2n.
double sampled_coverage(const Tri& t, std::int64_t i, std::int64_t j, int n) {
  int inside = 0;
  for (int sy = 0; sy < n; ++sy) {
    for (int sx = 0; sx < n; ++sx) {
      // Sample point in fixed point times 2n: (i kOne 2n + (2 sx + 1) kOne, ...).
      const std::int64_t px = i * kOne * 2 * n + (2 * sx + 1) * kOne;
      const std::int64_t py = j * kOne * 2 * n + (2 * sy + 1) * kOne;
      bool in = true;
      for (int k = 0; k < 3 && in; ++k) {
        const std::int64_t ax = std::int64_t(t.x[std::size_t(k)]) * 2 * n;
        const std::int64_t ay = std::int64_t(t.y[std::size_t(k)]) * 2 * n;
        const std::int64_t dx = std::int64_t(t.x[std::size_t((k + 1) % 3)]) * 2 * n - ax;
        const std::int64_t dy = std::int64_t(t.y[std::size_t((k + 1) % 3)]) * 2 * n - ay;
        in = dx * (py - ay) - dy * (px - ax) >= 0;
      }
      inside += in;
    }
  }
  return double(inside) / (double(n) * n);
}

TEST(TriangleCoverage, SumsToTheTrianglesAreaOverThousandsOfTriangles) {
  Rng rng{3501};
  for (int trial = 0; trial < 3000; ++trial) {
    const double scale = trial % 3 == 0 ? 1.5 : (trial % 3 == 1 ? 6 : 40);
    const Tri t = random_triangle(rng, -scale, scale);
    const Box b = box_of(t);
    double sum = 0;
    for (std::int64_t j = b.j0 - 1; j <= b.j1 + 1; ++j) {
      for (std::int64_t i = b.i0 - 1; i <= b.i1 + 1; ++i) {
        const double c = coverage(t, i, j);
        ASSERT_GE(c, 0.0);
        ASSERT_LE(c, 1.0);
        if (i < b.i0 || i > b.i1 || j < b.j0 || j > b.j1) {
          ASSERT_EQ(c, 0.0);
        }
        sum += c;
      }
    }
    ASSERT_NEAR(sum, t.area(), 1e-9 * std::max(1.0, t.area())) << "trial " << trial;
  }
}

TEST(TriangleCoverage, MatchesSupersamplingPixelByPixel) {
  Rng rng{3502};
  constexpr int kSamples = 128;
  // Each of the three edges misplaces at most two samples per sample row it crosses.
  constexpr double kTolerance = 6.0 / kSamples;
  for (int trial = 0; trial < 150; ++trial) {
    const Tri t = random_triangle(rng, 0, 5);
    const Box b = box_of(t);
    for (std::int64_t j = b.j0; j <= b.j1; ++j) {
      for (std::int64_t i = b.i0; i <= b.i1; ++i) {
        ASSERT_NEAR(coverage(t, i, j), sampled_coverage(t, i, j, kSamples), kTolerance)
            << "trial " << trial << " pixel " << i << "," << j;
      }
    }
  }
}

TEST(TriangleCoverage, TwoTrianglesSharingAnEdgeCoverAPixelOnce) {
  // A convex quadrilateral split along either diagonal covers each pixel equally.
  Rng rng{3503};
  for (int trial = 0; trial < 2000; ++trial) {
    const double r = rng.uniform(0.5, 8);
    std::array<double, 4> angle{};
    for (auto& a : angle)
      a = rng.uniform(0, 2 * std::numbers::pi);
    std::sort(angle.begin(), angle.end());
    std::array<std::int32_t, 4> qx{}, qy{};
    for (std::size_t k = 0; k < 4; ++k) {
      qx[k] = std::int32_t(std::lround(r * std::cos(angle[k]) * kOne));
      qy[k] = std::int32_t(std::lround(r * std::sin(angle[k]) * kOne));
    }
    const auto tri = [&](std::size_t a, std::size_t b, std::size_t c) {
      return Tri{{qx[a], qx[b], qx[c]}, {qy[a], qy[b], qy[c]}};
    };
    const Tri a = tri(0, 1, 2), b = tri(0, 2, 3), c = tri(0, 1, 3), d = tri(1, 2, 3);
    if (a.area() <= 0 || b.area() <= 0 || c.area() <= 0 || d.area() <= 0) continue;
    const int side = int(std::ceil(r)) + 1;
    for (int j = -side; j < side; ++j) {
      for (int i = -side; i < side; ++i) {
        const double one_way = coverage(a, i, j) + coverage(b, i, j);
        const double other = coverage(c, i, j) + coverage(d, i, j);
        ASSERT_NEAR(one_way, other, 1e-12) << "trial " << trial;
        ASSERT_LE(one_way, 1 + 1e-12);
      }
    }
  }
}

TEST(TriangleCoverage, DegenerateAndBoundaryCases) {
  // A pixel-sized square's lower-right half: the pixel is half covered, its neighbours not.
  const Tri half{{0, kOne, kOne}, {0, 0, kOne}};
  EXPECT_DOUBLE_EQ(coverage(half, 0, 0), 0.5);
  EXPECT_EQ(coverage(half, 1, 0), 0.0);
  EXPECT_EQ(coverage(half, 0, 1), 0.0);
  EXPECT_EQ(coverage(half, -1, 0), 0.0);
  // A pixel strictly inside a large triangle is covered; one touching it at a corner only
  // is not.
  const Tri big{{-10 * kOne, 10 * kOne, -10 * kOne}, {-10 * kOne, -10 * kOne, 10 * kOne}};
  EXPECT_EQ(coverage(big, -3, -3), 1.0);
  EXPECT_EQ(coverage(big, 0, 0), 0.0);  // on the far side of the hypotenuse x + y = 0
  EXPECT_DOUBLE_EQ(coverage(big, 0, -1), 0.5);
  // A sliver far thinner than a pixel covers its area, not nothing.
  const Tri sliver{{0, 4 * kOne, 0}, {0, 0, 1}};
  const double area = sliver.area();
  double sum = 0;
  for (int i = 0; i < 4; ++i)
    sum += coverage(sliver, i, 0);
  EXPECT_NEAR(sum, area, 1e-15);
  EXPECT_GT(sum, 0.0);
}

// ---------------------------------------------------------------------------------------
// Discs.

double sampled_disc(double cx, double cy, double r, std::int64_t i, std::int64_t j, int n) {
  int inside = 0;
  for (int sy = 0; sy < n; ++sy) {
    for (int sx = 0; sx < n; ++sx) {
      const double px = double(i) + (sx + 0.5) / n - cx, py = double(j) + (sy + 0.5) / n - cy;
      inside += px * px + py * py <= r * r;
    }
  }
  return double(inside) / (double(n) * n);
}

TEST(DiscCoverage, SumsToPiRSquaredAndCoversInsidePixelsWholly) {
  Rng rng{3504};
  for (int trial = 0; trial < 3000; ++trial) {
    const double r = trial % 4 == 0 ? rng.uniform(0.05, 1) : rng.uniform(0.5, 30);
    const double cx = rng.uniform(-3, 3), cy = rng.uniform(-3, 3);
    double sum = 0;
    for (auto j = std::int64_t(std::floor(cy - r)) - 1; j <= std::int64_t(cy + r) + 1; ++j) {
      for (auto i = std::int64_t(std::floor(cx - r)) - 1; i <= std::int64_t(cx + r) + 1; ++i) {
        const double c = disc_pixel_coverage(cx, cy, r, i, j);
        ASSERT_GE(c, 0.0);
        ASSERT_LE(c, 1.0);
        // All four corners inside: the square is inside (the disc is convex).
        bool corners_in = true;
        for (int k = 0; k < 4; ++k) {
          const double dx = double(i + (k & 1)) - cx, dy = double(j + (k >> 1)) - cy;
          corners_in = corners_in && dx * dx + dy * dy < r * r;
        }
        if (corners_in) {
          ASSERT_NEAR(c, 1.0, 1e-9);
        }
        sum += c;
      }
    }
    ASSERT_NEAR(sum, std::numbers::pi * r * r, 1e-9 * std::max(1.0, r * r)) << "trial " << trial;
  }
}

TEST(DiscCoverage, MatchesSupersamplingAndIsSymmetric) {
  Rng rng{3505};
  constexpr int kSamples = 200;
  for (int trial = 0; trial < 100; ++trial) {
    const double r = rng.uniform(0.2, 4);
    const double cx = rng.uniform(0, 1), cy = rng.uniform(0, 1);
    for (auto j = std::int64_t(std::floor(cy - r)); j <= std::int64_t(cy + r); ++j) {
      for (auto i = std::int64_t(std::floor(cx - r)); i <= std::int64_t(cx + r); ++i) {
        const double c = disc_pixel_coverage(cx, cy, r, i, j);
        // The circle crosses each sample row of the square at most twice.
        ASSERT_NEAR(c, sampled_disc(cx, cy, r, i, j, kSamples), 4.0 / kSamples)
            << "trial " << trial;
      }
    }
  }
  // About a centre on a pixel corner, the four pixels around it are covered alike.
  for (const double r : {0.3, 0.9, 1.7, 5.25}) {
    const double c = disc_pixel_coverage(0, 0, r, 0, 0);
    EXPECT_NEAR(disc_pixel_coverage(0, 0, r, -1, 0), c, 1e-13);
    EXPECT_NEAR(disc_pixel_coverage(0, 0, r, 0, -1), c, 1e-13);
    EXPECT_NEAR(disc_pixel_coverage(0, 0, r, -1, -1), c, 1e-13);
  }
  // A disc inside one pixel covers its own area there.
  EXPECT_NEAR(disc_pixel_coverage(0.5, 0.5, 0.4, 0, 0), std::numbers::pi * 0.16, 1e-14);
  EXPECT_EQ(disc_pixel_coverage(0.5, 0.5, 0.4, 1, 0), 0.0);
  EXPECT_EQ(disc_pixel_coverage(0.5, 0.5, 0, 0, 0), 0.0);
}

// ---------------------------------------------------------------------------------------
// The renderer.

constexpr int kSide = 64;

template <class T>
T must(Result<T> r) {
  EXPECT_TRUE(r.ok());
  return std::move(r).value();
}

RenderState window_state() {
  RenderState s;
  s.set_viewport_to(kSide, kSide);
  s.projection = must(gl_ortho(0, kSide, 0, kSide, -1, 1));
  return s;
}

// Draws `positions` (x, y pairs in pixels) as `mode` into a transparent black buffer.
Framebuffer draw(const RenderState& state, Primitive mode, const std::vector<float>& xy,
                 int threads = 2) {
  std::vector<float> positions;
  for (std::size_t k = 0; k < xy.size(); k += 2)
    positions.insert(positions.end(), {xy[k], xy[k + 1], 0});
  Framebuffer fb = must(Framebuffer::create(kSide, kSide));
  fb.clear_color({0, 0, 0, 0});
  fb.clear_depth(1.0);
  VertexArrays a;
  a.count = positions.size() / 3;
  a.positions = {positions.data(), 3, 0};
  Renderer renderer(threads);
  EXPECT_TRUE(renderer.draw(fb, state, a, {mode, 0, a.count, {}}).ok());
  return fb;
}

double alpha_sum(const Framebuffer& fb) {
  double sum = 0;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i)
      sum += fb.color().at(i, j).a / 255.0;
  return sum;
}

TEST(SmoothPolygons, AlphaIsEachPixelsCoverageAndSumsToTheArea) {
  Rng rng{3506};
  for (int trial = 0; trial < 200; ++trial) {
    // Vertices on the fixed-point grid, so the rasterizer sees them exactly.
    std::vector<float> xy;
    for (int k = 0; k < 6; ++k)
      xy.push_back(float(std::floor(rng.uniform(2, kSide - 2) * kOne)) / kOne);
    Tri t;
    for (std::size_t k = 0; k < 3; ++k) {
      t.x[k] = std::int32_t(xy[2 * k] * kOne);
      t.y[k] = std::int32_t(xy[2 * k + 1] * kOne);
    }
    if (t.area() == 0) continue;
    if (t.area() < 0) {
      std::swap(t.x[1], t.x[2]);
      std::swap(t.y[1], t.y[2]);
    }
    RenderState s = window_state();
    s.polygon_smooth = true;
    const Framebuffer fb = draw(s, Primitive::triangles, xy, 1 + trial % 2);
    std::int64_t touched = 0;
    for (int j = 0; j < kSide; ++j) {
      for (int i = 0; i < kSide; ++i) {
        const Rgba8 p = fb.color().at(i, j);
        const double c = coverage(t, i, j);
        ASSERT_EQ(int(p.a), int(std::lround(c * 255))) << "trial " << trial;
        // Colour is written wherever the square is touched; alpha carries the coverage.
        ASSERT_EQ(int(p.r), c > 0 ? 255 : 0);
        touched += c > 0;
      }
    }
    ASSERT_NEAR(alpha_sum(fb), t.area(), 0.5 / 255 * double(touched) + 1e-9);
  }
}

TEST(SmoothPolygons, SaturateBlendingLeavesNoSeamAlongSharedEdges) {
  // The classic front-to-back antialiasing: GL_SRC_ALPHA_SATURATE, GL_ONE into a buffer
  // of alpha 0. A fan of triangles tiling a disc-like polygon must fill its interior
  // pixels wholly, shared edges included.
  RenderState s = window_state();
  s.polygon_smooth = true;
  s.blend.enabled = true;
  s.blend.src_rgb = s.blend.src_alpha = BlendFactor::src_alpha_saturate;
  s.blend.dst_rgb = s.blend.dst_alpha = BlendFactor::one;
  std::vector<float> xy;
  constexpr int kFan = 13;
  const double cx = 31.3, cy = 32.6, r = 25;
  const auto rim = [&](int k) {
    const double a = 2 * std::numbers::pi * k / kFan;
    return std::array<float, 2>{float(cx + r * std::cos(a)), float(cy + r * std::sin(a))};
  };
  for (int k = 0; k < kFan; ++k) {
    const auto p = rim(k), q = rim(k + 1);
    xy.insert(xy.end(), {float(cx), float(cy), p[0], p[1], q[0], q[1]});
  }
  const Framebuffer fb = draw(s, Primitive::triangles, xy);
  int interior = 0;
  for (int j = 0; j < kSide; ++j) {
    for (int i = 0; i < kSide; ++i) {
      const double dx = i + 0.5 - cx, dy = j + 0.5 - cy;
      // Well inside the inscribed circle of the 13-gon.
      if (std::sqrt(dx * dx + dy * dy) > r * std::cos(std::numbers::pi / kFan) - 1) continue;
      ++interior;
      ASSERT_GE(int(fb.color().at(i, j).r), 253) << i << "," << j;
    }
  }
  EXPECT_GT(interior, 1500);
}

TEST(SmoothPoints, AlphaIsTheDiscsCoverage) {
  Rng rng{3507};
  for (int trial = 0; trial < 100; ++trial) {
    RenderState s = window_state();
    s.point_smooth = true;
    s.point_size = rng.uniform(0.5, 20);
    // Centres on the fixed-point grid: the window transform keeps them exact.
    const auto grid = [&] { return float(std::floor(rng.uniform(12, kSide - 12) * kOne)) / kOne; };
    const float x = grid(), y = grid();
    const Framebuffer fb = draw(s, Primitive::points, {x, y}, 1 + trial % 2);
    const double r = std::max(s.point_size, 1.0) / 2;
    std::int64_t touched = 0;
    for (int j = 0; j < kSide; ++j) {
      for (int i = 0; i < kSide; ++i) {
        const double c = disc_pixel_coverage(x, y, r, i, j);
        ASSERT_EQ(int(fb.color().at(i, j).a), int(std::lround(c * 255))) << "trial " << trial;
        touched += c > 0;
      }
    }
    ASSERT_NEAR(alpha_sum(fb), std::numbers::pi * r * r, 0.5 / 255 * double(touched) + 1e-9);
  }
}

}  // namespace
}  // namespace rastrum::render3d
