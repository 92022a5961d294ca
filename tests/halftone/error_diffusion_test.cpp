#include "rastrum/halftone/error_diffusion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "halftone/halftone_p.hpp"
#include "halftone/test_images.hpp"
#include "rastrum/halftone/dither.hpp"

namespace rastrum::halftone {
namespace {

using testing::allowed_levels;

using testing::alpha_equal;
using testing::channel_values;
using testing::colour_field;
using testing::grey_ramp;
using testing::mean_colour;

// The sRGB transfer function (IEC 61966-2-1), written out here as the test's own oracle.
double srgb_to_linear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

double mean_linear(const Image& image) {
  double sum = 0;
  for (Rgba8 p : image.pixels()) {
    for (int v : {p.r, p.g, p.b})
      sum += srgb_to_linear(v / 255.0);
  }
  return sum / (3.0 * double(image.pixels().size()));
}

TEST(Kernels, WeightsSumToTheDivisorExceptAtkinson) {
  ASSERT_EQ(diffusion_kernels().size(), 6u);
  for (const DiffusionKernel& k : diffusion_kernels()) {
    int total = 0;
    for (const DiffusionTap& t : k.taps)
      total += t.weight;
    if (k.name == "atkinson") {
      EXPECT_EQ(total * 8, 6 * k.divisor);
    } else {
      EXPECT_EQ(total, k.divisor) << k.name;
    }
  }
  EXPECT_EQ(diffusion_kernel(KernelId::floyd_steinberg).divisor, 16);
  EXPECT_EQ(diffusion_kernel(KernelId::jarvis_judice_ninke).taps.size(), 12u);
  EXPECT_EQ(diffusion_kernel(KernelId::stucki).divisor, 42);
  EXPECT_EQ(diffusion_kernel(KernelId::burkes).taps.size(), 7u);
  EXPECT_EQ(diffusion_kernel(KernelId::sierra).taps.size(), 10u);
  EXPECT_EQ(diffusion_kernel(KernelId::atkinson).name, "atkinson");
}

// The mean tone of a 256 x 64 linear grey ramp, per kernel, with and without serpentine
// scanning, measured relative to full scale.
TEST(ErrorDiffusion, EveryKernelKeepsTheMeanToneOfAGreyRamp) {
  const Image ramp = grey_ramp(256, 64);
  const double target = mean_colour(ramp);
  for (const DiffusionKernel& k : diffusion_kernels()) {
    for (bool serpentine : {false, true}) {
      Image out = ramp;
      ASSERT_TRUE(error_diffuse(out, k, {2, serpentine, false}).ok());
      const double drift = std::abs(mean_colour(out) - target) / 255.0;
      RecordProperty(std::string(k.name) + (serpentine ? "_serpentine" : ""),
                     std::to_string(drift * 100.0));
      // Atkinson passes here only because its losses near black and white mirror each
      // other over a symmetric ramp; the flat-grey tests below show the loss itself.
      EXPECT_LE(drift, 0.005) << k.name << " serpentine " << serpentine;
    }
  }
}

double flat_grey_mean(const DiffusionKernel& kernel, int v, bool serpentine) {
  const auto c = static_cast<std::uint8_t>(v);
  Image image = *Image::create(128, 128, {c, c, c, 255});
  EXPECT_TRUE(error_diffuse(image, kernel, {2, serpentine, false}).ok());
  return mean_colour(image);
}

// Every flat grey 0..255 on 128 x 128: the kernels that pass on all their error keep the
// tone within 0.6 % of full scale (the last rows and columns push some error off the
// image, which is the excess over 0.5 % for the three-row kernels at this size).
TEST(ErrorDiffusion, FullKernelsKeepEveryFlatGrey) {
  for (const DiffusionKernel& k : diffusion_kernels()) {
    if (k.name == "atkinson") continue;
    for (bool serpentine : {false, true}) {
      for (int v = 0; v < 256; ++v) {
        EXPECT_LE(std::abs(flat_grey_mean(k, v, serpentine) - v) / 255.0, 0.006)
            << k.name << " grey " << v;
      }
    }
  }
}

// Atkinson drops a quarter of every error, so flat greys drift towards the nearer extreme:
// darker below mid-grey, lighter above, nearly mirrored, and kept within 0.5 % only at 125..130.
TEST(ErrorDiffusion, AtkinsonLosesToneAwayFromMidGrey) {
  const DiffusionKernel& k = diffusion_kernel(KernelId::atkinson);
  double worst = 0;
  for (int v = 0; v < 256; ++v) {
    const double drift = (flat_grey_mean(k, v, false) - v) / 255.0;
    const double mirrored = (flat_grey_mean(k, 255 - v, false) - (255 - v)) / 255.0;
    EXPECT_NEAR(drift, -mirrored, 0.002) << v;  // float ties break the mirror slightly
    if (v < 125) {
      EXPECT_LE(drift, 0.0) << v;
    }
    if (v >= 125 && v <= 130) {
      EXPECT_LE(std::abs(drift), 0.005) << v;
    }
    worst = std::max(worst, std::abs(drift));
  }
  // The measured worst case, grey 31 (and 224): about 12 % of full scale.
  EXPECT_GT(worst, 0.10);
  EXPECT_LT(worst, 0.13);
}

TEST(ErrorDiffusion, OutputHoldsOnlyTheAllowedLevelsAndAlphaIsKept) {
  for (int levels : {2, 3, 4, 8, 256}) {
    for (const DiffusionKernel& k : diffusion_kernels()) {
      const Image input = colour_field(61, 37, std::uint64_t(levels));
      Image out = input;
      ASSERT_TRUE(error_diffuse(out, k, {levels, levels % 2 == 0, levels == 3}).ok());
      const std::set<int> values = channel_values(out);
      const std::set<int> allowed = allowed_levels(levels);
      EXPECT_TRUE(std::includes(allowed.begin(), allowed.end(), values.begin(), values.end()));
      EXPECT_TRUE(alpha_equal(input, out));
      if (levels == 256 && k.name != "atkinson") {
        // 256 levels: every value is already a level, nothing to diffuse.
        EXPECT_EQ(out, input);
      }
    }
  }
}

TEST(ErrorDiffusion, DeterministicAndSerpentineDiffersButKeepsTheMean) {
  const Image ramp = grey_ramp(256, 64);
  for (const DiffusionKernel& k : diffusion_kernels()) {
    Image a = ramp, b = ramp, s = ramp;
    ASSERT_TRUE(error_diffuse(a, k).ok());
    ASSERT_TRUE(error_diffuse(b, k).ok());
    ASSERT_TRUE(error_diffuse(s, k, {2, true, false}).ok());
    EXPECT_EQ(a, b) << k.name;
    EXPECT_NE(a, s) << k.name;
    if (k.name != "atkinson") {
      EXPECT_NEAR(mean_colour(s), mean_colour(a), 0.01 * 255.0);
    }
  }
}

TEST(ErrorDiffusion, FloydSteinbergMatchesAFullImageReference) {
  // Reference: the textbook formulation on a float copy of the whole image, top row first.
  const Image input = colour_field(40, 30, 77);
  for (bool serpentine : {false, true}) {
    Image fast = input;
    ASSERT_TRUE(
        error_diffuse(fast, diffusion_kernel(KernelId::floyd_steinberg), {2, serpentine, false})
            .ok());
    for (int c = 0; c < 3; ++c) {
      std::vector<float> plane(40 * 30);
      auto value = [&](const Rgba8& p) { return c == 0 ? p.r : (c == 1 ? p.g : p.b); };
      for (int j = 0; j < 30; ++j) {
        for (int i = 0; i < 40; ++i)
          plane[std::size_t((29 - j) * 40 + i)] = value(input.at(i, j)) / 255.0f;
      }
      for (int y = 0; y < 30; ++y) {
        const bool reversed = serpentine && y % 2 == 1;
        const int step = reversed ? -1 : 1;
        for (int n = 0; n < 40; ++n) {
          const int x = reversed ? 39 - n : n;
          const float old = plane[std::size_t(y * 40 + x)];
          const float q = old >= 0.5f ? 1.0f : 0.0f;
          const float err = old - q;
          plane[std::size_t(y * 40 + x)] = q;
          auto push = [&](int dx, int dy, float w) {
            const int xx = x + step * dx, yy = y + dy;
            if (xx >= 0 && xx < 40 && yy < 30) plane[std::size_t(yy * 40 + xx)] += err * w;
          };
          push(1, 0, 7.0f / 16);
          push(-1, 1, 3.0f / 16);
          push(0, 1, 5.0f / 16);
          push(1, 1, 1.0f / 16);
        }
      }
      int mismatches = 0;
      for (int j = 0; j < 30; ++j) {
        for (int i = 0; i < 40; ++i) {
          const int want = plane[std::size_t((29 - j) * 40 + i)] > 0.5f ? 255 : 0;
          mismatches += value(fast.at(i, j)) != want;
        }
      }
      // Float summation order differs; a tie at exactly one half may go either way.
      EXPECT_LE(mismatches, 2) << "channel " << c << " serpentine " << serpentine;
    }
  }
}

TEST(ErrorDiffusion, LinearLightKeepsTheLinearMean) {
  const Image ramp = grey_ramp(256, 64);
  const double target = mean_linear(ramp);
  for (const DiffusionKernel& k : diffusion_kernels()) {
    if (k.name == "atkinson") continue;
    Image linear = ramp, coded = ramp;
    ASSERT_TRUE(error_diffuse(linear, k, {2, true, true}).ok());
    ASSERT_TRUE(error_diffuse(coded, k, {2, true, false}).ok());
    EXPECT_LE(std::abs(mean_linear(linear) - target), 0.005) << k.name;
    // Diffusing code values darkens in light terms: a 50 % code grey shows 50 % white
    // pixels, about 21 % linear light too little.
    EXPECT_GT(mean_linear(coded) - target, 0.05) << k.name;
  }
}

TEST(ErrorDiffusion, RejectsBadKernelsAndLevels) {
  Image image = grey_ramp(16, 4);
  const DiffusionTap backwards[] = {{-1, 0, 1}};
  const DiffusionTap far[] = {{3, 0, 1}};
  const DiffusionTap heavy[] = {{1, 0, 3}};
  EXPECT_FALSE(error_diffuse(image, {"backwards", backwards, 1}).ok());
  EXPECT_FALSE(error_diffuse(image, {"far", far, 1}).ok());
  EXPECT_FALSE(error_diffuse(image, {"heavy", heavy, 2}).ok());
  EXPECT_FALSE(error_diffuse(image, {"zero", heavy, 0}).ok());
  EXPECT_FALSE(error_diffuse(image, diffusion_kernel(KernelId::burkes), {1, false, false}).ok());
  // A custom kernel within the rules works.
  const DiffusionTap right_only[] = {{1, 0, 1}};
  EXPECT_TRUE(error_diffuse(image, {"right", right_only, 1}).ok());
  Image one = *Image::create(1, 1, {200, 10, 128, 9});
  EXPECT_TRUE(error_diffuse(one, diffusion_kernel(KernelId::stucki)).ok());
  EXPECT_EQ(one.at(0, 0), (Rgba8{255, 0, 255, 9}));
}

}  // namespace
}  // namespace rastrum::halftone

