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
  // Doubling copies: memcpy runs at memset speed, a per-pixel loop does not.
  if (pixels_.empty()) return;
  pixels_[0] = color;
  std::size_t done = 1;
  while (done < pixels_.size()) {
    std::size_t n = std::min(done, pixels_.size() - done);
    std::memcpy(pixels_.data() + done, pixels_.data(), n * sizeof(Rgba8));
    done += n;
  }
}

}  // namespace rastrum
