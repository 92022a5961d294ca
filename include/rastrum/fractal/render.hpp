// Drawing an attractor: the chaos game ("fractal tennis") into a density image, the
// deterministic iteration of the set map, and colouring.
#pragma once

#include <cstdint>
#include <vector>

#include "rastrum/core/gray_image.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/fractal/ifs.hpp"

namespace rastrum::fractal {

// How many chaos-game points landed in each pixel; row j is stored at j * width (bottom
// to top, as Image).
struct DensityImage {
  int width = 0, height = 0;
  std::vector<std::uint32_t> counts;
  std::uint32_t at(int i, int j) const {
    return counts[std::size_t(j) * std::size_t(width) + std::size_t(i)];
  }
  std::uint32_t max_count() const;
  std::uint64_t total() const;
};

// Points are at most 2^32 - 1 in all, so that no pixel's count can overflow.
inline constexpr std::uint64_t kMaxChaosPoints = 0xFFFFFFFFu;
// Points are split into chunks of this many, whatever the thread count; chunk c starts
// from map 0's fixed point with its own random stream, splitmix64 seeded by
// mix(seed, c), and its own warm-up. Counts are integers, so their sum does not depend
// on which thread ran which chunk: the bytes are the same for every thread count.
inline constexpr std::uint64_t kChaosChunk = std::uint64_t(1) << 20;

struct ChaosOptions {
  std::uint64_t points = 1'000'000;
  int warmup = 100;  // steps of each chunk before it plots (0 to 1'000'000)
  std::uint64_t seed = 1;
  MapWeights weights = MapWeights::area;
  int threads = 0;      // 0: every core
  int supersample = 1;  // 1 to 4: plot at k times the resolution, then add k x k blocks
};

// Fails on a system that check_contractive refuses, on one with condensation polygons
// (they need the deterministic method), on options out of range, and when the buffers
// would exceed 2 GiB.
Result<DensityImage> chaos_game(const Ifs& ifs, const RenderRegion& region,
                                const ChaosOptions& options);

struct DeterministicOptions {
  int iterations = 64;  // at most; stops earlier once the set no longer changes (1 to 10000)
};

struct DeterministicResult {
  GrayImage set;        // 255 where the attractor is, 0 elsewhere
  int iterations = 0;   // steps taken
  bool stable = false;  // the last step changed nothing
};

// Iterates S <- C u W1(S) u ... u Wn(S) on the pixel grid, starting from the fitted
// attractor_bounds box filled. The image of S under a map is found by forward mapping:
// every pixel of S is sampled at s x s points ((i, j) offset by ((a + 0.5) / s - 0.5,
// (b + 0.5) / s - 0.5)) with s = 2 for a map whose contraction factor exceeds 1/2 and s = 1
// otherwise, and each image point marks the pixel it rounds to. Image points are then at
// most 1/2 pixel apart in the sampling lattice's directions, so the image of a filled
// region has no holes. The condensation polygons are scan converted (raster module,
// even-odd) once and added at every step.
Result<DeterministicResult> deterministic_ifs(const Ifs& ifs, const RenderRegion& region,
                                              const DeterministicOptions& options);

struct ColorOptions {
  Rgba8 color{0, 0, 0, 255};
  Rgba8 background{0, 0, 0, 0};  // transparent
  // Density shown as opacity: alpha = color.a * log(1 + count) / log(1 + max count),
  // blended over the background. Off: every pixel with a count > 0 gets `color`.
  bool log_density = false;
};

Result<Image> colorize(const DensityImage& density, const ColorOptions& options);
// A set (non-zero = in the set) in the colour, the rest in the background.
Result<Image> colorize(const GrayImage& set, const ColorOptions& options);

}  // namespace rastrum::fractal
