// glTF import: models built in code, written by tinygltf's writer as .gltf and .glb, read
// back; hand-written files; and malformed input, each with an error that names its place.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "gltf/model_builder.hpp"
#include "gltf/skinned_cylinder.hpp"
#include "rastrum/gltf/gltf.hpp"

namespace {

using namespace rastrum;
using namespace rastrum::gltf;
using namespace rastrum::gltf::testing;

std::span<const std::uint8_t> as_bytes(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

Result<Asset> round_trip(const tinygltf::Model& m, bool binary, const ImportOptions& o = {}) {
  const std::string bytes = write_model(m, binary);
  return import_memory(as_bytes(bytes), "", binary ? "t.glb" : "t.gltf", o);
}

// A message that `m` fails with, read from its .gltf form.
std::string error_of(const tinygltf::Model& m, const ImportOptions& o = {}) {
  auto r = round_trip(m, false, o);
  EXPECT_FALSE(r.ok());
  return r.ok() ? std::string() : r.error().message;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// One triangle with normals, texture coordinates, colours (normalized bytes) and indices.
tinygltf::Model triangle() {
  tinygltf::Model m;
  m.asset.version = "2.0";
  tinygltf::Primitive p;
  p.mode = TINYGLTF_MODE_TRIANGLES;
  p.attributes["POSITION"] = add_floats(m, {0, 0, 0, 1, 0, 0, 0, 1, 0}, TINYGLTF_TYPE_VEC3, 3);
  p.attributes["NORMAL"] = add_floats(m, {0, 0, 1, 0, 0, 1, 0, 0, 1}, TINYGLTF_TYPE_VEC3, 3);
  p.attributes["TEXCOORD_0"] = add_floats(m, {0, 0, 1, 0, 0, 1}, TINYGLTF_TYPE_VEC2, 2);
  p.attributes["COLOR_0"] =
      add_array(m, std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 51},
                TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, 4, true);
  p.indices = add_array(m, std::vector<std::uint16_t>{0, 1, 2},
                        TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, 1);
  tinygltf::Mesh mesh;
  mesh.name = "tri";
  mesh.primitives.push_back(p);
  m.meshes.push_back(mesh);
  tinygltf::Node n;
  n.name = "root";
  n.mesh = 0;
  m.nodes.push_back(n);
  tinygltf::Scene s;
  s.nodes = {0};
  m.scenes.push_back(s);
  m.defaultScene = 0;
  return m;
}

TEST(GltfImport, TriangleRoundTripsAsGltfAndGlb) {
  for (bool binary : {false, true}) {
    SCOPED_TRACE(binary ? "glb" : "gltf");
    auto r = round_trip(triangle(), binary);
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->nodes.size(), 1u);
    EXPECT_EQ(r->nodes[0].name, "root");
    EXPECT_EQ(r->nodes[0].mesh, 0);
    EXPECT_EQ(r->nodes[0].parent, -1);
    EXPECT_FALSE(r->nodes[0].has_matrix);
    EXPECT_EQ(r->nodes[0].matrix, Mat4::identity());
    ASSERT_EQ(r->meshes.size(), 1u);
    EXPECT_EQ(r->meshes[0].name, "tri");
    ASSERT_EQ(r->meshes[0].primitives.size(), 1u);
    const Primitive& p = r->meshes[0].primitives[0];
    EXPECT_EQ(p.material, -1);
    EXPECT_FALSE(p.skinned);
    EXPECT_EQ(p.mesh.positions, (std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
    EXPECT_EQ(p.mesh.normals, (std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}));
    EXPECT_EQ(p.mesh.texcoords, (std::vector<float>{0, 0, 1, 0, 0, 1}));
    ASSERT_EQ(p.mesh.colors.size(), 12u);
    EXPECT_FLOAT_EQ(p.mesh.colors[0], 1);
    EXPECT_FLOAT_EQ(p.mesh.colors[1], 0);
    EXPECT_FLOAT_EQ(p.mesh.colors[11], 0.2f);
    EXPECT_EQ(p.mesh.indices, (std::vector<std::uint32_t>{0, 1, 2}));
    EXPECT_TRUE(r->warnings.empty());
  }
}

TEST(GltfImport, WithoutNormalsFacesGetFlatNormals) {
  tinygltf::Model m = triangle();
  auto& attrs = m.meshes[0].primitives[0].attributes;
  attrs.erase("NORMAL");
  // Clockwise this time: the normal points down.
  m.meshes[0].primitives[0].indices =
      add_array(m, std::vector<std::uint8_t>{0, 2, 1, 0, 1, 2},
                TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_SCALAR, 1);
  auto r = round_trip(m, true);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const render3d::Mesh& mesh = r->meshes[0].primitives[0].mesh;
  ASSERT_EQ(mesh.vertex_count(), 6u);
  EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
  for (int v = 0; v < 3; ++v)
    EXPECT_EQ(mesh.normals[3 * v + 2], -1.0f);
  for (int v = 3; v < 6; ++v)
    EXPECT_EQ(mesh.normals[3 * v + 2], 1.0f);
  EXPECT_EQ(mesh.positions[3 * 1 + 1], 1.0f);  // corner 1 is vertex 2
  EXPECT_EQ(mesh.texcoords.size(), 12u);
  EXPECT_EQ(mesh.colors.size(), 24u);
}

TEST(GltfImport, NodesComeInPreOrderWithTransformsAndRemapping) {
  tinygltf::Model m = triangle();
  // glTF nodes: 0 root(mesh), 1 unused, 2 "b" (matrix), 3 "a" (TRS) with children 2 and 4,
  // 4 "c". The scene lists 3, then 0.
  tinygltf::Node unused, b, a, c;
  unused.name = "unused";
  b.name = "b";
  b.matrix = {1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 3, 0, 4, 5, 6, 1};  // column-major
  a.name = "a";
  a.translation = {1, 2, 3};
  a.rotation = {0, 0, std::sqrt(0.5), std::sqrt(0.5)};
  a.scale = {2, 2, 2};
  a.children = {2, 4};
  c.name = "c";
  c.mesh = 0;
  m.nodes.push_back(unused);
  m.nodes.push_back(b);
  m.nodes.push_back(a);
  m.nodes.push_back(c);
  m.scenes[0].nodes = {3, 0};
  for (bool binary : {false, true}) {
    auto r = round_trip(m, binary);
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->nodes.size(), 4u);
    EXPECT_EQ(r->nodes[0].name, "a");
    EXPECT_EQ(r->nodes[1].name, "b");
    EXPECT_EQ(r->nodes[2].name, "c");
    EXPECT_EQ(r->nodes[3].name, "root");
    EXPECT_EQ(r->nodes[0].parent, -1);
    EXPECT_EQ(r->nodes[1].parent, 0);
    EXPECT_EQ(r->nodes[2].parent, 0);
    EXPECT_EQ(r->nodes[3].parent, -1);
    EXPECT_EQ(r->nodes[2].mesh, 0);
    const Node& na = r->nodes[0];
    EXPECT_FALSE(na.has_matrix);
    EXPECT_EQ(na.trs.translation, (Vec3d{1, 2, 3}));
    EXPECT_NEAR(na.trs.rotation.z, std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(na.trs.rotation.w, std::sqrt(0.5), 1e-12);
    EXPECT_EQ(na.trs.scale, (Vec3d{2, 2, 2}));
    EXPECT_NEAR(na.matrix.m[0][1], -2, 1e-12);  // 90 degrees about z, scaled by 2
    EXPECT_NEAR(na.matrix.m[1][0], 2, 1e-12);
    EXPECT_EQ(na.matrix.m[0][3], 1);
    EXPECT_EQ(na.matrix.m[2][3], 3);
    const Node& nb = r->nodes[1];
    EXPECT_TRUE(nb.has_matrix);
    EXPECT_EQ(nb.matrix.m[1][1], 2);
    EXPECT_EQ(nb.matrix.m[2][2], 3);
    EXPECT_EQ(nb.matrix.m[0][3], 4);
    EXPECT_EQ(nb.matrix.m[1][3], 5);
    EXPECT_EQ(nb.matrix.m[2][3], 6);
    EXPECT_EQ(nb.matrix.m[3][3], 1);
  }
  // The second scene, and no scene at all (every parentless node is a root).
  tinygltf::Scene second;
  second.nodes = {1};
  m.scenes.push_back(second);
  ImportOptions o;
  o.scene = 1;
  auto r = round_trip(m, false, o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->nodes.size(), 1u);
  EXPECT_EQ(r->nodes[0].name, "unused");
  o.scene = 2;
  EXPECT_NE(error_of(m, o).find("scene 2 does not exist"), std::string::npos);
}

TEST(GltfImport, MaterialsMapOntoGl) {
  tinygltf::Model m = triangle();
  tinygltf::Material plastic, metal, glass;
  plastic.name = "plastic";
  plastic.pbrMetallicRoughness.baseColorFactor = {0.5, 0.25, 1, 1};
  plastic.pbrMetallicRoughness.metallicFactor = 0;
  plastic.pbrMetallicRoughness.roughnessFactor = 0.5;
  plastic.emissiveFactor = {0.1, 0.2, 0.3};
  metal.name = "metal";
  metal.pbrMetallicRoughness.baseColorFactor = {1, 0.5, 0, 1};
  metal.pbrMetallicRoughness.metallicFactor = 1;
  metal.pbrMetallicRoughness.roughnessFactor = 0.1;
  metal.doubleSided = true;
  metal.pbrMetallicRoughness.baseColorTexture.index = 0;
  glass.name = "glass";
  glass.pbrMetallicRoughness.baseColorFactor = {1, 1, 1, 0.25};
  glass.pbrMetallicRoughness.roughnessFactor = 1;
  glass.alphaMode = "BLEND";
  tinygltf::Value::Object ior;
  ior["ior"] = tinygltf::Value(1.5);
  glass.extensions["KHR_materials_ior"] = tinygltf::Value(ior);
  m.materials = {plastic, metal, glass};
  m.meshes[0].primitives[0].material = 2;
  m.extensionsUsed = {"KHR_materials_ior"};
  for (bool binary : {false, true}) {
    auto r = round_trip(m, binary);
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->materials.size(), 3u);
    EXPECT_EQ(r->meshes[0].primitives[0].material, 2);
    const Material& p = r->materials[0];
    EXPECT_EQ(p.name, "plastic");
    EXPECT_FLOAT_EQ(p.gl.diffuse.r, 0.5f);
    EXPECT_FLOAT_EQ(p.gl.diffuse.g, 0.25f);
    EXPECT_FLOAT_EQ(p.gl.diffuse.b, 1);
    EXPECT_FLOAT_EQ(p.gl.ambient.g, 0.25f);
    EXPECT_FLOAT_EQ(p.gl.specular.r, 0.04f);
    EXPECT_FLOAT_EQ(p.gl.specular.b, 0.04f);
    EXPECT_FLOAT_EQ(p.gl.emission.r, 0.1f);
    EXPECT_FLOAT_EQ(p.gl.emission.b, 0.3f);
    EXPECT_NEAR(p.gl.shininess, 30, 1e-9);  // alpha = 0.25: 2 / 0.0625 - 2
    EXPECT_FALSE(p.double_sided);
    EXPECT_FALSE(p.blend);
    const Material& mt = r->materials[1];
    EXPECT_FLOAT_EQ(mt.gl.diffuse.r, 0);
    EXPECT_FLOAT_EQ(mt.gl.specular.r, 1);
    EXPECT_FLOAT_EQ(mt.gl.specular.g, 0.5f);
    EXPECT_FLOAT_EQ(mt.gl.specular.b, 0);
    EXPECT_EQ(mt.gl.shininess, 128);
    EXPECT_TRUE(mt.double_sided);
    const Material& g = r->materials[2];
    EXPECT_TRUE(g.blend);
    EXPECT_FLOAT_EQ(g.gl.diffuse.a, 0.25f);
    EXPECT_EQ(g.gl.shininess, 0);
    bool texture_warning = false, extension_warning = false;
    for (const auto& w : r->warnings) {
      texture_warning |= w.find("textures") != std::string::npos;
      extension_warning |= w.find("KHR_materials_ior") != std::string::npos;
    }
    EXPECT_TRUE(texture_warning);
    EXPECT_TRUE(extension_warning);
  }
}

TEST(GltfImport, SkinnedCylinderRoundTrips) {
  for (bool binary : {false, true}) {
    auto r = round_trip(make_skinned_cylinder(), binary);
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->nodes.size(), 3u);
    EXPECT_EQ(r->nodes[0].name, "cylinder");
    EXPECT_EQ(r->nodes[1].name, "upper");
    EXPECT_EQ(r->nodes[2].name, "lower");
    EXPECT_EQ(r->nodes[2].parent, 1);
    EXPECT_EQ(r->nodes[2].trs.translation, (Vec3d{0, 1, 0}));
    EXPECT_EQ(r->nodes[0].skin, 0);
    ASSERT_EQ(r->skins.size(), 1u);
    const Skin& skin = r->skins[0];
    EXPECT_EQ(skin.name, "arm");
    EXPECT_EQ(skin.joints, (std::vector<int>{1, 2}));
    EXPECT_EQ(skin.skeleton.parents, (std::vector<int>{-1, 0}));
    ASSERT_EQ(skin.skeleton.inverse_bind.size(), 2u);
    EXPECT_EQ(skin.skeleton.inverse_bind[0], Mat4::identity());
    Mat4 down = Mat4::identity();
    down.m[1][3] = -1;
    EXPECT_EQ(skin.skeleton.inverse_bind[1], down);
    const Primitive& p = r->meshes[0].primitives[0];
    ASSERT_TRUE(p.skinned);
    const std::size_t n = std::size_t(kCylinderSides * kCylinderRings);
    ASSERT_EQ(p.mesh.vertex_count(), n);
    EXPECT_EQ(p.mesh.triangle_count(), std::size_t(2 * kCylinderSides * (kCylinderRings - 1)));
    ASSERT_EQ(p.weights.weights.size(), n);
    for (std::size_t v = 0; v < n; ++v) {
      const double y = p.mesh.positions[3 * v + 1];
      EXPECT_EQ(p.weights.joints[v][0], 0);
      EXPECT_EQ(p.weights.joints[v][1], 1);
      EXPECT_NEAR(p.weights.weights[v][1], cylinder_lower_weight(y), 1e-6);
      EXPECT_NEAR(p.weights.weights[v][0] + p.weights.weights[v][1], 1, 1e-6);
      const double r2 = double(p.mesh.positions[3 * v]) * p.mesh.positions[3 * v] +
                        double(p.mesh.positions[3 * v + 2]) * p.mesh.positions[3 * v + 2];
      EXPECT_NEAR(std::sqrt(r2), kCylinderRadius, 1e-6);
    }
    EXPECT_EQ(r->materials[0].name, "clay");
    ASSERT_EQ(r->animations.size(), 1u);
    const anim::Clip& clip = r->animations[0];
    EXPECT_EQ(clip.name, "bend");
    EXPECT_EQ(clip.duration, 4);
    EXPECT_EQ(clip.loop, anim::Loop::once);
    ASSERT_EQ(clip.tracks.size(), 1u);
    const anim::Track& t = clip.tracks[0];
    EXPECT_EQ(t.node, 2);
    EXPECT_EQ(t.path, anim::TrackPath::rotation);
    EXPECT_EQ(t.interpolation, anim::Interpolation::linear);
    ASSERT_EQ(t.keys.size(), 3u);
    EXPECT_EQ(t.keys[1].time, 2);
    EXPECT_NEAR(t.keys[1].value[2], std::sqrt(0.5), 1e-7);
    EXPECT_NEAR(t.keys[1].value[3], std::sqrt(0.5), 1e-7);
    const anim::Quat mid = anim::sample_rotation(t, 1);  // 45 degrees
    EXPECT_NEAR(mid.z, std::sin(std::numbers::pi / 8), 1e-6);
  }
}

