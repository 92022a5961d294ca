// Every limited-intensity method behind one description, so the command line, scenes and
// programs choose and check them the same way: a DitherSpec names the method and its
// parameters, check_spec says what is wrong with it, dither runs it.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "rastrum/core/gray_image.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/halftone/dither.hpp"
#include "rastrum/halftone/error_diffusion.hpp"

namespace rastrum::halftone {

enum class DitherMethod {
  threshold,
  halftone,
  ordered,
  random,
  blue_noise,
  floyd_steinberg,
  jarvis_judice_ninke,
  stucki,
  burkes,
  sierra,
  atkinson,
};

// The methods in a fixed order, and their names on the command line and in scenes
// ("threshold", "halftone", "ordered", "random", "blue-noise", "floyd-steinberg",
// "jarvis-judice-ninke", "stucki", "burkes", "sierra", "atkinson").
std::span<const DitherMethod> dither_methods();
std::string_view method_name(DitherMethod method);
std::optional<DitherMethod> parse_dither_method(std::string_view name);
// The diffusion kernel of an error-diffusion method; nullopt for the others.
std::optional<KernelId> method_kernel(DitherMethod method);

std::optional<CellOrder> parse_cell_order(std::string_view name);
std::string_view cell_order_name(CellOrder order);

struct DitherSpec {
  DitherMethod method = DitherMethod::floyd_steinberg;
  int levels = 2;  // per channel; halftone cells are always 2
  int cell = 4;    // halftone: n x n cells
  CellOrder cell_order = CellOrder::clustered;
  bool diffuse_cells = false;  // halftone: Floyd-Steinberg between cells
  int matrix = 8;              // ordered: Bayer size, a power of two 2..256
  int noise_size = 64;         // blue-noise: mask size 2..128
  std::uint64_t seed = 1;      // random, blue-noise, random cells
  bool serpentine = false;     // error diffusion only
  bool linear_light = false;   // error diffusion only
  friend bool operator==(const DitherSpec&, const DitherSpec&) = default;
};

// Whether the parameters suit the method; the message names the parameter at fault by
// its command-line option ("--levels must be in 2..256, got 1").
Status check_spec(const DitherSpec& spec);

// Runs the method on the colour channels of an image (alpha unchanged).
Status dither(Image& image, const DitherSpec& spec);
// The same on a grey image: pixel for pixel what dither() gives on the grey image as RGBA.
Status dither(GrayImage& image, const DitherSpec& spec);

}  // namespace rastrum::halftone
