// Drawing the scene3d shape: one render3d framebuffer for the visible part of the region,
// one draw call per node mesh, then the picture put over the canvas.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "rastrum/render3d/mesh.hpp"
#include "rastrum/render3d/pipeline.hpp"
#include "scene/scene3d_p.hpp"

namespace rastrum::scene {
namespace {

// An OBJ file, read only when it is a regular file of bounded size (a path may name a
// device or a huge file; neither should hang or exhaust memory).
Result<render3d::Mesh> read_obj(const ObjMesh& spec) {
  std::error_code ec;
  const auto status = std::filesystem::status(spec.path, ec);
  if (ec || !std::filesystem::exists(status)) return make_error(spec.path + ": no such file");
  if (!std::filesystem::is_regular_file(status))
    return make_error(spec.path + ": not a regular file");
  const auto size = std::filesystem::file_size(spec.path, ec);
  if (ec) return make_error(spec.path + ": cannot read its size");
  if (size > kMaxObjBytes)
    return make_error(spec.path + ": " + std::to_string(size) + " bytes, more than " +
                      std::to_string(kMaxObjBytes));
  std::ifstream in(spec.path, std::ios::binary);
  if (!in) return make_error(spec.path + ": cannot open");
  std::string text;
  text.resize(std::size_t(size));
  in.read(text.data(), std::streamsize(size));
  if (in.gcount() != std::streamsize(size)) return make_error(spec.path + ": cannot read");
  render3d::ObjOptions options;
  options.crease_angle_deg = spec.crease_angle_deg;
  auto mesh = render3d::parse_obj(text, options);
  if (!mesh) return make_error(spec.path + ": " + mesh.error().message);
  return mesh;
}

Result<render3d::Mesh> build_mesh(const MeshSpec& spec) {
  return std::visit(
      [](const auto& m) -> Result<render3d::Mesh> {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, SphereMesh>)
          return render3d::make_sphere(m.radius, m.slices, m.stacks);
        if constexpr (std::is_same_v<T, CubeMesh>) return render3d::make_cube(m.size);
        if constexpr (std::is_same_v<T, CylinderMesh>)
          return render3d::make_cylinder(m.base_radius, m.top_radius, m.height, m.slices, m.stacks);
        if constexpr (std::is_same_v<T, ConeMesh>)
          return render3d::make_cone(m.base_radius, m.height, m.slices, m.stacks);
        if constexpr (std::is_same_v<T, DiskMesh>)
          return render3d::make_disk(m.inner_radius, m.outer_radius, m.slices, m.loops);
        if constexpr (std::is_same_v<T, TorusMesh>)
          return render3d::make_torus(m.inner_radius, m.outer_radius, m.sides, m.rings);
        if constexpr (std::is_same_v<T, TeapotMesh>) return render3d::make_teapot(m.size, m.grid);
        if constexpr (std::is_same_v<T, ObjMesh>) return read_obj(m);
        if constexpr (std::is_same_v<T, DataMesh>) return *m.mesh;
      },
      spec);
}

// Meshes built once per distinct description: a hand's fingers share one.
class MeshCache {
 public:
  Result<const render3d::Mesh*> get(const MeshSpec& spec) {
    // Arrays are already a mesh (checked when read): used where they are, never copied.
    if (const auto* data = std::get_if<DataMesh>(&spec)) return data->mesh.get();
    for (const auto& entry : entries_)
      if (entry.first == spec) return entry.second.get();
    auto mesh = build_mesh(spec);
    if (!mesh) return mesh.error();
    if (Status s = render3d::check_mesh(*mesh); !s) return s.error();
    const std::uint64_t triangles = mesh->triangle_count();
    if (triangles > kMaxMeshTriangles)
      return make_error("the mesh has " + std::to_string(triangles) + " triangles, more than " +
                        std::to_string(kMaxMeshTriangles));
    entries_.emplace_back(spec, std::make_unique<render3d::Mesh>(std::move(*mesh)));
    return entries_.back().second.get();
  }

 private:
  std::vector<std::pair<MeshSpec, std::unique_ptr<render3d::Mesh>>> entries_;
};

}  // namespace

render3d::LightingState lighting_state(const Scene3dShape& shape, const Mat4& view) {
  render3d::LightingState state;
  for (int k = 0; k < render3d::kMaxLights; ++k)
    state.lights[std::size_t(k)].enabled = false;
  for (std::size_t k = 0; k < shape.lights.size(); ++k) {
    const Light3d& from = shape.lights[k];
    render3d::Light& light = state.lights[k];
    light.enabled = true;
    light.ambient = from.ambient;
    light.diffuse = from.diffuse;
    light.specular = from.specular;
    if (from.type == LightType::directional) {
      // GL's position of a directional light points towards the light.
      render3d::set_light_position(light, view,
                                   {-from.direction.x, -from.direction.y, -from.direction.z, 0});
    } else {
      render3d::set_light_position(light, view, render3d::homogeneous(from.position));
      light.constant_attenuation = from.constant_attenuation;
      light.linear_attenuation = from.linear_attenuation;
      light.quadratic_attenuation = from.quadratic_attenuation;
    }
    if (from.type == LightType::spot) {
      render3d::set_spot_direction(light, view, from.spot_direction);
      light.spot_exponent = from.spot_exponent;
      light.spot_cutoff = from.spot_cutoff;
    }
  }
  state.model = shape.light_model;
  state.specular_model = shape.specular_model;
  return state;
}

