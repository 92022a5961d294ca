// libFuzzer target for the IFS reader (the JSON of `rastrum ifs` files and of the scene's
// ifs shape): any bytes give a system or an error, never a crash, a sanitizer report or a
// hang. What is read and contractive is also bounded, fitted and drawn small, so the
// chaos game and the deterministic iteration see whatever the reader lets through.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rastrum/fractal/ifs.hpp"
#include "rastrum/fractal/render.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fr = rastrum::fractal;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto spec = fr::parse_ifs_spec(text);
  if (!spec) {
    if (spec.error().message.empty()) __builtin_trap();
    return 0;
  }
  if (!fr::check_contractive(spec->ifs)) return 0;
  auto bounds = fr::attractor_bounds(spec->ifs);
  if (!bounds) return 0;
  auto region = fr::fit(*bounds, 48, 48, fr::default_region(48, 48));
  if (!region) return 0;
  if (spec->ifs.condensation.empty()) {
    fr::ChaosOptions options;
    options.points = 5000;
    options.warmup = 20;
    options.threads = 1;
    auto density = fr::chaos_game(spec->ifs, *region, options);
    if (density && density->total() > options.points) __builtin_trap();
  }
  fr::DeterministicOptions det;
  det.iterations = 8;
  (void)fr::deterministic_ifs(spec->ifs, *region, det);
  return 0;
}
