// Animation in the scene format: clips on nodes, skins with meshes of arrays, the time
// settings, and rendering at a time: poses against closed forms, frames against frames.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <variant>

#include "rastrum/anim/skinning.hpp"
#include "rastrum/render3d/transform3d.hpp"
#include "rastrum/scene/scene.hpp"

namespace rastrum::scene {
namespace {

std::string document(const std::string& shape, const std::string& extra = "") {
  return R"({"canvas": {"width": 64, "height": 48})" + extra + R"(, "shapes": [)" + shape + "]}";
}
std::string scene3d(const std::string& keys) {
  return R"({"type": "scene3d", )" + keys + "}";
}

std::string error_of(const std::string& keys, const std::string& extra = "") {
  auto scene = parse_scene(document(scene3d(keys), extra), "s.json");
  return scene ? "ok" : scene.error().message;
}

Scene parsed(const std::string& keys, const std::string& extra = "") {
  auto scene = parse_scene(document(scene3d(keys), extra), "s.json");
  EXPECT_TRUE(scene.ok()) << scene.error().message;
  return scene ? *scene : Scene{};
}

const Scene3dShape& shape_of(const Scene& scene) {
  return std::get<Scene3dShape>(scene.shapes.at(0));
}

// A node "arm" that turns about z from 0 to 90 degrees in one second, and a child "tip"
// one unit along its x axis.
const char* kTurningArm = R"(
  "nodes": [{"name": "arm", "transform": [{"translate": [1, 2, 3]}],
             "children": [{"name": "tip", "transform": [{"translate": [1, 0, 0]}],
                           "mesh": {"shape": "cube", "size": 0.2}}]}],
  "animations": [{"name": "turn", "channels": [
    {"node": "arm", "path": "rotation",
     "keys": [{"time": 0, "value": [0, 0, 0, 1]}, {"time": 1, "value": [90, 0, 0, 1]}]}]}])";

void expect_near(Point3d a, Point3d b, double tolerance = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

// The tip sits at (1, 2, 3) + (cos a, sin a, 0) with a = 90 t degrees: slerp turns at a
// constant angular speed, so the angle is linear in time.
TEST(SceneAnimation, LinearRotationMovesAtConstantAngularSpeed) {
  const Scene scene = parsed(kTurningArm);
  const Scene3dShape& shape = shape_of(scene);
  ASSERT_EQ(shape.clips.size(), 1u);
  EXPECT_EQ(shape.clips[0].duration, 1);
  for (int k = 0; k <= 100; ++k) {
    const double t = k / 100.0;
    const auto world = world_transforms(shape, t);
    const double a = std::numbers::pi / 2 * t;
    expect_near(world[1].apply(Point3d{0, 0, 0}), {1 + std::cos(a), 2 + std::sin(a), 3});
  }
  // Before its start a clip shows its first pose, after its end (loop "once") its last.
  expect_near(world_transforms(shape, -1)[1].apply(Point3d{0, 0, 0}), {2, 2, 3});
  expect_near(world_transforms(shape, 5)[1].apply(Point3d{0, 0, 0}), {1, 3, 3});
  // The rest pose is the pose without any clip.
  expect_near(world_transforms(shape)[1].apply(Point3d{0, 0, 0}), {2, 2, 3});
}

TEST(SceneAnimation, LoopModesStartAndSpeed) {
  auto tip_at = [](const std::string& clip_keys, double t) {
    const Scene scene = parsed(R"("nodes": [{"name": "n"}], "animations": [{)" + clip_keys +
                               R"(, "channels": [{"node": "n", "path": "translation", "keys": [
        {"time": 0, "value": [0, 0, 0]}, {"time": 2, "value": [4, 0, 0]}]}]}])");
    return world_transforms(shape_of(scene), t)[0].apply(Point3d{0, 0, 0}).x;
  };
  EXPECT_DOUBLE_EQ(tip_at(R"("loop": "once")", 3), 4);
  EXPECT_DOUBLE_EQ(tip_at(R"("loop": "repeat")", 3), 2);
  EXPECT_DOUBLE_EQ(tip_at(R"("loop": "ping_pong")", 3), 2);
  EXPECT_DOUBLE_EQ(tip_at(R"("loop": "ping_pong")", 3.5), 1);
  EXPECT_DOUBLE_EQ(tip_at(R"("loop": "repeat", "duration": 1)", 1.5), 1);
  EXPECT_DOUBLE_EQ(tip_at(R"("start": 1)", 1.5), 1);
  EXPECT_DOUBLE_EQ(tip_at(R"("start": 1)", 0.5), 0);
  EXPECT_DOUBLE_EQ(tip_at(R"("speed": 2)", 0.5), 2);
}

