// Per-pixel comparison of two frames of the same size, tolerant of one-pixel edge shifts:
// the measure the GL conformance corpus reports for each program.
#pragma once

#include <cstdint>

#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"

namespace rastrum::gl_conformance {

// Two pixels "match" when no channel differs by more than this.
inline constexpr int kMatchLevels = 8;

struct CompareOptions {
  // Alpha is compared only when asked: a window's alpha is often undefined by the program.
  bool compare_alpha = false;
};

struct CompareStats {
  std::int64_t pixels = 0;
  std::int64_t over_1 = 0;  // pixels whose largest channel difference exceeds 1
  std::int64_t over_8 = 0;  // ... exceeds kMatchLevels
  // Pixels where the two images disagree by more than a one-pixel edge shift: the pixel of
  // one image has no pixel within 8 levels in the 3x3 neighbourhood of the other, in either
  // direction.
  std::int64_t unexplained = 0;
  int max_difference = 0;
};

// Largest channel difference between two pixels.
int channel_difference(Rgba8 a, Rgba8 b, const CompareOptions& options);

// Fails when the sizes differ.
Result<CompareStats> compare_images(const Image& a, const Image& b,
                                    const CompareOptions& options = {});

// A picture of where the images differ: the first image dimmed to a quarter, pixels above 1
// level in blue, above 8 levels but explained by an edge shift in yellow, unexplained in red.
Result<Image> difference_image(const Image& a, const Image& b, const CompareOptions& options = {});

}  // namespace rastrum::gl_conformance
