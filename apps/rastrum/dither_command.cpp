// rastrum dither IN.png -o OUT.png --method M [--levels N | --palette P]
//
// Grey files stay grey end to end (one byte per pixel, written back at the smallest bit
// depth that holds the levels); colour files are dithered per channel, or to a palette, and
// written as indexed PNG whenever at most 256 colours remain.
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <vector>

#include "commands.hpp"
#include "rastrum/core/gray_image.hpp"
#include "rastrum/halftone/dither.hpp"
#include "rastrum/halftone/error_diffusion.hpp"
#include "rastrum/halftone/method.hpp"
#include "rastrum/halftone/palette.hpp"
#include "rastrum/io/png.hpp"

namespace rastrum::cli {
namespace {

struct DitherArgs {
  std::string input;
  std::string output;
  std::string method;
  std::string palette;
  std::string cell_order = "clustered";
  halftone::DitherSpec spec;
  bool levels_given = false;
};

int fail(int status, const std::string& message) {
  std::fprintf(stderr, "rastrum dither: %s\n", message.c_str());
  return status;
}

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (halftone::DitherMethod m : halftone::dither_methods())
    names.emplace_back(halftone::method_name(m));
  return names;
}

// The palette argument: a number of colours to choose from the image, or a file.
struct PaletteChoice {
  int count = 0;               // > 0: choose this many colours from the image
  std::vector<Rgba8> colours;  // else: the file's colours
};

Result<PaletteChoice> read_palette_argument(const std::string& value) {
  PaletteChoice choice;
  if (!value.empty() && value.find_first_not_of("0123456789") == std::string::npos) {
    if (value.size() > 3 || std::stoi(value) < 1 || std::stoi(value) > 256)
      return make_error("--palette: a number of colours must be in 1..256, got " + value);
    choice.count = std::stoi(value);
    return choice;
  }
  auto bytes = io::read_file(value);
  if (!bytes) return make_error("--palette: cannot read " + bytes.error().message);
  const std::string_view text(reinterpret_cast<const char*>(bytes->data()), bytes->size());
  auto colours = halftone::parse_palette(text);
  if (!colours) return make_error("--palette: " + value + ": " + colours.error().message);
  choice.colours = std::move(*colours);
  return choice;
}

// Maps an image to palette indices with the chosen method; --linear measures the
// distances and the diffused error in linear light.
Result<GrayImage> dither_to_palette(const Image& image, std::span<const Rgba8> palette,
                                    const halftone::DitherSpec& spec) {
  using halftone::DitherMethod;
  const halftone::PaletteMetric metric =
      spec.linear_light ? halftone::PaletteMetric::linear_light : halftone::PaletteMetric::srgb;
  if (auto kernel = halftone::method_kernel(spec.method)) {
    halftone::PaletteDiffusionOptions options;
    options.serpentine = spec.serpentine;
    options.metric = metric;
    return halftone::quantize_diffused(image, palette, halftone::diffusion_kernel(*kernel),
                                       options);
  }
  if (spec.method == DitherMethod::ordered || spec.method == DitherMethod::blue_noise) {
    auto map = spec.method == DitherMethod::ordered
                   ? halftone::bayer_matrix(spec.matrix)
                   : halftone::blue_noise_mask(spec.noise_size, spec.seed);
    if (!map) return map.error();
    return halftone::quantize_ordered(image, palette, *map, metric);
  }
  return halftone::quantize(image, palette, metric);
}

// Error diffusion and random thresholds leave no repeats for zlib to find beyond runs.
io::PngEncodeOptions encode_options(const halftone::DitherSpec& spec) {
  io::PngEncodeOptions options;
  if (halftone::method_kernel(spec.method) || spec.method == halftone::DitherMethod::random)
    options.strategy = io::PngStrategy::run_length;
  return options;
}

// The smallest PNG grey bit depth whose levels are exactly `levels` (1, 2 or 4 bits hold
// 2, 4 or 16 levels at the same 8-bit values); 8 otherwise.
int gray_bit_depth(int levels) {
  for (int depth : {1, 2, 4})
    if (levels == (1 << depth)) return depth;
  return 8;
}

// Indexed PNG when the image has at most 256 distinct colours (every per-channel dither
// with few levels does), RGBA otherwise.
Result<std::vector<std::uint8_t>> encode_colour(const Image& image) {
  std::unordered_map<std::uint32_t, std::uint8_t> index_of;
  std::vector<Rgba8> palette;
  auto key = [](Rgba8 c) {
    return std::uint32_t(c.r) | std::uint32_t(c.g) << 8 | std::uint32_t(c.b) << 16 |
           std::uint32_t(c.a) << 24;
  };
  for (Rgba8 c : image.pixels()) {
    if (index_of.size() > 256) break;
    if (index_of.emplace(key(c), std::uint8_t(palette.size())).second) palette.push_back(c);
  }
  if (palette.size() > 256) return io::encode_png(image);
  auto indices = GrayImage::create(image.width(), image.height());
  if (!indices) return indices.error();
  std::span<const Rgba8> src = image.pixels();
  std::span<std::uint8_t> dst = indices->pixels();
  Rgba8 last = src[0];
  std::uint8_t last_index = index_of.at(key(last));
  for (std::size_t k = 0; k < src.size(); ++k) {
    if (!(src[k] == last)) {
      last = src[k];
      last_index = index_of.at(key(last));
    }
    dst[k] = last_index;
  }
  return io::encode_png_indexed(*indices, palette);
}

// Checks the combination of options before any file is read.
Status check_options(const DitherArgs& args) {
  if (args.levels_given && !args.palette.empty())
    return make_error("--levels and --palette exclude each other");
  if (!args.palette.empty() && args.spec.method == halftone::DitherMethod::halftone)
    return make_error("--palette does not apply to halftone cells (black and white)");
  if (!args.palette.empty() && args.spec.method == halftone::DitherMethod::random)
    return make_error(
        "--palette works with threshold, ordered, blue-noise and the error-diffusion methods; "
        "random thresholds take --levels");
  return halftone::check_spec(args.spec);
}

int run_dither(DitherArgs& args) {
  args.spec.method = *halftone::parse_dither_method(args.method);
  args.spec.cell_order = *halftone::parse_cell_order(args.cell_order);
  if (Status s = check_options(args); !s) return fail(kExitInvalid, s.message());
  if (args.output == "-" && ::isatty(STDOUT_FILENO) == 1)
    return fail(kExitInvalid,
                "refusing to write PNG data to a terminal; redirect standard output or use -o "
                "FILE");

  std::optional<PaletteChoice> palette;
  if (!args.palette.empty()) {
    auto choice = read_palette_argument(args.palette);
    if (!choice) return fail(kExitInvalid, choice.error().message);
    palette = std::move(*choice);
  }

  if (args.input != "-") {
    std::error_code ec;
    const auto status = std::filesystem::status(args.input, ec);
    if (!std::filesystem::exists(status)) return fail(kExitInvalid, args.input + ": no such file");
    if (std::filesystem::is_directory(status))
      return fail(kExitInvalid, args.input + ": is a directory, not a PNG file");
  }
  auto bytes = io::read_file(args.input);
  if (!bytes) return fail(kExitFailure, "cannot read " + bytes.error().message);
  const std::string name = args.input == "-" ? "<stdin>" : args.input;
  auto info = io::read_png_info(*bytes);
  if (!info) return fail(kExitInvalid, name + ": " + info.error().message);

  Result<std::vector<std::uint8_t>> png = std::vector<std::uint8_t>{};
  const bool gray_file = info->color_type == io::PngColorType::gray;
  if (gray_file && !palette) {
    auto gray = io::decode_png_gray(*bytes);
    if (!gray) return fail(kExitInvalid, name + ": " + gray.error().message);
    if (Status s = halftone::dither(*gray, args.spec); !s) return fail(kExitInvalid, s.message());
    const int depth = gray_bit_depth(args.spec.levels);
    png = io::encode_png_gray(*gray, depth, encode_options(args.spec));
  } else {
    auto image = io::decode_png(*bytes);
    if (!image) return fail(kExitInvalid, name + ": " + image.error().message);
    if (palette) {
      std::vector<Rgba8> colours = palette->colours;
      if (palette->count > 0) {
        auto chosen = halftone::choose_palette(*image, palette->count);
        if (!chosen) return fail(kExitFailure, chosen.error().message);
        colours = std::move(*chosen);
      }
      auto indices = dither_to_palette(*image, colours, args.spec);
      if (!indices) return fail(kExitInvalid, indices.error().message);
      png = io::encode_png_indexed(*indices, colours, encode_options(args.spec));
    } else {
      if (Status s = halftone::dither(*image, args.spec); !s)
        return fail(kExitInvalid, s.message());
      png = encode_colour(*image);
    }
  }
  if (!png) return fail(kExitFailure, png.error().message);
  if (Status written = io::write_file_atomic(args.output, *png); !written)
    return fail(kExitFailure, "cannot write " + written.message());
  return kExitOk;
}

}  // namespace