// Step keys hold, cubic keys pass through their values with the given tangents.
TEST(SceneAnimation, StepAndCubicKeys) {
  const Scene scene = parsed(R"("nodes": [{"name": "a"}, {"name": "b"}], "animations": [{
    "channels": [
      {"node": "a", "path": "scale", "interpolation": "step",
       "keys": [{"time": 0, "value": 1}, {"time": 1, "value": [2, 3, 4]}]},
      {"node": "b", "path": "translation", "interpolation": "cubic",
       "keys": [{"time": 0, "value": [0, 0, 0], "in_tangent": [0, 0, 0], "out_tangent": [3, 0, 0]},
                {"time": 1, "value": [1, 0, 0], "in_tangent": [-3, 0, 0],
                 "out_tangent": [0, 0, 0]}]}]}])");
  const Scene3dShape& shape = shape_of(scene);
  EXPECT_DOUBLE_EQ(world_transforms(shape, 0.99)[0].m[0][0], 1);
  EXPECT_DOUBLE_EQ(world_transforms(shape, 1.0)[1 - 1].m[1][1], 3);
  // Hermite with p0 = 0, m0 = 3, p1 = 1, m1 = -3 over d = 1: p(u) = -4u^3 + 3u^2 + 3u... by
  // the basis: h10 * 3 + h01 * 1 + h11 * (-3).
  for (double u : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const double h10 = u * u * u - 2 * u * u + u, h01 = -2 * u * u * u + 3 * u * u;
    const double h11 = u * u * u - u * u;
    const double expected = 3 * h10 + h01 - 3 * h11;
    EXPECT_NEAR(world_transforms(shape, u)[1].m[0][3], expected, 1e-12) << u;
  }
}

TEST(SceneAnimation, CubicKeysWithoutTangentsUseCatmullRom) {
  const Scene scene = parsed(R"("nodes": [{"name": "n"}], "animations": [{"channels": [
      {"node": "n", "path": "translation", "interpolation": "cubic",
       "keys": [{"time": 0, "value": [0, 0, 0]}, {"time": 1, "value": [1, 0, 0]},
                {"time": 2, "value": [4, 0, 0]}]}]}])");
  const anim::Track& track = shape_of(scene).clips[0].tracks[0];
  EXPECT_DOUBLE_EQ(track.keys[1].out_tangent[0], 2);  // (4 - 0) / (2 - 0)
  EXPECT_DOUBLE_EQ(track.keys[0].out_tangent[0], 1);  // one-sided
  EXPECT_DOUBLE_EQ(track.keys[2].in_tangent[0], 3);
}

TEST(SceneAnimation, QuaternionValues) {
  const Scene scene = parsed(R"("nodes": [{"name": "n"}], "animations": [{"channels": [
      {"node": "n", "path": "rotation", "interpolation": "step",
       "keys": [{"time": 0, "value": {"quaternion": [0, 0, 2, 0]}}]}]}])");
  // A half turn about y, given unnormalised: x -> -x.
  expect_near(world_transforms(shape_of(scene), 0)[0].apply(Point3d{1, 0, 0}), {-1, 0, 0});
}

