#include "rastrum/halftone/dither.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "halftone/test_images.hpp"

namespace rastrum::halftone {
namespace {

using testing::allowed_levels;

using testing::alpha_equal;
using testing::channel_values;
using testing::colour_field;
using testing::grey_ramp;
using testing::mean_colour;

bool subset(const std::set<int>& a, const std::set<int>& b) {
  return std::includes(b.begin(), b.end(), a.begin(), a.end());
}

bool is_permutation(const ThresholdMap& map) {
  std::vector<std::uint32_t> sorted = map.rank;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    if (sorted[k] != k) return false;
  }
  return sorted.size() == std::size_t(map.width) * std::size_t(map.height);
}

TEST(LevelValue, MatchesRoundedClosedForm) {
  for (int levels = 2; levels <= 256; ++levels) {
    for (int k = 0; k < levels; ++k) {
      // k * 255 / (levels - 1) is never a half-integer tie that float rounding could flip.
      EXPECT_EQ(level_value(k, levels), std::lround(k * 255.0 / (levels - 1)));
    }
  }
}

TEST(Threshold, RoundsToNearestLevelAndKeepsAlpha) {
  for (int levels : {2, 3, 4, 7, 16, 255, 256}) {
    const Image input = colour_field(64, 32, std::uint64_t(levels));
    Image out = input;
    ASSERT_TRUE(threshold(out, levels).ok());
    EXPECT_TRUE(alpha_equal(input, out));
    const std::set<int> allowed = allowed_levels(levels);
    for (std::size_t k = 0; k < out.pixels().size(); ++k) {
      const Rgba8 a = input.pixels()[k], b = out.pixels()[k];
      for (auto [in, got] : {std::pair{a.r, b.r}, {a.g, b.g}, {a.b, b.b}}) {
        ASSERT_TRUE(allowed.count(got));
        // Brute force: no allowed level is strictly nearer.
        for (int level : allowed)
          ASSERT_LE(std::abs(got - in), std::abs(level - in));
      }
    }
  }
  Image identity = colour_field(16, 16, 9);
  const Image before = identity;
  ASSERT_TRUE(threshold(identity, 256).ok());
  EXPECT_EQ(identity, before);
}

TEST(Threshold, RejectsBadLevels) {
  Image image = grey_ramp(8, 2);
  EXPECT_FALSE(threshold(image, 1).ok());
  EXPECT_FALSE(threshold(image, 257).ok());
  EXPECT_FALSE(ordered_dither(image, *bayer_matrix(2), 0).ok());
  EXPECT_FALSE(random_dither(image, 1, 300).ok());
}

TEST(Bayer, IsAPermutationWithTheRecursiveStructure) {
  for (int n = 1; n <= 256; n *= 2) {
    auto map = bayer_matrix(n);
    ASSERT_TRUE(map.ok()) << n;
    ASSERT_EQ(map->width, n);
    EXPECT_TRUE(is_permutation(*map)) << n;
    if (n == 1) continue;
    const ThresholdMap half = *bayer_matrix(n / 2);
    const int m = n / 2;
    const std::uint32_t offset[2][2] = {{0, 2}, {3, 1}};
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        ASSERT_EQ(map->at(x, y), 4 * half.at(x % m, y % m) + offset[y / m][x / m]);
      }
    }
  }
  const ThresholdMap b4 = *bayer_matrix(4);
  const std::vector<std::uint32_t> expected = {0, 8,  2, 10, 12, 4, 14, 6,
                                               3, 11, 1, 9,  15, 7, 13, 5};
  EXPECT_EQ(b4.rank, expected);
  for (int bad : {0, -4, 3, 6, 100, 512})
    EXPECT_FALSE(bayer_matrix(bad).ok()) << bad;
}

TEST(OrderedDither, UniformGreyKeepsItsMeanOverATile) {
  for (int levels : {2, 3, 5}) {
    const ThresholdMap map = *bayer_matrix(16);
    for (int v = 0; v < 256; ++v) {
      Image image = *Image::create(16, 16, {std::uint8_t(v), std::uint8_t(v), std::uint8_t(v), 7});
      ASSERT_TRUE(ordered_dither(image, map, levels).ok());
      EXPECT_TRUE(subset(channel_values(image), allowed_levels(levels)));
      // 256 thresholds: the mean is within half a threshold step of one level interval
      // (plus the rounding of levels to 8 bits).
      const double step = 255.0 / (levels - 1);
      EXPECT_NEAR(mean_colour(image), v, step / 512.0 + 0.5 + 1e-9) << v << " " << levels;
      EXPECT_EQ(image.at(3, 3).a, 7);
    }
  }
}

TEST(OrderedDither, RejectsAMapThatIsNotAPermutation) {
  Image image = grey_ramp(8, 8);
  EXPECT_FALSE(ordered_dither(image, ThresholdMap{2, 2, {0, 1, 1, 3}}, 2).ok());
  EXPECT_FALSE(ordered_dither(image, ThresholdMap{2, 2, {0, 1, 2}}, 2).ok());
  EXPECT_FALSE(ordered_dither(image, ThresholdMap{}, 2).ok());
}

