// Fractals and iterated function systems: every preset by the chaos game with log-density
// shading, the chaos game beside the deterministic algorithm, and why the chaos game
// weights maps by area. Writes PREFIX-presets.png, PREFIX-methods.png and
// PREFIX-weights.png (PREFIX defaults to "fractals").
#include <cstdio>
#include <string>
#include <vector>

#include "rastrum/fractal/ifs.hpp"
#include "rastrum/fractal/render.hpp"
#include "rastrum/io/png.hpp"

using namespace rastrum;

namespace {

constexpr int kCell = 300;
constexpr int kGap = 8;
constexpr Rgba8 kPaper{255, 255, 255, 255};
constexpr Rgba8 kSheet{200, 200, 210, 255};

fractal::RenderRegion region_for(const fractal::Ifs& ifs) {
  return *fractal::fit(*fractal::attractor_bounds(ifs), kCell, kCell,
                       fractal::default_region(kCell, kCell));
}

Image chaos_cell(const fractal::Ifs& ifs, std::uint64_t points, bool log_density,
                 fractal::MapWeights weights = fractal::MapWeights::area) {
  fractal::ChaosOptions options;
  options.points = points;
  options.weights = weights;
  fractal::ColorOptions colors;
  colors.color = {20, 70, 30, 255};
  colors.background = kPaper;
  colors.log_density = log_density;
  return *fractal::colorize(*fractal::chaos_game(ifs, region_for(ifs), options), colors);
}

Image deterministic_cell(const fractal::Ifs& ifs) {
  fractal::ColorOptions colors;
  colors.color = {120, 30, 30, 255};
  colors.background = kPaper;
  return *fractal::colorize(
      fractal::deterministic_ifs(ifs, region_for(ifs), fractal::DeterministicOptions{64})->set,
      colors);
}

bool write_sheet(const std::vector<Image>& cells, int columns, const std::string& path) {
  const int rows = int(cells.size() + columns - 1) / columns;
  Image sheet =
      *Image::create(columns * (kCell + kGap) + kGap, rows * (kCell + kGap) + kGap, kSheet);
  for (std::size_t n = 0; n < cells.size(); ++n) {
    const int col = int(n) % columns, row = rows - 1 - int(n) / columns;  // first row on top
    for (int j = 0; j < kCell; ++j)
      for (int i = 0; i < kCell; ++i)
        sheet.at(kGap + col * (kCell + kGap) + i, kGap + row * (kCell + kGap) + j) =
            cells[n].at(i, j);
  }
  if (Status s = io::write_png(sheet, path); !s) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string prefix = argc > 1 ? argv[1] : "fractals";

  // Every preset, 2 million points, shaded by log(1 + count).
  std::vector<Image> presets;
  for (const std::string& name : fractal::ifs_preset_names())
    presets.push_back(chaos_cell(*fractal::ifs_preset(name), 2'000'000, true));

  // Chaos game (plain) above, deterministic iteration below.
  std::vector<Image> methods;
  const char* compared[] = {"sierpinski", "fern", "dragon"};
  for (const char* name : compared)
    methods.push_back(chaos_cell(*fractal::ifs_preset(name), 1'000'000, false));
  for (const char* name : compared)
    methods.push_back(deterministic_cell(*fractal::ifs_preset(name)));

  // The fern's maps without Barnsley's probabilities, 100000 points each: equal weights,
  // area weights (|det|, with the floor for the stem), Barnsley's probabilities.
  fractal::Ifs bare = *fractal::ifs_preset("fern");
  for (fractal::IfsMap& m : bare.maps)
    m.probability.reset();
  std::vector<Image> weights = {chaos_cell(bare, 100'000, false, fractal::MapWeights::equal),
                                chaos_cell(bare, 100'000, false, fractal::MapWeights::area),
                                chaos_cell(*fractal::ifs_preset("fern"), 100'000, false)};

  const bool ok = write_sheet(presets, 3, prefix + "-presets.png") &&
                  write_sheet(methods, 3, prefix + "-methods.png") &&
                  write_sheet(weights, 3, prefix + "-weights.png");
  return ok ? 0 : 1;
}