TEST(SceneAnimation, Errors) {
  EXPECT_EQ(error_of(R"("nodes": [{"name": "arm"}], "animations": [{"channels": [
      {"node": "amr", "path": "rotation", "keys": [{"time": 0, "value": [0, 0, 0, 1]}]}]}])"),
            "s.json: shapes[0].animations[0].channels[0].node: no node is named \"amr\" (did you "
            "mean \"arm\"?)");
  EXPECT_EQ(error_of(R"("nodes": [{"name": "a"}, {"name": "a"}], "animations": [{"channels": [
      {"node": "a", "path": "scale", "keys": [{"time": 0, "value": 1}]}]}])"),
            "s.json: shapes[0].animations[0].channels[0].node: more than one node is named \"a\"");
  EXPECT_EQ(error_of(R"("nodes": [{"name": "a"}], "animations": [{"channels": [
      {"node": "a", "path": "scale", "keys": [{"time": 1, "value": 1}, {"time": 1, "value": 2}]}]}])"),
            "s.json: shapes[0].animations[0].channels[0].keys[1].time: key times must increase "
            "strictly");
  EXPECT_EQ(error_of(R"("nodes": [{"name": "a"}], "animations": [{"channels": [
      {"node": "a", "path": "spin", "keys": [{"time": 0, "value": 1}]}]}])"),
            "s.json: shapes[0].animations[0].channels[0].path: unknown channel path \"spin\" "
            "(expected \"translation\", \"rotation\", or \"scale\")");
  EXPECT_EQ(error_of(R"("nodes": [{"name": "a"}], "animations": [{"channels": [
      {"node": "a", "path": "rotation", "keys": [{"time": 0, "value": [10, 0, 0, 0]}]}]}])"),
            "s.json: shapes[0].animations[0].channels[0].keys[0].value: expected a nonzero "
            "rotation axis, got [0, 0, 0]");
  EXPECT_EQ(error_of(R"("nodes": [{"name": "a"}], "animations": [{"loop": "repeat",
      "channels": [{"node": "a", "path": "scale", "keys": [{"time": 0, "value": 1}]}]}])"),
            "s.json: shapes[0].animations[0]: a repeating animation needs a duration > 0");
  EXPECT_EQ(error_of(R"("nodes": [{"name": "a"}], "animations": [{"channels": [
      {"node": "a", "path": "scale", "interpolation": "cubic",
       "keys": [{"time": 0, "value": 1, "in_tangent": [0, 0, 0], "out_tangent": [0, 0, 0]},
                {"time": 1, "value": 2}]}]}])"),
            "s.json: shapes[0].animations[0].channels[0].keys[1]: either every key of a cubic "
            "channel gives tangents, or none does");
  EXPECT_EQ(error_of(R"("nodes": [{"name": "a"}], "animations": [{"channels": [
      {"node": "a", "path": "scale", "keys": [{"time": 0, "value": 1, "in_tangent": [0, 0, 0]}]}]}])"),
            "s.json: shapes[0].animations[0].channels[0].keys[0]: unknown key \"in_tangent\" "
            "(keys of a key: \"time\", \"value\")");
  EXPECT_EQ(error_of(R"("nodes": [{"name": "a"}])", R"(, "animation": {"fps": 0})"),
            "s.json: animation.fps: 0 is out of range (0, 1000]");
  EXPECT_EQ(error_of(R"("nodes": [{"name": "a"}], "skinning": "dual_quaternions")"),
            "s.json: shapes[0].skinning: unknown skinning method \"dual_quaternions\" (did you "
            "mean \"dual_quaternion\"?)");
}

TEST(SceneAnimation, DurationAndFrames) {
  Scene scene = parsed(kTurningArm);
  EXPECT_DOUBLE_EQ(scene_duration(scene), 1);
  EXPECT_EQ(frame_count(scene), 24);
  EXPECT_DOUBLE_EQ(frame_time(scene, 12), 0.5);
  scene = parsed(kTurningArm, R"(, "animation": {"fps": 10, "duration": 3})");
  EXPECT_DOUBLE_EQ(scene_duration(scene), 3);
  EXPECT_EQ(frame_count(scene), 30);
  scene = parsed(R"("nodes": [{"name": "still"}])");
  EXPECT_EQ(frame_count(scene), 1);
  // A ping-pong clip lasts a pass forth and back; start and speed shift and scale it.
  scene = parsed(R"("nodes": [{"name": "n"}], "animations": [{"loop": "ping_pong",
      "start": 1, "speed": 2, "channels": [{"node": "n", "path": "scale",
      "keys": [{"time": 0, "value": 1}, {"time": 3, "value": 2}]}]}])");
  EXPECT_DOUBLE_EQ(scene_duration(scene), 1 + 2 * 3 / 2.0);
}

