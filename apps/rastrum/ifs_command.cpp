// rastrum ifs PRESET|FILE.json: renders the attractor of an iterated function system with
// the chaos game or the deterministic algorithm. Subcommands of `ifs` (such as one that
// measures the attractor) register beside the renderer; a word that names one runs it.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "commands.hpp"
#include "rastrum/fractal/dimension.hpp"
#include "rastrum/fractal/ifs.hpp"
#include "rastrum/fractal/render.hpp"
#include "rastrum/io/png.hpp"

namespace rastrum::cli {
namespace {

struct IfsArgs {
  std::string source;
  std::string output;
  std::optional<std::uint64_t> points;
  std::optional<std::string> method;
  std::string size = "512x512";
  std::optional<std::uint64_t> seed;
  std::optional<int> warmup;
  std::optional<std::string> weights;
  bool log_density = false;
  int supersample = 1;
  int threads = 0;
  std::optional<int> iterations;
};

int fail(int status, const std::string& message) {
  std::fprintf(stderr, "rastrum ifs: %s\n", message.c_str());
  return status;
}

bool is_preset(const std::string& name) {
  for (const std::string& p : fractal::ifs_preset_names())
    if (p == name) return true;
  return false;
}

// "WxH" with whole numbers from 1 to 16384.
bool parse_size(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  if (x == std::string::npos) return false;
  auto whole = [](const std::string& s, int& out) {
    if (s.empty() || s.size() > 5) return false;
    for (char c : s)
      if (c < '0' || c > '9') return false;
    out = std::stoi(s);
    return out >= 1 && out <= kMaxImageSide;
  };
  return whole(text.substr(0, x), width) && whole(text.substr(x + 1), height);
}

Result<fractal::IfsSpec> load(const std::string& source) {
  if (is_preset(source)) {
    fractal::IfsSpec spec;
    spec.ifs = *fractal::ifs_preset(source);
    spec.preset = source;
    return spec;
  }
  std::error_code ec;
  if (source != "-" && !std::filesystem::is_regular_file(source, ec)) {
    std::string known;
    for (const std::string& p : fractal::ifs_preset_names())
      known += (known.empty() ? "" : ", ") + p;
    return make_error("'" + source + "' is neither a preset (" + known + ") nor a JSON file");
  }
  auto bytes = io::read_file(source);
  if (!bytes) return make_error("cannot read " + bytes.error().message);
  const std::string name = source == "-" ? "<stdin>" : source;
  auto spec = fractal::parse_ifs_spec(
      std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()));
  if (!spec) return make_error(name + ": " + spec.error().message);
  return spec;
}

std::string default_output(const std::string& source) {
  if (is_preset(source)) return source + ".png";
  if (source == "-") return "ifs.png";
  return std::filesystem::path(source).stem().string() + ".png";
}

int run_ifs(const IfsArgs& args) {
  if (args.source.empty())
    return fail(kExitInvalid, "expected a preset or a JSON file (run 'rastrum ifs --help')");
  int width = 0, height = 0;
  if (!parse_size(args.size, width, height))
    return fail(kExitInvalid,
                "--size: expected WxH with whole numbers from 1 to 16384, got '" + args.size + "'");
  const std::string output = args.output.empty() ? default_output(args.source) : args.output;
  if (output == "-" && ::isatty(STDOUT_FILENO) == 1)
    return fail(kExitInvalid,
                "refusing to write PNG data to a terminal; redirect standard output or use -o "
                "FILE");
  auto spec = load(args.source);
  if (!spec) return fail(kExitInvalid, spec.error().message);

  // Condensation sets are drawn by the deterministic method only, so it is their default.
  const std::string method = args.method.value_or(
      spec->method.value_or(spec->ifs.condensation.empty() ? "chaos" : "deterministic"));
  auto bounds = fractal::attractor_bounds(spec->ifs);
  if (!bounds) return fail(kExitInvalid, bounds.error().message);
  auto region = fractal::fit(*bounds, width, height,
                             spec->region.value_or(fractal::default_region(width, height)));
  if (!region) return fail(kExitInvalid, region.error().message);

  fractal::ColorOptions colors;
  if (spec->color) {
    const auto& c = *spec->color;
    colors.color = {c[0], c[1], c[2], c[3]};
  }
  colors.log_density = args.log_density;
  Result<Image> image = Image{};
  if (method == "chaos") {
    fractal::ChaosOptions options;
    options.points = args.points.value_or(spec->points.value_or(options.points));
    options.warmup = args.warmup.value_or(spec->warmup.value_or(options.warmup));
    options.seed = args.seed.value_or(spec->seed.value_or(options.seed));
    options.weights = args.weights ? (*args.weights == "equal" ? fractal::MapWeights::equal
                                                               : fractal::MapWeights::area)
                                   : spec->weights.value_or(fractal::MapWeights::area);
    options.threads = args.threads;
    options.supersample = args.supersample;
    auto density = fractal::chaos_game(spec->ifs, *region, options);
    if (!density) return fail(kExitInvalid, density.error().message);
    image = fractal::colorize(*density, colors);
  } else {
    if (args.log_density) return fail(kExitInvalid, "--log-density needs the chaos method");
    fractal::DeterministicOptions options;
    options.iterations = args.iterations.value_or(spec->iterations.value_or(options.iterations));
    auto set = fractal::deterministic_ifs(spec->ifs, *region, options);
    if (!set) return fail(kExitInvalid, set.error().message);
    image = fractal::colorize(set->set, colors);
  }
  if (!image) return fail(kExitInvalid, image.error().message);
  auto png = io::encode_png(*image);
  if (!png) return fail(kExitFailure, png.error().message);
  if (Status s = io::write_file_atomic(output, *png); !s) return fail(kExitFailure, s.message());
  return kExitOk;
}

// rastrum ifs dimension: the similarity dimension where every map is a similarity, and a
// box-counting estimate on a square raster of the attractor.
struct DimensionArgs {
  std::string source;
  int size = 2048;
  std::optional<std::uint64_t> points;
  std::optional<std::string> method;
  std::optional<std::uint64_t> seed;
  int threads = 0;
};

int run_ifs_dimension(const DimensionArgs& args) {
  if (args.source.empty())
    return fail(kExitInvalid,
                "dimension: expected a preset or a JSON file (run 'rastrum ifs dimension --help')");
  auto spec = load(args.source);
  if (!spec) return fail(kExitInvalid, spec.error().message);
  if (Status s = fractal::check_contractive(spec->ifs); !s) return fail(kExitInvalid, s.message());

  std::vector<Mat3> maps;
  std::optional<std::size_t> not_similar;
  for (const fractal::IfsMap& map : spec->ifs.maps) {
    if (!not_similar && !fractal::is_similarity(map.transform)) not_similar = maps.size();
    maps.push_back(map.transform);
  }
  auto similarity = fractal::similarity_dimension(maps);
  if (!spec->ifs.condensation.empty())
    std::printf("similarity dimension: none (the system has a condensation set)\n");
  else if (not_similar)
    std::printf("similarity dimension: none (map %zu is not a similarity)\n", *not_similar);
  else if (similarity)
    std::printf("similarity dimension: %.15g\n", *similarity);
  else
    std::printf("similarity dimension: none (%s)\n", similarity.error().message.c_str());

  auto bounds = fractal::attractor_bounds(spec->ifs);
  if (!bounds) return fail(kExitInvalid, bounds.error().message);
  auto region =
      fractal::fit(*bounds, args.size, args.size, fractal::default_region(args.size, args.size));
  if (!region) return fail(kExitInvalid, region.error().message);
  // A condensation set needs the deterministic method; otherwise the chaos game, with 16
  // points a pixel by default so that thin parts of the attractor are covered.
  const std::string method = args.method.value_or(
      spec->ifs.condensation.empty() ? spec->method.value_or("chaos") : "deterministic");
  auto raster = GrayImage::create(args.size, args.size);
  if (!raster) return fail(kExitInvalid, raster.error().message);
  if (method == "chaos") {
    fractal::ChaosOptions options;
    options.points = args.points.value_or(std::min<std::uint64_t>(
        fractal::kMaxChaosPoints, 16 * std::uint64_t(args.size) * std::uint64_t(args.size)));
    options.seed = args.seed.value_or(spec->seed.value_or(options.seed));
    options.weights = spec->weights.value_or(fractal::MapWeights::area);
    options.threads = args.threads;
    auto density = fractal::chaos_game(spec->ifs, *region, options);
    if (!density) return fail(kExitInvalid, density.error().message);
    for (std::size_t k = 0; k < density->counts.size(); ++k)
      raster->pixels()[k] = density->counts[k] != 0 ? 1 : 0;
  } else {
    fractal::DeterministicOptions options;
    options.iterations = spec->iterations.value_or(options.iterations);
    auto set = fractal::deterministic_ifs(spec->ifs, *region, options);
    if (!set) return fail(kExitInvalid, set.error().message);
    *raster = std::move(set->set);
  }
  auto estimate = fractal::box_count(*raster);
  if (!estimate) return fail(kExitInvalid, estimate.error().message);
  std::size_t fitted = 0;
  for (int s : estimate->sizes)
    fitted += s >= estimate->min_box && s <= estimate->max_box;
  std::printf(
      "box-counting dimension: %.4f (fit over box sizes %d to %d pixels, %zu sizes, R^2 "
      "%.5f; %s method on a %dx%d raster)\n",
      estimate->dimension, estimate->min_box, estimate->max_box, fitted, estimate->r_squared,
      method.c_str(), args.size, args.size);
  return kExitOk;
}

Command add_ifs_dimension_command(CLI::App& ifs) {
  auto args = std::make_shared<DimensionArgs>();
  CLI::App* app = ifs.add_subcommand(
      "dimension", "Print the similarity dimension and a box-counting estimate of an attractor");
  app->add_option("source", args->source, "A preset or a JSON file with the keys of the ifs shape")
      ->type_name("PRESET|FILE.json");
  app->add_option("--size", args->size, "Side of the square raster counted (default 2048)")
      ->check(CLI::Range(64, kMaxImageSide))
      ->type_name("N");
  app->add_option("--points", args->points, "Chaos-game points (default 16 per pixel)")
      ->check(CLI::Range(std::uint64_t(1), fractal::kMaxChaosPoints))
      ->type_name("N");
  app->add_option("--method", args->method,
                  "chaos (default) or deterministic (default with a condensation set)")
      ->check(CLI::IsMember({"chaos", "deterministic"}))
      ->type_name("M");
  app->add_option("--seed", args->seed, "Seed of the chaos game (default 1)")->type_name("S");
  app->add_option("--threads", args->threads,
                  "Threads (default 0: every core); same output for any")
      ->check(CLI::Range(0, 1024))
      ->type_name("N");
  app->footer(
      "Prints two lines. The similarity dimension is the D with r1^D + ... + rn^D = 1 for\n"
      "the maps' ratios r (log n / log(1/r) when they are equal); it exists only when every\n"
      "map is r times a rotation or reflection plus a translation, and is 'none' otherwise.\n"
      "The box-counting estimate is the slope of log N(s) against log(1/s) over the window\n"
      "of box sizes with the best straight-line fit (docs/fractal-dimension.md).\n\n"
      "Exit status: 0 success; 2 invalid input or usage (one line on standard error).");
  return {app, [args] { return run_ifs_dimension(*args); }};
}

}  // namespace

