#include "rastrum/core/gray_image.hpp"

#include <string>

namespace rastrum {

Result<GrayImage> GrayImage::create(int width, int height, std::uint8_t fill) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
    return make_error("image size " + std::to_string(width) + " x " + std::to_string(height) +
                      " is outside 1.." + std::to_string(kMaxImageSide) + " per side");
  }
  return GrayImage(width, height, fill);
}

GrayImage to_gray(const Image& image) {
  GrayImage out = GrayImage::create(image.width(), image.height()).value();
  std::span<const Rgba8> src = image.pixels();
  std::span<std::uint8_t> dst = out.pixels();
  for (std::size_t k = 0; k < src.size(); ++k) {
    Rgba8 c = src[k];
    if (c.r == c.g && c.g == c.b) {
      dst[k] = c.r;
    } else {
      // Rec. 709 weights in 1/10000: 2126, 7152, 722 (they sum to 10000).
      unsigned y = 2126u * c.r + 7152u * c.g + 722u * c.b;
      dst[k] = static_cast<std::uint8_t>((y + 5000u) / 10000u);
    }
  }
  return out;
}

Image to_rgba(const GrayImage& image) {
  Image out = Image::create(image.width(), image.height()).value();
  std::span<const std::uint8_t> src = image.pixels();
  std::span<Rgba8> dst = out.pixels();
  for (std::size_t k = 0; k < src.size(); ++k)
    dst[k] = {src[k], src[k], src[k], 255};
  return out;
}

}  // namespace rastrum
