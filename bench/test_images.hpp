// Deterministic synthetic grey test images for the halftone quality measurement. Each one
// is size x size, opaque, r = g = b, in rastrum's convention (pixel (i, j), j up); "row y"
// below counts from the top row as displayed, like a PGM file. The random draws use
// std::mt19937, whose sequence the C++ standard fixes, so every platform gets the same bytes.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "rastrum/core/image.hpp"
#include "workloads.hpp"

namespace rastrum_bench {

struct TestImage {
  std::string name;  // one word, used as a table column and a file name
  rastrum::Image image;
};

inline std::uint8_t clamp_to_byte(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
}

inline rastrum::Image grey_image(int size) {
  return rastrum::Image::create(size, size, {0, 0, 0, 255}).value();
}

inline void set_grey(rastrum::Image& image, int x, int row_from_top, std::uint8_t v) {
  image.at(x, image.height() - 1 - row_from_top) = {v, v, v, 255};
}

// Column x has grey round(255 x / (size - 1)): every code value, the same count of each
// when size is a multiple of 256.
inline rastrum::Image ramp_image(int size) {
  rastrum::Image image = grey_image(size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      set_grey(image, x, y, clamp_to_byte(255.0 * x / (size - 1)));
  return image;
}

// A zone plate: 127.5 + 127.5 cos(pi r^2 / size), r the distance from the centre. The local
// frequency is r / size cycles per pixel, so it passes every frequency from 0 at the centre
// to the Nyquist limit at the middle of each edge (the corners alias, in the source too).
inline rastrum::Image zone_plate_image(int size) {
  rastrum::Image image = grey_image(size);
  const double c = size / 2.0;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double dx = x + 0.5 - c, dy = y + 0.5 - c;
      set_grey(image, x, y,
               clamp_to_byte(127.5 + 127.5 * std::cos(kPi * (dx * dx + dy * dy) / size)));
    }
  }
  return image;
}

// Something like a photograph: smooth shading from 24 Gaussian blobs of both signs over
// mid-grey, and three flat discs with hard edges on top. Drawn from std::mt19937 seeded 1
// through the workloads' conversions: per blob centre x, centre y, sigma, amplitude; then
// per disc centre x, centre y, radius, grey.
inline rastrum::Image blobs_image(int size) {
  struct Blob {
    double x, y, sigma, amplitude;
  };
  struct Disc {
    double x, y, radius, grey;
  };
  Rng rng;
  std::vector<Blob> blobs(24);
  for (Blob& b : blobs) {
    b.x = rng.uni(0, size);
    b.y = rng.uni(0, size);
    b.sigma = rng.uni(0.03, 0.2) * size;
    b.amplitude = rng.uni(-110, 110);
  }
  std::vector<Disc> discs(3);
  for (Disc& d : discs) {
    d.x = rng.uni(0.15, 0.85) * size;
    d.y = rng.uni(0.15, 0.85) * size;
    d.radius = rng.uni(0.04, 0.1) * size;
    d.grey = rng.uni(20, 235);
  }
  rastrum::Image image = grey_image(size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      double v = 128;
      for (const Blob& b : blobs) {
        const double d2 = (px - b.x) * (px - b.x) + (py - b.y) * (py - b.y);
        v += b.amplitude * std::exp(-d2 / (2 * b.sigma * b.sigma));
      }
      for (const Disc& d : discs) {
        if ((px - d.x) * (px - d.x) + (py - d.y) * (py - d.y) < d.radius * d.radius) v = d.grey;
      }
      set_grey(image, x, y, clamp_to_byte(v));
    }
  }
  return image;
}

// The W7 error-diffusion input at another size: floor(255 (x + y) / (2 (size - 1))) plus
// (r() % 65) - 32, clamped, with r = std::mt19937 seeded 1 drawn row by row from the top,
// x fastest. A diagonal ramp under strong white noise.
inline rastrum::Image noisy_ramp_image(int size) {
  std::mt19937 r(1);
  rastrum::Image image = grey_image(size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const int ramp = 255 * (x + y) / (2 * (size - 1));
      const int noise = static_cast<int>(static_cast<std::uint32_t>(r()) % 65u) - 32;
      set_grey(image, x, y, static_cast<std::uint8_t>(std::clamp(ramp + noise, 0, 255)));
    }
  }
  return image;
}

inline std::vector<TestImage> quality_test_images(int size) {
  std::vector<TestImage> out;
  out.push_back({"ramp", ramp_image(size)});
  out.push_back({"zoneplate", zone_plate_image(size)});
  out.push_back({"blobs", blobs_image(size)});
  out.push_back({"noisyramp", noisy_ramp_image(size)});
  return out;
}

}  // namespace rastrum_bench
