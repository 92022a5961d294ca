// Chapters "openGL data CPU to GPU" and "lighting": the fixed-function pipeline of
// render3d in three pictures.
//   PREFIX-shading.png   one low-polygon sphere under a spot light and a white light:
//                        flat (the provoking vertex's colour), Gouraud (colours
//                        interpolated), Phong (normals interpolated, lit per pixel).
//   PREFIX-clipping.png  a torus cut by a user clip plane, lit two-sided (the inside
//                        shows the back material), and a floor grid running behind the
//                        eye, clipped at the near plane in clip space (flat shaded:
//                        each quad takes its provoking vertex's colour).
//   PREFIX-coverage.png  eight triangles of a fan drawn into a 24 x 16 framebuffer and
//                        enlarged: every pixel whose centre is inside exactly one of
//                        them, shared edges and the common vertex included.
// PREFIX defaults to "pipeline".
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rastrum/io/png.hpp"
#include "rastrum/render3d/mesh.hpp"
#include "rastrum/render3d/pipeline.hpp"

using namespace rastrum;
namespace r3 = rastrum::render3d;

namespace {

constexpr Rgba8 kBackground{24, 26, 34, 255};

r3::VertexArrays arrays_of(const r3::Mesh& mesh) {
  r3::VertexArrays a;
  a.count = mesh.vertex_count();
  a.positions = {mesh.positions.data(), 3, 0};
  if (!mesh.normals.empty()) a.normals = {mesh.normals.data(), 3, 0};
  return a;
}

Status draw_mesh(r3::Renderer& renderer, r3::Framebuffer& fb, const r3::RenderState& state,
                 const r3::Mesh& mesh) {
  return renderer.draw(fb, state, arrays_of(mesh),
                       {r3::Primitive::triangles, 0, mesh.indices.size(), mesh.indices});
}

// Lights are set with the view matrix in force, as a GL program does after gluLookAt.
void add_lights(r3::RenderState& s, const Mat4& view) {
  r3::Light& key = s.light.lights[0];
  key.enabled = true;
  key.diffuse = {0.9f, 0.9f, 0.85f, 1};
  key.specular = {1, 1, 1, 1};
  r3::set_light_position(key, view, {3, 4, 5, 0});
  r3::Light& spot = s.light.lights[1];
  spot.enabled = true;
  spot.diffuse = {0.9f, 0.5f, 0.2f, 1};
  spot.specular = {0.9f, 0.6f, 0.3f, 1};
  r3::set_light_position(spot, view, {-2.5, 2.5, 2.0, 1});
  r3::set_spot_direction(spot, view, {2.5, -2.5, -2.0});
  spot.spot_cutoff = 18;
  spot.spot_exponent = 8;
}

Result<Image> shading_panel(r3::Renderer& renderer) {
  constexpr int kCell = 300;
  Result<Image> out = Image::create(3 * kCell, kCell, kBackground);
  if (!out) return out;
  Result<r3::Mesh> sphere = r3::make_sphere(1.0, 14, 9);
  if (!sphere) return sphere.error();
  const r3::ShadeModel models[] = {r3::ShadeModel::flat, r3::ShadeModel::smooth,
                                   r3::ShadeModel::phong};
  for (int k = 0; k < 3; ++k) {
    Result<r3::Framebuffer> fb = r3::Framebuffer::create(kCell, kCell);
    if (!fb) return fb.error();
    fb->clear_color(kBackground);
    fb->clear_depth();
    r3::RenderState s;
    s.set_viewport_to(kCell, kCell);
    s.projection = *r3::glu_perspective(35, 1, 1, 20);
    const Mat4 view = *r3::glu_look_at({0, 0.6, 4.2}, {0, 0, 0}, {0, 1, 0});
    s.modelview = view;
    s.lighting = true;
    s.depth_test = true;
    s.shade_model = models[k];
    s.light.front.diffuse = {0.35f, 0.45f, 0.8f, 1};
    s.light.front.specular = {0.8f, 0.8f, 0.8f, 1};
    s.light.front.shininess = 40;
    add_lights(s, view);
    s.modelview = view * *r3::gl_rotate(90, 1, 0, 0);  // poles up
    if (Status st = draw_mesh(renderer, *fb, s, *sphere); !st) return st.error();
    for (int j = 0; j < kCell; ++j)
      for (int i = 0; i < kCell; ++i)
        out->at(k * kCell + i, j) = fb->color().at(i, j);
  }
  return out;
}

Result<Image> clipping_panel(r3::Renderer& renderer) {
  constexpr int kWidth = 600, kHeight = 300;
  Result<r3::Framebuffer> fb = r3::Framebuffer::create(kWidth, kHeight);
  if (!fb) return fb.error();
  fb->clear_color(kBackground);
  fb->clear_depth();
  // Left half: the torus, cut open by a user clip plane, lit on both sides.
  Result<r3::Mesh> torus = r3::make_torus(0.35, 0.9, 24, 48);
  if (!torus) return torus.error();
  r3::RenderState s;
  s.viewport = {0, 0, kWidth / 2.0, double(kHeight)};
  s.projection = *r3::glu_perspective(40, 1, 1, 20);
  const Mat4 view = *r3::glu_look_at({0, 2.2, 3.4}, {0, 0, 0}, {0, 1, 0});
  s.lighting = true;
  s.depth_test = true;
  s.light.model.two_side = true;
  s.light.front.diffuse = {0.85f, 0.7f, 0.3f, 1};
  s.light.front.specular = {0.6f, 0.6f, 0.6f, 1};
  s.light.front.shininess = 30;
  s.light.back.diffuse = {0.25f, 0.6f, 0.35f, 1};
  add_lights(s, view);
  s.modelview = view * *r3::gl_rotate(-90, 1, 0, 0);
  if (Status st = r3::set_clip_plane(s, 0, {0.3, -1, 0.2, 0.1}, view); !st) return st.error();
  if (Status st = draw_mesh(renderer, *fb, s, *torus); !st) return st.error();

  // Right half: a floor grid from under the eye to far away; the part behind the eye and
  // in front of the near plane is clipped before the divide.
  r3::RenderState g;
  g.viewport = {kWidth / 2.0, 0, kWidth / 2.0, double(kHeight)};
  g.projection = *r3::glu_perspective(70, 1, 0.5, 60);
  g.modelview = *r3::glu_look_at({0, 1, 0}, {0, 0.6, -4}, {0, 1, 0});
  g.shade_model = r3::ShadeModel::flat;  // the provoking vertex colours each quad
  g.depth_test = true;
  std::vector<float> pos, col;
  const int n = 24;
  for (int r = 0; r <= n; ++r) {
    for (int c = 0; c <= n; ++c) {
      pos.insert(pos.end(), {float(c - n / 2) * 1.5f, 0.0f, float(r - n / 2) * 2.5f});
      const bool dark = (r + c) % 2 == 0;
      col.insert(col.end(), {dark ? 0.2f : 0.85f, dark ? 0.35f : 0.85f, dark ? 0.5f : 0.9f, 1});
    }
  }
  std::vector<std::uint32_t> quads;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const std::uint32_t a = std::uint32_t(r * (n + 1) + c);
      quads.insert(quads.end(), {a, a + std::uint32_t(n + 1), a + std::uint32_t(n + 2), a + 1});
    }
  }
  r3::VertexArrays a;
  a.count = pos.size() / 3;
  a.positions = {pos.data(), 3, 0};
  a.colors = {col.data(), 4, 0};
  if (Status st = renderer.draw(*fb, g, a, {r3::Primitive::quads, 0, quads.size(), quads}); !st)
    return st.error();
  return fb->color();
}

