// An RGBA8 image with the pixel convention of the scene format: pixel (i, j) has
// 0 <= i < width, 0 <= j < height, the origin is the bottom-left corner and y grows up.
// Row j is stored at index j * width, so memory runs bottom to top; files flip the rows
// when they are written, nowhere else.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "rastrum/core/aligned_allocator.hpp"
#include "rastrum/core/color.hpp"
#include "rastrum/core/result.hpp"

namespace rastrum {

// Largest width or height accepted anywhere (the scene format's bound). 16384^2 pixels
// are 1 GiB; larger requests are refused before anything is allocated.
inline constexpr int kMaxImageSide = 16384;

// Integer rectangle of pixels, inclusive bounds: xmin <= i <= xmax, ymin <= j <= ymax.
struct PixelRect {
  std::int64_t xmin = 0, ymin = 0, xmax = -1, ymax = -1;
  constexpr bool empty() const { return xmin > xmax || ymin > ymax; }
  constexpr bool contains(std::int64_t i, std::int64_t j) const {
    return i >= xmin && i <= xmax && j >= ymin && j <= ymax;
  }
  friend constexpr bool operator==(PixelRect, PixelRect) = default;
};

class Image {
 public:
  Image() = default;
  // Fails (without allocating) unless 1 <= width, height <= kMaxImageSide.
  static Result<Image> create(int width, int height, Rgba8 fill = {0, 0, 0, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  PixelRect bounds() const { return {0, 0, width_ - 1, height_ - 1}; }

  Rgba8& at(int i, int j) { return pixels_[index(i, j)]; }
  Rgba8 at(int i, int j) const { return pixels_[index(i, j)]; }
  std::span<Rgba8> row(int j) { return {pixels_.data() + index(0, j), std::size_t(width_)}; }
  std::span<const Rgba8> row(int j) const {
    return {pixels_.data() + index(0, j), std::size_t(width_)};
  }
  std::span<Rgba8> pixels() { return pixels_; }
  std::span<const Rgba8> pixels() const { return pixels_; }
  // Distance in pixels between (i, j) and (i, j + 1).
  std::ptrdiff_t stride() const { return width_; }

  void clear(Rgba8 color);
  friend bool operator==(const Image&, const Image&) = default;

 private:
  Image(int width, int height, Rgba8 fill);
  std::size_t index(int i, int j) const {
    return std::size_t(j) * std::size_t(width_) + std::size_t(i);
  }
  int width_ = 0;
  int height_ = 0;
  // Cache-line aligned: the 3D renderer's tiles write disjoint 256-byte runs of rows.
  std::vector<Rgba8, CacheAlignedAllocator<Rgba8>> pixels_;
};

// Writes one pixel: opaque colours replace, others blend "source over".
inline void put_pixel(Rgba8& dst, Rgba8 src) {
  dst = src.opaque() ? src : blend_over(src, dst);
}

}  // namespace rastrum
