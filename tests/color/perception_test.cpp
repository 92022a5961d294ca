// Perception helpers: power-law gamma, mixing in linear light, the notes' equal-looking
// intensity series against its closed form, dynamic range and contrast.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "rastrum/color/perception.hpp"

namespace {

using namespace rastrum::color;

TEST(ColorGamma, PowerLawRoundTripsAndRejectsBadGamma) {
  EXPECT_DOUBLE_EQ(*gamma_encode(0.5, 2.2), std::pow(0.5, 1 / 2.2));
  EXPECT_DOUBLE_EQ(*gamma_decode(0.5, 2.2), std::pow(0.5, 2.2));
  EXPECT_DOUBLE_EQ(*gamma_encode(-0.5, 2.0), -std::sqrt(0.5));
  for (int i = 0; i <= 1000; ++i) {
    const double v = i / 1000.0;
    EXPECT_NEAR(*gamma_decode(*gamma_encode(v, 2.4), 2.4), v, 1e-15);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(gamma_encode(0.5, 0.0).ok());
  EXPECT_FALSE(gamma_encode(0.5, -1.0).ok());
  EXPECT_FALSE(gamma_decode(0.5, nan).ok());
  EXPECT_FALSE(gamma_decode(nan, 2.2).ok());
}

TEST(ColorMix, LinearLightIsBrighterThanEncodedMixing) {
  const Triple black{0, 0, 0}, white{1, 1, 1};
  const Triple lin = mix_linear(black, white, 0.5);
  const Triple enc = mix_encoded(black, white, 0.5);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(lin[i], srgb_encode(0.5), 1e-15);
    EXPECT_NEAR(lin[i], 0.735357, 1e-6);
    EXPECT_DOUBLE_EQ(enc[i], 0.5);
  }
  const Triple a{0.1, 0.7, 0.3}, b{0.9, 0.2, 0.6};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(mix_linear(a, b, 0)[i], a[i], 1e-15);
    EXPECT_NEAR(mix_linear(a, b, 1)[i], b[i], 1e-15);
  }
  // The linear mix's luminance is the mix of luminances (light adds).
  const Triple m = mix_linear(a, b, 0.25);
  const double ym = linear_rgb_to_xyz(srgb_to_linear_rgb(m))[1];
  const double ya = linear_rgb_to_xyz(srgb_to_linear_rgb(a))[1];
  const double yb = linear_rgb_to_xyz(srgb_to_linear_rgb(b))[1];
  EXPECT_NEAR(ym, 0.75 * ya + 0.25 * yb, 1e-14);
}

TEST(ColorIntensity, SeriesFollowsTheNotes) {
  // I0 = 0.01: n = ceil(ln 100 / ln 1.01) = ceil(462.8) = 463.
  EXPECT_EQ(*just_noticeable_steps(0.01), 463u);
  const auto series = *intensity_series(0.01);
  ASSERT_EQ(series.size(), 464u);
  EXPECT_EQ(series.front(), 0.01);
  EXPECT_EQ(series.back(), 1.0);
  const double r = *intensity_ratio(0.01, 463);
  EXPECT_LE(r, 1.01);
  EXPECT_NEAR(std::pow(r, 463) * 0.01, 1.0, 1e-13);
  for (std::size_t k = 1; k < series.size(); ++k)
    EXPECT_NEAR(series[k] / series[k - 1], r, 1e-12);
}

// Closed form I0^(1 - k/n) over seeded I0 and n.
TEST(ColorIntensity, SeriesMatchesTheClosedForm) {
  std::uint64_t state = 5;
  for (int trial = 0; trial < 2000; ++trial) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double i0 = std::exp(-double(state >> 11) * 0x1.0p-53 * 10.0) * 0.999;
    if (!(i0 > 0.0 && i0 < 1.0)) continue;
    const std::size_t n = 1 + (state >> 40) % 300;
    const auto series = intensity_series(i0, n);
    ASSERT_TRUE(series.ok());
    ASSERT_EQ(series->size(), n + 1);
    for (std::size_t k = 0; k <= n; ++k)
      EXPECT_NEAR((*series)[k], std::pow(i0, 1.0 - double(k) / double(n)), 1e-12);
    const std::size_t jnd = *just_noticeable_steps(i0);
    EXPECT_LE(*intensity_ratio(i0, jnd), 1.01 * (1 + 1e-15));
    if (jnd > 1) {
      EXPECT_GT(*intensity_ratio(i0, jnd - 1), 1.01);
    }
  }
}

TEST(ColorIntensity, InvalidArgumentsAreErrors) {
  EXPECT_FALSE(intensity_series(0.0).ok());
  EXPECT_FALSE(intensity_series(1.0).ok());
  EXPECT_FALSE(intensity_series(-0.5).ok());
  EXPECT_FALSE(intensity_series(std::nan("")).ok());
  EXPECT_FALSE(intensity_series(0.5, 0).ok());
  EXPECT_FALSE(intensity_series(0.5, kMaxIntensitySteps + 1).ok());
  // Even the smallest positive double needs fewer than 75,000 steps.
  EXPECT_LT(*just_noticeable_steps(std::numeric_limits<double>::denorm_min()), 75000u);
  EXPECT_EQ(*just_noticeable_steps(0.999), 1u);
}

TEST(ColorContrast, DynamicRangeWeberMichelson) {
  EXPECT_DOUBLE_EQ(*dynamic_range(0.01, 1.0), 100.0);
  EXPECT_DOUBLE_EQ(*dynamic_range(2.0, 500.0), 250.0);
  EXPECT_FALSE(dynamic_range(0.0, 1.0).ok());
  EXPECT_FALSE(dynamic_range(2.0, 1.0).ok());
  EXPECT_NEAR(*weber_contrast(1.1, 1.0), 0.1, 1e-15);
  EXPECT_DOUBLE_EQ(*weber_contrast(0.5, 1.0), -0.5);
  EXPECT_FALSE(weber_contrast(1.0, 0.0).ok());
  EXPECT_DOUBLE_EQ(*michelson_contrast(1.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(*michelson_contrast(3.0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(*michelson_contrast(2.0, 2.0), 0.0);
  EXPECT_FALSE(michelson_contrast(1.0, 2.0).ok());
  EXPECT_FALSE(michelson_contrast(0.0, 0.0).ok());
  EXPECT_FALSE(michelson_contrast(1.0, -0.1).ok());
}

}  // namespace
