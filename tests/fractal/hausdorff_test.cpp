// The exact distance transform and the Hausdorff distances against brute force over every
// pair of pixels or points, plus the metric's laws (zero on equal sets, symmetry, the
// triangle inequality) and closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "rastrum/fractal/hausdorff.hpp"
#include "support/splitmix.hpp"

namespace rastrum::fractal {
namespace {

using test_support::Rng;
using i64 = std::int64_t;

GrayImage random_raster(Rng& rng, int w, int h, double density) {
  GrayImage image = *GrayImage::create(w, h);
  for (std::uint8_t& v : image.pixels())
    v = rng.unit() < density ? 255 : 0;
  if (std::none_of(image.pixels().begin(), image.pixels().end(), [](auto v) { return v; }))
    image.at(int(rng.below(std::size_t(w))), int(rng.below(std::size_t(h)))) = 1;
  return image;
}

i64 brute_force_squared_distance(const GrayImage& features, int i, int j) {
  i64 best = std::numeric_limits<i64>::max();
  for (int y = 0; y < features.height(); ++y)
    for (int x = 0; x < features.width(); ++x)
      if (features.at(x, y) != 0)
        best = std::min(best, i64(x - i) * (x - i) + i64(y - j) * (y - j));
  return best;
}

i64 brute_force_directed(const GrayImage& from, const GrayImage& to) {
  i64 worst = 0;
  for (int j = 0; j < from.height(); ++j)
    for (int i = 0; i < from.width(); ++i)
      if (from.at(i, j) != 0) worst = std::max(worst, brute_force_squared_distance(to, i, j));
  return worst;
}

TEST(DistanceTransform, MatchesBruteForceOnRandomRasters) {
  Rng rng{1213};
  for (int trial = 0; trial < 4000; ++trial) {
    const int w = 1 + int(rng.below(14)), h = 1 + int(rng.below(14));
    const double density = trial % 4 == 0 ? 0.02 : rng.uniform(0.0, 0.6);
    const GrayImage features = random_raster(rng, w, h, density);
    auto field = squared_distance_transform(features);
    ASSERT_TRUE(field.ok());
    ASSERT_EQ(field->width, w);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        ASSERT_EQ(field->at(i, j), brute_force_squared_distance(features, i, j))
            << "trial " << trial << " pixel " << i << "," << j;
  }
}

TEST(DistanceTransform, FewFeaturesInALargeRaster) {
  Rng rng{5};
  for (int trial = 0; trial < 6; ++trial) {
    GrayImage features = *GrayImage::create(300, 170);
    for (int k = 0; k < 1 + trial * 3; ++k)
      features.at(int(rng.below(300)), int(rng.below(170))) = 9;
    auto field = squared_distance_transform(features);
    ASSERT_TRUE(field.ok());
    for (int j = 0; j < 170; j += 3)
      for (int i = 0; i < 300; i += 7)
        ASSERT_EQ(field->at(i, j), brute_force_squared_distance(features, i, j));
  }
  // One feature in a corner: the far corner is at the squared diagonal.
  GrayImage corner = *GrayImage::create(1000, 700);
  corner.at(0, 0) = 1;
  EXPECT_EQ(squared_distance_transform(corner)->at(999, 699), i64(999) * 999 + i64(699) * 699);
  EXPECT_FALSE(squared_distance_transform(*GrayImage::create(5, 5)).ok());
  // The longest rows and columns the images allow, a feature at one end.
  for (const auto& [w, h] : {std::pair{kMaxImageSide, 1}, std::pair{1, kMaxImageSide}}) {
    GrayImage line = *GrayImage::create(w, h);
    line.at(0, 0) = 1;
    const i64 far = kMaxImageSide - 1;
    EXPECT_EQ(squared_distance_transform(line)->at(w - 1, h - 1), far * far);
  }
}

TEST(RasterHausdorff, MatchesBruteForceAndTheMetricLaws) {
  Rng rng{77};
  for (int trial = 0; trial < 1500; ++trial) {
    const int w = 1 + int(rng.below(12)), h = 1 + int(rng.below(12));
    const GrayImage a = random_raster(rng, w, h, rng.uniform(0, 0.4));
    const GrayImage b = random_raster(rng, w, h, rng.uniform(0, 0.4));
    const GrayImage c = random_raster(rng, w, h, rng.uniform(0, 0.4));
    const i64 expected = std::max(brute_force_directed(a, b), brute_force_directed(b, a));
    ASSERT_EQ(*squared_directed_hausdorff(a, b), brute_force_directed(a, b));
    ASSERT_EQ(*squared_hausdorff_distance(a, b), expected) << "trial " << trial;
    ASSERT_EQ(*squared_hausdorff_distance(b, a), expected);
    ASSERT_EQ(*hausdorff_distance(a, b), std::sqrt(double(expected)));
    ASSERT_EQ(*squared_hausdorff_distance(a, a), 0);
    const double ab = *hausdorff_distance(a, b), bc = *hausdorff_distance(b, c);
    ASSERT_LE(*hausdorff_distance(a, c), ab + bc + 1e-12);
  }
}

TEST(RasterHausdorff, ClosedFormsAndErrors) {
  GrayImage a = *GrayImage::create(50, 40), b = *GrayImage::create(50, 40);
  a.at(1, 2) = 1;
  b.at(4, 6) = 1;
  EXPECT_EQ(*hausdorff_distance(a, b), 5.0);
  b.at(1, 2) = 1;  // B now holds A: A's side is 0, B's far pixel is 5 away
  EXPECT_EQ(*squared_directed_hausdorff(a, b), 0);
  EXPECT_EQ(*squared_directed_hausdorff(b, a), 25);
  EXPECT_EQ(*hausdorff_distance(a, b), 5.0);
  EXPECT_FALSE(hausdorff_distance(a, *GrayImage::create(50, 41)).ok());
  EXPECT_FALSE(hausdorff_distance(a, *GrayImage::create(50, 40)).ok());
  EXPECT_FALSE(hausdorff_distance(*GrayImage::create(50, 40), a).ok());
}

std::vector<Point2d> random_points(Rng& rng, std::size_t n, int kind) {
  std::vector<Point2d> points(n);
  const double cx = rng.uniform(-50, 50), cy = rng.uniform(-50, 50);
  for (Point2d& p : points) {
    switch (kind) {
      case 0:  // uniform in a square
        p = {rng.uniform(-100, 100), rng.uniform(-100, 100)};
        break;
      case 1:  // a tight cluster and a few far away
        p = rng.unit() < 0.95 ? Point2d{cx + rng.uniform(-1, 1), cy + rng.uniform(-1, 1)}
                              : Point2d{rng.uniform(-1e4, 1e4), rng.uniform(-1e4, 1e4)};
        break;
      case 2:  // collinear, horizontal
        p = {rng.uniform(-100, 100), cy};
        break;
      case 3:  // on an integer lattice, with repeats and exact ties
        p = {double(rng.below(8)), double(rng.below(8))};
        break;
      default:  // far from the origin, spread thinly
        p = {1e9 + rng.uniform(0, 1e-3), -3e8 + rng.uniform(0, 10)};
        break;
    }
  }
  return points;
}

TEST(PointHausdorff, GridMatchesBruteForceExactly) {
  Rng rng{4242};
  for (int trial = 0; trial < 3000; ++trial) {
    const std::size_t n = 1 + rng.below(trial % 10 == 0 ? 600 : 60);
    const std::size_t m = 1 + rng.below(trial % 10 == 1 ? 600 : 60);
    const int kind_a = int(rng.below(5)), kind_b = trial % 3 == 0 ? kind_a : int(rng.below(5));
    const auto a = random_points(rng, n, kind_a), b = random_points(rng, m, kind_b);
    auto brute = hausdorff_distance_brute_force(a, b);
    auto grid = hausdorff_distance_grid(a, b);
    ASSERT_TRUE(brute.ok() && grid.ok());
    ASSERT_EQ(*grid, *brute) << "trial " << trial << " kinds " << kind_a << kind_b;
    ASSERT_EQ(*hausdorff_distance(a, b), *brute);
  }
}

TEST(PointHausdorff, LargeSetsMatchBruteForce) {
  Rng rng{8};
  for (int kind = 0; kind < 5; ++kind) {
    const auto a = random_points(rng, 3000, kind), b = random_points(rng, 2500, (kind + 1) % 5);
    ASSERT_EQ(*hausdorff_distance(a, b), *hausdorff_distance_brute_force(a, b)) << kind;
  }
}

TEST(PointHausdorff, MetricLaws) {
  Rng rng{31};
  for (int trial = 0; trial < 500; ++trial) {
    const auto a = random_points(rng, 1 + rng.below(200), int(rng.below(4)));
    const auto b = random_points(rng, 1 + rng.below(200), int(rng.below(4)));
    const auto c = random_points(rng, 1 + rng.below(200), int(rng.below(4)));
    ASSERT_EQ(*hausdorff_distance(a, a), 0.0);
    ASSERT_EQ(*hausdorff_distance(a, b), *hausdorff_distance(b, a));
    ASSERT_EQ(*hausdorff_distance_grid(a, b), *hausdorff_distance_grid(b, a));
    const double ab = *hausdorff_distance(a, b), bc = *hausdorff_distance(b, c);
    ASSERT_LE(*hausdorff_distance(a, c), (ab + bc) * (1 + 1e-14));
    // The order of the points does not matter.
    auto shuffled = a;
    std::reverse(shuffled.begin(), shuffled.end());
    ASSERT_EQ(*hausdorff_distance_grid(shuffled, b), *hausdorff_distance_grid(a, b));
  }
}

TEST(PointHausdorff, TheHutchinsonOperatorContracts) {
  // The notes' contractive system: the union of the images under maps of factor <= c
  // brings any two sets closer, h(W(A), W(B)) <= c h(A, B).
  Rng rng{2026};
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Mat3> maps;
    double c = 0;
    for (std::size_t k = 0, n = 1 + rng.below(4); k < n; ++k) {
      const double r = rng.uniform(0.1, 0.9), theta = rng.uniform(-3, 3);
      maps.push_back(Mat3::affine(r * std::cos(theta), -r * std::sin(theta), rng.uniform(-5, 5),
                                  r * std::sin(theta), r * std::cos(theta), rng.uniform(-5, 5)));
      c = std::max(c, r);
    }
    auto image = [&](const std::vector<Point2d>& set) {
      std::vector<Point2d> out;
      for (const Mat3& m : maps)
        for (const Point2d p : set)
          out.push_back(m.apply(p));
      return out;
    };
    const auto a = random_points(rng, 1 + rng.below(80), int(rng.below(4)));
    const auto b = random_points(rng, 1 + rng.below(80), int(rng.below(4)));
    const double before = *hausdorff_distance(a, b);
    ASSERT_LE(*hausdorff_distance(image(a), image(b)), c * before * (1 + 1e-12) + 1e-12)
        << "trial " << trial;
  }
}

TEST(PointHausdorff, ClosedFormsAndErrors) {
  const std::vector<Point2d> origin{{0, 0}}, three_four{{3, 4}}, pair{{0, 0}, {10, 0}};
  EXPECT_EQ(*hausdorff_distance(origin, three_four), 5.0);
  EXPECT_EQ(*hausdorff_distance_grid(origin, three_four), 5.0);
  EXPECT_EQ(*hausdorff_distance(pair, origin), 10.0);
  EXPECT_EQ(*hausdorff_distance_grid(origin, pair), 10.0);
  // The unit square's corners against its centre.
  const std::vector<Point2d> corners{{0, 0}, {1, 0}, {0, 1}, {1, 1}}, centre{{0.5, 0.5}};
  EXPECT_EQ(*hausdorff_distance_grid(corners, centre), std::sqrt(0.5));
  const std::vector<Point2d> empty, bad{{0, 0}, {NAN, 1}}, far{{HUGE_VAL, 0}};
  EXPECT_FALSE(hausdorff_distance(empty, origin).ok());
  EXPECT_FALSE(hausdorff_distance_grid(origin, empty).ok());
  EXPECT_FALSE(hausdorff_distance_brute_force(origin, bad).ok());
  EXPECT_FALSE(hausdorff_distance_grid(far, origin).ok());
}

}  // namespace
}  // namespace rastrum::fractal
