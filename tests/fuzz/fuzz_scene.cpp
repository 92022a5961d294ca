// libFuzzer target for the scene loader: any bytes must give a scene or an error message,
// never a crash, a sanitizer report or a hang. Scenes with small canvases are rendered too,
// so the renderer sees whatever the loader lets through.
#include <cstddef>
#include <cstdint>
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
    if (!image) __builtin_trap();  // a validated scene always renders
  }
  return 0;
}
