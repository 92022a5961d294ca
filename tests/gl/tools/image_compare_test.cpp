#include "image_compare.hpp"

#include <gtest/gtest.h>

#include <cstdint>

#include "support/splitmix.hpp"

namespace rastrum::gl_conformance {
namespace {

using test_support::Rng;

Image filled(int w, int h, Rgba8 c) {
  Result<Image> made = Image::create(w, h, c);
  EXPECT_TRUE(made.ok());
  return std::move(made.value());
}

// A disc of radius r centred at (cx, cy) on black, sampled at pixel centres.
Image disc(int w, int h, double cx, double cy, double r, Rgba8 c) {
  Image img = filled(w, h, {0, 0, 0, 255});
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const double dx = i + 0.5 - cx, dy = j + 0.5 - cy;
      if (dx * dx + dy * dy <= r * r) img.at(i, j) = c;
    }
  return img;
}

// Random blocky picture whose outer two rows and columns are one colour, so a translated
// copy only ever shows colours that lie within one pixel of where they were.
Image random_blocks(Rng& rng, int w, int h) {
  Image img = filled(w, h, {10, 20, 30, 255});
  for (int j = 2; j < h - 2; ++j)
    for (int i = 2; i < w - 2; ++i) {
      const std::uint64_t cell = (std::uint64_t(i / 3) * 7919u + std::uint64_t(j / 3) * 104729u);
      const std::uint64_t bits = (cell * 0x9e3779b97f4a7c15ull) ^ rng.state;
      img.at(i, j) = {std::uint8_t(bits >> 8), std::uint8_t(bits >> 24), std::uint8_t(bits >> 40),
                      255};
    }
  return img;
}

TEST(ImageCompare, IdenticalImagesHaveNoDifference) {
  const Image a = disc(64, 48, 30, 20, 12, {200, 100, 50, 255});
  Result<CompareStats> s = compare_images(a, a);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->pixels, 64 * 48);
  EXPECT_EQ(s->over_1, 0);
  EXPECT_EQ(s->over_8, 0);
  EXPECT_EQ(s->unexplained, 0);
  EXPECT_EQ(s->max_difference, 0);
}

TEST(ImageCompare, SizeMismatchIsAnError) {
  EXPECT_FALSE(compare_images(filled(4, 4, {}), filled(4, 5, {})).ok());
  EXPECT_FALSE(difference_image(filled(4, 4, {}), filled(5, 4, {})).ok());
}

TEST(ImageCompare, OneLevelNoiseStaysBelowTheFirstThreshold) {
  Rng rng{7};
  Image a = filled(40, 40, {128, 128, 128, 255});
  Image b = a;
  for (Rgba8& p : b.pixels()) {
    p.r = std::uint8_t(p.r + int(rng.below(3)) - 1);
    p.b = std::uint8_t(p.b + int(rng.below(3)) - 1);
  }
  Result<CompareStats> s = compare_images(a, b);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->over_1, 0);
  EXPECT_LE(s->max_difference, 1);
}

TEST(ImageCompare, SmallNoiseCountsAboveOneButMatches) {
  Image a = filled(10, 10, {100, 100, 100, 255});
  Image b = a;
  b.at(3, 4).g = 105;  // 5 levels
  b.at(6, 6).r = 108;  // 8 levels: still a match
  Result<CompareStats> s = compare_images(a, b);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->over_1, 2);
  EXPECT_EQ(s->over_8, 0);
  EXPECT_EQ(s->unexplained, 0);
  EXPECT_EQ(s->max_difference, 8);
}

TEST(ImageCompare, EdgeShiftedByOnePixelIsExplained) {
  const Image a = disc(64, 64, 32, 32, 15, {255, 255, 255, 255});
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy) {
      const Image b = disc(64, 64, 32 + dx, 32 + dy, 15, {255, 255, 255, 255});
      Result<CompareStats> s = compare_images(a, b);
      ASSERT_TRUE(s.ok());
      if (dx != 0 || dy != 0) {
        EXPECT_GT(s->over_8, 0);
      }
      EXPECT_EQ(s->unexplained, 0) << dx << "," << dy;
    }
}

TEST(ImageCompare, EdgeShiftedByTwoPixelsIsNot) {
  const Image a = disc(64, 64, 32, 32, 15, {255, 255, 255, 255});
  const Image b = disc(64, 64, 34, 32, 15, {255, 255, 255, 255});
  Result<CompareStats> s = compare_images(a, b);
  ASSERT_TRUE(s.ok());
  EXPECT_GT(s->unexplained, 0);
  EXPECT_EQ(s->max_difference, 255);
}

TEST(ImageCompare, MissingObjectIsUnexplainedInBothDirections) {
  const Image a = disc(32, 32, 16, 16, 6, {0, 255, 0, 255});
  const Image b = filled(32, 32, {0, 0, 0, 255});
  Result<CompareStats> ab = compare_images(a, b);
  Result<CompareStats> ba = compare_images(b, a);
  ASSERT_TRUE(ab.ok() && ba.ok());
  // Inside the disc, away from its rim, nothing nearby matches.
  EXPECT_GT(ab->unexplained, 50);
  EXPECT_EQ(ab->unexplained, ba->unexplained);
  EXPECT_EQ(ab->over_8, ba->over_8);
}

