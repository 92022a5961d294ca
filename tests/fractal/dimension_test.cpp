// Similarity dimension against closed forms and Moran's equation; box counting against
// sets of known dimension rasterised exactly, and its counts against a brute-force count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <set>
#include <utility>
#include <vector>

#include "rastrum/core/gray_image.hpp"
#include "rastrum/fractal/dimension.hpp"
#include "rastrum/raster/line.hpp"
#include "support/splitmix.hpp"

namespace rastrum::fractal {
namespace {

using test_support::Rng;

Mat3 rotation_scale(double r, double theta, bool reflect, double tx = 0, double ty = 0) {
  const double c = r * std::cos(theta), s = r * std::sin(theta);
  // A reflection flips the second column.
  return reflect ? Mat3::affine(c, s, tx, s, -c, ty) : Mat3::affine(c, -s, tx, s, c, ty);
}

TEST(SimilarityDimension, EqualRatiosMatchClosedForms) {
  const std::vector<double> sierpinski(3, 0.5), koch(4, 1.0 / 3), cantor(2, 1.0 / 3);
  const std::vector<double> halves(2, 0.5), square(9, 1.0 / 3);
  EXPECT_DOUBLE_EQ(*similarity_dimension(sierpinski), std::log(3.0) / std::log(2.0));
  EXPECT_DOUBLE_EQ(*similarity_dimension(koch), std::log(4.0) / std::log(3.0));
  EXPECT_DOUBLE_EQ(*similarity_dimension(cantor), std::log(2.0) / std::log(3.0));
  EXPECT_DOUBLE_EQ(*similarity_dimension(halves), 1.0);
  EXPECT_DOUBLE_EQ(*similarity_dimension(square), 2.0);
  const std::vector<double> one{0.5};
  EXPECT_EQ(*similarity_dimension(one), 0.0);
}

TEST(SimilarityDimension, UnequalRatiosMatchClosedForms) {
  // 1/3 + 2/3 = 1: D = 1.
  const std::vector<double> thirds{1.0 / 3, 2.0 / 3};
  EXPECT_NEAR(*similarity_dimension(thirds), 1.0, 1e-12);
  // x = 2^-D solves x + 2 x^2 = 1, so x = 1/2 and D = 1.
  const std::vector<double> half_quarters{0.5, 0.25, 0.25};
  EXPECT_NEAR(*similarity_dimension(half_quarters), 1.0, 1e-12);
  // x + x^2 = 1: x = 1 / golden ratio, D = log(golden ratio) / log 2.
  const std::vector<double> half_quarter{0.5, 0.25};
  EXPECT_NEAR(*similarity_dimension(half_quarter), std::log(std::numbers::phi) / std::log(2.0),
              1e-12);
  // {1/3, 1/3, 1/9}: x = 3^-D solves 2 x + x^2 = 1, so x = sqrt 2 - 1.
  const std::vector<double> ninth{1.0 / 3, 1.0 / 3, 1.0 / 9};
  EXPECT_NEAR(*similarity_dimension(ninth), -std::log(std::sqrt(2.0) - 1) / std::log(3.0), 1e-12);
}

TEST(SimilarityDimension, RandomRatiosSolveMoransEquation) {
  Rng rng{20261213};
  for (int trial = 0; trial < 5000; ++trial) {
    std::vector<double> ratios(1 + rng.below(12));
    for (double& r : ratios)
      r = rng.uniform(0.001, 0.999);
    if (trial % 7 == 0) ratios.push_back(ratios[0]);  // repeated values among others
    auto d = similarity_dimension(ratios);
    ASSERT_TRUE(d.ok()) << d.error().message;
    double sum = 0;
    for (double r : ratios)
      sum += std::pow(r, *d);
    ASSERT_NEAR(sum, 1.0, 1e-12) << "trial " << trial << " D " << *d;
    ASSERT_GE(*d, 0.0);
  }
}

TEST(SimilarityDimension, RefusesRatiosOutsideTheOpenInterval) {
  EXPECT_FALSE(similarity_dimension(std::span<const double>{}).ok());
  for (double bad : {0.0, 1.0, -0.5, 1.5, std::nan(""), HUGE_VAL}) {
    const std::vector<double> ratios{0.5, bad};
    auto d = similarity_dimension(ratios);
    ASSERT_FALSE(d.ok()) << bad;
    EXPECT_NE(d.error().message.find("ratio 1"), std::string::npos) << d.error().message;
  }
}

TEST(IsSimilarity, RotationsAndReflectionsTimesAScale) {
  Rng rng{7};
  for (int trial = 0; trial < 2000; ++trial) {
    const double r = rng.uniform(0.01, 0.99), theta = rng.uniform(-4, 4);
    const Mat3 m = rotation_scale(r, theta, trial % 2 == 1, rng.uniform(-9, 9), 3);
    ASSERT_TRUE(is_similarity(m));
    ASSERT_NEAR(*similarity_ratio(m), r, 1e-14);
  }
  EXPECT_FALSE(is_similarity(Mat3::affine(0.5, 0.2, 0, 0, 0.5, 0)));  // shear
  EXPECT_FALSE(is_similarity(Mat3::affine(0.5, 0, 0, 0, 0.25, 0)));   // unequal scales
  Mat3 projective = Mat3::affine(0.5, 0, 0, 0, 0.5, 0);
  projective.m[2][0] = 0.1;
  EXPECT_FALSE(is_similarity(projective));
  EXPECT_FALSE(is_similarity(Mat3::affine(NAN, 0, 0, 0, 0.5, 0)));
  EXPECT_FALSE(similarity_ratio(Mat3::affine(0.5, 0, 0, 0, 0.25, 0)).ok());
}

TEST(SimilarityDimension, FromMaps) {
  const std::vector<Mat3> sierpinski{Mat3::affine(0.5, 0, 0, 0, 0.5, 0),
                                     Mat3::affine(0.5, 0, 0.5, 0, 0.5, 0),
                                     Mat3::affine(0.5, 0, 0.25, 0, 0.5, 0.5)};
  EXPECT_NEAR(*similarity_dimension(sierpinski), std::log(3.0) / std::log(2.0), 1e-12);
  // The Koch curve's four maps: two scalings by 1/3 and two rotated by +-60 degrees.
  const double third = 1.0 / 3, pi = std::numbers::pi;
  const std::vector<Mat3> koch{rotation_scale(third, 0, false),
                               rotation_scale(third, pi / 3, false, third, 0),
                               rotation_scale(third, -pi / 3, false, 0.5, 0.2886751345948129),
                               rotation_scale(third, 0, false, 2 * third, 0)};
  EXPECT_NEAR(*similarity_dimension(koch), std::log(4.0) / std::log(3.0), 1e-12);
  // A reflected map is still a similarity.
  const std::vector<Mat3> mirrored{rotation_scale(0.5, 0.3, true), rotation_scale(0.5, 1, false)};
  EXPECT_NEAR(*similarity_dimension(mirrored), 1.0, 1e-12);

  const std::vector<Mat3> with_shear{sierpinski[0], Mat3::affine(0.5, 0.3, 0, 0, 0.5, 0)};
  auto d = similarity_dimension(with_shear);
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message.find("map 1 is not a similarity"), std::string::npos)
      << d.error().message;
  const std::vector<Mat3> expanding{Mat3::affine(2, 0, 0, 0, 2, 0)};
  EXPECT_FALSE(similarity_dimension(expanding).ok());
  EXPECT_FALSE(similarity_dimension(std::span<const Mat3>{}).ok());
}

// Pascal's triangle mod 2 on a 2^k grid: pixel (i, j) is in the gasket iff i & j == 0.
GrayImage sierpinski_gasket(int side) {
  GrayImage image = *GrayImage::create(side, side);
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i)
      image.at(i, j) = (i & j) == 0 ? 255 : 0;
  return image;
}

