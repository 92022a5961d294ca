// The animation reader with its bounds as parameters: decode_animation uses the defaults, the
// fuzz target smaller ones so that a run stays within its memory limit.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"

namespace rastrum::io::detail {

struct AnimationLimits {
  int max_side = kMaxImageSide;                           // canvas and GIF frame rectangles
  std::int64_t max_frames = 100000;                       // frames in one file
  std::int64_t max_total_pixels = std::int64_t(1) << 31;  // canvas pixels times frames
};

Result<std::vector<Image>> decode_animation(std::span<const std::uint8_t> bytes,
                                            const AnimationLimits& limits);

}  // namespace rastrum::io::detail
