#include "image_compare.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

namespace rastrum::gl_conformance {
namespace {

// Per-pixel classification shared by the statistics and the picture.
enum class PixelClass : std::uint8_t { same, over_1, explained_shift, unexplained };

// True when some pixel of `other` within the 3x3 neighbourhood of (i, j) matches `pixel`.
bool has_match_nearby(Rgba8 pixel, const Image& other, int i, int j,
                      const CompareOptions& options) {
  const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, other.width() - 1);
  const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, other.height() - 1);
  for (int y = j0; y <= j1; ++y)
    for (int x = i0; x <= i1; ++x)
      if (channel_difference(pixel, other.at(x, y), options) <= kMatchLevels) return true;
  return false;
}

Status check_sizes(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height())
    return make_error("images differ in size: " + std::to_string(a.width()) + "x" +
                      std::to_string(a.height()) + " and " + std::to_string(b.width()) + "x" +
                      std::to_string(b.height()));
  return {};
}

PixelClass classify(const Image& a, const Image& b, int i, int j, int difference,
                    const CompareOptions& options) {
  if (difference <= 1) return PixelClass::same;
  if (difference <= kMatchLevels) return PixelClass::over_1;
  const bool a_in_b = has_match_nearby(a.at(i, j), b, i, j, options);
  const bool b_in_a = has_match_nearby(b.at(i, j), a, i, j, options);
  return a_in_b && b_in_a ? PixelClass::explained_shift : PixelClass::unexplained;
}

}  // namespace

int channel_difference(Rgba8 a, Rgba8 b, const CompareOptions& options) {
  int d = std::max({std::abs(int(a.r) - int(b.r)), std::abs(int(a.g) - int(b.g)),
                    std::abs(int(a.b) - int(b.b))});
  if (options.compare_alpha) d = std::max(d, std::abs(int(a.a) - int(b.a)));
  return d;
}

Result<CompareStats> compare_images(const Image& a, const Image& b, const CompareOptions& options) {
  if (Status sizes = check_sizes(a, b); !sizes) return sizes.error();
  CompareStats stats;
  stats.pixels = std::int64_t(a.width()) * a.height();
  for (int j = 0; j < a.height(); ++j) {
    for (int i = 0; i < a.width(); ++i) {
      const int d = channel_difference(a.at(i, j), b.at(i, j), options);
      stats.max_difference = std::max(stats.max_difference, d);
      if (d > 1) ++stats.over_1;
      if (d > kMatchLevels) ++stats.over_8;
      if (classify(a, b, i, j, d, options) == PixelClass::unexplained) ++stats.unexplained;
    }
  }
  return stats;
}

Result<Image> difference_image(const Image& a, const Image& b, const CompareOptions& options) {
  if (Status sizes = check_sizes(a, b); !sizes) return sizes.error();
  Result<Image> made = Image::create(a.width(), a.height());
  if (!made) return made.error();
  Image out = std::move(made.value());
  for (int j = 0; j < a.height(); ++j) {
    for (int i = 0; i < a.width(); ++i) {
      const Rgba8 p = a.at(i, j);
      const int d = channel_difference(p, b.at(i, j), options);
      Rgba8 shown{std::uint8_t(p.r / 4), std::uint8_t(p.g / 4), std::uint8_t(p.b / 4), 255};
      switch (classify(a, b, i, j, d, options)) {
        case PixelClass::same:
          break;
        case PixelClass::over_1:
          shown = {40, 80, 255, 255};
          break;
        case PixelClass::explained_shift:
          shown = {255, 220, 0, 255};
          break;
        case PixelClass::unexplained:
          shown = {255, 0, 0, 255};
          break;
      }
      out.at(i, j) = shown;
    }
  }
  return out;
}

}  // namespace rastrum::gl_conformance
