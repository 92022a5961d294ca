// libFuzzer target for the OBJ reader and, through it, the 3D pipeline: any bytes give a
// mesh or an error, never a crash, a sanitizer report or a hang. A mesh that is read must
// pass check_mesh, and is then drawn small, lit and depth-tested, from a camera that
// fits its bounding box, with two threads, so clipping, setup and the tiles see whatever
// geometry the reader lets through.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rastrum/render3d/mesh.hpp"
#include "rastrum/render3d/pipeline.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace r3 = rastrum::render3d;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto mesh = r3::parse_obj(text);
  if (!mesh) {
    if (mesh.error().message.empty()) __builtin_trap();
    return 0;
  }
  if (!r3::check_mesh(*mesh)) __builtin_trap();
  if (mesh->triangle_count() > 20000) return 0;
  double lo = 1e300, hi = -1e300;
  for (float v : mesh->positions) {
    lo = std::min(lo, double(v));
    hi = std::max(hi, double(v));
  }
  const double extent = std::max(hi - lo, 1e-6);
  const double centre = (lo + hi) / 2;
  auto fb = r3::Framebuffer::create(40, 30);
  if (!fb) __builtin_trap();
  fb->clear_depth();
  r3::RenderState s;
  s.set_viewport_to(40, 30);
  s.lighting = true;
  s.light.lights[0].enabled = true;
  s.depth_test = true;
  s.shade_model = size % 3 == 0 ? r3::ShadeModel::flat
                                : (size % 3 == 1 ? r3::ShadeModel::smooth : r3::ShadeModel::phong);
  auto projection = r3::glu_perspective(50, 4.0 / 3, extent * 0.1, extent * 10);
  auto view = r3::glu_look_at({centre + extent * 0.3, centre + extent * 0.4, centre + extent * 2},
                              {centre, centre, centre}, {0, 1, 0});
  if (!projection || !view) return 0;
  s.projection = *projection;
  s.modelview = *view;
  r3::VertexArrays a;
  a.count = mesh->vertex_count();
  a.positions = {mesh->positions.data(), 3, 0};
  if (!mesh->normals.empty()) a.normals = {mesh->normals.data(), 3, 0};
  if (!mesh->colors.empty()) a.colors = {mesh->colors.data(), 4, 0};
  r3::Renderer renderer(2);
  const r3::Primitive modes[] = {r3::Primitive::triangles, r3::Primitive::lines,
                                 r3::Primitive::points, r3::Primitive::triangle_strip};
  const r3::DrawCall call{modes[size % 4], 0, mesh->indices.size(), mesh->indices};
  if (!renderer.draw(*fb, s, a, call)) __builtin_trap();
  return 0;
}
