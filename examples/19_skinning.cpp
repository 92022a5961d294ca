// Skeletal skinning: a striped cylinder on two joints, the second twisted by 180 degrees
// about the cylinder's axis, skinned by linear blending (left) and by dual quaternions
// (right). Linear blending averages the two joints' matrices, and halfway through a half
// turn that average squeezes the cylinder onto its axis (the "candy wrapper"); dual
// quaternions blend the rotations themselves, so the middle turns by a quarter turn and
// keeps its radius.
//   PREFIX.png, PREFIX defaults to "skinning_candy_wrapper".
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "rastrum/anim/quaternion.hpp"
#include "rastrum/anim/skinning.hpp"
#include "rastrum/io/png.hpp"
#include "rastrum/render3d/mesh.hpp"
#include "rastrum/render3d/pipeline.hpp"

using namespace rastrum;
namespace r3 = rastrum::render3d;

namespace {

constexpr Rgba8 kBackground{24, 26, 34, 255};
constexpr double kLength = 4;
constexpr float kRadius = 0.55f;

struct Tube {
  r3::Mesh mesh;
  std::vector<float> colors;
  anim::SkinWeights weights;
};

// A cylinder along x from -2 to 2 with eight lengthwise stripes, bound to joint 0 (at
// x = -2) and joint 1 (at x = 0), the weight of joint 1 rising linearly over -1 <= x <= 1.
Tube make_tube() {
  Tube t;
  const int rings = 81, slices = 64;
  for (int i = 0; i < rings; ++i) {
    const double x = -kLength / 2 + kLength * i / (rings - 1);
    const float w1 = static_cast<float>(std::clamp((x + 1) / 2, 0.0, 1.0));
    for (int j = 0; j <= slices; ++j) {
      const double a = 2 * std::numbers::pi * j / slices;
      const float c = static_cast<float>(std::cos(a)), s = static_cast<float>(std::sin(a));
      t.mesh.positions.insert(t.mesh.positions.end(),
                              {static_cast<float>(x), kRadius * c, kRadius * s});
      t.mesh.normals.insert(t.mesh.normals.end(), {0.0f, c, s});
      const bool stripe = (j * 8 / slices) % 2 == 0;
      static constexpr float kOrange[4] = {0.95f, 0.55f, 0.15f, 1},
                             kBlue[4] = {0.2f, 0.45f, 0.9f, 1};
      const float* colour = stripe ? kOrange : kBlue;
      t.colors.insert(t.colors.end(), colour, colour + 4);
      t.weights.joints.push_back({0, 1, 0, 0});
      t.weights.weights.push_back({1 - w1, w1, 0, 0});
    }
  }
  const auto row = static_cast<std::uint32_t>(slices + 1);
  for (int i = 0; i + 1 < rings; ++i) {
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = static_cast<std::uint32_t>(i) * row + static_cast<std::uint32_t>(j);
      // Counter-clockwise seen from outside (the normal points away from the axis).
      t.mesh.indices.insert(t.mesh.indices.end(), {a, a + 1, a + row, a + 1, a + row + 1, a + row});
    }
  }
  return t;
}

Status draw_panel(r3::Renderer& renderer, r3::Framebuffer& fb, int x0, int width, int height,
                  const r3::Mesh& mesh, const std::vector<float>& colors) {
  r3::RenderState s;
  s.viewport = {double(x0), 0, double(width), double(height)};
  s.projection = *r3::glu_perspective(30, double(width) / height, 1, 30);
  const Mat4 view = *r3::glu_look_at({0.8, 2.2, 5.6}, {0, 0, 0}, {0, 1, 0});
  s.modelview = view;
  s.lighting = true;
  s.depth_test = true;
  s.shade_model = r3::ShadeModel::phong;
  s.light.model.two_side = true;
  s.light.color_material = true;
  s.light.front.specular = {0.5f, 0.5f, 0.5f, 1};
  s.light.front.shininess = 30;
  r3::Light& key = s.light.lights[0];
  key.enabled = true;
  key.diffuse = {0.9f, 0.9f, 0.9f, 1};
  key.specular = {1, 1, 1, 1};
  r3::set_light_position(key, view, {2, 4, 6, 0});
  r3::VertexArrays a;
  a.count = mesh.vertex_count();
  a.positions = {mesh.positions.data(), 3, 0};
  a.normals = {mesh.normals.data(), 3, 0};
  a.colors = {colors.data(), 4, 0};
  return renderer.draw(fb, s, a, {r3::Primitive::triangles, 0, mesh.indices.size(), mesh.indices});
}

}  // namespace

int main(int argc, char** argv) {
  const std::string prefix = argc > 1 ? argv[1] : "skinning_candy_wrapper";
  Tube tube = make_tube();

  // The bind pose: joint 0 at x = -2, joint 1 at x = 0. The pose: joint 1 twisted by 180
  // degrees about x.
  anim::Skeleton skeleton;
  skeleton.parents = {-1, 0};
  const std::vector<Mat4> bind_world{r3::translation({-2, 0, 0}), r3::translation({0, 0, 0})};
  Result<std::vector<Mat4>> inverse_bind = anim::inverse_bind_matrices(bind_world);
  if (!inverse_bind) {
    std::fprintf(stderr, "%s\n", inverse_bind.error().message.c_str());
    return 1;
  }
  skeleton.inverse_bind = *inverse_bind;
  const std::vector<Mat4> local{
      r3::translation({-2, 0, 0}),
      r3::translation({2, 0, 0}) * anim::to_matrix(anim::from_axis_angle(180, {1, 0, 0}))};
  const std::vector<Mat4> skinning =
      anim::skinning_matrices(skeleton, anim::joint_world_matrices(skeleton, local));
  if (Status st = anim::check_skeleton(skeleton); !st) {
    std::fprintf(stderr, "%s\n", st.message().c_str());
    return 1;
  }
  if (Status st = anim::prepare_weights(tube.weights, tube.mesh.vertex_count(), 2); !st) {
    std::fprintf(stderr, "%s\n", st.message().c_str());
    return 1;
  }

  constexpr int kWidth = 560, kHeight = 300;
  Result<r3::Framebuffer> fb = r3::Framebuffer::create(2 * kWidth, kHeight);
  if (!fb) {
    std::fprintf(stderr, "%s\n", fb.error().message.c_str());
    return 1;
  }
  fb->clear_color(kBackground);
  fb->clear_depth();
  r3::Renderer renderer;
  const anim::SkinningMethod methods[] = {anim::SkinningMethod::linear_blend,
                                          anim::SkinningMethod::dual_quaternion};
  for (int k = 0; k < 2; ++k) {
    r3::Mesh skinned;
    Status st = anim::skin_mesh(tube.mesh, tube.weights, skinning, skinned, {methods[k], 0});
    if (st) st = draw_panel(renderer, *fb, k * kWidth, kWidth, kHeight, skinned, tube.colors);
    if (!st) {
      std::fprintf(stderr, "%s\n", st.message().c_str());
      return 1;
    }
  }
  if (Status st = io::write_png(fb->color(), prefix + ".png"); !st) {
    std::fprintf(stderr, "%s\n", st.message().c_str());
    return 1;
  }
  std::printf("wrote %s.png (left: linear blending, right: dual quaternions)\n", prefix.c_str());
  return 0;
}
