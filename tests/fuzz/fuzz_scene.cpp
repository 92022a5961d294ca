// libFuzzer target for the scene loader: any bytes must give a scene or an error message,
// never a crash, a sanitizer report or a hang. Scenes with small canvases are rendered too,
// so the renderer sees whatever the loader lets through; it may refuse what only drawing
// can tell (a seed outside the canvas, an end point a transform moves out of range), with
// one line that names the shape.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "rastrum/scene/scene.hpp"

namespace {

// Attractors with many points are slow by request, not by fault: rendering them would only
// slow the fuzzer down. Shapes are walked with an explicit stack, as the renderer does.
bool quick_to_render(const rastrum::scene::Scene& scene) {
  using namespace rastrum::scene;
  std::vector<const Shape*> pending;
  for (const Shape& s : scene.shapes)
    pending.push_back(&s);
  while (!pending.empty()) {
    const Shape* shape = pending.back();
    pending.pop_back();
    if (const auto* ifs = std::get_if<IfsShape>(shape)) {
      if (ifs->points > 100'000 || ifs->iterations > 32 || ifs->warmup > 10'000) return false;
    } else if (const auto* scene3d = std::get_if<Scene3dShape>(shape)) {
      // Big meshes are slow by request; OBJ files would read whatever path the input names.
      std::uint64_t triangles = 0;
      for (const Node3d& node : scene3d->nodes) {
        if (!node.mesh) continue;
        if (std::holds_alternative<ObjMesh>(*node.mesh)) return false;
        triangles += triangle_bound(*node.mesh);
      }
      if (triangles > 20'000) return false;
    } else if (const auto* clip = std::get_if<ClipShape>(shape)) {
      for (const Shape& s : clip->shapes)
        pending.push_back(&s);
    } else if (const auto* group = std::get_if<GroupShape>(shape)) {
      for (const Shape& s : group->shapes)
        pending.push_back(&s);
    }
  }
  return true;
}

}  // namespace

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
  if (canvas.width <= 256 && canvas.height <= 256 && quick_to_render(*scene)) {
    auto image = rastrum::scene::render_scene(*scene);
    if (!image) {
      const std::string& message = image.error().message;
      if (message.rfind("shapes[", 0) != 0 || message.find('\n') != std::string::npos)
        __builtin_trap();
    }
  }
  return 0;
}