Command add_ifs_command(CLI::App& program) {
  auto args = std::make_shared<IfsArgs>();
  CLI::App* app =
      program.add_subcommand("ifs", "Render the attractor of an iterated function system");
  app->require_subcommand(0, 1);
  app->add_option("source", args->source, "A preset or a JSON file with the keys of the ifs shape")
      ->type_name("PRESET|FILE.json");
  app->add_option("-o,--output", args->output,
                  "Output PNG ('-' for standard output; default PRESET.png or FILE.png)")
      ->type_name("OUT.png");
  app->add_option("--points", args->points, "Chaos-game points (default 1000000)")
      ->check(CLI::Range(std::uint64_t(1), fractal::kMaxChaosPoints))
      ->type_name("N");
  app->add_option("--method", args->method, "chaos (default) or deterministic")
      ->check(CLI::IsMember({"chaos", "deterministic"}))
      ->type_name("M");
  app->add_option("--size", args->size, "Picture size in pixels (default 512x512)")
      ->type_name("WxH");
  app->add_option("--seed", args->seed, "Seed of the chaos game (default 1)")->type_name("S");
  app->add_option("--warmup", args->warmup, "Steps before each chunk plots (default 100)")
      ->check(CLI::Range(0, 1000000))
      ->type_name("N");
  app->add_option("--weights", args->weights, "area (default, by |det|) or equal")
      ->check(CLI::IsMember({"area", "equal"}))
      ->type_name("W");
  app->add_flag("--log-density", args->log_density,
                "Opacity by log(1 + count) / log(1 + max count) instead of solid");
  app->add_option("--supersample", args->supersample, "Plot at K times the resolution (1 to 4)")
      ->check(CLI::Range(1, 4))
      ->type_name("K");
  app->add_option("--threads", args->threads, "Threads (default 0: every core); same bytes for any")
      ->check(CLI::Range(0, 1024))
      ->type_name("N");
  app->add_option("--iterations", args->iterations,
                  "Deterministic method: most steps (default 64; stops when the set is stable)")
      ->check(CLI::Range(1, 10000))
      ->type_name("N");
  app->footer(
      "Presets: sierpinski, fern, koch, dragon, levy, tree. A JSON file holds \"preset\" or\n"
      "\"maps\": [{\"matrix\": [a, b, c, d, e, f], \"probability\": p}, ...] (x' = a x + b y + c,\n"
      "y' = d x + e y + f) and optionally the keys of the ifs shape of the scene format\n"
      "(method, points, iterations, warmup, seed, weights, condensation, color, region);\n"
      "options given here win over the file. Every map must be contractive (factor < 1).\n"
      "The attractor is drawn in black (or the file's colour) on a transparent background.\n\n"
      "Exit status: 0 success; 1 output could not be written; 2 invalid input or usage (one\n"
      "line on standard error).");
  auto subcommands = std::make_shared<std::vector<Command>>();
  subcommands->push_back(add_ifs_dimension_command(*app));
  return {app, [args, subcommands] {
            for (const Command& sub : *subcommands)
              if (sub.app->parsed()) return sub.run();
            return run_ifs(*args);
          }};
}

}  // namespace rastrum::cli