TEST(GltfImport, WeightsAreNormalisedOrRejected) {
  tinygltf::Model m = make_skinned_cylinder();
  // Scale every weight by 0.9.
  const int w = m.meshes[0].primitives[0].attributes["WEIGHTS_0"];
  const auto& view = m.bufferViews[std::size_t(m.accessors[std::size_t(w)].bufferView)];
  for (std::size_t k = 0; k < view.byteLength; k += 4) {
    float f;
    std::memcpy(&f, &m.buffers[0].data[view.byteOffset + k], 4);
    f *= 0.9f;
    std::memcpy(&m.buffers[0].data[view.byteOffset + k], &f, 4);
  }
  auto r = round_trip(m, false);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const auto& weights = r->meshes[0].primitives[0].weights.weights;
  for (const auto& v : weights)
    EXPECT_NEAR(v[0] + v[1] + v[2] + v[3], 1, 1e-6);
  ImportOptions o;
  o.weights = anim::WeightPolicy::reject;
  const std::string e = error_of(m, o);
  EXPECT_NE(e.find("meshes[0].primitives[0].attributes.WEIGHTS_0: vertex 0"), std::string::npos)
      << e;
}

tinygltf::Model animated() {
  tinygltf::Model m = triangle();
  tinygltf::Animation a;
  a.name = "moves";
  auto sampler = [&](std::vector<float> times, std::vector<float> values, int type, int comps,
                     const char* interp) {
    tinygltf::AnimationSampler s;
    s.input = add_floats(m, times, TINYGLTF_TYPE_SCALAR, 1);
    s.output = add_floats(m, values, type, comps);
    s.interpolation = interp;
    a.samplers.push_back(s);
    return int(a.samplers.size()) - 1;
  };
  auto channel = [&](int s, const char* path) {
    tinygltf::AnimationChannel c;
    c.sampler = s;
    c.target_node = 0;
    c.target_path = path;
    a.channels.push_back(c);
  };
  channel(sampler({0, 1}, {1, 2, 3, 4, 5, 6}, TINYGLTF_TYPE_VEC3, 3, "STEP"), "translation");
  channel(sampler({0.5, 1.5, 2.5}, {1, 1, 1, 2, 2, 2, 3, 3, 3}, TINYGLTF_TYPE_VEC3, 3, "LINEAR"),
          "scale");
  // Cubic: per key in-tangent, value, out-tangent.
  channel(sampler({0, 3}, {0, 0, 0,     0, 0, 0, 0, 1, 0, 0, 0.5f, 0,   // key 0
                           0, 0, 0.25f, 0, 0, 0, 1, 0, 0, 0, 0,    0},  // key 1
                  TINYGLTF_TYPE_VEC4, 4, "CUBICSPLINE"),
          "rotation");
  m.animations.push_back(a);
  return m;
}

