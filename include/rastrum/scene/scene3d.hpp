// The "scene3d" shape: a 3D scene (camera, lights, materials and a hierarchy of nodes with
// meshes) rendered by the render3d pipeline into a region of the canvas.
//
// The loader resolves everything it can: node transforms are composed into one local
// matrix each, materials are resolved (named, inline or inherited) into every node, and
// the node tree is flattened in pre-order, so a parent always comes before its children
// and the tree is walked without recursion. Meshes are built when the shape is drawn.
// docs/scene-format.md, "3D scenes", is the normative description of the keys.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "rastrum/anim/keyframes.hpp"
#include "rastrum/anim/skinning.hpp"
#include "rastrum/core/color.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"
#include "rastrum/render3d/lighting.hpp"
#include "rastrum/render3d/mesh.hpp"
#include "rastrum/render3d/pipeline.hpp"

namespace rastrum::scene {

// Limits that keep a document's cost bounded (errors, not crashes, beyond them).
inline constexpr int kMaxNodeDepth = 32;                        // levels of "children"
inline constexpr std::size_t kMaxNodes = 4096;                  // nodes in one scene3d shape
inline constexpr std::uint64_t kMaxMeshTriangles = 1'000'000;   // in one mesh
inline constexpr std::uint64_t kMaxShapeTriangles = 4'000'000;  // in all of a shape's meshes
inline constexpr std::uint64_t kMaxObjBytes = 64u << 20;        // an OBJ file's size
inline constexpr std::size_t kMaxClips = 1024;                  // animations in one shape
inline constexpr std::size_t kMaxKeys = 1'000'000;              // keys in all of them

enum class Projection { perspective, orthographic };

// gluPerspective (the aspect ratio is the region's) or glOrtho, after gluLookAt.
struct Camera3d {
  Projection projection = Projection::perspective;
  double fovy_deg = 45;
  double left = -1, right = 1, bottom = -1, top = 1;  // orthographic only
  double near_plane = 0.1, far_plane = 100;
  Point3d eye{0, 0, 5}, center{0, 0, 0};
  Vec3d up{0, 1, 0};
  friend bool operator==(const Camera3d&, const Camera3d&) = default;
};

enum class LightType { directional, point, spot };

// A light in world coordinates; drawing moves it into eye coordinates with the camera's
// view matrix, as GL does for lights set right after gluLookAt.
struct Light3d {
  LightType type = LightType::directional;
  Vec3d direction{0, 0, -1};  // directional: the way the light travels
  Point3d position{0, 0, 0};  // point and spot
  RgbaF ambient{0, 0, 0, 1}, diffuse{1, 1, 1, 1}, specular{1, 1, 1, 1};
  double constant_attenuation = 1, linear_attenuation = 0, quadratic_attenuation = 0;
  Vec3d spot_direction{0, 0, -1};
  double spot_exponent = 0;
  double spot_cutoff = 180;
  friend bool operator==(const Light3d&, const Light3d&) = default;
};

// Built-in meshes, with the parameters of render3d's builders, and OBJ files.
struct SphereMesh {
  double radius = 1;
  int slices = 32, stacks = 16;
  friend bool operator==(const SphereMesh&, const SphereMesh&) = default;
};
struct CubeMesh {
  double size = 1;
  friend bool operator==(const CubeMesh&, const CubeMesh&) = default;
};
struct CylinderMesh {
  double base_radius = 1, top_radius = 1, height = 1;
  int slices = 32, stacks = 1;
  friend bool operator==(const CylinderMesh&, const CylinderMesh&) = default;
};
struct ConeMesh {
  double base_radius = 1, height = 1;
  int slices = 32, stacks = 1;
  friend bool operator==(const ConeMesh&, const ConeMesh&) = default;
};
struct DiskMesh {
  double inner_radius = 0, outer_radius = 1;
  int slices = 32, loops = 1;
  friend bool operator==(const DiskMesh&, const DiskMesh&) = default;
};
struct TorusMesh {
  double inner_radius = 0.25, outer_radius = 1;
  int sides = 16, rings = 32;
  friend bool operator==(const TorusMesh&, const TorusMesh&) = default;
};
struct TeapotMesh {
  double size = 1;
  int grid = 8;
  friend bool operator==(const TeapotMesh&, const TeapotMesh&) = default;
};
// `path` is resolved by the loader: relative paths against the scene file's folder.
struct ObjMesh {
  std::string path;
  double crease_angle_deg = 30;
  friend bool operator==(const ObjMesh&, const ObjMesh&) = default;
};
// A mesh given as arrays: written in the document, or imported from a glTF file. Shared,
// since a scene is copied by value and its meshes can be large; compared by content.
struct DataMesh {
  std::shared_ptr<const render3d::Mesh> mesh;
  std::shared_ptr<const anim::SkinWeights> weights;  // null: not skinned
  friend bool operator==(const DataMesh& a, const DataMesh& b);
};
using MeshSpec = std::variant<SphereMesh, CubeMesh, CylinderMesh, ConeMesh, DiskMesh, TorusMesh,
                              TeapotMesh, ObjMesh, DataMesh>;

// An upper bound of the triangles the built-in mesh has (0 for an OBJ file, whose count
// is known once it is read).
std::uint64_t triangle_bound(const MeshSpec& mesh);

// One node of the hierarchy, with what it inherited already resolved.
struct Node3d {
  std::string name;
  int parent = -1;                    // an earlier node's index, or -1 for a root
  Mat4 transform = Mat4::identity();  // the node's OPs composed as GL calls
  // The animated part of the local transform, after `transform`: local = transform *
  // T R S. Its rest value is the identity (or a glTF node's TRS); clips overwrite parts.
  anim::Trs trs;
  int skin = -1;                 // into Scene3dShape::skins: the mesh follows that skeleton
  std::optional<MeshSpec> mesh;  // none: a joint that only carries a transform
  bool lit = true;               // false: drawn in `color`, without lighting
  render3d::Material front, back;
  Rgba8 color{255, 255, 255, 255};
  std::string place;  // e.g. "nodes[0].children[2]", for messages
  friend bool operator==(const Node3d& a, const Node3d& b);
};

// A skeleton that skinned meshes follow: joints are nodes of the shape, and the inverse
// bind matrices undo each joint's world matrix in the pose the mesh was modelled in.
struct Skin3d {
  std::vector<int> joints;
  std::vector<Mat4> inverse_bind;
  friend bool operator==(const Skin3d&, const Skin3d&) = default;
};

struct Scene3dShape {
  // [xmin, ymin, xmax, ymax]: the pixels xmin <= i < xmax, ymin <= j < ymax; by default
  // the canvas.
  bool whole_canvas = true;
  std::int64_t xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  Camera3d camera;
  std::optional<Rgba8> background;  // none: the picture goes over what is drawn
  bool depth_test = true;
  render3d::ShadeModel shading = render3d::ShadeModel::smooth;
  bool cull = false;
  render3d::Faces cull_faces = render3d::Faces::back;
  render3d::FrontFace front_face = render3d::FrontFace::ccw;
  render3d::LightModel light_model;
  render3d::SpecularModel specular_model = render3d::SpecularModel::half_vector;
  std::vector<Light3d> lights;    // at most render3d::kMaxLights
  std::vector<Node3d> nodes;      // pre-order: parents before their children
  std::vector<anim::Clip> clips;  // tracks' `node` index `nodes`
  std::vector<Skin3d> skins;
  anim::SkinningMethod skinning = anim::SkinningMethod::linear_blend;
  friend bool operator==(const Scene3dShape& a, const Scene3dShape& b);
};

// gluLookAt(eye, center, up). Errors as glu_look_at's.
Result<Mat4> view_matrix(const Camera3d& camera);
// gluPerspective(fovy, aspect, near, far) or glOrtho(left, ..., far).
Result<Mat4> projection_matrix(const Camera3d& camera, double aspect);
// Every node's local matrix at scene time t (seconds): its transform times its TRS, with
// every clip applied in order (a later clip wins where two animate the same property).
std::vector<Mat4> local_transforms(const Scene3dShape& shape, double time);
// Every node's world matrix: its parent's world matrix times its local transform. The
// rest pose (no clip applied) when `time` is absent.
std::vector<Mat4> world_transforms(const Scene3dShape& shape);
std::vector<Mat4> world_transforms(const Scene3dShape& shape, double time);
// When the shape's animation is over: the latest end of its clips (a repeating clip counts
// one pass, a ping-pong clip a pass forth and back); 0 without clips.
double animation_end(const Scene3dShape& shape);

}  // namespace rastrum::scene
