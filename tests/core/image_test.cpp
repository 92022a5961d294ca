#include <gtest/gtest.h>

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

}  // namespace
}  // namespace rastrum