TEST(RandomDither, DeterministicUnbiasedAndSeedDependent) {
  const Image input = grey_ramp(256, 64);
  Image a = input, b = input, c = input;
  ASSERT_TRUE(random_dither(a, 42).ok());
  ASSERT_TRUE(random_dither(b, 42).ok());
  ASSERT_TRUE(random_dither(c, 43).ok());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_TRUE(alpha_equal(input, a));
  EXPECT_TRUE(subset(channel_values(a), allowed_levels(2)));
  // 49152 Bernoulli draws per channel: the standard deviation of the mean is below 0.6.
  EXPECT_NEAR(mean_colour(a), mean_colour(input), 3.0);
  for (Rgba8 p : a.pixels())
    ASSERT_TRUE(p.r == p.g && p.g == p.b);  // greys stay grey
  Image multi = input;
  ASSERT_TRUE(random_dither(multi, 5, 4).ok());
  EXPECT_TRUE(subset(channel_values(multi), allowed_levels(4)));
  EXPECT_NEAR(mean_colour(multi), mean_colour(input), 1.5);
}

TEST(HalftoneCell, EachLevelContainsThePreviousOne) {
  for (CellOrder order : {CellOrder::clustered, CellOrder::dispersed}) {
    for (int n = 1; n <= 16; ++n) {
      auto cell = halftone_cell(n, order);
      if (order == CellOrder::dispersed && !std::has_single_bit(unsigned(n))) {
        EXPECT_FALSE(cell.ok());
        continue;
      }
      ASSERT_TRUE(cell.ok());
      ASSERT_TRUE(is_permutation(*cell));
      // Pattern k = {rank < k}: n^2 + 1 patterns, each one pixel more than the last.
      std::vector<bool> previous(std::size_t(n * n), false);
      for (int k = 1; k <= n * n; ++k) {
        int added = 0;
        for (std::size_t p = 0; p < previous.size(); ++p) {
          const bool on = cell->rank[p] < std::uint32_t(k);
          ASSERT_TRUE(on || !previous[p]);
          added += on && !previous[p];
          previous[p] = on;
        }
        ASSERT_EQ(added, 1);
      }
    }
  }
  EXPECT_FALSE(halftone_cell(0, CellOrder::clustered).ok());
  EXPECT_FALSE(halftone_cell(17, CellOrder::clustered).ok());
  EXPECT_FALSE(halftone_cell(4, CellOrder::random).ok());
}

TEST(HalftoneCell, ClusteredDotGrowsFromTheCentre) {
  const ThresholdMap cell = *halftone_cell(5, CellOrder::clustered);
  EXPECT_EQ(cell.at(2, 2), 0u);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 5; ++x) {
      for (int y2 = 0; y2 < 5; ++y2) {
        for (int x2 = 0; x2 < 5; ++x2) {
          const int d = (x - 2) * (x - 2) + (y - 2) * (y - 2);
          const int d2 = (x2 - 2) * (x2 - 2) + (y2 - 2) * (y2 - 2);
          if (d < d2) {
            EXPECT_LT(cell.at(x, y), cell.at(x2, y2));
          }
        }
      }
    }
  }
}

TEST(Halftone, BlocksShowTheLevelNearestTheirMean) {
  for (CellOrder order : {CellOrder::clustered, CellOrder::dispersed, CellOrder::random}) {
    const int n = 4;
    const Image input = colour_field(64, 48, 3);
    Image out = input;
    ASSERT_TRUE(halftone(out, n, order, 11).ok());
    EXPECT_TRUE(alpha_equal(input, out));
    EXPECT_TRUE(subset(channel_values(out), {0, 255}));
    for (int by = 0; by < 48; by += n) {
      for (int bx = 0; bx < 64; bx += n) {
        double in_sum = 0, out_count = 0;
        for (int y = 0; y < n; ++y) {
          for (int x = 0; x < n; ++x) {
            in_sum += input.at(bx + x, by + y).g;
            out_count += out.at(bx + x, by + y).g == 255;
          }
        }
        // The number of white pixels is the level, within half a level of the mean.
        EXPECT_LE(std::abs(out_count - in_sum / 255.0), 0.5 + 1e-9);
      }
    }
  }
  Image a = colour_field(32, 32, 1), b = a, c = a;
  ASSERT_TRUE(halftone(a, 4, CellOrder::random, 1).ok());
  ASSERT_TRUE(halftone(b, 4, CellOrder::random, 1).ok());
  ASSERT_TRUE(halftone(c, 4, CellOrder::random, 2).ok());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_FALSE(halftone(a, 0, CellOrder::random).ok());
  EXPECT_FALSE(halftone(a, 3, CellOrder::dispersed).ok());
}

TEST(Halftone, PartialBlocksAtTheEdgesStayInBounds) {
  Image image = grey_ramp(37, 23);
  ASSERT_TRUE(halftone(image, 5, CellOrder::clustered).ok());
  EXPECT_TRUE(subset(channel_values(image), {0, 255}));
  Image white = *Image::create(7, 3, {255, 255, 255, 255});
  ASSERT_TRUE(halftone(white, 4, CellOrder::clustered).ok());
  EXPECT_EQ(channel_values(white), std::set<int>{255});
}

}  // namespace
}  // namespace rastrum::halftone
