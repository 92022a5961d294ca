// Chapter "openGL data CPU to GPU", continued: the per-fragment operations and the
// rasterization options of render3d's GL 1.x pipeline in four pictures.
//   PREFIX-blend.png     three translucent discs: alpha blending (left of the scissor
//                        split), additive blending (middle), XOR logic op (right).
//   PREFIX-fog.png       a checkerboard floor receding from the eye: linear fog (left) and
//                        exp2 fog (right), per fragment, toward a grey sky.
//   PREFIX-polygons.png  a sphere filled with polygon offset under its own outline (line
//                        mode), the same sphere in point mode, and a stippled square.
//   PREFIX-lines.png     stippled strips (pattern and factor), wide lines of widths 1 to 5,
//                        smooth lines in a fan and round points of growing size.
// PREFIX defaults to "fragment".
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

constexpr double kPi = 3.14159265358979323846;
constexpr int kWidth = 384, kHeight = 192;

// Vertices with RGBA colours, drawn in window coordinates or under the state's matrices.
struct Batch {
  std::vector<float> positions, colors;
  void add(double x, double y, double z, RgbaF c) {
    positions.insert(positions.end(), {float(x), float(y), float(z)});
    colors.insert(colors.end(), {c.r, c.g, c.b, c.a});
  }
  r3::VertexArrays arrays() const {
    r3::VertexArrays a;
    a.count = positions.size() / 3;
    a.positions = {positions.data(), 3, 0};
    a.colors = {colors.data(), 4, 0};
    return a;
  }
  Status draw(r3::Renderer& renderer, r3::Framebuffer& fb, const r3::RenderState& s,
              r3::Primitive mode) const {
    return renderer.draw(fb, s, arrays(), {mode, 0, positions.size() / 3, {}});
  }
};

r3::RenderState window_state() {
  r3::RenderState s;
  s.set_viewport_to(kWidth, kHeight);
  s.projection = r3::gl_ortho(0, kWidth, 0, kHeight, -1, 1).value();
  return s;
}

Result<r3::Framebuffer> cleared(Rgba8 color) {
  Result<r3::Framebuffer> fb = r3::Framebuffer::create(kWidth, kHeight);
  if (!fb) return fb;
  fb->clear_color(color);
  fb->clear_depth(1.0);
  return fb;
}

Batch disc(double cx, double cy, double r, RgbaF c) {
  Batch b;
  b.add(cx, cy, 0, c);
  for (int k = 0; k <= 48; ++k) {
    const double a = 2 * kPi * k / 48;
    b.add(cx + r * std::cos(a), cy + r * std::sin(a), 0, c);
  }
  return b;
}

Result<Image> blend_panel(r3::Renderer& renderer) {
  Result<r3::Framebuffer> fb = cleared({30, 30, 40, 255});
  if (!fb) return fb.error();
  const RgbaF colors[3] = {{1, 0.2f, 0.2f, 0.6f}, {0.2f, 1, 0.3f, 0.6f}, {0.3f, 0.4f, 1, 0.6f}};
  for (int panel = 0; panel < 3; ++panel) {
    r3::RenderState s = window_state();
    s.scissor = {true, panel * kWidth / 3, 0, kWidth / 3, kHeight};
    if (panel < 2) {
      s.blend.enabled = true;
      s.blend.src_rgb = s.blend.src_alpha = r3::BlendFactor::src_alpha;
      s.blend.dst_rgb = s.blend.dst_alpha =
          panel == 0 ? r3::BlendFactor::one_minus_src_alpha : r3::BlendFactor::one;
    } else {
      s.logic_op_enabled = true;
      s.logic_op = r3::LogicOp::xor_op;
      s.color_mask = {true, true, true, false};  // keep the destination's alpha
    }
    const double x0 = panel * kWidth / 3.0 + kWidth / 6.0;
    for (int k = 0; k < 3; ++k) {
      const double a = kPi / 2 + 2 * kPi * k / 3;
      const Batch d = disc(x0 + 24 * std::cos(a), kHeight / 2.0 + 24 * std::sin(a), 44, colors[k]);
      if (Status st = d.draw(renderer, *fb, s, r3::Primitive::triangle_fan); !st) return st.error();
    }
  }
  return fb->color();
}

