// Colour models: an HSV wheel (hue by angle, saturation by radius, value 1), and beside it
// red-to-green blends mixed on encoded numbers (top) and in linear light (middle), above
// the notes' equal-looking intensity series from 0.02 to 1 in 16 steps (bottom).
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "rastrum/color/lab8.hpp"
#include "rastrum/color/models.hpp"
#include "rastrum/color/perception.hpp"
#include "rastrum/io/png.hpp"

using namespace rastrum;

namespace {

Rgba8 to_rgba8_srgb(const color::Triple& srgb) {
  return {color::srgb8_encode(color::srgb_decode(srgb[0])),
          color::srgb8_encode(color::srgb_decode(srgb[1])),
          color::srgb8_encode(color::srgb_decode(srgb[2])), 255};
}

}  // namespace

int main(int argc, char** argv) {
  const std::string output = argc > 1 ? argv[1] : "color-hsv-wheel.png";
  constexpr int kSide = 240, kWidth = 2 * kSide, kGap = 12;
  auto image = Image::create(kWidth, kSide, {40, 40, 40, 255});
  if (!image) return 1;

  // The wheel: pixel centres inside the disc; y grows up, so hue runs counter-clockwise.
  const double centre = kSide / 2.0, radius = kSide / 2.0 - kGap;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i) {
      const double dx = i + 0.5 - centre, dy = j + 0.5 - centre;
      const double r = std::hypot(dx, dy);
      if (r > radius) continue;
      const double hue = std::atan2(dy, dx) * 180.0 / std::numbers::pi;
      image->at(i, j) = to_rgba8_srgb(color::hsv_to_srgb({hue, r / radius, 1.0}));
    }

  // Three bands on the right, top to bottom.
  const int x0 = kSide + kGap, x1 = kWidth - kGap, band = (kSide - 4 * kGap) / 3;
  const color::Triple red{1, 0, 0}, green{0, 1, 0};
  for (int i = x0; i < x1; ++i) {
    const double t = (i + 0.5 - x0) / (x1 - x0);
    const Rgba8 encoded = to_rgba8_srgb(color::mix_encoded(red, green, t));
    const Rgba8 linear = to_rgba8_srgb(color::mix_linear(red, green, t));
    for (int j = 0; j < band; ++j) {
      image->at(i, kSide - kGap - 1 - j) = encoded;
      image->at(i, kSide - 2 * kGap - band - 1 - j) = linear;
    }
  }
  constexpr std::size_t kSteps = 16;
  auto levels = color::intensity_series(0.02, kSteps);
  if (!levels) return 1;
  for (int i = x0; i < x1; ++i) {
    const auto k = static_cast<std::size_t>((i - x0) * (kSteps + 1) / (x1 - x0));
    const std::uint8_t v = color::srgb8_encode((*levels)[k]);
    for (int j = kGap; j < kGap + band; ++j)
      image->at(i, j) = {v, v, v, 255};
  }

  if (Status s = io::write_png(*image, output); !s) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return 1;
  }
  return 0;
}
