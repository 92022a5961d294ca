#include "rastrum/color/lab8.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace rastrum::color {
namespace {

constexpr int kBuckets = 1024;

struct Tables {
  std::array<double, 256> decode{};
  // upper[k] is the linear value where rounding moves from code k to k + 1.
  std::array<double, 255> upper{};
  // first_code[i] is the code of linear i / kBuckets: a start for a short forward scan.
  std::array<std::uint8_t, kBuckets + 1> first_code{};
};

const Tables& tables() {
  static const Tables t = [] {
    Tables out;
    for (int k = 0; k < 256; ++k)
      out.decode[k] = srgb_decode(k / 255.0);
    for (int k = 0; k < 255; ++k)
      out.upper[k] = srgb_decode((k + 0.5) / 255.0);
    for (int i = 0; i <= kBuckets; ++i) {
      const double v = double(i) / kBuckets;
      out.first_code[i] = static_cast<std::uint8_t>(
          std::upper_bound(out.upper.begin(), out.upper.end(), v) - out.upper.begin());
    }
    return out;
  }();
  return t;
}

}  // namespace

double srgb8_decode(std::uint8_t code) {
  return tables().decode[code];
}

std::uint8_t srgb8_encode(double linear) {
  if (!(linear > 0.0)) return 0;  // NaN too
  if (linear >= 1.0) return 255;
  // The code is the count of thresholds at or below the value (a half rounds upward). The
  // bucket's code is a lower bound; the curve is steep only near black, where a bucket
  // spans a few codes, so the scan is short.
  const Tables& t = tables();
  int code = t.first_code[static_cast<int>(linear * kBuckets)];
  while (code < 255 && linear >= t.upper[code])
    ++code;
  return static_cast<std::uint8_t>(code);
}

Triple srgb8_to_lab(Rgba8 color) {
  return xyz_to_lab(
      linear_rgb_to_xyz({srgb8_decode(color.r), srgb8_decode(color.g), srgb8_decode(color.b)}));
}

Rgba8 lab_to_srgb8(const Triple& lab) {
  const Triple linear = xyz_to_linear_rgb(lab_to_xyz(lab));
  return {srgb8_encode(linear[0]), srgb8_encode(linear[1]), srgb8_encode(linear[2]), 255};
}

std::vector<LabPixel> image_to_lab(const Image& image) {
  std::vector<LabPixel> out;
  out.reserve(image.pixels().size());
  for (Rgba8 p : image.pixels()) {
    const Triple lab = srgb8_to_lab(p);
    out.push_back(
        {static_cast<float>(lab[0]), static_cast<float>(lab[1]), static_cast<float>(lab[2]), p.a});
  }
  return out;
}

Result<Image> lab_to_image(std::span<const LabPixel> lab, int width, int height) {
  auto image = Image::create(width, height);
  if (!image) return image.error();
  if (lab.size() != std::size_t(width) * std::size_t(height))
    return make_error("Lab buffer has " + std::to_string(lab.size()) + " pixels, a " +
                      std::to_string(width) + "x" + std::to_string(height) + " image needs " +
                      std::to_string(std::size_t(width) * std::size_t(height)));
  auto pixels = image->pixels();
  for (std::size_t i = 0; i < lab.size(); ++i) {
    Rgba8 c = lab_to_srgb8({lab[i].l, lab[i].a, lab[i].b});
    c.a = lab[i].alpha;
    pixels[i] = c;
  }
  return image;
}

}  // namespace rastrum::color
