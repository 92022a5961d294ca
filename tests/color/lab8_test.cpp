// The 8-bit path: the tables against the double transfer function, and every one of the
// 2^24 sRGB colours through Lab (float, as images hold it) and back unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "rastrum/color/lab8.hpp"

namespace {

using namespace rastrum;
using namespace rastrum::color;

TEST(ColorLab8, DecodeTableIsTheTransferFunction) {
  for (int k = 0; k < 256; ++k)
    EXPECT_EQ(srgb8_decode(std::uint8_t(k)), srgb_decode(k / 255.0)) << k;
}

// Reference: round in encoded space with the double transfer function.
TEST(ColorLab8, EncodeRoundsToNearestInEncodedSpace) {
  std::uint64_t state = 99;
  for (int i = 0; i < 200000; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double v = double(state >> 11) * 0x1.0p-53 * 1.2 - 0.1;
    const double reference = std::floor(std::clamp(srgb_encode(v), 0.0, 1.0) * 255.0 + 0.5);
    const double half = reference - 0.5;
    // Values within rounding of a half-way point may go either way.
    if (std::fabs(srgb_encode(v) * 255.0 - half) < 1e-9) continue;
    EXPECT_EQ(srgb8_encode(v), std::uint8_t(reference)) << v;
  }
  for (int k = 0; k < 256; ++k)
    EXPECT_EQ(srgb8_encode(srgb8_decode(std::uint8_t(k))), k);
  EXPECT_EQ(srgb8_encode(-3.0), 0);
  EXPECT_EQ(srgb8_encode(7.0), 255);
  EXPECT_EQ(srgb8_encode(std::nan("")), 0);
}

TEST(ColorLab8, WhiteAndBlack) {
  const Triple white = srgb8_to_lab({255, 255, 255, 255});
  EXPECT_NEAR(white[0], 100.0, 1e-12);
  EXPECT_NEAR(white[1], 0.0, 1e-12);
  EXPECT_NEAR(white[2], 0.0, 1e-12);
  EXPECT_EQ(lab_to_srgb8({100, 0, 0}), (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(lab_to_srgb8({0, 0, 0}), (Rgba8{0, 0, 0, 255}));
  // MATLAB's lab2rgb documentation: Lab (70, 5, 10) as 8-bit is (188, 167, 153).
  EXPECT_EQ(lab_to_srgb8({70, 5, 10}), (Rgba8{188, 167, 153, 255}));
  // Out of gamut saturates.
  EXPECT_EQ(lab_to_srgb8({50, 200, 0}).g, 0);
}

// All 2^24 colours, one 256 x 256 image per red value, through the image path.
TEST(ColorLab8, EveryColourSurvivesTheImageRoundTrip) {
  auto image = Image::create(256, 256);
  ASSERT_TRUE(image.ok());
  std::uint64_t mismatches = 0;
  for (int r = 0; r < 256; ++r) {
    for (int g = 0; g < 256; ++g)
      for (int b = 0; b < 256; ++b)
        image->at(b, g) = {std::uint8_t(r), std::uint8_t(g), std::uint8_t(b),
                           std::uint8_t((r + g + b) & 255)};
    const std::vector<LabPixel> lab = image_to_lab(*image);
    auto back = lab_to_image(lab, 256, 256);
    ASSERT_TRUE(back.ok());
    for (std::size_t i = 0; i < lab.size(); ++i)
      mismatches += back->pixels()[i] != image->pixels()[i];
  }
  EXPECT_EQ(mismatches, 0u);
}

TEST(ColorLab8, SizeMismatchIsAnError) {
  std::vector<LabPixel> lab(6);
  EXPECT_TRUE(lab_to_image(lab, 3, 2).ok());
  EXPECT_FALSE(lab_to_image(lab, 2, 2).ok());
  EXPECT_FALSE(lab_to_image(lab, 0, 6).ok());
}

}  // namespace
