// libFuzzer target for the glTF importer: any bytes (.gltf text or .glb) give an asset or
// an error, never a crash, a sanitizer report, a hang or a huge allocation. External files
// are refused (base_dir ""). An imported asset must keep the importer's promises: meshes
// that pass check_mesh, parents before children, skins and weights that fit, clips that
// pass check_clip.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "rastrum/gltf/gltf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace g = rastrum::gltf;
  g::ImportOptions options;
  options.weights =
      size % 2 == 0 ? rastrum::anim::WeightPolicy::normalize : rastrum::anim::WeightPolicy::reject;
  auto asset =
      g::import_memory(std::span<const std::uint8_t>(data, size), "", "fuzz.gltf", options);
  if (!asset) {
    if (asset.error().message.empty()) __builtin_trap();
    return 0;
  }
  const int nodes = int(asset->nodes.size());
  for (int i = 0; i < nodes; ++i) {
    const g::Node& n = asset->nodes[std::size_t(i)];
    if (n.parent < -1 || n.parent >= i) __builtin_trap();
    if (n.mesh >= int(asset->meshes.size()) || n.skin >= int(asset->skins.size())) __builtin_trap();
  }
  for (const g::Mesh& mesh : asset->meshes)
    for (const g::Primitive& p : mesh.primitives) {
      if (!rastrum::render3d::check_mesh(p.mesh)) __builtin_trap();
      if (p.mesh.normals.size() != p.mesh.positions.size()) __builtin_trap();
      if (p.material >= int(asset->materials.size())) __builtin_trap();
      if (!p.skinned) continue;
      if (p.weights.weights.size() != p.mesh.vertex_count() ||
          p.weights.joints.size() != p.mesh.vertex_count())
        __builtin_trap();
      for (const auto& w : p.weights.weights) {
        const double sum = double(w[0]) + w[1] + w[2] + w[3];
        if (!(std::fabs(sum - 1) < 1e-4)) __builtin_trap();
      }
    }
  for (const g::Skin& skin : asset->skins) {
    if (skin.joints.size() != skin.skeleton.parents.size() ||
        skin.joints.size() != skin.skeleton.inverse_bind.size())
      __builtin_trap();
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
      if (skin.joints[j] < 0 || skin.joints[j] >= nodes) __builtin_trap();
      if (skin.skeleton.parents[j] >= int(j)) __builtin_trap();
    }
  }
  for (const rastrum::anim::Clip& clip : asset->animations) {
    if (!rastrum::anim::check_clip(clip)) __builtin_trap();
    for (const auto& t : clip.tracks)
      if (t.node < 0 || t.node >= nodes || asset->nodes[std::size_t(t.node)].has_matrix)
        __builtin_trap();
  }
  return 0;
}