// The Koch curve of `levels` subdivisions over [x0, x0 + length], built level by level.
std::vector<Point2i> koch_polyline(double x0, double y0, double length, int levels) {
  std::vector<Point2d> points{{x0, y0}, {x0 + length, y0}};
  const double c = 0.5, s = std::sqrt(3.0) / 6;
  for (int level = 0; level < levels; ++level) {
    std::vector<Point2d> next;
    next.reserve(points.size() * 4);
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      const Point2d a = points[k], b = points[k + 1];
      const Vec2d d = b - a;
      next.push_back(a);
      next.push_back(a + (1.0 / 3) * d);
      next.push_back(a + c * d + s * perp(d));
      next.push_back(a + (2.0 / 3) * d);
    }
    next.push_back(points.back());
    points = std::move(next);
  }
  std::vector<Point2i> pixels;
  for (const Point2d p : points)
    pixels.push_back({std::llround(p.x), std::llround(p.y)});
  return pixels;
}

GrayImage koch_curve() {
  Image image = *Image::create(4096, 1280, {0, 0, 0, 255});
  EXPECT_TRUE(
      raster::draw_polyline(image, koch_polyline(20, 20, 4056, 7), false, {255, 255, 255, 255})
          .ok());
  return to_gray(image);
}

TEST(BoxCount, SierpinskiGasket) {
  auto result = box_count(sierpinski_gasket(2048));
  ASSERT_TRUE(result.ok()) << result.error().message;
  const double expected = std::log(3.0) / std::log(2.0);
  EXPECT_NEAR(result->dimension, expected, 0.01 * expected)
      << "fit over " << result->min_box << ".." << result->max_box;
  // Sizes between powers of 2 see the gasket's gaps unevenly: the points wobble about the
  // line.
  EXPECT_GT(result->r_squared, 0.99);
  EXPECT_GE(result->min_box, 2);
  EXPECT_LE(result->max_box, 512);
}

