#include <gtest/gtest.h>

#include "rastrum/core/gray_image.hpp"
#include "rastrum/core/image.hpp"

namespace rastrum {
namespace {

TEST(Image, SizeLimitsAreErrorsNotAllocations) {
  EXPECT_FALSE(Image::create(0, 10).ok());
  EXPECT_FALSE(Image::create(10, -1).ok());
  EXPECT_FALSE(Image::create(kMaxImageSide + 1, 1).ok());
  auto huge = Image::create(1000000, 1000000);
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.error().message.find("1000000"), std::string::npos);
  EXPECT_TRUE(Image::create(kMaxImageSide, 1).ok());
}

TEST(Image, BottomLeftOriginRowsBottomToTop) {
  auto img = Image::create(3, 2, {1, 2, 3, 255});
  ASSERT_TRUE(img.ok());
  img->at(2, 1) = {9, 9, 9, 255};
  EXPECT_EQ(img->pixels()[1 * 3 + 2], (Rgba8{9, 9, 9, 255}));
  EXPECT_EQ(img->row(1)[2], (Rgba8{9, 9, 9, 255}));
  EXPECT_EQ(img->bounds(), (PixelRect{0, 0, 2, 1}));
  img->clear({0, 0, 0, 0});
  for (Rgba8 p : img->pixels())
    EXPECT_EQ(p, (Rgba8{0, 0, 0, 0}));
}

TEST(GrayImage, SizeLimitsAndLayout) {
  EXPECT_FALSE(GrayImage::create(0, 1).ok());
  EXPECT_FALSE(GrayImage::create(1000000, 1000000).ok());
  auto img = GrayImage::create(3, 2, 7);
  ASSERT_TRUE(img.ok());
  img->at(2, 1) = 9;
  EXPECT_EQ(img->pixels()[1 * 3 + 2], 9);
  EXPECT_EQ(img->row(1)[2], 9);
  EXPECT_EQ(img->row(0)[0], 7);
}

TEST(GrayImage, GreyPixelsKeepTheirLevelColoursTakeLuma) {
  auto rgba = Image::create(256, 2);
  ASSERT_TRUE(rgba.ok());
  for (int i = 0; i < 256; ++i) {
    auto v = static_cast<std::uint8_t>(i);
    rgba->at(i, 0) = {v, v, v, 255};
    rgba->at(i, 1) = {v, 0, 0, 10};
  }
  GrayImage g = to_gray(*rgba);
  for (int i = 0; i < 256; ++i) {
    EXPECT_EQ(g.at(i, 0), i);
    // Rec. 709: Y = 0.2126 R for pure red, rounded.
    EXPECT_EQ(g.at(i, 1), static_cast<int>(0.2126 * i + 0.5)) << i;
  }
  Image back = to_rgba(g);
  for (int i = 0; i < 256; ++i)
    EXPECT_EQ(back.at(i, 0), rgba->at(i, 0));
  EXPECT_EQ(to_gray(back), g);
}

}  // namespace
}  // namespace rastrum