// A strip of two quads along x, skinned to two joints: "root" at the origin and "bend"
// at x = 1. Vertices at x = 0 follow root, at x = 2 follow bend, and at x = 1 half each.
std::string skinned_strip(const std::string& skin_extra, const std::string& weights_at_one) {
  return R"("camera": {"projection": "orthographic", "left": -3, "right": 3, "bottom": -3,
               "top": 3, "eye": [0, 0, 5]},
     "lights": [],
     "nodes": [
       {"name": "root", "children": [{"name": "bend", "transform": [{"translate": [1, 0, 0]}]}]},
       {"name": "strip", "color": "#ffffff",
        "mesh": {"positions": [[0, -0.5, 0], [0, 0.5, 0], [1, -0.5, 0], [1, 0.5, 0],
                               [2, -0.5, 0], [2, 0.5, 0]],
                 "triangles": [[0, 2, 3], [0, 3, 1], [2, 4, 5], [2, 5, 3]],
                 "joints": [[0], [0], [0, 1], [0, 1], [1], [1]],
                 "weights": [[1], [1], )" +
         weights_at_one + R"(, [1], [1]]},
        "skin": {"joints": ["root", "bend"])" +
         skin_extra + R"(}}],
     "animations": [{"channels": [{"node": "bend", "path": "rotation",
       "keys": [{"time": 0, "value": [0, 0, 0, 1]}, {"time": 1, "value": [90, 0, 0, 1]}]}]}])";
}

TEST(SceneSkinning, ReadsSkinsAndDefaultsTheBindPoseToTheRestPose) {
  const Scene scene = parsed(skinned_strip("", "[0.5, 0.5], [0.5, 0.5]"));
  const Scene3dShape& shape = shape_of(scene);
  ASSERT_EQ(shape.skins.size(), 1u);
  const Skin3d& skin = shape.skins[0];
  ASSERT_EQ(skin.joints, (std::vector<int>{0, 1}));
  // The bend joint's rest world matrix is a translation by (1, 0, 0): its inverse undoes it.
  EXPECT_DOUBLE_EQ(skin.inverse_bind[1].m[0][3], -1);
  EXPECT_EQ(shape.nodes[2].skin, 0);

  // At t = 1 the bend joint has turned by 90 degrees about (1, 0, 0): the far vertex
  // (2, 0.5) goes to (0.5, 1); a half-and-half vertex (1, 0.5) goes, by linear blending, to
  // the mean of (1, 0.5) and its turned self (0.5, 0): (0.75, 0.25).
  const auto world = world_transforms(shape, 1.0);
  std::vector<Mat4> m;
  for (std::size_t j = 0; j < 2; ++j)
    m.push_back(world[std::size_t(skin.joints[j])] * skin.inverse_bind[j]);
  const auto& data = std::get<DataMesh>(*shape.nodes[2].mesh);
  render3d::Mesh out;
  ASSERT_TRUE(anim::skin_reference(*data.mesh, *data.weights, m, out).ok());
  EXPECT_NEAR(out.positions[5 * 3 + 0], 0.5, 1e-6);
  EXPECT_NEAR(out.positions[5 * 3 + 1], 1.0, 1e-6);
  EXPECT_NEAR(out.positions[3 * 3 + 0], 0.75, 1e-6);
  EXPECT_NEAR(out.positions[3 * 3 + 1], 0.25, 1e-6);
}

TEST(SceneSkinning, WeightPolicies) {
  // Weights 1 and 3 sum to 4: normalised to 0.25 and 0.75 by default, refused on request.
  const Scene scene = parsed(skinned_strip("", "[1, 3], [1, 3]"));
  const auto& data = std::get<DataMesh>(*shape_of(scene).nodes[2].mesh);
  EXPECT_FLOAT_EQ(data.weights->weights[2][0], 0.25f);
  EXPECT_FLOAT_EQ(data.weights->weights[2][1], 0.75f);
  const std::string refused = error_of(skinned_strip(R"(, "weights": "reject")", "[1, 3], [1, 3]"));
  EXPECT_NE(refused.find("s.json: shapes[0].nodes[1].mesh: "), std::string::npos) << refused;
  EXPECT_NE(refused.find("vertex 2: weights sum to 4"), std::string::npos) << refused;
}

TEST(SceneSkinning, Errors) {
  EXPECT_EQ(error_of(R"("nodes": [{"name": "j"}, {"mesh": {"shape": "cube"},
      "skin": {"joints": ["j"]}}])"),
            "s.json: shapes[0].nodes[1].skin: a skinned node needs a mesh of arrays with "
            "\"joints\" and \"weights\"");
  EXPECT_EQ(error_of(R"("nodes": [{"name": "j"}, {"mesh": {"positions": [[0, 0, 0]],
      "triangles": [], "joints": [[1]], "weights": [[1]]}, "skin": {"joints": ["j"]}}])")
                .substr(0, 35),
            "s.json: shapes[0].nodes[1].mesh: sk");
  EXPECT_EQ(
      error_of(R"("nodes": [{"mesh": {"positions": [[0, 0, 0]], "triangles": [[0, 0, 1]]}}])"),
      "s.json: shapes[0].nodes[0].mesh.triangles[0][2]: 1 is out of range (0..0)");
  EXPECT_EQ(error_of(R"("nodes": [{"mesh": {"positions": [[0, 0, 0]], "triangles": [],
      "joints": [[0]]}}])"),
            "s.json: shapes[0].nodes[0].mesh: a skinned mesh gives both \"joints\" and "
            "\"weights\"");
  EXPECT_EQ(error_of(R"("nodes": [{"mesh": {"positions": [[0, 0, 0]], "triangles": [],
      "joints": [[0, 1]], "weights": [[1]]}}])"),
            "s.json: shapes[0].nodes[0].mesh.weights[0]: expected 2 weights, one per joint of "
            "joints[0]");
  EXPECT_EQ(error_of(R"("nodes": [{"name": "j"}, {"mesh": {"positions": [[0, 0, 0]],
      "triangles": [], "joints": [[0]], "weights": [[1]]},
      "skin": {"joints": ["j"], "inverse_bind_matrices": []}}])"),
            "s.json: shapes[0].nodes[1].skin.inverse_bind_matrices: expected one matrix per joint "
            "(1)");
}

