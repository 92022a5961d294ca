// Test images shared by the halftone tests.
#pragma once

#include <cmath>
#include <cstdint>
#include <set>

#include "rastrum/core/image.hpp"

namespace rastrum::halftone::testing {

// The output values of `levels` levels, round(k * 255 / (levels - 1)), from the closed form.
inline std::set<int> allowed_levels(int levels) {
  std::set<int> out;
  for (int k = 0; k < levels; ++k)
    out.insert(int(std::lround(k * 255.0 / (levels - 1))));
  return out;
}

// width x height, column i grey value round(i * 255 / (width - 1)), alpha varying by row.
inline Image grey_ramp(int width, int height) {
  Image image = *Image::create(width, height);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const auto v = static_cast<std::uint8_t>((2 * i * 255 + (width - 1)) / (2 * (width - 1)));
      image.at(i, j) = {v, v, v, static_cast<std::uint8_t>(j % 256)};
    }
  }
  return image;
}

// A colourful test image: three different ramps per channel, seeded noise on top.
inline Image colour_field(int width, int height, std::uint64_t seed) {
  Image image = *Image::create(width, height);
  std::uint64_t s = seed;
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      image.at(i, j) = {
          static_cast<std::uint8_t>(s >> 56), static_cast<std::uint8_t>(i * 255 / width),
          static_cast<std::uint8_t>(j * 255 / height), static_cast<std::uint8_t>(s >> 40)};
    }
  }
  return image;
}

inline double mean_colour(const Image& image) {
  double sum = 0;
  for (Rgba8 p : image.pixels())
    sum += p.r + p.g + p.b;
  return sum / (3.0 * double(image.pixels().size()));
}

inline std::set<int> channel_values(const Image& image) {
  std::set<int> out;
  for (Rgba8 p : image.pixels())
    out.insert({p.r, p.g, p.b});
  return out;
}

inline bool alpha_equal(const Image& a, const Image& b) {
  for (std::size_t k = 0; k < a.pixels().size(); ++k) {
    if (a.pixels()[k].a != b.pixels()[k].a) return false;
  }
  return true;
}

}  // namespace rastrum::halftone::testing
