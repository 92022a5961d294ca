#include "rastrum/halftone/method.hpp"

#include <array>
#include <string>

namespace rastrum::halftone {
namespace {

struct MethodEntry {
  DitherMethod method;
  std::string_view name;
  std::optional<KernelId> kernel;
};

constexpr std::array kMethodTable{
    MethodEntry{DitherMethod::threshold, "threshold", std::nullopt},
    MethodEntry{DitherMethod::halftone, "halftone", std::nullopt},
    MethodEntry{DitherMethod::ordered, "ordered", std::nullopt},
    MethodEntry{DitherMethod::random, "random", std::nullopt},
    MethodEntry{DitherMethod::blue_noise, "blue-noise", std::nullopt},
    MethodEntry{DitherMethod::floyd_steinberg, "floyd-steinberg", KernelId::floyd_steinberg},
    MethodEntry{DitherMethod::jarvis_judice_ninke, "jarvis-judice-ninke",
                KernelId::jarvis_judice_ninke},
    MethodEntry{DitherMethod::stucki, "stucki", KernelId::stucki},
    MethodEntry{DitherMethod::burkes, "burkes", KernelId::burkes},
    MethodEntry{DitherMethod::sierra, "sierra", KernelId::sierra},
    MethodEntry{DitherMethod::atkinson, "atkinson", KernelId::atkinson},
};

constexpr std::array kMethods = [] {
  std::array<DitherMethod, kMethodTable.size()> methods{};
  for (std::size_t k = 0; k < methods.size(); ++k)
    methods[k] = kMethodTable[k].method;
  return methods;
}();

const MethodEntry& entry(DitherMethod method) {
  for (const MethodEntry& e : kMethodTable)
    if (e.method == method) return e;
  return kMethodTable[0];
}

bool is_power_of_two(int n) {
  return n > 0 && (n & (n - 1)) == 0;
}

DiffusionOptions diffusion_options(const DitherSpec& spec) {
  DiffusionOptions options;
  options.levels = spec.levels;
  options.serpentine = spec.serpentine;
  options.linear_light = spec.linear_light;
  return options;
}

}  // namespace

std::span<const DitherMethod> dither_methods() {
  return kMethods;
}

std::string_view method_name(DitherMethod method) {
  return entry(method).name;
}

std::optional<DitherMethod> parse_dither_method(std::string_view name) {
  for (const MethodEntry& e : kMethodTable)
    if (e.name == name) return e.method;
  return std::nullopt;
}

std::optional<KernelId> method_kernel(DitherMethod method) {
  return entry(method).kernel;
}

std::optional<CellOrder> parse_cell_order(std::string_view name) {
  if (name == "clustered") return CellOrder::clustered;
  if (name == "dispersed") return CellOrder::dispersed;
  if (name == "random") return CellOrder::random;
  return std::nullopt;
}

std::string_view cell_order_name(CellOrder order) {
  switch (order) {
    case CellOrder::dispersed:
      return "dispersed";
    case CellOrder::random:
      return "random";
    default:
      return "clustered";
  }
}

Status check_spec(const DitherSpec& spec) {
  if (spec.levels < kMinLevels || spec.levels > kMaxLevels)
    return make_error("--levels must be in 2..256, got " + std::to_string(spec.levels));
  const bool diffusion = method_kernel(spec.method).has_value();
  if (!diffusion && spec.serpentine)
    return make_error("--serpentine applies to the error-diffusion methods only");
  if (!diffusion && spec.linear_light)
    return make_error("--linear applies to the error-diffusion methods only");
  switch (spec.method) {
    case DitherMethod::halftone: {
      if (spec.levels != 2)
        return make_error(
            "--levels: halftone cells are black and white; their n^2 + 1 levels come from "
            "--cell");
      const int largest = spec.diffuse_cells ? 15 : 16;
      if (spec.cell < 1 || spec.cell > largest)
        return make_error("--cell must be in 1.." + std::to_string(largest) + ", got " +
                          std::to_string(spec.cell));
      if (spec.cell_order == CellOrder::dispersed && !is_power_of_two(spec.cell))
        return make_error("--cell must be a power of two for the dispersed order, got " +
                          std::to_string(spec.cell));
      break;
    }
    case DitherMethod::ordered:
      if (spec.matrix < 2 || spec.matrix > 256 || !is_power_of_two(spec.matrix))
        return make_error("--matrix must be a power of two in 2..256, got " +
                          std::to_string(spec.matrix));
      break;
    case DitherMethod::blue_noise:
      if (spec.noise_size < 2 || spec.noise_size > 128)
        return make_error("--noise-size must be in 2..128, got " + std::to_string(spec.noise_size));
      break;
    default:
      break;
  }
  return {};
}

Status dither(Image& image, const DitherSpec& spec) {
  if (Status s = check_spec(spec); !s) return s;
  if (auto kernel = method_kernel(spec.method))
    return error_diffuse(image, diffusion_kernel(*kernel), diffusion_options(spec));
  switch (spec.method) {
    case DitherMethod::threshold:
      return threshold(image, spec.levels);
    case DitherMethod::random:
      return random_dither(image, spec.seed, spec.levels);
    case DitherMethod::halftone:
      if (spec.diffuse_cells)
        return diffused_halftone(image, spec.cell, spec.cell_order,
                                 diffusion_kernel(KernelId::floyd_steinberg), spec.seed);
      return halftone(image, spec.cell, spec.cell_order, spec.seed);
    case DitherMethod::ordered:
    case DitherMethod::blue_noise: {
      auto map = spec.method == DitherMethod::ordered ? bayer_matrix(spec.matrix)
                                                      : blue_noise_mask(spec.noise_size, spec.seed);
      if (!map) return map.error();
      return ordered_dither(image, *map, spec.levels);
    }
    default:
      return make_error("unknown dithering method");
  }
}

Status dither(GrayImage& image, const DitherSpec& spec) {
  if (Status s = check_spec(spec); !s) return s;
  // Error diffusion has a grey path of its own, a quarter of the memory traffic.
  if (auto kernel = method_kernel(spec.method))
    return error_diffuse(image, diffusion_kernel(*kernel), diffusion_options(spec));
  Image rgba = to_rgba(image);
  if (Status s = dither(rgba, spec); !s) return s;
  image = to_gray(rgba);
  return {};
}

}  // namespace rastrum::halftone
