#include <cmath>

#include "rastrum/fractal/render.hpp"

namespace rastrum::fractal {

Result<Image> colorize(const DensityImage& density, const ColorOptions& options) {
  if (density.counts.size() != std::size_t(density.width) * std::size_t(density.height))
    return make_error("the density image's size does not match its counts");
  auto image = Image::create(density.width, density.height, options.background);
  if (!image) return image.error();
  const std::uint32_t max = density.max_count();
  const double log_max = std::log1p(double(max));
  auto pixels = image->pixels();
  for (std::size_t p = 0; p < density.counts.size(); ++p) {
    const std::uint32_t c = density.counts[p];
    if (c == 0) continue;
    Rgba8 src = options.color;
    if (options.log_density)
      src.a = std::uint8_t(std::lround(options.color.a * (std::log1p(double(c)) / log_max)));
    pixels[p] = blend_over(src, options.background);
  }
  return image;
}

Result<Image> colorize(const GrayImage& set, const ColorOptions& options) {
  auto image = Image::create(set.width(), set.height(), options.background);
  if (!image) return image.error();
  const Rgba8 in = blend_over(options.color, options.background);
  auto src = set.pixels();
  auto dst = image->pixels();
  for (std::size_t p = 0; p < src.size(); ++p)
    if (src[p] != 0) dst[p] = in;
  return image;
}

}  // namespace rastrum::fractal
