// glTF 2.0 import (.gltf with external or embedded buffers, and .glb) through tinygltf:
// the node hierarchy, meshes, materials mapped onto OpenGL's material model, skins and
// animations. docs/gltf.md says what is read, what is not, and how materials map.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rastrum/anim/keyframes.hpp"
#include "rastrum/anim/skinning.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"
#include "rastrum/render3d/lighting.hpp"
#include "rastrum/render3d/mesh.hpp"

namespace rastrum::gltf {

// Bounds that keep an import's cost predictable (beyond them: an error, not an attempt).
inline constexpr std::uint64_t kMaxFileBytes = 256u << 20;
inline constexpr std::size_t kMaxNodes = 65536;
inline constexpr std::uint64_t kMaxTriangles = 4'000'000;  // over all meshes
inline constexpr std::uint64_t kMaxKeys = 4'000'000;       // over all animations

// A node of the chosen scene. Nodes are in pre-order (a parent before its children); a
// node used twice in the scene's trees is an error, as glTF requires trees.
struct Node {
  std::string name;
  int parent = -1;  // an earlier node's index, or -1 for a root
  // The local transform: `matrix` when the file gives one (such a node is never animated),
  // else to_matrix(trs).
  bool has_matrix = false;
  Mat4 matrix = Mat4::identity();
  anim::Trs trs;
  int mesh = -1;  // into Asset::meshes
  int skin = -1;  // into Asset::skins
};

struct Material {
  std::string name;
  render3d::Material gl;  // front and back
  bool double_sided = false;
  bool blend = false;  // alphaMode BLEND
};

// One primitive, as triangles (strips and fans are unrolled), with normals (flat ones
// computed when the file has none, as glTF prescribes).
struct Primitive {
  render3d::Mesh mesh;
  int material = -1;  // into Asset::materials; -1: glTF's default material
  bool skinned = false;
  anim::SkinWeights weights;  // JOINTS_0 and WEIGHTS_0 when skinned, normalised
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
};

struct Skin {
  std::string name;
  std::vector<int> joints;  // node indices
  anim::Skeleton skeleton;  // parents among `joints`, and the inverse bind matrices
};

struct Asset {
  std::vector<Node> nodes;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Skin> skins;
  std::vector<anim::Clip> animations;  // tracks' `node` index Asset::nodes
  std::vector<std::string> warnings;   // what was read but not used (e.g. textures)
};

struct ImportOptions {
  int scene = -1;  // -1: the file's default scene (or its first)
  anim::WeightPolicy weights = anim::WeightPolicy::normalize;
};

// Reads a .gltf or .glb file; external buffers are resolved against its folder. Errors
// name the file and the part of it that is wrong ("model.gltf: meshes[0].primitives[1]:
// accessor 4 reads past the end of buffer view 2").
Result<Asset> import_file(const std::string& path, const ImportOptions& options = {});
// The same from bytes in memory (binary when they start with "glTF"); `base_dir` resolves
// external buffers ("" refuses them), `name` starts error messages.
Result<Asset> import_memory(std::span<const std::uint8_t> bytes, const std::string& base_dir,
                            const std::string& name, const ImportOptions& options = {});

}  // namespace rastrum::gltf