Result<Image> fog_panel(r3::Renderer& renderer) {
  Result<r3::Framebuffer> fb = cleared({150, 150, 160, 255});
  if (!fb) return fb.error();
  Batch floor;
  for (int i = -12; i < 12; ++i) {
    for (int k = 0; k < 30; ++k) {
      const RgbaF c = (i + k) % 2 == 0 ? RgbaF{0.9f, 0.8f, 0.3f, 1} : RgbaF{0.2f, 0.3f, 0.7f, 1};
      const double z0 = -1.0 - k, z1 = -2.0 - k;
      floor.add(i, -2, z0, c);
      floor.add(i + 1, -2, z0, c);
      floor.add(i + 1, -2, z1, c);
      floor.add(i, -2, z1, c);
    }
  }
  for (int panel = 0; panel < 2; ++panel) {
    r3::RenderState s;
    s.set_viewport_to(kWidth, kHeight);
    const double aspect = double(kWidth) / kHeight, t = std::tan(25 * kPi / 180);
    s.projection = r3::gl_frustum(-t * aspect, t * aspect, -t, t, 0.5, 40).value();
    s.scissor = {true, panel * kWidth / 2, 0, kWidth / 2, kHeight};
    s.depth_test = true;
    s.shade_model = r3::ShadeModel::flat;
    s.fog.enabled = true;
    s.fog.mode = panel == 0 ? r3::FogMode::linear : r3::FogMode::exp2;
    s.fog.start = 1;
    s.fog.end = 12;
    s.fog.density = 0.2;
    s.fog.color = {150 / 255.0f, 150 / 255.0f, 160 / 255.0f, 1};
    s.fog.per_fragment = true;
    if (Status st = floor.draw(renderer, *fb, s, r3::Primitive::quads); !st) return st.error();
  }
  return fb->color();
}

Result<Image> polygons_panel(r3::Renderer& renderer) {
  Result<r3::Framebuffer> fb = cleared({24, 26, 34, 255});
  if (!fb) return fb.error();
  Result<r3::Mesh> sphere = r3::make_sphere(1, 16, 10);
  if (!sphere) return sphere.error();
  r3::VertexArrays a;
  a.count = sphere->vertex_count();
  a.positions = {sphere->positions.data(), 3, 0};
  a.normals = {sphere->normals.data(), 3, 0};
  const r3::DrawCall call{r3::Primitive::triangles, 0, sphere->indices.size(), sphere->indices};
  r3::RenderState s;
  s.set_viewport_to(kWidth, kHeight);
  const double aspect = double(kWidth) / kHeight;
  s.projection = r3::gl_frustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1, 10).value();
  s.depth_test = true;
  s.lighting = true;
  s.light.lights[0].enabled = true;
  s.light.lights[0].position = {2, 3, 4, 0};
  s.light.front.diffuse = {0.3f, 0.6f, 0.9f, 1};
  // Left: filled and pushed back by the offset, then its outline in line mode on top.
  s.modelview = r3::gl_translate(-2.2, 0, -4) * r3::gl_rotate(25, 1, 0.3, 0).value();
  s.polygon_offset = {true, false, false, 1, 1};
  if (Status st = renderer.draw(*fb, s, a, call); !st) return st.error();
  r3::RenderState outline = s;
  outline.lighting = false;
  outline.current_color = {1, 1, 1, 1};
  outline.polygon_mode_front = outline.polygon_mode_back = r3::PolygonMode::line;
  outline.depth_func = r3::CompareFunc::lequal;
  outline.cull = true;
  if (Status st = renderer.draw(*fb, outline, a, call); !st) return st.error();
  // Middle: point mode, points of size 3.
  r3::RenderState points = outline;
  points.modelview = r3::gl_translate(0, 0, -4) * r3::gl_rotate(25, 1, 0.3, 0).value();
  points.polygon_mode_front = r3::PolygonMode::point;
  points.point_size = 3;
  points.current_color = {1, 0.8f, 0.3f, 1};
  if (Status st = renderer.draw(*fb, points, a, call); !st) return st.error();
  // Right: a square through a polygon stipple of diagonal stripes.
  r3::RenderState stippled = window_state();
  stippled.polygon_stipple_enabled = true;
  for (int row = 0; row < 32; ++row) {
    std::uint32_t bits = 0;
    for (int x = 0; x < 32; ++x)
      if ((x + row) % 8 < 3) bits |= 1u << x;
    stippled.polygon_stipple[std::size_t(row)] = bits;
  }
  Batch square;
  square.add(kWidth - 110, 46, 0, {0.9f, 0.3f, 0.3f, 1});
  square.add(kWidth - 10, 46, 0, {0.9f, 0.8f, 0.2f, 1});
  square.add(kWidth - 10, 146, 0, {0.3f, 0.9f, 0.4f, 1});
  square.add(kWidth - 110, 146, 0, {0.3f, 0.4f, 0.9f, 1});
  if (Status st = square.draw(renderer, *fb, stippled, r3::Primitive::quads); !st)
    return st.error();
  return fb->color();
}