TEST(GltfImport, AnimationsWithStepLinearAndCubicSamplers) {
  for (bool binary : {false, true}) {
    auto r = round_trip(animated(), binary);
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->animations.size(), 1u);
    const anim::Clip& c = r->animations[0];
    EXPECT_EQ(c.name, "moves");
    EXPECT_EQ(c.duration, 3);
    ASSERT_EQ(c.tracks.size(), 3u);
    const anim::Track& t = c.tracks[0];
    EXPECT_EQ(t.path, anim::TrackPath::translation);
    EXPECT_EQ(t.interpolation, anim::Interpolation::step);
    EXPECT_EQ(t.node, 0);
    ASSERT_EQ(t.keys.size(), 2u);
    EXPECT_EQ(t.keys[1].time, 1);
    EXPECT_EQ(t.keys[1].value, (std::array<double, 4>{4, 5, 6, 0}));
    const anim::Track& s = c.tracks[1];
    EXPECT_EQ(s.path, anim::TrackPath::scale);
    EXPECT_EQ(s.interpolation, anim::Interpolation::linear);
    EXPECT_EQ(s.keys[0].time, 0.5);
    EXPECT_EQ(s.keys[2].value, (std::array<double, 4>{3, 3, 3, 0}));
    const anim::Track& q = c.tracks[2];
    EXPECT_EQ(q.path, anim::TrackPath::rotation);
    EXPECT_EQ(q.interpolation, anim::Interpolation::cubic);
    ASSERT_EQ(q.keys.size(), 2u);
    EXPECT_EQ(q.keys[0].in_tangent, (std::array<double, 4>{0, 0, 0, 0}));
    EXPECT_EQ(q.keys[0].value, (std::array<double, 4>{0, 0, 0, 1}));
    EXPECT_EQ(q.keys[0].out_tangent, (std::array<double, 4>{0, 0, 0.5, 0}));
    EXPECT_EQ(q.keys[1].in_tangent, (std::array<double, 4>{0, 0, 0.25, 0}));
    EXPECT_EQ(q.keys[1].value, (std::array<double, 4>{0, 0, 1, 0}));
    EXPECT_EQ(q.keys[1].time, 3);
  }
}