Status draw_scene3d(Image& image, const Scene3dShape& shape, const PixelRect& allowed, int threads,
                    double time) {
  const std::int64_t x0 = shape.whole_canvas ? 0 : shape.xmin;
  const std::int64_t y0 = shape.whole_canvas ? 0 : shape.ymin;
  const std::int64_t x1 = shape.whole_canvas ? image.width() : shape.xmax;
  const std::int64_t y1 = shape.whole_canvas ? image.height() : shape.ymax;
  // The framebuffer covers only the visible pixels; the viewport stays the whole region's,
  // shifted, so the picture is the region's picture cropped.
  PixelRect visible = allowed;
  visible.xmin = std::max(visible.xmin, x0), visible.xmax = std::min(visible.xmax, x1 - 1);
  visible.ymin = std::max(visible.ymin, y0), visible.ymax = std::min(visible.ymax, y1 - 1);

  auto view = view_matrix(shape.camera);
  if (!view) return make_error("camera: " + view.error().message);
  auto projection = projection_matrix(shape.camera, double(x1 - x0) / double(y1 - y0));
  if (!projection) return make_error("camera: " + projection.error().message);
  if (visible.empty()) return {};

  const int width = int(visible.xmax - visible.xmin + 1);
  const int height = int(visible.ymax - visible.ymin + 1);
  auto target = render3d::Framebuffer::create(width, height);
  if (!target) return target.error();
  target->clear_color(shape.background.value_or(Rgba8{0, 0, 0, 0}));
  target->clear_depth(1.0);

  render3d::RenderState state;
  state.viewport = {double(x0 - visible.xmin), double(y0 - visible.ymin), double(x1 - x0),
                    double(y1 - y0)};
  state.projection = *projection;
  state.shade_model = shape.shading;
  state.light = lighting_state(shape, *view);
  state.normalize = true;  // node scalings must not change the lighting
  state.depth_test = shape.depth_test;
  state.cull = shape.cull;
  state.cull_faces = shape.cull_faces;
  state.front_face = shape.front_face;

  const std::vector<Mat4> world = world_transforms(shape, time);
  MeshCache meshes;
  render3d::Mesh skinned;  // the deformed copy of a skinned node's mesh
  render3d::Renderer renderer(threads);
  std::uint64_t triangles = 0;
  for (std::size_t k = 0; k < shape.nodes.size(); ++k) {
    const Node3d& node = shape.nodes[k];
    if (!node.mesh) continue;
    auto mesh = meshes.get(*node.mesh);
    if (!mesh) return make_error(node.place + ".mesh: " + mesh.error().message);
    triangles += (*mesh)->triangle_count();
    if (triangles > kMaxShapeTriangles)
      return make_error(node.place + ".mesh: the shape's meshes have more than " +
                        std::to_string(kMaxShapeTriangles) + " triangles in all");
    state.modelview = *view * world[k];
    state.lighting = node.lit;
    state.light.front = node.front;
    state.light.back = node.back;
    state.current_color = to_float(node.color);
    const render3d::Mesh* drawn = *mesh;
    if (node.skin >= 0) {
      // As in glTF, a skinned mesh follows its joints alone: the node's own matrix is not used.
      const Skin3d& skin = shape.skins[std::size_t(node.skin)];
      std::vector<Mat4> joint_matrices;
      joint_matrices.reserve(skin.joints.size());
      for (std::size_t j = 0; j < skin.joints.size(); ++j)
        joint_matrices.push_back(world[std::size_t(skin.joints[j])] * skin.inverse_bind[j]);
      const auto& data = std::get<DataMesh>(*node.mesh);
      anim::SkinOptions options;
      options.method = shape.skinning;
      options.threads = threads;
      if (Status s = anim::skin_mesh(*data.mesh, *data.weights, joint_matrices, skinned, options);
          !s)
        return make_error(node.place + ".mesh: " + s.message());
      drawn = &skinned;
      state.modelview = *view;
    }
    const render3d::Mesh& m = *drawn;
    render3d::VertexArrays arrays;
    arrays.count = m.vertex_count();
    arrays.positions = {m.positions.data(), 3, 0};
    if (!m.normals.empty()) arrays.normals = {m.normals.data(), 3, 0};
    render3d::DrawCall call;
    call.mode = render3d::Primitive::triangles;
    call.count = m.indices.size();
    call.indices = m.indices;
    if (Status s = renderer.draw(*target, state, arrays, call); !s)
      return make_error(node.place + ": " + s.message());
  }

  const Image& picture = target->color();
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const Rgba8 p = picture.at(i, j);
      if (p.a != 0) put_pixel(image.at(int(visible.xmin) + i, int(visible.ymin) + j), p);
    }
  return {};
}

}  // namespace rastrum::scene
