// rastrum render [SCENE.json] [-o OUT.png] [--frames A-B | --time T0[-T1]]
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <unistd.h>

#include "commands.hpp"
#include "progress.hpp"
#include "rastrum/io/animation.hpp"
#include "rastrum/io/png.hpp"
#include "rastrum/scene/scene.hpp"
#include "rastrum/scene/showcase.hpp"

namespace rastrum::cli {
namespace {

struct RenderArgs {
  std::string scene;
  std::string output;
  int threads = 0;
  std::string frames;  // "A-B", "A" or "all"
  std::string time;    // "T" or "T0-T1"
  double fps = 0;      // 0: the scene's
  bool frame_count = false;
};

constexpr const char* kShowcaseOutput = "showcase.png";

// SCENE.json -> SCENE.png beside it; a name without ".json" gets ".png" added.
std::string default_output(const std::string& scene) {
  std::string out = scene;
  const std::string_view ext = ".json";
  if (out.size() > ext.size()) {
    std::string tail = out.substr(out.size() - ext.size());
    for (char& c : tail)
      c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    if (tail == ext) out.resize(out.size() - ext.size());
  }
  return out + ".png";
}

int fail(int status, const std::string& message) {
  std::fprintf(stderr, "%s\n", message.c_str());
  return status;
}

// A number range "A-B" or one number "A" (then B = A).
template <class T>
std::optional<std::pair<T, T>> parse_range(const std::string& text,
                                           T (*convert)(const std::string&, std::size_t*)) {
  auto one = [&](const std::string& part) -> std::optional<T> {
    if (part.empty() || part.front() == '-' || part.front() == '+' || part.front() == ' ')
      return std::nullopt;
    try {
      std::size_t used = 0;
      const T value = convert(part, &used);
      if (used != part.size()) return std::nullopt;
      return value;
    } catch (...) {
      return std::nullopt;
    }
  };
  // The separating dash: not the sign of an exponent ("1e-3").
  std::size_t dash = std::string::npos;
  for (std::size_t k = 1; k < text.size() && dash == std::string::npos; ++k)
    if (text[k] == '-' && text[k - 1] != 'e' && text[k - 1] != 'E') dash = k;
  if (dash == std::string::npos) {
    auto a = one(text);
    if (!a) return std::nullopt;
    return std::pair{*a, *a};
  }
  auto a = one(text.substr(0, dash));
  auto b = one(text.substr(dash + 1));
  if (!a || !b) return std::nullopt;
  return std::pair{*a, *b};
}

long long to_integer(const std::string& s, std::size_t* used) {
  return std::stoll(s, used);
}
double to_number(const std::string& s, std::size_t* used) {
  return std::stod(s, used);
}

// The one integer conversion of a frame-name pattern ("%d", "%04d"), or an error.
std::optional<std::string> check_pattern(const std::string& pattern) {
  int conversions = 0;
  for (std::size_t k = 0; k < pattern.size(); ++k) {
    if (pattern[k] != '%') continue;
    if (k + 1 < pattern.size() && pattern[k + 1] == '%') {
      ++k;
      continue;
    }
    std::size_t j = k + 1;
    if (j < pattern.size() && pattern[j] == '0') ++j;
    while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9' && j - k < 4)
      ++j;
    if (j >= pattern.size() || pattern[j] != 'd')
      return "rastrum: " + pattern + ": expected %d or %0Nd (N at most 2 digits) in a frame name";
    ++conversions;
    k = j;
  }
  if (conversions != 1)
    return "rastrum: " + pattern + ": a frame name needs exactly one %d (e.g. frame_%04d.png)";
  return std::nullopt;
}

std::string frame_name(const std::string& pattern, std::int64_t frame) {
  std::vector<char> buffer(pattern.size() + 32);
  std::snprintf(buffer.data(), buffer.size(), pattern.c_str(), int(frame));
  return buffer.data();
}

// SCENE.json -> SCENE_%04d.png beside it.
std::string default_frame_pattern(const std::string& scene) {
  std::string png = default_output(scene);
  std::string out = png.substr(0, png.size() - 4);
  for (std::size_t k = out.find('%'); k != std::string::npos; k = out.find('%', k + 2))
    out.insert(k, 1, '%');
  return out + "_%04d.png";
}

// Renders the frames at `times` (the first numbered `first`), to numbered PNGs or one animated
// image.
int render_frames(const scene::Scene& scene, const RenderArgs& args, std::int64_t first,
                  const std::vector<double>& times) {
  const std::size_t total = times.size();
  std::optional<io::AnimationFormat> format;
  if (args.output.empty() && args.scene == "-")
    return fail(kExitInvalid, "rastrum: frames of a scene from standard input need -o");
  std::string pattern = args.output.empty() ? default_frame_pattern(args.scene) : args.output;
  if (pattern == "-") return fail(kExitInvalid, "rastrum: frames cannot go to standard output");
  if (auto f = io::animation_format_for(pattern)) {
    format = *f;
  } else if (total > 1 || pattern.find('%') != std::string::npos) {
    if (auto problem = check_pattern(pattern)) return fail(kExitInvalid, *problem);
  }
  if (total > std::size_t(scene::kMaxFrames))
    return fail(kExitInvalid,
                "rastrum: more than " + std::to_string(scene::kMaxFrames) + " frames");

  std::optional<io::AnimationEncoder> encoder;
  if (format) {
    io::AnimationOptions options;
    options.fps = scene.animation.fps;
    auto made =
        io::AnimationEncoder::create(*format, scene.canvas.width, scene.canvas.height, options);
    if (!made) return fail(kExitFailure, "rastrum: " + made.error().message);
    encoder.emplace(std::move(*made));
  }
  ProgressBar bar(total > 1 ? "rendering frames" : "rendering");
  for (std::size_t k = 0; k < total; ++k) {
    scene::RenderOptions options;
    options.threads = args.threads;
    options.time = times[k];
    if (total == 1)
      options.progress = [&bar](std::size_t done, std::size_t all) { bar.update(done, all); };
    auto image = scene::render_scene(scene, options);
    if (!image) {
      bar.finish();
      return fail(kExitFailure, "rastrum: cannot render frame " +
                                    std::to_string(first + std::int64_t(k)) + ": " +
                                    image.error().message);
    }
    if (encoder) {
      if (Status s = encoder->add_frame(*image); !s) {
        bar.finish();
        return fail(kExitFailure, "rastrum: " + s.message());
      }
    } else {
      auto png = io::encode_png(*image);
      if (!png) return fail(kExitFailure, "rastrum: " + png.error().message);
      const std::string name = pattern.find('%') == std::string::npos
                                   ? pattern
                                   : frame_name(pattern, first + std::int64_t(k));
      if (auto written = io::write_file_atomic(name, *png); !written) {
        bar.finish();
        return fail(kExitFailure, "rastrum: cannot write " + written.message());
      }
    }
    if (total > 1) bar.update(k + 1, total);
  }
  bar.finish();
  if (encoder) {
    auto bytes = encoder->finish();
    if (!bytes) return fail(kExitFailure, "rastrum: " + bytes.error().message);
    if (auto written = io::write_file_atomic(pattern, *bytes); !written)
      return fail(kExitFailure, "rastrum: cannot write " + written.message());
  }
  return kExitOk;
}

int run_render(const RenderArgs& args) {
  const bool showcase = args.scene.empty();
  const bool from_stdin = args.scene == "-";
  std::string output = args.output;
  if (output.empty()) {
    if (showcase)
      output = kShowcaseOutput;
    else if (from_stdin)
      output = "-";
    else
      output = default_output(args.scene);
  }
  // Checked before any work: PNG bytes on a terminal are never what anyone wants.
  if (output == "-" && ::isatty(STDOUT_FILENO) == 1)
    return fail(kExitInvalid,
                "rastrum: refusing to write PNG data to a terminal; redirect standard "
                "output or use -o FILE");

  scene::Scene scene;  // the showcase renders its own
  if (!showcase) {
    const std::string source = from_stdin ? "<stdin>" : args.scene;
    if (!from_stdin) {
      std::error_code ec;
      const auto status = std::filesystem::status(args.scene, ec);
      if (!std::filesystem::exists(status)) return fail(kExitInvalid, source + ": no such file");
      if (std::filesystem::is_directory(status))
        return fail(kExitInvalid, source + ": is a directory, not a scene file");
    }
    auto bytes = io::read_file(args.scene);
    if (!bytes) return fail(kExitFailure, "rastrum: cannot read " + bytes.error().message);
    const std::string_view text(reinterpret_cast<const char*>(bytes->data()), bytes->size());
    auto parsed = scene::parse_scene(text, source);
    if (!parsed) return fail(kExitInvalid, parsed.error().message);
    scene = std::move(*parsed);
  }
  if (args.fps != 0) scene.animation.fps = args.fps;
  if (args.frame_count) {
    if (showcase) return fail(kExitInvalid, "rastrum: --frame-count needs a SCENE");
    std::printf("%lld\n", static_cast<long long>(scene::frame_count(scene)));
    return kExitOk;
  }

  if (!args.frames.empty() || !args.time.empty()) {
    if (showcase)
      return fail(kExitInvalid,
                  "rastrum: --frames and --time need a SCENE (the showcase is still)");
    std::vector<double> times;
    std::int64_t first = 0, last = 0;
    if (!args.frames.empty()) {
      if (args.frames == "all") {
        last = scene::frame_count(scene) - 1;
      } else {
        auto range = parse_range<long long>(args.frames, to_integer);
        if (!range || range->first > range->second || range->second >= scene::kMaxFrames)
          return fail(kExitInvalid, "rastrum: --frames " + args.frames +
                                        ": expected A-B with 0 <= A <= B, A, or all");
        first = range->first, last = range->second;
      }
      for (std::int64_t k = first; k <= last; ++k)
        times.push_back(scene::frame_time(scene, k));
    } else {
      auto range = parse_range<double>(args.time, to_number);
      if (!range || !std::isfinite(range->first) || !std::isfinite(range->second) ||
          range->first > range->second)
        return fail(kExitInvalid,
                    "rastrum: --time " + args.time + ": expected T0-T1 with 0 <= T0 <= T1, or T");
      if (range->first == range->second) {
        times.push_back(range->first);  // exactly that time, on a frame or not
        first = last = std::int64_t(std::llround(range->first * scene.animation.fps));
      } else {
        const double fps = scene.animation.fps;
        first = std::int64_t(std::ceil(range->first * fps - 1e-9));
        last = std::int64_t(std::floor(range->second * fps + 1e-9));
        if (last - first + 1 > scene::kMaxFrames)
          return fail(kExitInvalid, "rastrum: --time " + args.time + ": too many frames");
        for (std::int64_t k = first; k <= last; ++k)
          times.push_back(scene::frame_time(scene, k));
        if (times.empty())
          return fail(kExitInvalid, "rastrum: --time " + args.time + ": no frame in that range");
      }
    }
    return render_frames(scene, args, first, times);
  }

  ProgressBar bar("rendering");
  scene::RenderOptions options;
  options.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
  options.threads = args.threads;
  auto image = showcase ? scene::render_showcase(options) : scene::render_scene(scene, options);
  bar.finish();
  if (!image) return fail(kExitFailure, "rastrum: cannot render: " + image.error().message);

  auto png = io::encode_png(*image);
  if (!png) return fail(kExitFailure, "rastrum: " + png.error().message);
  if (auto written = io::write_file_atomic(output, *png); !written)
    return fail(kExitFailure, "rastrum: cannot write " + written.message());
  return kExitOk;
}

}  // namespace

Command add_render_command(CLI::App& program) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* app = program.add_subcommand(
      "render", "Render a JSON scene to a PNG image (no SCENE: the built-in showcase)");
  app->add_option("SCENE", args->scene,
                  "Scene file, '-' for standard input. Without it, renders the showcase "
                  "poster to showcase.png")
      ->type_name("SCENE.json");
  app->add_option("-o,--output", args->output,
                  "Output PNG, '-' for standard output. Default: SCENE with .json replaced "
                  "by .png (beside it); standard output when SCENE is '-'")
      ->type_name("OUT.png");
  app->add_option("--threads", args->threads,
                  "Threads of the 3D renderer (scene3d shapes; default 0: every core); the "
                  "same bytes for any number")
      ->check(CLI::Range(0, 1024))
      ->type_name("N");
  auto* frames = app->add_option("--frames", args->frames,
                                 "Render frames A to B (frame k shows time k / fps), or one "
                                 "frame A, or all of the scene's frames")
                     ->type_name("A-B|A|all");
  app->add_option("--time", args->time,
                  "Render the frames between T0 and T1 seconds, or the one time T")
      ->type_name("T0-T1|T")
      ->excludes(frames);
  app->add_flag("--frame-count", args->frame_count,
                "Print the scene's number of frames (round(duration x fps)) and render nothing");
  app->add_option("--fps", args->fps, "Frames per second (default: the scene's, or 24)")
      ->check(CLI::Range(0.01, 1000.0))
      ->type_name("F");
  app->footer(
      "Scene defaults: canvas background \"#000000\"; shape color \"#ffffff\"; line and\n"
      "polyline algorithm \"midpoint\"; polyline closed false; polygon fill_rule\n"
      "\"even-odd\", algorithm \"scanline\". Unknown keys are errors. 3D: the\n"
      "\"scene3d\" shape (camera, lights, materials, a node hierarchy of meshes).\n\n"
      "Exit status: 0 success; 2 invalid scene or usage (one line on standard error,\n"
      "starting with the scene's name); 1 any other failure, such as an unwritable\n"
      "output. On error nothing is written: an existing output file is kept.\n\n"
      "Animation: with --frames or --time, OUT is a name with one %d (frame_%04d.png;\n"
      "the default is SCENE_%04d.png), or OUT.webp / OUT.gif for one animated image.\n"
      "Every frame is rendered on its own, so ranges can be split across machines.");
  return {app, [args] { return run_render(*args); }};
}

}  // namespace rastrum::cli