TEST(GltfImport, HandWrittenStripsAndFans) {
  auto strip = import_file(RASTRUM_GLTF_TEST_DATA "/strip.gltf");
  ASSERT_TRUE(strip.ok()) << strip.error().message;
  // glTF/GL strips: triangle 0 is (0 1 2), triangle 1 (1 3 2), both counter-clockwise.
  EXPECT_EQ(strip->meshes[0].primitives[0].mesh.indices.size(), 6u);  // flat: 2 x 3 corners
  const auto& sp = strip->meshes[0].primitives[0].mesh;
  for (std::size_t v = 0; v < sp.vertex_count(); ++v)
    EXPECT_EQ(sp.normals[3 * v + 2], 1.0f);
  EXPECT_EQ(sp.positions[3 * 3], 1.0f);  // corner 3 is vertex 1 (1, 0, 0)
  EXPECT_EQ(sp.positions[3 * 4], 1.0f);  // corner 4 is vertex 3 (1, 1, 0)
  EXPECT_EQ(sp.positions[3 * 4 + 1], 1.0f);
  auto fan = import_file(RASTRUM_GLTF_TEST_DATA "/fan.gltf");
  ASSERT_TRUE(fan.ok()) << fan.error().message;
  const auto& fp = fan->meshes[0].primitives[0].mesh;
  EXPECT_EQ(fp.triangle_count(), 3u);
  for (std::size_t v = 0; v < fp.vertex_count(); ++v)
    EXPECT_EQ(fp.normals[3 * v + 2], 1.0f);
  for (std::size_t t = 0; t < 3; ++t) {
    EXPECT_EQ(fp.positions[9 * t], 0.0f);  // every triangle starts at the centre
    EXPECT_EQ(fp.positions[9 * t + 1], 0.0f);
  }
}

