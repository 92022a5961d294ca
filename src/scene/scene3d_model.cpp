// The scene3d shape's matrices and bounds: what the loader and the renderer both use.
#include <algorithm>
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

bool operator==(const DataMesh& a, const DataMesh& b) {
  auto same_mesh = [](const render3d::Mesh* x, const render3d::Mesh* y) {
    if (x == y) return true;
    if (!x || !y) return false;
    return x->positions == y->positions && x->normals == y->normals &&
           x->texcoords == y->texcoords && x->colors == y->colors && x->indices == y->indices;
  };
  auto same_weights = [](const anim::SkinWeights* x, const anim::SkinWeights* y) {
    if (x == y) return true;
    return x && y && *x == *y;
  };
  return same_mesh(a.mesh.get(), b.mesh.get()) && same_weights(a.weights.get(), b.weights.get());
}

bool operator==(const Node3d& a, const Node3d& b) {
  return a.name == b.name && a.parent == b.parent && a.transform == b.transform && a.trs == b.trs &&
         a.skin == b.skin && a.mesh == b.mesh && a.lit == b.lit &&
         same_material(a.front, b.front) && same_material(a.back, b.back) && a.color == b.color &&
         a.place == b.place;
}

bool operator==(const Scene3dShape& a, const Scene3dShape& b) {
  const render3d::LightModel &m = a.light_model, &n = b.light_model;
  return a.whole_canvas == b.whole_canvas && a.xmin == b.xmin && a.ymin == b.ymin &&
         a.xmax == b.xmax && a.ymax == b.ymax && a.camera == b.camera &&
         a.background == b.background && a.depth_test == b.depth_test && a.shading == b.shading &&
         a.cull == b.cull && a.cull_faces == b.cull_faces && a.front_face == b.front_face &&
         m.ambient == n.ambient && m.local_viewer == n.local_viewer && m.two_side == n.two_side &&
         m.separate_specular == n.separate_specular && a.specular_model == b.specular_model &&
         a.lights == b.lights && a.nodes == b.nodes && a.clips == b.clips && a.skins == b.skins &&
         a.skinning == b.skinning;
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
        if constexpr (std::is_same_v<T, DataMesh>) return m.mesh ? m.mesh->triangle_count() : 0;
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

namespace {

// The identity TRS leaves a node's matrix exactly as its OPs made it.
Mat4 local_matrix(const Node3d& node, const anim::Trs& trs) {
  if (trs == anim::Trs{}) return node.transform;
  return node.transform * anim::to_matrix(trs);
}

std::vector<Mat4> compose(const Scene3dShape& shape, const std::vector<anim::Trs>& pose) {
  std::vector<Mat4> world;
  world.reserve(shape.nodes.size());
  for (std::size_t k = 0; k < shape.nodes.size(); ++k) {
    const Node3d& node = shape.nodes[k];
    const Mat4 local = local_matrix(node, pose[k]);
    world.push_back(node.parent < 0 ? local : world[std::size_t(node.parent)] * local);
  }
  return world;
}

std::vector<anim::Trs> rest_pose(const Scene3dShape& shape) {
  std::vector<anim::Trs> pose;
  pose.reserve(shape.nodes.size());
  for (const Node3d& node : shape.nodes)
    pose.push_back(node.trs);
  return pose;
}

std::vector<anim::Trs> pose_at(const Scene3dShape& shape, double time) {
  std::vector<anim::Trs> pose = rest_pose(shape);
  for (const anim::Clip& clip : shape.clips)
    anim::apply_clip(clip, time, pose);
  return pose;
}

}  // namespace

std::vector<Mat4> local_transforms(const Scene3dShape& shape, double time) {
  const std::vector<anim::Trs> pose = pose_at(shape, time);
  std::vector<Mat4> local;
  local.reserve(shape.nodes.size());
  for (std::size_t k = 0; k < shape.nodes.size(); ++k)
    local.push_back(local_matrix(shape.nodes[k], pose[k]));
  return local;
}

std::vector<Mat4> world_transforms(const Scene3dShape& shape) {
  return compose(shape, rest_pose(shape));
}

std::vector<Mat4> world_transforms(const Scene3dShape& shape, double time) {
  return compose(shape, pose_at(shape, time));
}

double animation_end(const Scene3dShape& shape) {
  double end = 0;
  for (const anim::Clip& clip : shape.clips) {
    const double passes = clip.loop == anim::Loop::ping_pong ? 2 : 1;
    end = std::max(end, clip.start + passes * clip.duration / clip.speed);
  }
  return end;
}

}  // namespace rastrum::scene