TEST(ImageCompare, ThinLineMissingInOneImageIsUnexplained) {
  // Only one direction fails: the black of b is found beside the line in a, but the line's
  // colour has no match anywhere near in b.
  Image a = filled(20, 20, {0, 0, 0, 255});
  const Image b = a;
  for (int i = 0; i < 20; ++i)
    a.at(i, 10) = {255, 0, 0, 255};
  Result<CompareStats> s = compare_images(a, b);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->over_8, 20);
  EXPECT_EQ(s->unexplained, 20);
}

TEST(ImageCompare, AlphaIsIgnoredUnlessAsked) {
  const Image a = filled(4, 4, {10, 10, 10, 255});
  const Image b = filled(4, 4, {10, 10, 10, 0});
  Result<CompareStats> rgb = compare_images(a, b);
  Result<CompareStats> rgba = compare_images(a, b, CompareOptions{.compare_alpha = true});
  ASSERT_TRUE(rgb.ok() && rgba.ok());
  EXPECT_EQ(rgb->max_difference, 0);
  EXPECT_EQ(rgba->max_difference, 255);
  EXPECT_EQ(rgba->unexplained, 16);
}

// Seeded property test: translating a picture by one pixel in any direction explains every
// pixel, the counts nest, and the measure is symmetric.
TEST(ImageCompare, RandomTranslationsByOnePixelAreExplained) {
  Rng rng{20261213};
  for (int round = 0; round < 2000; ++round) {
    const int w = 8 + int(rng.below(20)), h = 8 + int(rng.below(20));
    const Image a = random_blocks(rng, w, h);
    const int dx = int(rng.below(3)) - 1, dy = int(rng.below(3)) - 1;
    Image b = filled(w, h, {10, 20, 30, 255});
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const int si = i - dx, sj = j - dy;
        if (si >= 0 && si < w && sj >= 0 && sj < h) b.at(i, j) = a.at(si, sj);
      }
    Result<CompareStats> ab = compare_images(a, b);
    Result<CompareStats> ba = compare_images(b, a);
    ASSERT_TRUE(ab.ok() && ba.ok());
    EXPECT_EQ(ab->unexplained, 0) << "round " << round;
    EXPECT_LE(ab->over_8, ab->over_1);
    EXPECT_LE(ab->over_1, ab->pixels);
    EXPECT_EQ(ab->over_1, ba->over_1);
    EXPECT_EQ(ab->over_8, ba->over_8);
    EXPECT_EQ(ab->unexplained, ba->unexplained);
    EXPECT_EQ(ab->max_difference, ba->max_difference);
  }
}

// Brute force over random small images: the counts equal a direct recount with the
// neighbourhoods written out as explicit offset lists.
TEST(ImageCompare, CountsAgreeWithDirectRecount) {
  Rng rng{99};
  for (int round = 0; round < 1000; ++round) {
    const int w = 1 + int(rng.below(7)), h = 1 + int(rng.below(7));
    Image a = filled(w, h, {}), b = filled(w, h, {});
    for (int k = 0; k < w * h; ++k) {
      // Few distinct levels so that matches within 8 happen often.
      auto level = [&] { return std::uint8_t(rng.below(4) * 6); };
      a.pixels()[k] = {level(), level(), level(), 255};
      b.pixels()[k] = {level(), level(), level(), 255};
    }
    std::int64_t over1 = 0, over8 = 0, unexplained = 0;
    int max_d = 0;
    auto diff = [](Rgba8 p, Rgba8 q) {
      int d = 0;
      for (int c : {int(p.r) - q.r, int(p.g) - q.g, int(p.b) - q.b})
        d = std::max(d, c < 0 ? -c : c);
      return d;
    };
    auto found = [&](const Image& from, const Image& in, int i, int j) {
      static constexpr int kOffsets[9][2] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {0, 0},
                                             {1, 0},   {-1, 1}, {0, 1},  {1, 1}};
      for (const auto& o : kOffsets) {
        const int x = i + o[0], y = j + o[1];
        if (x < 0 || y < 0 || x >= w || y >= h) continue;
        if (diff(from.at(i, j), in.at(x, y)) <= 8) return true;
      }
      return false;
    };
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const int d = diff(a.at(i, j), b.at(i, j));
        max_d = std::max(max_d, d);
        over1 += d > 1;
        over8 += d > 8;
        unexplained += !(found(a, b, i, j) && found(b, a, i, j));
      }
    Result<CompareStats> s = compare_images(a, b);
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s->over_1, over1);
    EXPECT_EQ(s->over_8, over8);
    EXPECT_EQ(s->unexplained, unexplained);
    EXPECT_EQ(s->max_difference, max_d);
  }
}

TEST(ImageCompare, DifferenceImageMarksEachClass) {
  Image a = filled(9, 3, {100, 100, 100, 255});
  Image b = a;
  b.at(1, 1).r = 104;                 // above one level: blue
  a.at(4, 1) = {255, 255, 255, 255};  // a one-pixel shift of a white dot: yellow
  b.at(5, 1) = {255, 255, 255, 255};
  b.at(8, 1) = {0, 0, 0, 255};  // no black anywhere near in a: red
  Result<Image> d = difference_image(a, b);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->at(0, 0), (Rgba8{25, 25, 25, 255}));
  EXPECT_EQ(d->at(1, 1), (Rgba8{40, 80, 255, 255}));
  EXPECT_EQ(d->at(4, 1), (Rgba8{255, 220, 0, 255}));
  EXPECT_EQ(d->at(5, 1), (Rgba8{255, 220, 0, 255}));
  EXPECT_EQ(d->at(8, 1), (Rgba8{255, 0, 0, 255}));
}

}  // namespace
}  // namespace rastrum::gl_conformance