TEST(GltfImport, TexturesAreNotImportedButWarnedAbout) {
  // An external image (not even looked for) and an embedded one (not decoded).
  auto r = import_file(RASTRUM_GLTF_TEST_DATA "/textured.gltf");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->materials.size(), 1u);
  EXPECT_EQ(r->meshes[0].primitives[0].material, 0);
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_EQ(r->warnings[0], "textures and images are not imported");
}

TEST(GltfImport, ExternalBuffersOnlyInsideTheFolder) {
  auto ok = import_file(RASTRUM_GLTF_TEST_DATA "/external.gltf");
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->meshes[0].primitives[0].mesh.positions[3], 1.0f);
  for (const char* f : {"/escape.gltf", "/absolute.gltf"}) {
    auto r = import_file(std::string(RASTRUM_GLTF_TEST_DATA) + f);
    ASSERT_FALSE(r.ok()) << f;
    EXPECT_NE(r.error().message.find("inside the file's folder"), std::string::npos)
        << r.error().message;
  }
  const std::string text = read_text(RASTRUM_GLTF_TEST_DATA "/external.gltf");
  auto mem = import_memory(as_bytes(text), "", "external.gltf");
  ASSERT_FALSE(mem.ok());
  EXPECT_NE(mem.error().message.find("external.gltf: "), std::string::npos);
  EXPECT_NE(mem.error().message.find("not read when importing from memory"), std::string::npos)
      << mem.error().message;
  auto dir = import_memory(as_bytes(text), RASTRUM_GLTF_TEST_DATA, "external.gltf");
  EXPECT_TRUE(dir.ok());
  auto missing = import_file(RASTRUM_GLTF_TEST_DATA "/no-such-file.gltf");
  EXPECT_FALSE(missing.ok());
}

TEST(GltfImport, TheCommittedSkinnedCylinderIsWhatTheProgramMakes) {
  const std::string committed =
      read_text(RASTRUM_SOURCE_DIR "/examples/scenes/skinned_cylinder.gltf");
  EXPECT_EQ(committed, write_model(make_skinned_cylinder(), false));
  EXPECT_LT(committed.size(), 50000u);
  auto r = import_file(RASTRUM_SOURCE_DIR "/examples/scenes/skinned_cylinder.gltf");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->skins.size(), 1u);
  EXPECT_EQ(r->skins[0].joints.size(), 2u);
  ASSERT_EQ(r->animations.size(), 1u);
  EXPECT_EQ(r->animations[0].name, "bend");
}

