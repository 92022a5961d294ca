// A one-channel 8-bit image (grey levels, or palette indices) with the conventions of
// Image: pixel (i, j), origin at the bottom-left, row j stored at index j * width. Limited
// displays and dithering work on it directly, at a quarter of an RGBA image's memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"

namespace rastrum {

class GrayImage {
 public:
  GrayImage() = default;
  // Fails (without allocating) unless 1 <= width, height <= kMaxImageSide.
  static Result<GrayImage> create(int width, int height, std::uint8_t fill = 0);

  int width() const { return width_; }
  int height() const { return height_; }
  PixelRect bounds() const { return {0, 0, width_ - 1, height_ - 1}; }

  std::uint8_t& at(int i, int j) { return pixels_[index(i, j)]; }
  std::uint8_t at(int i, int j) const { return pixels_[index(i, j)]; }
  std::span<std::uint8_t> row(int j) { return {pixels_.data() + index(0, j), std::size_t(width_)}; }
  std::span<const std::uint8_t> row(int j) const {
    return {pixels_.data() + index(0, j), std::size_t(width_)};
  }
  std::span<std::uint8_t> pixels() { return pixels_; }
  std::span<const std::uint8_t> pixels() const { return pixels_; }
  std::ptrdiff_t stride() const { return width_; }

  friend bool operator==(const GrayImage&, const GrayImage&) = default;

 private:
  GrayImage(int width, int height, std::uint8_t fill)
      : width_(width), height_(height), pixels_(std::size_t(width) * std::size_t(height), fill) {}
  std::size_t index(int i, int j) const {
    return std::size_t(j) * std::size_t(width_) + std::size_t(i);
  }
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> pixels_;
};

// The grey level of each pixel: its red channel when the image is grey (r == g == b), else
// the Rec. 709 luma of the 8-bit codes, rounded. Alpha is ignored.
GrayImage to_gray(const Image& image);
// An opaque RGBA image with r = g = b = the grey level.
Image to_rgba(const GrayImage& image);

}  // namespace rastrum
