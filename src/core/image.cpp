#include "rastrum/core/image.hpp"

#include <algorithm>
#include <cstring>
#include <string>

namespace rastrum {

Result<Image> Image::create(int width, int height, Rgba8 fill) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
    return make_error("image size " + std::to_string(width) + " x " + std::to_string(height) +
                      " is outside 1.." + std::to_string(kMaxImageSide) + " per side");
  }
  return Image(width, height, fill);
}

Image::Image(int width, int height, Rgba8 fill)
    : width_(width), height_(height), pixels_(std::size_t(width) * std::size_t(height), fill) {}

void Image::clear(Rgba8 color) {
  std::fill(pixels_.begin(), pixels_.end(), color);
}

}  // namespace rastrum
