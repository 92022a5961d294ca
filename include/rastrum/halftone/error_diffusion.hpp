// Error diffusion: pixels are visited row by row, each colour channel is rounded to the
// nearest output level and the rounding error is handed on, in fixed proportions, to the
// neighbours not yet visited. Kernels are plain data (taps and a divisor).
//
// The arithmetic is exact integer arithmetic: tones are code values (or, in linear light,
// sRGB-decoded values on the same 0..255 scale) in units of 2^-16. A pixel takes the level
// nearest to its tone plus the error carried to it (ties to the lower level); the residual
// R is split among the taps in their order, tap k getting floor(R C_k / D) -
// floor(R C_(k-1) / D), where C_k is the sum of the first k + 1 weights and D the divisor.
// The shares therefore add up to floor(R W / D) for weight sum W: nothing is lost to
// rounding, and the result depends on the inputs alone.
#pragma once

#include <span>
#include <string_view>

#include "rastrum/core/gray_image.hpp"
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
// the image's edges is lost. Alpha is left unchanged. The three colour channels are
// diffused independently, each exactly as the grey overload below diffuses a grey image.
Status error_diffuse(Image& image, const DiffusionKernel& kernel,
                     const DiffusionOptions& options = {});
// The same on one channel: the result equals the red (= green = blue) channel of the
// RGBA overload run on the image expanded to r = g = b. The six built-in kernels run
// through code specialised for each (the taps of a kernel are compared, not its name).
Status error_diffuse(GrayImage& image, const DiffusionKernel& kernel,
                     const DiffusionOptions& options = {});

// Halftoning with error diffusion between blocks: each n x n block (1 <= n <= 15) is one
// pixel with n^2 + 1 levels; the block means are error-diffused with `kernel` at that
// resolution and each block then shows the pattern of its chosen level. The rounding error
// of one block's pattern is carried to its unvisited neighbours instead of being lost.
Status diffused_halftone(Image& image, int n, CellOrder order, const DiffusionKernel& kernel,
                         std::uint64_t seed = 1);

}  // namespace rastrum::halftone