Result<Image> lines_panel(r3::Renderer& renderer) {
  Result<r3::Framebuffer> fb = cleared({24, 26, 34, 255});
  if (!fb) return fb.error();
  // Stippled strips: one pattern at factors 1, 2, 3 and two other patterns.
  const std::uint16_t patterns[5] = {0x00FF, 0x00FF, 0x00FF, 0x5555, 0x1C47};
  const int factors[5] = {1, 2, 3, 1, 2};
  for (int k = 0; k < 5; ++k) {
    r3::RenderState s = window_state();
    s.line_stipple_enabled = true;
    s.line_stipple_pattern = patterns[k];
    s.line_stipple_factor = factors[k];
    Batch strip;
    for (int v = 0; v <= 6; ++v) {
      strip.add(10 + 20 * v, 170 - 14 * k - (v % 2) * 8, 0, {1, 0.85f, 0.4f, 1});
    }
    if (Status st = strip.draw(renderer, *fb, s, r3::Primitive::line_strip); !st) return st.error();
  }
  // Wide lines: widths 1 to 5, x-major and y-major.
  for (int w = 1; w <= 5; ++w) {
    r3::RenderState s = window_state();
    s.line_width = w;
    Batch lines;
    lines.add(10, 80 - 12 * w, 0, {0.4f, 0.8f, 1, 1});
    lines.add(140, 70 - 12 * w, 0, {0.9f, 0.4f, 1, 1});
    lines.add(150 + 14 * w, 10, 0, {0.4f, 0.8f, 1, 1});
    lines.add(160 + 14 * w, 180, 0, {0.9f, 0.4f, 1, 1});
    if (Status st = lines.draw(renderer, *fb, s, r3::Primitive::lines); !st) return st.error();
  }
  // Smooth lines in a fan and round points, blended.
  r3::RenderState s = window_state();
  s.line_smooth = true;
  s.line_width = 1.5;
  s.blend.enabled = true;
  s.blend.src_rgb = s.blend.src_alpha = r3::BlendFactor::src_alpha;
  s.blend.dst_rgb = s.blend.dst_alpha = r3::BlendFactor::one_minus_src_alpha;
  Batch fan;
  for (int k = 0; k < 12; ++k) {
    const double a = kPi * k / 22;
    fan.add(250, 20, 0, {1, 1, 1, 1});
    fan.add(250 + 120 * std::cos(a), 20 + 120 * std::sin(a), 0, {0.5f, 1, 0.6f, 1});
  }
  if (Status st = fan.draw(renderer, *fb, s, r3::Primitive::lines); !st) return st.error();
  s.line_smooth = false;
  s.point_smooth = true;
  for (int k = 0; k < 6; ++k) {
    s.point_size = 2 + 3 * k;
    Batch point;
    point.add(250 + 22 * k, 170, 0, {1, 0.6f, 0.3f, 1});
    if (Status st = point.draw(renderer, *fb, s, r3::Primitive::points); !st) return st.error();
  }
  return fb->color();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string prefix = argc > 1 ? argv[1] : "fragment";
  r3::Renderer renderer;
  const struct {
    const char* name;
    Result<Image> (*make)(r3::Renderer&);
  } pictures[] = {{"-blend.png", blend_panel},
                  {"-fog.png", fog_panel},
                  {"-polygons.png", polygons_panel},
                  {"-lines.png", lines_panel}};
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
