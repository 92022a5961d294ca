// rastrum render [SCENE.json] [-o OUT.png]
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>

#include <unistd.h>

#include "commands.hpp"
#include "progress.hpp"
#include "rastrum/io/png.hpp"
#include "rastrum/scene/scene.hpp"
#include "rastrum/scene/showcase.hpp"

namespace rastrum::cli {
namespace {

struct RenderArgs {
  std::string scene;
  std::string output;
  int threads = 0;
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
  app->footer(
      "Scene defaults: canvas background \"#000000\"; shape color \"#ffffff\"; line and\n"
      "polyline algorithm \"midpoint\"; polyline closed false; polygon fill_rule\n"
      "\"even-odd\", algorithm \"scanline\". Unknown keys are errors. 3D: the\n"
      "\"scene3d\" shape (camera, lights, materials, a node hierarchy of meshes).\n\n"
      "Exit status: 0 success; 2 invalid scene or usage (one line on standard error,\n"
      "starting with the scene's name); 1 any other failure, such as an unwritable\n"
      "output. On error nothing is written: an existing output file is kept.");
  return {app, [args] { return run_render(*args); }};
}

}  // namespace rastrum::cli