TEST(BoxCount, KochCurve) {
  auto result = box_count(koch_curve());
  ASSERT_TRUE(result.ok()) << result.error().message;
  const double expected = std::log(4.0) / std::log(3.0);
  EXPECT_NEAR(result->dimension, expected, 0.01 * expected)
      << "fit over " << result->min_box << ".." << result->max_box;
  EXPECT_GT(result->r_squared, 0.99);
}

TEST(BoxCount, FilledSquareAndLine) {
  GrayImage square = *GrayImage::create(1500, 1200);
  for (int j = 100; j < 1124; ++j)
    for (int i = 200; i < 1224; ++i)
      square.at(i, j) = 1;
  auto result = box_count(square);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_NEAR(result->dimension, 2.0, 0.02);
  EXPECT_GT(result->r_squared, 0.999);

  Image line = *Image::create(2000, 2000, {0, 0, 0, 255});
  ASSERT_TRUE(raster::draw_line(line, {10, 30}, {1990, 1700}, {255, 255, 255, 255}).ok());
  auto line_result = box_count(to_gray(line));
  ASSERT_TRUE(line_result.ok()) << line_result.error().message;
  // A digital line has one pixel per column, fewer than the boxes a real line crosses at
  // small sizes: the slope climbs to 1 only over the first few sizes.
  EXPECT_NEAR(line_result->dimension, 1.0, 0.02);
}

TEST(BoxCount, CantorDustOnAPowerOfThreeGrid) {
  // Pixels whose base-3 digits in both coordinates avoid 1: dimension log 4 / log 3, on a
  // grid whose scales are powers of 3, not of the 2 the box sizes favour.
  const int side = 2187;
  GrayImage dust = *GrayImage::create(side, side);
  auto in_cantor = [](int v) {
    for (; v > 0; v /= 3)
      if (v % 3 == 1) return false;
    return true;
  };
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i)
      dust.at(i, j) = in_cantor(i) && in_cantor(j) ? 1 : 0;
  auto result = box_count(dust);
  ASSERT_TRUE(result.ok()) << result.error().message;
  const double expected = std::log(4.0) / std::log(3.0);
  EXPECT_NEAR(result->dimension, expected, 0.03 * expected)
      << "fit over " << result->min_box << ".." << result->max_box;
}