TEST(GltfImport, TheFuzzSeedsImport) {
  int files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(RASTRUM_SOURCE_DIR "/tests/fuzz/corpus-gltf")) {
    const std::string text = read_text(entry.path().string());
    auto r = import_memory(as_bytes(text), "", entry.path().filename().string());
    EXPECT_TRUE(r.ok()) << r.error().message;
    ++files;
  }
  EXPECT_GE(files, 4);
  auto r = import_file(RASTRUM_SOURCE_DIR "/tests/fuzz/corpus-gltf/skinned.glb");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->nodes.size(), 3u);                 // "fixed" is outside the scene
  EXPECT_EQ(r->meshes[0].primitives.size(), 2u);  // the LINES primitive is skipped
  ASSERT_EQ(r->animations.size(), 1u);
  EXPECT_EQ(r->animations[0].tracks.size(), 3u);
  EXPECT_EQ(r->animations[0].tracks[0].interpolation, anim::Interpolation::cubic);
  EXPECT_TRUE(r->materials[0].blend);
}

// Each malformed model fails with a message naming the file and the place.
void expect_error(const tinygltf::Model& m, const std::string& part) {
  const std::string e = error_of(m);
  EXPECT_EQ(e.rfind("t.gltf: ", 0), 0u) << e;
  EXPECT_NE(e.find(part), std::string::npos) << "message: " << e << "\nexpected: " << part;
}

TEST(GltfImportErrors, Accessors) {
  {
    tinygltf::Model m = triangle();
    m.accessors[0].byteOffset = 4;
    expect_error(m,
                 "meshes[0].primitives[0].attributes.POSITION: accessor 0 reads past the "
                 "end of buffer view 0");
  }
  {
    tinygltf::Model m = triangle();
    m.accessors[0].count = 4;
    expect_error(m, "accessor 0 reads past the end of buffer view 0");
  }
  {
    tinygltf::Model m = triangle();
    m.bufferViews[0].byteStride = 8;
    expect_error(m, "buffer view 0's byte stride 8 is less than accessor 0's element size 12");
  }
  {
    tinygltf::Model m = triangle();
    m.bufferViews[1].byteOffset = m.buffers[0].data.size() - 4;
    expect_error(m, "buffer view 1 reads past the end of buffer 0");
  }
  {
    tinygltf::Model m = triangle();
    m.accessors[0].componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    expect_error(m, "attributes.POSITION: accessor 0 has components of type UNSIGNED_SHORT");
  }
  {
    tinygltf::Model m = triangle();
    m.accessors[0].type = TINYGLTF_TYPE_VEC2;
    expect_error(m, "attributes.POSITION: accessor 0 is VEC2");
  }
  {
    tinygltf::Model m = triangle();
    m.meshes[0].primitives[0].attributes["NORMAL"] = 2;  // the texture coordinates
    expect_error(m, "attributes.NORMAL: accessor 2 is VEC2");
  }
  {
    tinygltf::Model m = triangle();
    m.meshes[0].primitives[0].attributes["TEXCOORD_0"] =
        add_floats(m, {0, 0}, TINYGLTF_TYPE_VEC2, 2);
    expect_error(m, "attributes.TEXCOORD_0: accessor 5 has 1 elements, but POSITION has 3");
  }
  {
    tinygltf::Model m = triangle();
    m.meshes[0].primitives[0].attributes.erase("POSITION");
    expect_error(m, "meshes[0].primitives[0]: the POSITION attribute is missing");
  }
  {
    tinygltf::Model m = triangle();
    m.meshes[0].primitives[0].attributes["COLOR_0"] = 9;
    expect_error(m, "attributes.COLOR_0: accessor 9 does not exist");
  }
  {
    tinygltf::Model m = triangle();
    m.accessors[4].componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    expect_error(m, "meshes[0].primitives[0].indices: accessor 4 has components of type FLOAT");
  }
  {
    tinygltf::Model m = triangle();
    m.buffers[0].data[m.bufferViews[4].byteOffset] = 3;  // index 0 becomes 3
    expect_error(m, "meshes[0].primitives[0].indices: index 0 is 3, beyond the 3 vertices");
  }
  {
    tinygltf::Model m = triangle();
    float nan = std::nanf("");
    std::memcpy(&m.buffers[0].data[4], &nan, 4);
    expect_error(m, "attributes.POSITION: accessor 0 element 0 is not a finite number");
  }
  {
    tinygltf::Model m = triangle();
    m.meshes[0].primitives[0].material = 3;
    expect_error(m, "meshes[0].primitives[0]: material 3 does not exist");
  }
  {
    tinygltf::Model m = triangle();
    m.accessors[4].count = 2;
    expect_error(m, "2 vertices for TRIANGLES, not a multiple of 3");
  }
}

