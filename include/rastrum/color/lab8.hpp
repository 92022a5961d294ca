// The 8-bit path: sRGB-encoded 8-bit channels to CIE Lab and back, for whole images. Decoding
// reads a 256-entry table; encoding rounds to the nearest 8-bit code in encoded space by a
// search in 255 precomputed linear thresholds, so no power is taken per pixel. Every one of
// the 2^24 colours survives 8-bit -> Lab (float) -> 8-bit unchanged.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rastrum/color/models.hpp"
#include "rastrum/core/color.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"

namespace rastrum::color {

// Lab in single precision with the pixel's alpha carried through unchanged.
struct LabPixel {
  float l = 0, a = 0, b = 0;
  std::uint8_t alpha = 255;
};

// Linear value of an 8-bit sRGB code (exactly srgb_decode(code / 255.0)).
double srgb8_decode(std::uint8_t code);
// Nearest 8-bit code of a linear value, in encoded space, halves upward; saturates outside
// [0, 1]; NaN gives 0.
std::uint8_t srgb8_encode(double linear);

Triple srgb8_to_lab(Rgba8 color);
// Alpha of the result is 255.
Rgba8 lab_to_srgb8(const Triple& lab);

std::vector<LabPixel> image_to_lab(const Image& image);
// Fails unless lab.size() == width * height and the size is a valid image size.
Result<Image> lab_to_image(std::span<const LabPixel> lab, int width, int height);

}  // namespace rastrum::color
