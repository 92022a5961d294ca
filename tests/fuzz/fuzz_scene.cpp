// libFuzzer target for the scene loader: any bytes must give a scene or an error message,
// never a crash, a sanitizer report or a hang. Scenes with small canvases are rendered too,
// so the renderer sees whatever the loader lets through; it may refuse what only drawing
// can tell (a seed outside the canvas, an end point a transform moves out of range), with
// one line that names the shape.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "rastrum/scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto scene = rastrum::scene::parse_scene(text, "fuzz.json");
  if (!scene) {
    // Every error is one line that starts with the source name.
    const std::string& message = scene.error().message;
    if (message.rfind("fuzz.json: ", 0) != 0 || message.find('\n') != std::string::npos)
      __builtin_trap();
    return 0;
  }
  const auto& canvas = scene->canvas;
  if (canvas.width <= 256 && canvas.height <= 256) {
    auto image = rastrum::scene::render_scene(*scene);
    if (!image) {
      const std::string& message = image.error().message;
      if (message.rfind("shapes[", 0) != 0 || message.find('\n') != std::string::npos)
        __builtin_trap();
    }
  }
  return 0;
}
