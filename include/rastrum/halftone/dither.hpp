// Limited intensities: thresholding, ordered dithering (Bayer, blue noise, random) and
// halftone cells. Every function works on the colour channels of an RGBA8 image, each
// channel on its own, and leaves alpha unchanged. An output with `levels` levels per
// channel (2..256) holds only the values round(k * 255 / (levels - 1)), k = 0..levels-1.
#pragma once

#include <cstdint>
#include <vector>

#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"

namespace rastrum::halftone {

inline constexpr int kMinLevels = 2;
inline constexpr int kMaxLevels = 256;

// The 8-bit value of output level k out of `levels` (levels in 2..256, 0 <= k < levels).
std::uint8_t level_value(int k, int levels);

// Rounds every colour channel to the nearest of `levels` levels (halves go up).
Status threshold(Image& image, int levels = 2);

// A tile of thresholds: rank holds a permutation of 0..width*height-1, row y at y*width.
// Pixel (i, j) of an image uses the entry (i mod width, j mod height); a pixel whose
// fraction between two levels exceeds (rank + 1/2) / (width * height) goes up.
struct ThresholdMap {
  int width = 0;
  int height = 0;
  std::vector<std::uint32_t> rank;
  std::uint32_t at(int x, int y) const {
    return rank[std::size_t(y) * std::size_t(width) + std::size_t(x)];
  }
  friend bool operator==(const ThresholdMap&, const ThresholdMap&) = default;
};

// The n x n Bayer matrix, n a power of two in 1..256: B1 = [0] and
// B2n = [[4 Bn, 4 Bn + 2], [4 Bn + 3, 4 Bn + 1]], listed from map row 0.
Result<ThresholdMap> bayer_matrix(int n);

// A size x size blue-noise mask (2 <= size <= 128) by void-and-cluster on the torus with a
// Gaussian filter (sigma 1.5); the same seed always gives the same mask.
Result<ThresholdMap> blue_noise_mask(int size, std::uint64_t seed = 1);

// Ordered dithering: each channel moves up one level where its fraction between the two
// surrounding levels exceeds the tiled threshold. The map must be a valid permutation.
Status ordered_dither(Image& image, const ThresholdMap& map, int levels = 2);

// Dithering against independent uniform thresholds, one per pixel shared by its three
// channels, drawn from a hash of (seed, i, j): deterministic, independent of visiting order.
Status random_dither(Image& image, std::uint64_t seed, int levels = 2);

// How the pixels of a halftone cell are switched on as the level rises.
enum class CellOrder {
  clustered,  // a dot grows from the cell's centre outwards (any n)
  dispersed,  // the Bayer order (n a power of two)
  random,     // every cell of the image gets its own seeded random order
};

// The n x n cell order (1 <= n <= 16) for the clustered or dispersed orders: level k of
// the n^2 + 1 levels switches on the pixels of rank < k, so each level's pattern contains
// the previous one's.
Result<ThresholdMap> halftone_cell(int n, CellOrder order);

// Halftoning: the image is cut into n x n blocks (partial blocks at the right and top
// edges are averaged over their own pixels); each block's mean in each channel picks one of
// the n^2 + 1 patterns, drawn in black (0) and white (255).
Status halftone(Image& image, int n, CellOrder order, std::uint64_t seed = 1);

}  // namespace rastrum::halftone