TEST(BoxCount, PointListIsBinnedAsARaster) {
  // The gasket's pixels as points, binned at the same resolution: the same counts.
  std::vector<Point2d> points;
  const int side = 1024;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i)
      if ((i & j) == 0) points.push_back({double(i) * 0.25 - 3, double(j) * 0.25 + 7});
  // A bounding square of side 255.75 binned into 1024 cells puts every point in its own
  // cell, in the gasket's pattern.
  auto from_points = box_count(points, side);
  auto from_raster = box_count(sierpinski_gasket(side));
  ASSERT_TRUE(from_points.ok()) << from_points.error().message;
  ASSERT_TRUE(from_raster.ok());
  EXPECT_NEAR(from_points->dimension, std::log(3.0) / std::log(2.0), 0.02);
  EXPECT_EQ(from_points->points.size(), from_raster->points.size());

  EXPECT_FALSE(box_count(std::span<const Point2d>{}).ok());
  const std::vector<Point2d> bad{{0, 0}, {NAN, 1}};
  EXPECT_FALSE(box_count(bad).ok());
  EXPECT_FALSE(box_count(points, 8).ok());
}

TEST(BoxCount, CountsMatchABruteForceCountAtEveryOffset) {
  Rng rng{99};
  for (int trial = 0; trial < 300; ++trial) {
    const int w = 40 + int(rng.below(90)), h = 40 + int(rng.below(90));
    GrayImage image = *GrayImage::create(w, h);
    const double density = rng.uniform(0.001, 0.3);
    int xmin = w, ymin = h;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        if (rng.unit() < density) {
          image.at(i, j) = 1;
          xmin = std::min(xmin, i);
          ymin = std::min(ymin, j);
        }
    image.at(int(rng.below(std::size_t(w))), 0) = 1;
    image.at(w - 1, int(rng.below(std::size_t(h)))) = 1;
    xmin = std::min(xmin, w - 1);
    ymin = 0;
    BoxCountOptions options;
    options.offsets_per_axis = 1 + int(rng.below(4));
    options.min_fit_sizes = 2;
    auto result = box_count(image, options);
    ASSERT_TRUE(result.ok()) << result.error().message;
    for (std::size_t k = 0; k < result->sizes.size(); ++k) {
      const int s = result->sizes[k];
      const int n = s == 1 ? 1 : std::min(options.offsets_per_axis, s);
      std::int64_t best = -1;
      for (int ty = 0; ty < n; ++ty)
        for (int tx = 0; tx < n; ++tx) {
          const int ox = tx * s / n, oy = ty * s / n;
          std::set<std::pair<int, int>> boxes;
          for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i)
              if (image.at(i, j) != 0) boxes.insert({(i - xmin + ox) / s, (j - ymin + oy) / s});
          if (best < 0 || std::int64_t(boxes.size()) < best) best = std::int64_t(boxes.size());
        }
      ASSERT_EQ(std::llround(std::exp(result->points[k].second)), best)
          << "trial " << trial << " size " << s;
      ASSERT_DOUBLE_EQ(result->points[k].first, std::log(1.0 / s));
    }
  }
}

TEST(BoxCount, RefusesSetsTooSmallToFit) {
  GrayImage empty = *GrayImage::create(64, 64);
  EXPECT_FALSE(box_count(empty).ok());
  GrayImage dot = empty;
  dot.at(3, 4) = 1;
  EXPECT_FALSE(box_count(dot).ok());
  BoxCountOptions bad;
  bad.offsets_per_axis = 0;
  EXPECT_FALSE(box_count(sierpinski_gasket(256), bad).ok());
}

}  // namespace
}  // namespace rastrum::fractal