Command add_dither_command(CLI::App& program) {
  auto args = std::make_shared<DitherArgs>();
  CLI::App* app = program.add_subcommand(
      "dither", "Reduce an image to a few intensities (or a palette) by dithering");
  app->add_option("IN", args->input, "Input PNG (8-bit grey, RGB or RGBA), '-' for standard input")
      ->required()
      ->type_name("IN.png");
  app->add_option("-o,--output", args->output, "Output PNG, '-' for standard output")
      ->required()
      ->type_name("OUT.png");
  app->add_option("--method", args->method,
                  "threshold, halftone, ordered, random, blue-noise, floyd-steinberg, "
                  "jarvis-judice-ninke, stucki, burkes, sierra or atkinson")
      ->required()
      ->check(CLI::IsMember(method_names()))
      ->type_name("M");
  app->add_option("--levels", args->spec.levels, "Output levels per channel, 2..256 (default 2)")
      ->each([args](const std::string&) { args->levels_given = true; })
      ->type_name("N");
  app->add_option("--palette", args->palette,
                  "A file of #rrggbb lines, or a number of colours (1..256) to choose from the "
                  "image by median cut refined by k-means; the output is an indexed PNG")
      ->type_name("P");
  app->add_option("--cell", args->spec.cell,
                  "halftone: cell size n (n^2 + 1 levels), 1..16 (default 4)")
      ->type_name("n");
  app->add_option("--cell-order", args->cell_order,
                  "halftone: clustered (a growing dot, default), dispersed (Bayer) or random")
      ->check(CLI::IsMember({"clustered", "dispersed", "random"}));
  app->add_flag("--diffuse-cells", args->spec.diffuse_cells,
                "halftone: carry each cell's rounding error to its neighbours (Floyd-Steinberg "
                "between cells)");
  app->add_option("--matrix", args->spec.matrix,
                  "ordered: Bayer matrix size, a power of two 2..256 (default 8)")
      ->type_name("n");
  app->add_option("--noise-size", args->spec.noise_size,
                  "blue-noise: mask size, 2..128 (default 64)")
      ->type_name("n");
  app->add_option("--seed", args->spec.seed,
                  "random, blue-noise and random cells: the seed (default 1); the same seed "
                  "gives the same output");
  app->add_flag("--serpentine", args->spec.serpentine,
                "error diffusion: scan every other row right to left");
  app->add_flag("--linear", args->spec.linear_light,
                "error diffusion: measure the error in linear light (sRGB decoded)");
  app->footer(
      "Grey input stays grey: the output is a grey PNG at the smallest bit depth that holds\n"
      "the levels (1 bit for 2 levels). Colour input is dithered per channel and written as\n"
      "an indexed PNG when at most 256 colours remain; with --palette it is mapped to the\n"
      "palette's colours. Alpha is kept. Rows are scanned top to bottom as displayed.\n\n"
      "Exit status: 0 success; 2 invalid input or usage (one line on standard error naming\n"
      "the problem); 1 any other failure. On error nothing is written.");
  return {app, [args] { return run_dither(*args); }};
}

}  // namespace rastrum::cli