// The strip bends as the joint turns: at t = 0 it lies along x; at t = 1 its far end points
// up, so pixels above the bend are lit and pixels at its old far end are not.
TEST(SceneSkinning, RendersTheDeformedMesh) {
  for (const char* method : {"linear_blend", "dual_quaternion"}) {
    const Scene scene = parsed(skinned_strip(R"()", "[0.5, 0.5], [0.5, 0.5]") +
                               R"(, "skinning": ")" + method + "\"");
    RenderOptions at_rest, bent;
    bent.time = 1;
    auto a = render_scene(scene, at_rest);
    auto b = render_scene(scene, bent);
    ASSERT_TRUE(a.ok() && b.ok());
    // World (x, y) to pixel: the orthographic window [-3, 3] x [-3, 3] over 64 x 48 pixels.
    auto pixel = [](const Image& image, double x, double y) {
      return image.at(int((x + 3) / 6 * 64), int((y + 3) / 6 * 48));
    };
    const Rgba8 white{255, 255, 255, 255};
    EXPECT_EQ(pixel(*a, 1.8, 0), white) << method;
    EXPECT_FALSE(pixel(*a, 0.9, 0.8) == white) << method;
    EXPECT_FALSE(pixel(*b, 1.8, 0) == white) << method;
    EXPECT_EQ(pixel(*b, 1.0, 0.8), white) << method;
  }
}