TEST(GltfImportErrors, SparseAccessorsAreRefused) {
  const std::string text = R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],
    "nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
    "buffers":[{"byteLength":12,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAA"}],
    "bufferViews":[{"buffer":0,"byteLength":12}],
    "accessors":[{"componentType":5126,"count":3,"type":"VEC3",
      "sparse":{"count":1,"indices":{"bufferView":0,"componentType":5125},
                "values":{"bufferView":0}}}]})";
  auto r = import_memory(as_bytes(text), "", "sparse.gltf");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("sparse.gltf: meshes[0].primitives[0].attributes.POSITION: "
                                   "accessor 0 is sparse"),
            std::string::npos)
      << r.error().message;
}

TEST(GltfImportErrors, Nodes) {
  {
    tinygltf::Model m = triangle();
    m.nodes[0].children = {5};
    expect_error(m, "nodes[0]: child 5 does not exist");
  }
  {
    tinygltf::Model m = triangle();
    m.nodes.emplace_back();
    m.nodes[1].name = "twice";
    m.nodes[0].children = {1};
    m.scenes[0].nodes = {0, 1};
    expect_error(m, "nodes[1]: is reached twice from scenes[0] (the nodes must form trees)");
  }
  {
    tinygltf::Model m = triangle();
    m.nodes.emplace_back();
    m.nodes[0].children = {1};
    m.nodes[1].children = {0};
    expect_error(m, "nodes[0]: is reached twice");
  }
  {
    tinygltf::Model m = triangle();
    m.scenes[0].nodes = {7};
    expect_error(m, "scenes[0]: node 7 does not exist");
  }
  {
    tinygltf::Model m = triangle();
    m.nodes[0].mesh = 2;
    expect_error(m, "nodes[0]: mesh 2 does not exist");
  }
  {
    tinygltf::Model m = triangle();
    m.nodes[0].matrix = {1, 0, 0};
    expect_error(m, "nodes[0]: matrix must have 16 numbers");
  }
  {
    tinygltf::Model m = triangle();
    m.nodes[0].rotation = {0, 0, 0, 0};
    expect_error(m, "nodes[0]: rotation is the zero quaternion");
  }
  {
    // A long chain is walked without recursion.
    tinygltf::Model m = triangle();
    for (int i = 1; i < 20000; ++i) {
      tinygltf::Node n;
      n.name = std::to_string(i);
      m.nodes.push_back(n);
      m.nodes[std::size_t(i - 1)].children = {i};
    }
    auto r = round_trip(m, true);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->nodes.size(), 20000u);
    EXPECT_EQ(r->nodes.back().parent, 19998);
  }
}

TEST(GltfImportErrors, Skins) {
  {
    tinygltf::Model m = make_skinned_cylinder();
    m.skins[0].joints = {1, 9};
    expect_error(m, "skins[0]: joint 1 names node 9, which does not exist");
  }
  {
    tinygltf::Model m = make_skinned_cylinder();
    m.nodes.emplace_back();
    m.nodes.back().name = "outside";
    m.skins[0].joints = {1, 3};
    expect_error(m, "skins[0]: joint 1 (nodes[3]) is not in the imported scene");
  }
  {
    tinygltf::Model m = make_skinned_cylinder();
    m.skins[0].joints = {2, 1};
    expect_error(m, "skins[0]: joint 0's parent joint 1 comes after it");
  }
  {
    tinygltf::Model m = make_skinned_cylinder();
    m.accessors[std::size_t(m.skins[0].inverseBindMatrices)].count = 1;
    expect_error(m, "skins[0].inverseBindMatrices: accessor 5 has 1 matrices for 2 joints");
  }
  {
    tinygltf::Model m = make_skinned_cylinder();
    m.skins[0].joints = {1};
    expect_error(m, "meshes[0].primitives[0].attributes.JOINTS_0: vertex ");
  }
  {
    tinygltf::Model m = make_skinned_cylinder();
    m.meshes[0].primitives[0].attributes.erase("WEIGHTS_0");
    expect_error(m, "meshes[0].primitives[0]: JOINTS_0 and WEIGHTS_0 must come together");
  }
}

TEST(GltfImportErrors, Animations) {
  {
    tinygltf::Model m = animated();
    m.animations[0].channels[1].sampler = 7;
    expect_error(m, "animations[0].channels[1]: sampler 7 does not exist");
  }
  {
    tinygltf::Model m = animated();
    m.animations[0].channels[0].target_path = "colour";
    expect_error(m, "animations[0].channels[0]: unknown target path \"colour\"");
  }
  {
    tinygltf::Model m = animated();
    m.animations[0].channels[0].target_node = 4;
    expect_error(m, "animations[0].channels[0]: node 4 does not exist");
  }
  {
    tinygltf::Model m = animated();
    const int in = m.animations[0].samplers[1].input;
    const auto& v = m.bufferViews[std::size_t(m.accessors[std::size_t(in)].bufferView)];
    const float back = 0.25f;
    std::memcpy(&m.buffers[0].data[v.byteOffset + 4], &back, 4);
    expect_error(m, "animations[0].samplers[1].input: key 1's time does not increase");
  }
  {
    tinygltf::Model m = animated();
    m.animations[0].samplers[1].interpolation = "STEP";
    m.animations[0].samplers[0].interpolation = "CUBICSPLINE";
    expect_error(m, "animations[0].samplers[0]: output accessor ");
  }
  {
    tinygltf::Model m = animated();
    m.animations[0].samplers[2].interpolation = "LINEAR";
    expect_error(m, "has 6 elements for 2 keys");
  }
  {
    tinygltf::Model m = animated();
    m.animations[0].samplers[2].interpolation = "SMOOTH";
    expect_error(m, "animations[0].samplers[2]: unknown interpolation \"SMOOTH\"");
  }
  {
    tinygltf::Model m = animated();
    m.animations[0].channels[0].target_path = "weights";
    auto r = round_trip(m, false);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->animations[0].tracks.size(), 2u);
    ASSERT_FALSE(r->warnings.empty());
    EXPECT_NE(r->warnings[0].find("morph target weights"), std::string::npos);
  }
  {
    tinygltf::Model m = animated();
    m.nodes[0].matrix = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    expect_error(m, "animations[0].channels[0]: animates nodes[0], which has a matrix");
  }
}

