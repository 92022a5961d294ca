// The scene3d shape's matrices and bounds: what the loader and the renderer both use.
#include <cstdint>
#include <type_traits>
#include <variant>
#include <vector>

#include "rastrum/render3d/transform3d.hpp"
#include "rastrum/scene/scene3d.hpp"

namespace rastrum::scene {
namespace {

bool same_material(const render3d::Material& a, const render3d::Material& b) {
  return a.ambient == b.ambient && a.diffuse == b.diffuse && a.specular == b.specular &&
         a.emission == b.emission && a.shininess == b.shininess;
}

}  // namespace

bool operator==(const Node3d& a, const Node3d& b) {
  return a.name == b.name && a.parent == b.parent && a.transform == b.transform &&
         a.mesh == b.mesh && a.lit == b.lit && same_material(a.front, b.front) &&
         same_material(a.back, b.back) && a.color == b.color && a.place == b.place;
}

bool operator==(const Scene3dShape& a, const Scene3dShape& b) {
  const render3d::LightModel &m = a.light_model, &n = b.light_model;
  return a.whole_canvas == b.whole_canvas && a.xmin == b.xmin && a.ymin == b.ymin &&
         a.xmax == b.xmax && a.ymax == b.ymax && a.camera == b.camera &&
         a.background == b.background && a.depth_test == b.depth_test && a.shading == b.shading &&
         a.cull == b.cull && a.cull_faces == b.cull_faces && a.front_face == b.front_face &&
         m.ambient == n.ambient && m.local_viewer == n.local_viewer && m.two_side == n.two_side &&
         m.separate_specular == n.separate_specular && a.specular_model == b.specular_model &&
         a.lights == b.lights && a.nodes == b.nodes;
}

std::uint64_t triangle_bound(const MeshSpec& mesh) {
  return std::visit(
      [](const auto& m) -> std::uint64_t {
        using T = std::decay_t<decltype(m)>;
        using U = std::uint64_t;
        if constexpr (std::is_same_v<T, SphereMesh>) return 2 * U(m.slices) * U(m.stacks);
        if constexpr (std::is_same_v<T, CubeMesh>) return 12;
        if constexpr (std::is_same_v<T, CylinderMesh>) return 2 * U(m.slices) * U(m.stacks);
        if constexpr (std::is_same_v<T, ConeMesh>)
          return 2 * U(m.slices) * U(m.stacks) + U(m.slices);
        if constexpr (std::is_same_v<T, DiskMesh>) return 2 * U(m.slices) * U(m.loops);
        if constexpr (std::is_same_v<T, TorusMesh>) return 2 * U(m.sides) * U(m.rings);
        if constexpr (std::is_same_v<T, TeapotMesh>) return 32 * 2 * U(m.grid) * U(m.grid);
        if constexpr (std::is_same_v<T, ObjMesh>) return 0;
      },
      mesh);
}

Result<Mat4> view_matrix(const Camera3d& camera) {
  return render3d::glu_look_at(camera.eye, camera.center, camera.up);
}

Result<Mat4> projection_matrix(const Camera3d& camera, double aspect) {
  if (camera.projection == Projection::perspective)
    return render3d::glu_perspective(camera.fovy_deg, aspect, camera.near_plane, camera.far_plane);
  return render3d::gl_ortho(camera.left, camera.right, camera.bottom, camera.top, camera.near_plane,
                            camera.far_plane);
}

std::vector<Mat4> world_transforms(const Scene3dShape& shape) {
  std::vector<Mat4> world;
  world.reserve(shape.nodes.size());
  for (const Node3d& node : shape.nodes)
    world.push_back(node.parent < 0 ? node.transform
                                    : world[std::size_t(node.parent)] * node.transform);
  return world;
}

}  // namespace rastrum::scene
