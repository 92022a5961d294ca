#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>

#include "halftone/halftone_p.hpp"
#include "halftone/test_images.hpp"
#include "rastrum/halftone/dither.hpp"

namespace rastrum::halftone {
namespace {

// Share of the (mean-free) spectrum's power at radial frequencies below size / 8, by a
// direct 2D DFT: blue noise keeps little there, white noise about its area share.
double low_frequency_share(const ThresholdMap& map) {
  const int n = map.width;
  const double mean = (double(n) * n - 1) / 2;
  std::vector<std::complex<double>> rows(std::size_t(n * n));
  for (int y = 0; y < n; ++y) {
    for (int u = 0; u < n; ++u) {
      std::complex<double> s = 0;
      for (int x = 0; x < n; ++x) {
        s += (map.at(x, y) - mean) * std::polar(1.0, -2 * std::numbers::pi * u * x / n);
      }
      rows[std::size_t(y * n + u)] = s;
    }
  }
  double low = 0, total = 0;
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) {
      std::complex<double> s = 0;
      for (int y = 0; y < n; ++y)
        s += rows[std::size_t(y * n + u)] * std::polar(1.0, -2 * std::numbers::pi * v * y / n);
      const double power = std::norm(s);
      const int fu = std::min(u, n - u), fv = std::min(v, n - v);
      total += power;
      if (fu * fu + fv * fv < (n / 8) * (n / 8)) low += power;
    }
  }
  return low / total;
}

TEST(BlueNoise, IsADeterministicPermutation) {
  for (int size : {2, 3, 8, 17, 64}) {
    auto mask = blue_noise_mask(size, 7);
    ASSERT_TRUE(mask.ok()) << size;
    std::vector<std::uint32_t> sorted = mask->rank;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t k = 0; k < sorted.size(); ++k)
      ASSERT_EQ(sorted[k], k);
    EXPECT_EQ(*blue_noise_mask(size, 7), *mask);
  }
  EXPECT_NE(*blue_noise_mask(32, 1), *blue_noise_mask(32, 2));
  EXPECT_FALSE(blue_noise_mask(1).ok());
  EXPECT_FALSE(blue_noise_mask(129).ok());
}

TEST(BlueNoise, HasLessLowFrequencyEnergyThanWhiteNoise) {
  const ThresholdMap blue = *blue_noise_mask(64, 3);
  ThresholdMap white{64, 64, std::vector<std::uint32_t>(64 * 64)};
  std::iota(white.rank.begin(), white.rank.end(), 0u);
  std::uint64_t key = 99;
  for (std::size_t k = white.rank.size(); k > 1; --k) {
    key = detail::mix64(key);
    std::swap(white.rank[k - 1], white.rank[std::size_t(key % k)]);
  }
  const double blue_share = low_frequency_share(blue);
  const double white_share = low_frequency_share(white);
  RecordProperty("blue_low_share", std::to_string(blue_share));
  RecordProperty("white_low_share", std::to_string(white_share));
  EXPECT_LT(blue_share, white_share / 10) << blue_share << " vs " << white_share;
}

TEST(BlueNoise, EveryThresholdLevelIsEvenlySpread) {
  // At each fill fraction the lit pixels of the mask's 8 x 8 blocks differ little in count.
  const ThresholdMap mask = *blue_noise_mask(64, 5);
  for (std::uint32_t level : {409u, 1024u, 2048u, 3072u}) {
    int fewest = 64, most = 0;
    for (int by = 0; by < 64; by += 8) {
      for (int bx = 0; bx < 64; bx += 8) {
        int lit = 0;
        for (int y = 0; y < 8; ++y) {
          for (int x = 0; x < 8; ++x)
            lit += mask.at(bx + x, by + y) < level;
        }
        fewest = std::min(fewest, lit);
        most = std::max(most, lit);
      }
    }
    EXPECT_LE(most - fewest, 12) << level;
  }
}

}  // namespace
}  // namespace rastrum::halftone