namespace rastrum::halftone {
namespace {

TEST(DiffusedHalftone, CarriesTheBlockRoundingErrorToNeighbours) {
  // Grey 8 with 4 x 4 cells lies exactly halfway between levels 0 and 1 (8 * 16 / 255 is
  // about 0.5): plain halftoning rounds every block up, diffusion alternates them.
  const Image grey = *Image::create(64, 64, {8, 8, 8, 200});
  Image plain = grey, diffused = grey;
  ASSERT_TRUE(halftone(plain, 4, CellOrder::clustered).ok());
  ASSERT_TRUE(diffused_halftone(diffused, 4, CellOrder::clustered,
                                diffusion_kernel(KernelId::floyd_steinberg))
                  .ok());
  EXPECT_NEAR(mean_colour(plain), 255.0 / 16, 1e-9);
  EXPECT_NEAR(mean_colour(diffused), 8.0, 0.005 * 255);
  EXPECT_TRUE(alpha_equal(grey, diffused));
  for (int by = 0; by < 64; by += 4) {
    for (int bx = 0; bx < 64; bx += 4) {
      int lit = 0;
      for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 4; ++x)
          lit += diffused.at(bx + x, by + y).r == 255;
      }
      EXPECT_LE(lit, 1);  // every block shows level 0 or level 1
    }
  }
}

