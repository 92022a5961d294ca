#include "gltf/skinned_cylinder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "gltf/model_builder.hpp"

namespace rastrum::gltf::testing {

double cylinder_lower_weight(double y) {
  const double u = std::clamp((y - 0.6) / 0.8, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

tinygltf::Model make_skinned_cylinder() {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "rastrum make_skinned_cylinder";
  std::vector<float> positions, normals;
  std::vector<std::uint8_t> joints;
  std::vector<float> weights;
  for (int r = 0; r < kCylinderRings; ++r) {
    const double y = kCylinderLength * r / (kCylinderRings - 1);
    const double w = cylinder_lower_weight(y);
    for (int s = 0; s < kCylinderSides; ++s) {
      const double a = 2 * std::numbers::pi * s / kCylinderSides;
      const double c = std::cos(a), sn = std::sin(a);
      positions.insert(positions.end(),
                       {float(kCylinderRadius * c), float(y), float(kCylinderRadius * sn)});
      normals.insert(normals.end(), {float(c), 0.0f, float(sn)});
      joints.insert(joints.end(), {0, 1, 0, 0});
      weights.insert(weights.end(), {float(1 - w), float(w), 0.0f, 0.0f});
    }
  }
  std::vector<std::uint16_t> indices;
  for (int r = 0; r + 1 < kCylinderRings; ++r)
    for (int s = 0; s < kCylinderSides; ++s) {
      const auto at = [](int ring, int side) {
        return std::uint16_t(ring * kCylinderSides + side % kCylinderSides);
      };
      // Counter-clockwise seen from outside.
      indices.insert(indices.end(), {at(r, s), at(r + 1, s), at(r, s + 1)});
      indices.insert(indices.end(), {at(r, s + 1), at(r + 1, s), at(r + 1, s + 1)});
    }

  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.attributes["POSITION"] = add_floats(m, positions, TINYGLTF_TYPE_VEC3, 3);
  m.accessors.back().minValues = {-kCylinderRadius, 0, -kCylinderRadius};
  m.accessors.back().maxValues = {kCylinderRadius, kCylinderLength, kCylinderRadius};
  prim.attributes["NORMAL"] = add_floats(m, normals, TINYGLTF_TYPE_VEC3, 3);
  prim.attributes["JOINTS_0"] =
      add_array(m, joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, 4);
  prim.attributes["WEIGHTS_0"] = add_floats(m, weights, TINYGLTF_TYPE_VEC4, 4);
  prim.indices =
      add_array(m, indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, 1);
  prim.material = 0;
  tinygltf::Mesh mesh;
  mesh.name = "tube";
  mesh.primitives.push_back(prim);
  m.meshes.push_back(mesh);

  tinygltf::Material mat;
  mat.name = "clay";
  mat.pbrMetallicRoughness.baseColorFactor = {0.8, 0.5, 0.3, 1};
  mat.pbrMetallicRoughness.metallicFactor = 0;
  mat.pbrMetallicRoughness.roughnessFactor = 0.5;
  m.materials.push_back(mat);

  tinygltf::Node cylinder, upper, lower;
  cylinder.name = "cylinder";
  cylinder.mesh = 0;
  cylinder.skin = 0;
  upper.name = "upper";
  upper.children = {2};
  lower.name = "lower";
  lower.translation = {0, 1, 0};
  m.nodes = {cylinder, upper, lower};

  // Column-major inverse bind matrices: identity, and a translation by -1 along y.
  const std::vector<float> inverse_bind = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0,  0, 1,
                                           1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1};
  tinygltf::Skin skin;
  skin.name = "arm";
  skin.joints = {1, 2};
  skin.skeleton = 1;
  skin.inverseBindMatrices = add_floats(m, inverse_bind, TINYGLTF_TYPE_MAT4, 16);
  m.skins.push_back(skin);

  const float h = float(std::sqrt(0.5));
  tinygltf::AnimationSampler sampler;
  sampler.input = add_floats(m, {0, 2, 4}, TINYGLTF_TYPE_SCALAR, 1);
  m.accessors.back().minValues = {0};
  m.accessors.back().maxValues = {4};
  sampler.output = add_floats(m, {0, 0, 0, 1, 0, 0, h, h, 0, 0, 0, 1}, TINYGLTF_TYPE_VEC4, 4);
  sampler.interpolation = "LINEAR";
  tinygltf::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = 2;
  channel.target_path = "rotation";
  tinygltf::Animation bend;
  bend.name = "bend";
  bend.samplers.push_back(sampler);
  bend.channels.push_back(channel);
  m.animations.push_back(bend);

  tinygltf::Scene scene;
  scene.name = "arm";
  scene.nodes = {0, 1};
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  return m;
}

}  // namespace rastrum::gltf::testing
