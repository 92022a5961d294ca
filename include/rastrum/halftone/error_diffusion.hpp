// Error diffusion: pixels are visited row by row, each colour channel is rounded to the
// nearest output level and the rounding error is handed on, in fixed proportions, to the
// neighbours not yet visited. Kernels are plain data (taps and a divisor).
#pragma once

#include <span>
#include <string_view>

#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/halftone/dither.hpp"

namespace rastrum::halftone {

// One share of the error: weight / divisor goes to the pixel dx columns further along the
// scan and dy rows further down it (dy in 0..2, |dx| <= 2, dx > 0 when dy == 0).
struct DiffusionTap {
  int dx = 0;
  int dy = 0;
  int weight = 0;
};

struct DiffusionKernel {
  std::string_view name;
  std::span<const DiffusionTap> taps;
  int divisor = 1;
};

enum class KernelId { floyd_steinberg, jarvis_judice_ninke, stucki, burkes, sierra, atkinson };

// The classic kernels. Their weights sum to the divisor except Atkinson's, which hands on
// only 6/8 of the error (the remaining quarter is dropped on purpose).
const DiffusionKernel& diffusion_kernel(KernelId id);
std::span<const DiffusionKernel> diffusion_kernels();

struct DiffusionOptions {
  int levels = 2;             // output levels per channel, 2..256
  bool serpentine = false;    // every other row is scanned right to left, taps mirrored
  bool linear_light = false;  // errors measured in linear light (sRGB decoded), not in code values
};

// Rows are visited top to bottom as displayed (j = height - 1 down to 0). Error pushed past
// the image's edges is lost. Alpha is left unchanged.
Status error_diffuse(Image& image, const DiffusionKernel& kernel,
                     const DiffusionOptions& options = {});

// Halftoning with error diffusion between blocks: each n x n block (1 <= n <= 15) is one
// pixel with n^2 + 1 levels; the block means are error-diffused with `kernel` at that
// resolution and each block then shows the pattern of its chosen level. The rounding error
// of one block's pattern is carried to its unvisited neighbours instead of being lost.
Status diffused_halftone(Image& image, int n, CellOrder order, const DiffusionKernel& kernel,
                         std::uint64_t seed = 1);

}  // namespace rastrum::halftone