TEST(DiffusedHalftone, KeepsTheRampMeanForEveryKernelAndOrder) {
  const Image ramp = grey_ramp(256, 64);
  for (const DiffusionKernel& k : diffusion_kernels()) {
    if (k.name == "atkinson") continue;
    for (CellOrder order : {CellOrder::clustered, CellOrder::dispersed, CellOrder::random}) {
      Image out = ramp;
      ASSERT_TRUE(diffused_halftone(out, 4, order, k, 3).ok());
      EXPECT_TRUE(std::set<int>({0, 255}) == channel_values(out));
      EXPECT_LE(std::abs(mean_colour(out) - mean_colour(ramp)) / 255.0, 0.005) << k.name;
    }
  }
  Image image = grey_ramp(30, 10);
  EXPECT_FALSE(diffused_halftone(image, 16, CellOrder::clustered,
                                 diffusion_kernel(KernelId::floyd_steinberg))
                   .ok());
  EXPECT_FALSE(
      diffused_halftone(image, 3, CellOrder::dispersed, diffusion_kernel(KernelId::sierra)).ok());
  EXPECT_EQ(image, grey_ramp(30, 10));  // a refused call leaves the image as it was
  ASSERT_TRUE(
      diffused_halftone(image, 7, CellOrder::clustered, diffusion_kernel(KernelId::sierra)).ok());
  EXPECT_TRUE(std::set<int>({0, 255}) == channel_values(image));
}

}  // namespace
}  // namespace rastrum::halftone