Result<Image> coverage_panel(r3::Renderer& renderer) {
  constexpr int kW = 24, kH = 16, kZoom = 24;
  Result<r3::Framebuffer> fb = r3::Framebuffer::create(kW, kH);
  if (!fb) return fb.error();
  fb->clear_color({255, 255, 255, 255});
  r3::RenderState s;
  s.set_viewport_to(kW, kH);
  s.projection = *r3::gl_ortho(0, kW, 0, kH, -1, 1);
  s.shade_model = r3::ShadeModel::flat;
  // A fan around a vertex on a pixel centre, rim vertices on centres and between them.
  std::vector<float> pos{12.5f, 8.5f};
  std::vector<std::uint8_t> col{0, 0, 0, 255};
  const std::uint8_t palette[8][3] = {{230, 80, 60},  {240, 170, 40}, {120, 190, 70},
                                      {40, 160, 150}, {60, 110, 210}, {130, 80, 200},
                                      {200, 80, 160}, {150, 150, 150}};
  for (int k = 0; k <= 8; ++k) {
    const double angle = 2 * 3.14159265358979 * k / 8 + 0.3;
    const double radius = k % 2 == 0 ? 7.0 : 6.0;
    pos.push_back(float(std::round((12.5 + 1.6 * radius * std::cos(angle)) * 2) / 2));
    pos.push_back(float(std::round((8.5 + radius * std::sin(angle)) * 2) / 2));
    const std::uint8_t* c = palette[k % 8];
    col.insert(col.end(), {c[0], c[1], c[2], 255});
  }
  r3::VertexArrays a;
  a.count = pos.size() / 2;
  a.positions = {pos.data(), 2, 0};
  a.colors8 = {col.data(), 4, 0};
  if (Status st = renderer.draw(*fb, s, a, {r3::Primitive::triangle_fan, 0, a.count, {}}); !st)
    return st.error();
  // Enlarge, with a pixel grid and a dot on every pixel centre.
  Result<Image> out = Image::create(kW * kZoom, kH * kZoom, {255, 255, 255, 255});
  if (!out) return out;
  for (int j = 0; j < kH * kZoom; ++j) {
    for (int i = 0; i < kW * kZoom; ++i) {
      const int u = i % kZoom, v = j % kZoom;
      Rgba8 p = fb->color().at(i / kZoom, j / kZoom);
      if (u == 0 || v == 0) p = {200, 200, 200, 255};
      if (std::abs(u - kZoom / 2) <= 1 && std::abs(v - kZoom / 2) <= 1) p = {0, 0, 0, 255};
      out->at(i, j) = p;
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string prefix = argc > 1 ? argv[1] : "pipeline";
  r3::Renderer renderer;
  const struct {
    const char* name;
    Result<Image> (*make)(r3::Renderer&);
  } pictures[] = {{"-shading.png", shading_panel},
                  {"-clipping.png", clipping_panel},
                  {"-coverage.png", coverage_panel}};
  for (const auto& p : pictures) {
    Result<Image> image = p.make(renderer);
    if (!image) {
      std::fprintf(stderr, "%s\n", image.error().message.c_str());
      return 1;
    }
    if (Status st = io::write_png(*image, prefix + p.name); !st) {
      std::fprintf(stderr, "%s\n", st.message().c_str());
      return 1;
    }
  }
  return 0;
}
