// The renderers: the chaos game's bytes for every thread count, its agreement with the
// deterministic iteration, supersampling, condensation and colouring.
#include "rastrum/fractal/render.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace rastrum::fractal {
namespace {

RenderRegion fitted(const Ifs& ifs, int side) {
  return *fit(*attractor_bounds(ifs), side, side, default_region(side, side));
}

TEST(Chaos, SameBytesForEveryThreadCount) {
  for (const char* name : {"fern", "dragon"}) {
    const Ifs ifs = *ifs_preset(name);
    const RenderRegion region = fitted(ifs, 256);
    ChaosOptions options;
    options.points = 3 * kChaosChunk + 12345;  // several chunks and a short one
    options.threads = 1;
    const auto reference = chaos_game(ifs, region, options);
    ASSERT_TRUE(reference.ok()) << reference.error().message;
    // Every point starts in the attractor, which the fitted box holds: none is lost.
    EXPECT_EQ(reference->total(), options.points) << name;
    for (int threads : {2, 3, 8, 0}) {
      options.threads = threads;
      const auto other = chaos_game(ifs, region, options);
      ASSERT_TRUE(other.ok());
      EXPECT_EQ(other->counts, reference->counts) << name << " threads " << threads;
    }
    options.seed = 2;
    EXPECT_NE(chaos_game(ifs, region, options)->counts, reference->counts);
  }
}

TEST(Chaos, SupersamplingKeepsEveryPoint) {
  const Ifs ifs = *ifs_preset("sierpinski");
  const RenderRegion region = fitted(ifs, 128);
  ChaosOptions options;
  options.points = 200000;
  for (int k = 1; k <= 4; ++k) {
    options.supersample = k;
    const auto d = chaos_game(ifs, region, options);
    ASSERT_TRUE(d.ok());
    EXPECT_EQ(d->width, 128);
    EXPECT_EQ(d->total(), options.points);
  }
  options.supersample = 5;
  EXPECT_FALSE(chaos_game(ifs, region, options).ok());
}

TEST(Chaos, RefusesBadInput) {
  Ifs ifs = *ifs_preset("sierpinski");
  const RenderRegion region = fitted(ifs, 64);
  ChaosOptions options;
  options.points = kMaxChaosPoints + 1;
  EXPECT_FALSE(chaos_game(ifs, region, options).ok());
  options.points = 10;
  ifs.condensation.push_back({{0, 0}, {1, 0}, {0, 1}});
  EXPECT_EQ(chaos_game(ifs, region, options).error().message,
            "condensation sets need the deterministic method");
  ifs.condensation.clear();
  ifs.maps[0].transform = Mat3::affine(1, 0, 0, 0, 1, 0);
  EXPECT_FALSE(chaos_game(ifs, region, options).ok());
}

// Chebyshev distance (in pixels, capped at `cap`) from every pixel to the nearest set pixel.
std::vector<int> distance_to_set(const GrayImage& set, int cap) {
  const int w = set.width(), h = set.height();
  std::vector<int> d(std::size_t(w) * h, cap);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      if (set.at(i, j))
        for (int dj = -cap; dj <= cap; ++dj)
          for (int di = -cap; di <= cap; ++di) {
            const int x = i + di, y = j + dj;
            if (x < 0 || y < 0 || x >= w || y >= h) continue;
            int& v = d[std::size_t(y) * w + x];
            v = std::min(v, std::max(std::abs(di), std::abs(dj)));
          }
  return d;
}

TEST(Deterministic, AgreesWithTheChaosGame) {
  // At 256 x 256, iterated until stable: every pixel the chaos game reaches is in the
  // deterministic set or next to it (Chebyshev distance <= 1), and almost every set pixel
  // is reached by the chaos game or has a reached neighbour (all but 5 percent).
  for (const std::string& name : ifs_preset_names()) {
    const Ifs ifs = *ifs_preset(name);
    const RenderRegion region = fitted(ifs, 256);
    const auto det = deterministic_ifs(ifs, region, DeterministicOptions{200});
    ASSERT_TRUE(det.ok()) << det.error().message;
    // Rounding can end in a short cycle of nearly equal sets instead of a fixed one.
    EXPECT_GE(det->iterations, 5) << name;
    ChaosOptions options;
    options.points = 4'000'000;
    const auto chaos = chaos_game(ifs, region, options);
    ASSERT_TRUE(chaos.ok());
    const std::vector<int> to_set = distance_to_set(det->set, 3);
    int outside = 0;
    for (std::size_t p = 0; p < to_set.size(); ++p)
      if (chaos->counts[p] > 0 && to_set[p] > 1) ++outside;
    EXPECT_EQ(outside, 0) << name;

    GrayImage hit = *GrayImage::create(256, 256);
    for (std::size_t p = 0; p < to_set.size(); ++p)
      hit.pixels()[p] = chaos->counts[p] > 0 ? 255 : 0;
    const std::vector<int> to_hit = distance_to_set(hit, 3);
    int set_pixels = 0, unreached = 0;
    for (std::size_t p = 0; p < to_hit.size(); ++p)
      if (det->set.pixels()[p]) {
        ++set_pixels;
        unreached += to_hit[p] > 1 ? 1 : 0;
      }
    EXPECT_GT(set_pixels, 0);
    EXPECT_LE(unreached, set_pixels / 20) << name;
  }
}

TEST(Deterministic, CondensationIsAdded) {
  Ifs ifs;
  ifs.maps.push_back({Mat3::affine(0.5, 0, 0, 0, 0.5, 0), std::nullopt});
  ifs.condensation.push_back({{0.5, 0.5}, {1, 0.5}, {1, 1}, {0.5, 1}});
  // Attractor: the square [0.5, 1]^2 and its halvings towards the origin.
  const RenderRegion region = *fit(Box{0, 0, 1, 1}, 64, 64, {0, 0, 63, 63});
  const auto det = deterministic_ifs(ifs, region, DeterministicOptions{100});
  ASSERT_TRUE(det.ok()) << det.error().message;
  EXPECT_TRUE(det->stable);
  EXPECT_EQ(det->set.at(50, 50), 255);  // the condensation square
  EXPECT_EQ(det->set.at(20, 20), 255);  // its first image, [0.25, 0.5]^2
  EXPECT_EQ(det->set.at(50, 10), 0);    // nothing below the square
}

TEST(Colorize, PlainAndLogDensity) {
  DensityImage d;
  d.width = 3;
  d.height = 1;
  d.counts = {0, 1, 99};
  ColorOptions options;
  options.color = {10, 20, 30, 255};
  const Image plain = *colorize(d, options);
  EXPECT_EQ(plain.at(0, 0), (Rgba8{0, 0, 0, 0}));
  EXPECT_EQ(plain.at(1, 0), options.color);
  EXPECT_EQ(plain.at(2, 0), options.color);
  options.log_density = true;
  const Image log = *colorize(d, options);
  EXPECT_EQ(log.at(2, 0), options.color);
  EXPECT_EQ(log.at(1, 0).a, std::uint8_t(std::lround(255 * std::log(2.0) / std::log(100.0))));
  options.background = {255, 255, 255, 255};
  const Image over_white = *colorize(d, options);
  EXPECT_EQ(over_white.at(0, 0), options.background);
  EXPECT_EQ(over_white.at(1, 0).a, 255);
}

}  // namespace
}  // namespace rastrum::fractal
