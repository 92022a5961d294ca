// The 3D part of the scene loader and renderer, used by parse.cpp and scene.cpp.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/render3d/lighting.hpp"
#include "rastrum/scene/scene.hpp"

namespace rastrum::scene {

// Reads a "scene3d" shape object at `path` (its "type" already known). glTF files are read
// now, relative to `folder` (empty: the working folder).
Result<Scene3dShape> parse_scene3d(const nlohmann::json& v, std::string_view path,
                                   std::string_view folder);

// The folder of the scene file `source_name`; empty for names like "<stdin>".
std::string source_folder(std::string_view source_name);

// A node key read once the whole node tree is known ("skin", "gltf").
struct PendingNodeKey {
  std::size_t node;
  const nlohmann::json* value;
  std::string path;
};

// A mesh given by its arrays: {"positions", "triangles", "normals", "joints", "weights"}.
Result<MeshSpec> parse_data_mesh(const nlohmann::json& v, std::string_view path);

// After the node tree: expands glTF nodes, reads skins, the "animations" and "skinning"
// keys of the shape. `triangles` is the count of the tree's meshes so far.
Status parse_animated_parts(const nlohmann::json& v, std::string_view path, std::string_view folder,
                            const std::vector<PendingNodeKey>& gltf_nodes,
                            const std::vector<PendingNodeKey>& skins, std::uint64_t triangles,
                            Scene3dShape& shape);

// Makes relative OBJ paths relative to the folder of the scene file `source_name` (names
// in angle brackets, like "<stdin>", leave them relative to the working folder).
void resolve_obj_paths(std::vector<Shape>& shapes, std::string_view source_name);

// The lights of the shape in eye coordinates (moved by `view`), the model and the
// specular model; every node's materials are set by the renderer before its draw call.
render3d::LightingState lighting_state(const Scene3dShape& shape, const Mat4& view);

// Renders the shape at scene time `time` into its region of `image`, drawing only the
// pixels of `allowed` (the canvas or an enclosing clip window). `threads` as
// render3d::Renderer takes it.
Status draw_scene3d(Image& image, const Scene3dShape& shape, const PixelRect& allowed, int threads,
                    double time);

}  // namespace rastrum::scene