TEST(GltfImportErrors, BrokenFiles) {
  auto fails = [](const std::string& bytes, const std::string& part) {
    auto r = import_memory(as_bytes(bytes), "", "bad.glb");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message.rfind("bad.glb: ", 0), 0u) << r.error().message;
    EXPECT_NE(r.error().message.find(part), std::string::npos) << r.error().message;
  };
  fails("", "the file is empty");
  fails("this is not JSON", "");
  fails("{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [", "");
  fails(std::string(100, '[') + std::string(100, ']'), "nests deeper than 64");
  fails("glTF", "at least 20 bytes");
  const std::string glb = write_model(make_skinned_cylinder(), true);
  // Every truncation of the GLB is refused without a crash.
  for (std::size_t n = 1; n < glb.size(); n += 97)
    EXPECT_FALSE(import_memory(as_bytes(glb.substr(0, n)), "", "cut.glb").ok()) << n;
  fails(glb.substr(0, glb.size() - 4), "truncated");
  // Corrupted headers and chunk lengths.
  std::string bad = glb;
  bad[4] = 3;
  fails(bad, "GLB version 3");
  bad = glb;
  bad[12] = char(0xff), bad[13] = char(0xff), bad[14] = char(0xff);
  fails(bad, "JSON chunk's length");
  bad = glb;
  const std::uint32_t json_len =
      std::uint32_t(std::uint8_t(glb[12])) | (std::uint32_t(std::uint8_t(glb[13])) << 8);
  bad[20 + json_len] = char(0xf0);
  bad[20 + json_len + 1] = char(0xff);
  fails(bad, "BIN chunk's length");
  // Flipping bytes anywhere gives a result or an error, never a crash.
  for (std::size_t k = 0; k < glb.size(); k += 13) {
    std::string flipped = glb;
    flipped[k] = char(flipped[k] ^ 0x5a);
    (void)import_memory(as_bytes(flipped), "", "flip.glb");
  }
}

TEST(GltfImportErrors, HugeCountsFailWithoutHugeAllocations) {
  {
    tinygltf::Model m = triangle();
    m.accessors[0].count = 1000000;
    expect_error(m, "accessor 0 reads past the end of buffer view 0");
  }
  {
    tinygltf::Model m = triangle();
    m.accessors[0].count = 4000000000u;
    expect_error(m, "meshes[0].primitives[0]: more than 12000000 vertices over all meshes");
  }
  {
    tinygltf::Model m = triangle();
    m.accessors[0].bufferView = -1;  // zeros, as glTF allows
    m.accessors[0].count = 4000000000u;
    expect_error(m, "vertices over all meshes, beyond the limit");
  }
  {
    // Two strips of 3 million (zero) vertices each: refused before anything is read.
    tinygltf::Model m = triangle();
    m.accessors[0].bufferView = -1;
    m.accessors[0].count = 3000000;
    tinygltf::Primitive strip;
    strip.mode = TINYGLTF_MODE_TRIANGLE_STRIP;
    strip.attributes["POSITION"] = 0;
    m.meshes[0].primitives = {strip, strip};
    expect_error(m, "meshes[0].primitives[1]: more than 4000000 triangles over all meshes");
  }
  {
    // Only the matrices the joints need are read.
    tinygltf::Model m = make_skinned_cylinder();
    m.accessors[5].bufferView = -1;
    m.accessors[5].count = 4000000000u;
    auto r = round_trip(m, false);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->skins[0].skeleton.inverse_bind[1].m[0][0], 0);
  }
  {
    tinygltf::Model m = animated();
    m.accessors[std::size_t(m.animations[0].samplers[0].input)].bufferView = -1;
    m.accessors[std::size_t(m.animations[0].samplers[0].input)].count = 5000000;
    expect_error(m, "keys over all animations, beyond the limit");
  }
  {
    const std::string text = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":4000000000,
      "uri":"data:application/octet-stream;base64,AAAA"}]})";
    EXPECT_FALSE(import_memory(as_bytes(text), "", "huge.gltf").ok());
  }
}

}  // namespace