// A glTF file's trees go under the node, its skins and animations into the shape.
TEST(SceneGltf, ImportsTheSkinnedCylinder) {
  const std::string source = std::string(RASTRUM_EXAMPLE_SCENES) + "/s.json";
  auto read = [&](const std::string& gltf) {
    return parse_scene(document(scene3d(R"("nodes": [{"name": "holder", "gltf": )" + gltf + "}]")),
                       source);
  };
  auto scene = read(R"({"file": "skinned_cylinder.gltf", "loop": "repeat"})");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const Scene3dShape& shape = shape_of(*scene);
  ASSERT_EQ(shape.skins.size(), 1u);
  EXPECT_EQ(shape.skins[0].joints.size(), 2u);
  ASSERT_EQ(shape.clips.size(), 1u);
  EXPECT_EQ(shape.clips[0].name, "bend");
  EXPECT_EQ(shape.clips[0].loop, anim::Loop::repeat);
  int skinned = 0;
  for (const Node3d& node : shape.nodes) {
    skinned += node.skin == 0;
    if (&node != &shape.nodes[0]) {
      EXPECT_GE(node.parent, 0);  // all under the holder
    }
  }
  EXPECT_EQ(skinned, 1);
  // The file's joints keep their names, so the shape's own animations can move them.
  EXPECT_EQ(error_of(R"("nodes": [{"gltf": "skinned_cylinder.gltf"}],
      "animations": [{"channels": [{"node": "lower", "path": "scale",
                                    "keys": [{"time": 0, "value": 2}]}]}])"),
            "s.json: shapes[0].nodes[0].gltf: skinned_cylinder.gltf: no such file");
  auto named = parse_scene(document(scene3d(R"("nodes": [{"gltf": "skinned_cylinder.gltf"}],
      "animations": [{"channels": [{"node": "lower", "path": "scale",
                                    "keys": [{"time": 0, "value": 2}]}]}])")),
                           source);
  ASSERT_TRUE(named.ok()) << named.error().message;
  EXPECT_EQ(shape_of(*named).clips.size(), 2u);

  auto none = read(R"({"file": "skinned_cylinder.gltf", "animations": false})");
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(shape_of(*none).clips.empty());
  auto unknown = read(R"({"file": "skinned_cylinder.gltf", "animations": ["wave"]})");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().message.substr(unknown.error().message.find("shapes")),
            "shapes[0].nodes[0].gltf.animations[0]: the file has no animation named \"wave\"");
  // Frames of the imported animation differ; its rest pose is frame 0.
  RenderOptions later;
  later.time = 1;
  auto a = render_scene(*scene), b = render_scene(*scene, later);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_FALSE(*a == *b);
}

// Frame k of a range is the frame rendered alone: each frame depends on its time only.
TEST(SceneAnimation, FramesAreIndependent) {
  std::ifstream in(std::string(RASTRUM_EXAMPLE_SCENES) + "/robot_arm.json", std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  auto scene = parse_scene(text, "robot_arm.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(frame_count(*scene), 120);
  std::vector<Image> range;
  for (int k = 30; k < 33; ++k) {
    RenderOptions options;
    options.time = frame_time(*scene, k);
    options.threads = 1 + k % 3;
    auto image = render_scene(*scene, options);
    ASSERT_TRUE(image.ok());
    range.push_back(std::move(*image));
  }
  RenderOptions alone;
  alone.time = frame_time(*scene, 31);
  auto image = render_scene(*scene, alone);
  ASSERT_TRUE(image.ok());
  EXPECT_TRUE(*image == range[1]);
  EXPECT_FALSE(range[0] == range[2]);  // and the arm does move
  // Frame 0 is the still picture: the rest pose.
  RenderOptions still;
  auto first = render_scene(*scene, still);
  Scene without = *scene;
  std::get<Scene3dShape>(without.shapes[0]).clips.clear();
  auto rest = render_scene(without, still);
  ASSERT_TRUE(first.ok() && rest.ok());
  EXPECT_TRUE(*first == *rest);
}

}  // namespace
}  // namespace rastrum::scene
