// The "scene3d" shape: every key parsed and checked with errors naming their place, the
// node hierarchy composing transforms as products of GL matrices, lights moved into eye
// coordinates by the view matrix, and renderings checked against what the lighting,
// depth and culling rules predict.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "rastrum/render3d/mesh.hpp"
#include "rastrum/render3d/transform3d.hpp"
#include "rastrum/scene/scene.hpp"
#include "scene/scene3d_p.hpp"
#include "support/splitmix.hpp"

namespace rastrum::scene {
namespace {

std::string document(const std::string& shape, int width = 64, int height = 64) {
  return R"({"canvas": {"width": )" + std::to_string(width) + R"(, "height": )" +
         std::to_string(height) + R"(}, "shapes": [)" + shape + "]}";
}

// The message of the first error, or "ok".
std::string error_of(const std::string& shape) {
  auto scene = parse_scene(document(shape), "s.json");
  return scene ? "ok" : scene.error().message;
}

// The shape's keys after "type": "scene3d"; `keys` may be empty.
std::string scene3d(const std::string& keys) {
  return R"({"type": "scene3d")" + (keys.empty() ? "" : ", " + keys) + "}";
}

Scene3dShape parsed(const std::string& keys, const std::string& source = "s.json") {
  auto scene = parse_scene(document(scene3d(keys)), source);
  EXPECT_TRUE(scene.ok()) << scene.error().message;
  if (!scene) return {};
  return std::get<Scene3dShape>(scene->shapes.at(0));
}

TEST(Scene3dParse, Defaults) {
  const Scene3dShape s = parsed(R"("nodes": [])");
  EXPECT_TRUE(s.whole_canvas);
  EXPECT_EQ(s.camera, Camera3d{});
  EXPECT_EQ(s.camera.projection, Projection::perspective);
  EXPECT_EQ(s.camera.fovy_deg, 45);
  EXPECT_EQ(s.camera.near_plane, 0.1);
  EXPECT_EQ(s.camera.far_plane, 100);
  EXPECT_EQ(s.camera.eye, (Point3d{0, 0, 5}));
  EXPECT_FALSE(s.background.has_value());
  EXPECT_TRUE(s.depth_test);
  EXPECT_EQ(s.shading, render3d::ShadeModel::smooth);
  EXPECT_FALSE(s.cull);
  EXPECT_EQ(s.front_face, render3d::FrontFace::ccw);
  EXPECT_EQ(s.specular_model, render3d::SpecularModel::half_vector);
  EXPECT_EQ(s.light_model.ambient, (RgbaF{0.2f, 0.2f, 0.2f, 1}));
  EXPECT_FALSE(s.light_model.local_viewer || s.light_model.two_side ||
               s.light_model.separate_specular);
  // No "lights": one white headlight along the view direction.
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, LightType::directional);
  EXPECT_EQ(s.lights[0].direction, (Vec3d{0, 0, -5}));
  EXPECT_EQ(s.lights[0].diffuse, (RgbaF{1, 1, 1, 1}));
  EXPECT_EQ(s.lights[0].ambient, (RgbaF{0, 0, 0, 1}));
  EXPECT_TRUE(s.nodes.empty());
  // "lights": [] is darkness, not the headlight.
  EXPECT_TRUE(parsed(R"("lights": [], "nodes": [])").lights.empty());
}

TEST(Scene3dParse, EveryKey) {
  const Scene3dShape s = parsed(R"(
    "region": [4, 8, 60, 40],
    "camera": {"projection": "orthographic", "left": -2, "right": 2, "bottom": -1, "top": 1.5,
               "near": -3, "far": 7, "eye": [1, 2, 3], "center": [0, 1, 0], "up": [0, 0, 1]},
    "background": "#102030", "depth_test": false, "shading": "phong", "cull": "front",
    "front_face": "cw",
    "light_model": {"ambient": [51, 0, 0], "local_viewer": true, "two_side": true,
                    "separate_specular": true},
    "specular_model": "reflection_vector",
    "lights": [
      {"type": "directional", "direction": [0, -1, 0], "diffuse": "#808080"},
      {"type": "point", "position": [1, 2, 3], "ambient": [255, 0, 0],
       "specular": [0, 0, 255], "attenuation": [1, 0.5, 0.25]},
      {"type": "spot", "position": [0, 5, 0], "spot_direction": [0, -1, 0],
       "spot_exponent": 8, "spot_cutoff": 30}],
    "materials": {"gold": {"ambient": [64, 48, 16], "diffuse": "#d4af37",
                           "specular": [255, 255, 255, 128], "emission": "#010203",
                           "shininess": 64}},
    "nodes": [{"name": "base", "transform": [{"translate": [1, 2, 3]}],
               "mesh": {"shape": "cube", "size": 2}, "material": "gold",
               "children": [{"name": "arm", "mesh": {"shape": "sphere", "radius": 0.5,
                                                       "slices": 8, "stacks": 4},
                             "back_material": {"diffuse": "#ff0000"}}]},
              {"name": "label", "color": "#00ff0080",
               "mesh": {"shape": "torus", "inner_radius": 0.1, "outer_radius": 0.4,
                        "sides": 5, "rings": 7}}])");
  EXPECT_FALSE(s.whole_canvas);
  EXPECT_EQ(s.xmin, 4);
  EXPECT_EQ(s.ymin, 8);
  EXPECT_EQ(s.xmax, 60);
  EXPECT_EQ(s.ymax, 40);
  EXPECT_EQ(s.camera.projection, Projection::orthographic);
  EXPECT_EQ(s.camera.left, -2);
  EXPECT_EQ(s.camera.top, 1.5);
  EXPECT_EQ(s.camera.near_plane, -3);
  EXPECT_EQ(s.camera.far_plane, 7);
  EXPECT_EQ(s.camera.eye, (Point3d{1, 2, 3}));
  EXPECT_EQ(s.camera.center, (Point3d{0, 1, 0}));
  EXPECT_EQ(s.camera.up, (Vec3d{0, 0, 1}));
  EXPECT_EQ(s.background, (Rgba8{16, 32, 48, 255}));
  EXPECT_FALSE(s.depth_test);
  EXPECT_EQ(s.shading, render3d::ShadeModel::phong);
  EXPECT_TRUE(s.cull);
  EXPECT_EQ(s.cull_faces, render3d::Faces::front);
  EXPECT_EQ(s.front_face, render3d::FrontFace::cw);
  EXPECT_EQ(s.light_model.ambient, to_float(Rgba8{51, 0, 0, 255}));
  EXPECT_TRUE(s.light_model.local_viewer && s.light_model.two_side &&
              s.light_model.separate_specular);
  EXPECT_EQ(s.specular_model, render3d::SpecularModel::reflection_vector);
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[0].direction, (Vec3d{0, -1, 0}));
  EXPECT_EQ(s.lights[0].diffuse, to_float(Rgba8{128, 128, 128, 255}));
  EXPECT_EQ(s.lights[0].specular, (RgbaF{1, 1, 1, 1}));
  EXPECT_EQ(s.lights[1].type, LightType::point);
  EXPECT_EQ(s.lights[1].position, (Point3d{1, 2, 3}));
  EXPECT_EQ(s.lights[1].ambient, (RgbaF{1, 0, 0, 1}));
  EXPECT_EQ(s.lights[1].specular, (RgbaF{0, 0, 1, 1}));
  EXPECT_EQ(s.lights[1].linear_attenuation, 0.5);
  EXPECT_EQ(s.lights[1].quadratic_attenuation, 0.25);
  EXPECT_EQ(s.lights[2].type, LightType::spot);
  EXPECT_EQ(s.lights[2].spot_direction, (Vec3d{0, -1, 0}));
  EXPECT_EQ(s.lights[2].spot_exponent, 8);
  EXPECT_EQ(s.lights[2].spot_cutoff, 30);
  ASSERT_EQ(s.nodes.size(), 3u);
  const Node3d &base = s.nodes[0], &arm = s.nodes[1], &label = s.nodes[2];
  EXPECT_EQ(base.name, "base");
  EXPECT_EQ(base.parent, -1);
  EXPECT_EQ(base.place, "nodes[0]");
  EXPECT_EQ(base.transform, render3d::gl_translate(1, 2, 3));
  EXPECT_EQ(base.mesh, MeshSpec{CubeMesh{2}});
  EXPECT_TRUE(base.lit);
  EXPECT_EQ(base.front.diffuse, to_float(Rgba8{0xd4, 0xaf, 0x37, 255}));
  EXPECT_EQ(base.front.specular, to_float(Rgba8{255, 255, 255, 128}));
  EXPECT_EQ(base.front.emission, to_float(Rgba8{1, 2, 3, 255}));
  EXPECT_EQ(base.front.shininess, 64);
  EXPECT_EQ(base.back.diffuse, base.front.diffuse);
  // The child inherits the front material and overrides the back one.
  EXPECT_EQ(arm.parent, 0);
  EXPECT_EQ(arm.place, "nodes[0].children[0]");
  EXPECT_EQ(arm.mesh, (MeshSpec{SphereMesh{0.5, 8, 4}}));
  EXPECT_EQ(arm.front.diffuse, base.front.diffuse);
  EXPECT_EQ(arm.back.diffuse, (RgbaF{1, 0, 0, 1}));
  EXPECT_EQ(arm.back.ambient, (RgbaF{0.2f, 0.2f, 0.2f, 1}));
  EXPECT_EQ(label.parent, -1);
  EXPECT_FALSE(label.lit);
  EXPECT_EQ(label.color, (Rgba8{0, 255, 0, 128}));
  EXPECT_EQ(label.mesh, (MeshSpec{TorusMesh{0.1, 0.4, 5, 7}}));
}

TEST(Scene3dParse, Meshes) {
  auto mesh_of = [](const std::string& mesh) {
    const Scene3dShape s = parsed(R"("nodes": [{"mesh": )" + mesh + "}]");
    return s.nodes.empty() ? MeshSpec{} : *s.nodes[0].mesh;
  };
  EXPECT_EQ(mesh_of(R"({"shape": "sphere"})"), MeshSpec{SphereMesh{}});
  EXPECT_EQ(mesh_of(R"({"shape": "cube"})"), MeshSpec{CubeMesh{}});
  EXPECT_EQ(mesh_of(R"({"shape": "cylinder", "base_radius": 0, "top_radius": 2, "height": 3,
                        "slices": 5, "stacks": 2})"),
            (MeshSpec{CylinderMesh{0, 2, 3, 5, 2}}));
  EXPECT_EQ(mesh_of(R"({"shape": "cone", "base_radius": 2, "height": 3, "slices": 6})"),
            (MeshSpec{ConeMesh{2, 3, 6, 1}}));
  EXPECT_EQ(mesh_of(R"({"shape": "disk", "inner_radius": 0.5, "loops": 3})"),
            (MeshSpec{DiskMesh{0.5, 1, 32, 3}}));
  EXPECT_EQ(mesh_of(R"({"shape": "teapot", "size": 2, "grid": 4})"), (MeshSpec{TeapotMesh{2, 4}}));
  EXPECT_EQ(mesh_of(R"({"obj": "/abs/model.obj", "crease_angle": 45})"),
            (MeshSpec{ObjMesh{"/abs/model.obj", 45}}));
  EXPECT_EQ(mesh_of(R"({"obj": "model.obj"})"), (MeshSpec{ObjMesh{"model.obj", 30}}));
  // A node without a mesh is a joint.
  EXPECT_FALSE(parsed(R"("nodes": [{"name": "joint"}])").nodes.at(0).mesh.has_value());
}

TEST(Scene3dParse, ObjPathsAreRelativeToTheSceneFile) {
  auto path_of = [](const std::string& obj, const std::string& source) {
    const Scene3dShape s = parsed(R"("nodes": [{"mesh": {"obj": ")" + obj + R"("}}])", source);
    return std::get<ObjMesh>(*s.nodes.at(0).mesh).path;
  };
  const std::string in_folder = (std::filesystem::path("scenes") / "m.obj").string();
  EXPECT_EQ(path_of("m.obj", "scenes/a.json"), in_folder);
  EXPECT_EQ(path_of("m.obj", "a.json"), "m.obj");
  EXPECT_EQ(path_of("m.obj", "<stdin>"), "m.obj");
  EXPECT_EQ(path_of("/data/m.obj", "scenes/a.json"), "/data/m.obj");
  // Inside groups and clips too.
  auto scene =
      parse_scene(document(R"({"type": "group", "shapes": [{"type": "clip", "window": [0, 0, 9, 9],
                   "shapes": [)" +
                           scene3d(R"("nodes": [{"mesh": {"obj": "m.obj"}}])") + "]}]}"),
                  "scenes/a.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const auto& clip = std::get<ClipShape>(std::get<GroupShape>(scene->shapes[0]).shapes[0]);
  EXPECT_EQ(std::get<ObjMesh>(*std::get<Scene3dShape>(clip.shapes[0]).nodes[0].mesh).path,
            in_folder);
}

struct BadCase {
  const char* keys;
  const char* message;
};

TEST(Scene3dParse, ErrorsNameThePlace) {
  const BadCase cases[] = {
      {R"("nodes": [], "colour": 1)",
       R"(shapes[0]: unknown key "colour" (keys of a scene3d: "type", "region", "camera", )"
       R"("background", "depth_test", "shading", "cull", "front_face", "light_model", )"
       R"("specular_model", "lights", "materials", "nodes", "animations", "skinning"))"},
      {R"("node": [])", R"(shapes[0]: unknown key "node" (did you mean "nodes"?))"},
      {"", R"(shapes[0]: missing key "nodes")"},
      {R"("nodes": {})", R"(shapes[0].nodes: expected an array of nodes, got {})"},
      {R"("region": [0, 0, 10], "nodes": [])",
       R"(shapes[0].region: expected [xmin, ymin, xmax, ymax], got [0, 0, 10])"},
      {R"("region": [0, 0, 10, 0], "nodes": [])",
       R"(shapes[0].region: expected xmin < xmax and ymin < ymax, got [0, 0, 10, 0])"},
      {R"("region": [0, 0, 10.5, 9], "nodes": [])",
       R"(shapes[0].region[2]: expected an integer, got 10.5)"},
      {R"("region": [0, 0, 99999, 9], "nodes": [])",
       R"(shapes[0].region[2]: 99999 is out of range (-16384..32768))"},
      {R"("camera": 5, "nodes": [])", R"(shapes[0].camera: expected a camera object, got 5)"},
      {R"("camera": {"projection": "fisheye"}, "nodes": [])",
       R"(shapes[0].camera.projection: unknown projection "fisheye" (expected )"
       R"("perspective" or "orthographic"))"},
      {R"("camera": {"left": -1}, "nodes": [])",
       R"(shapes[0].camera: unknown key "left" (keys of a perspective camera: "projection", )"
       R"("fovy", "near", "far", "eye", "center", "up"))"},
      {R"("camera": {"fovy": 180}, "nodes": [])",
       R"(shapes[0].camera.fovy: 180 is out of range (0, 180))"},
      {R"("camera": {"fovy": 0}, "nodes": [])",
       R"(shapes[0].camera.fovy: 0 is out of range (0, 180))"},
      {R"("camera": {"near": 0}, "nodes": [])",
       R"(shapes[0].camera.near: 0 is out of range (0, 1.0000000000000001e+300])"},
      {R"("camera": {"near": 5, "far": 2}, "nodes": [])",
       R"(shapes[0].camera.far: expected far > near for a perspective camera)"},
      {R"("camera": {"eye": [0, 0, 0]}, "nodes": [])",
       R"(shapes[0].camera: glu_look_at: eye and center coincide)"},
      {R"("camera": {"up": [0, 0, 0]}, "nodes": [])",
       R"(shapes[0].camera.up: expected a nonzero direction, got [0, 0, 0])"},
      {R"("camera": {"eye": [0, 1]}, "nodes": [])",
       R"(shapes[0].camera.eye: expected [x, y, z], got [0, 1])"},
      {R"("camera": {"projection": "orthographic", "left": -1, "right": 1, "bottom": -1},
          "nodes": [])",
       R"(shapes[0].camera: missing key "top")"},
      {R"("camera": {"projection": "orthographic", "left": 1, "right": 1, "bottom": -1,
          "top": 1}, "nodes": [])",
       R"(shapes[0].camera.right: expected right != left)"},
      {R"("camera": {"projection": "orthographic", "left": -1, "right": 1, "bottom": -1,
          "top": 1, "near": 2, "far": 2}, "nodes": [])",
       R"(shapes[0].camera.far: expected far != near)"},
      {R"("background": 3, "nodes": [])",
       R"(shapes[0].background: expected a colour or null, got 3)"},
      {R"("background": [256, 0, 0], "nodes": [])",
       R"(shapes[0].background[0]: 256 is out of range (0..255))"},
      {R"("depth_test": "yes", "nodes": [])",
       R"(shapes[0].depth_test: expected true or false, got "yes")"},
      {R"("shading": "gouraud", "nodes": [])",
       R"(shapes[0].shading: unknown shading "gouraud" (expected "flat", "smooth", or "phong"))"},
      {R"("shading": "smoth", "nodes": [])",
       R"(shapes[0].shading: unknown shading "smoth" (did you mean "smooth"?))"},
      {R"("cull": "both", "nodes": [])",
       R"(shapes[0].cull: unknown culling "both" (expected "none", "back", "front", or )"
       R"("front_and_back"))"},
      {R"("front_face": "ccw ", "nodes": [])",
       R"(shapes[0].front_face: unknown front face "ccw " (did you mean "ccw"?))"},
      {R"("light_model": {"ambient": "#12"}, "nodes": [])",
       R"(shapes[0].light_model.ambient: expected a colour "#rrggbb", "#rrggbbaa", [r, g, b] )"
       R"(or [r, g, b, a], got "#12")"},
      {R"("light_model": {"twoside": true}, "nodes": [])",
       R"(shapes[0].light_model: unknown key "twoside" (did you mean "two_side"?))"},
      {R"("specular_model": "blinn", "nodes": [])",
       R"(shapes[0].specular_model: unknown specular model "blinn" (expected "half_vector" )"
       R"(or "reflection_vector"))"},
      {R"("lights": {}, "nodes": [])", R"(shapes[0].lights: expected an array of lights, got {})"},
      {R"("lights": [{}, {}, {}, {}, {}, {}, {}, {}, {}], "nodes": [])",
       R"(shapes[0].lights: at most 8 lights, got 9)"},
      {R"("lights": [{"position": [0, 0, 1]}], "nodes": [])",
       R"(shapes[0].lights[0]: missing key "type")"},
      {R"("lights": [{"type": "area"}], "nodes": [])",
       R"(shapes[0].lights[0].type: unknown light type "area" (expected "directional", )"
       R"("point", or "spot"))"},
      {R"("lights": [{"type": "directional"}], "nodes": [])",
       R"(shapes[0].lights[0]: missing key "direction")"},
      {R"("lights": [{"type": "directional", "direction": [0, 0, 0]}], "nodes": [])",
       R"(shapes[0].lights[0].direction: expected a nonzero direction, got [0, 0, 0])"},
      {R"("lights": [{"type": "directional", "direction": [0, 0, 1], "position": [0, 0, 1]}],
          "nodes": [])",
       R"(shapes[0].lights[0]: unknown key "position" (keys of a directional light: "type", )"
       R"("direction", "ambient", "diffuse", "specular"))"},
      {R"("lights": [{"type": "point", "position": [0, 0, 1], "spot_cutoff": 10}],
          "nodes": [])",
       R"(shapes[0].lights[0]: unknown key "spot_cutoff" (keys of a point light: "type", )"
       R"("position", "ambient", "diffuse", "specular", "attenuation"))"},
      {R"("lights": [{"type": "point", "position": [0, 0, 1], "attenuation": [1, -1, 0]}],
          "nodes": [])",
       R"(shapes[0].lights[0].attenuation[1]: -1 is out of range [0, 1.0000000000000001e+300])"},
      {R"("lights": [{"type": "point", "position": [0, 0, 1], "attenuation": [0, 0, 0]}],
          "nodes": [])",
       R"(shapes[0].lights[0].attenuation: expected at least one nonzero coefficient, got )"
       R"([0, 0, 0])"},
      {R"("lights": [{"type": "point", "position": [0, 0, 1], "attenuation": [1, 0]}],
          "nodes": [])",
       R"(shapes[0].lights[0].attenuation: expected [constant, linear, quadratic], got [1, 0])"},
      {R"("lights": [{"type": "spot", "position": [0, 0, 1], "spot_direction": [0, 0, -1]}],
          "nodes": [])",
       R"(shapes[0].lights[0]: missing key "spot_cutoff")"},
      {R"("lights": [{"type": "spot", "position": [0, 0, 1], "spot_direction": [0, 0, -1],
          "spot_cutoff": 91}], "nodes": [])",
       R"(shapes[0].lights[0].spot_cutoff: 91 is out of range [0, 90])"},
      {R"("lights": [{"type": "spot", "position": [0, 0, 1], "spot_direction": [0, 0, -1],
          "spot_cutoff": 45, "spot_exponent": 129}], "nodes": [])",
       R"(shapes[0].lights[0].spot_exponent: 129 is out of range [0, 128])"},
      {R"("materials": [], "nodes": [])",
       R"(shapes[0].materials: expected an object of named materials, got [])"},
      {R"("materials": {"m": {"shininess": 200}}, "nodes": [])",
       R"(shapes[0].materials.m.shininess: 200 is out of range [0, 128])"},
      {R"("materials": {"m": {"diffuse": "red"}}, "nodes": [])",
       R"(shapes[0].materials.m.diffuse: expected a colour "#rrggbb", "#rrggbbaa", [r, g, b] )"
       R"(or [r, g, b, a], got "red")"},
      {R"("materials": {"m": {"specularity": 1}}, "nodes": [])",
       R"(shapes[0].materials.m: unknown key "specularity" (keys of a material: "ambient", )"
       R"("diffuse", "specular", "emission", "shininess"))"},
      {R"("materials": {"m": {"diffuze": "#ffffff"}}, "nodes": [])",
       R"(shapes[0].materials.m: unknown key "diffuze" (did you mean "diffuse"?))"},
      {R"("materials": {"": {}}, "nodes": [])",
       R"(shapes[0].materials: a material name must not be empty)"},
      {R"("nodes": [3])", R"(shapes[0].nodes[0]: expected a node object, got 3)"},
      {R"("nodes": [{"kids": []}])", R"(shapes[0].nodes[0]: unknown key "kids" (keys of a node: )"
                                     R"("name", "transform", "mesh", "material", "back_material", )"
                                     R"("color", "skin", "gltf", "children"))"},
      {R"("nodes": [{"name": 1}])", R"(shapes[0].nodes[0].name: expected a string, got 1)"},
      {R"("nodes": [{"children": {}}])",
       R"(shapes[0].nodes[0].children: expected an array of nodes, got {})"},
      {R"("nodes": [{}, {"children": [{}, {"material": "steel"}]}])",
       R"(shapes[0].nodes[1].children[1].material: unknown material "steel" (the scene )"
       R"(defines no "materials"))"},
      {R"("materials": {"steel": {}}, "nodes": [{"material": "stel"}])",
       R"(shapes[0].nodes[0].material: unknown material "stel" (did you mean "steel"?))"},
      {R"("nodes": [{"material": 4}])",
       R"(shapes[0].nodes[0].material: expected a material name or a material object, got 4)"},
      {R"("nodes": [{"color": "#ffffff", "material": {}}])",
       R"(shapes[0].nodes[0]: a node is lit ("material", "back_material") or unlit )"
       R"(("color"), not both)"},
      {R"("nodes": [{"transform": {"translate": [1, 2, 3]}}])",
       R"(shapes[0].nodes[0].transform: expected an array of OPs, got {"translate": [1, 2, 3]})"},
      {R"("nodes": [{"transform": [{"translate": [1, 2]}]}])",
       R"(shapes[0].nodes[0].transform[0].translate: expected [x, y, z], got [1, 2])"},
      {R"("nodes": [{"transform": [{"rotate": [90, 0, 0, 0]}]}])",
       R"(shapes[0].nodes[0].transform[0].rotate: gl_rotate: the axis must be nonzero and finite)"},
      {R"("nodes": [{"transform": [{"rotate": {"degrees": 90}}]}])",
       R"(shapes[0].nodes[0].transform[0].rotate: expected [degrees, x, y, z], got )"
       R"({"degrees": 90})"},
      {R"("nodes": [{"transform": [{"scale": "big"}]}])",
       R"(shapes[0].nodes[0].transform[0].scale: expected a number s or [sx, sy, sz], got "big")"},
      {R"("nodes": [{"transform": [{"translate": [1, 2, 3], "scale": 2}]}])",
       R"(shapes[0].nodes[0].transform[0]: expected an object with one OP ("translate", )"
       R"("rotate", or "scale"), got {"scale": 2, "translate": [1, 2, 3]})"},
      {R"("nodes": [{"transform": [{"shear": 1}]}])",
       R"(shapes[0].nodes[0].transform[0]: unknown transform "shear" (expected "translate", )"
       R"("rotate", or "scale"))"},
      {R"("nodes": [{"mesh": "sphere"}])",
       R"(shapes[0].nodes[0].mesh: expected a mesh object with "shape" or "obj", got "sphere")"},
      {R"("nodes": [{"mesh": {}}])", R"(shapes[0].nodes[0].mesh: missing key "shape" (or "obj"))"},
      {R"("nodes": [{"mesh": {"shape": "sphere", "obj": "a.obj"}}])",
       R"(shapes[0].nodes[0].mesh: a mesh has either "shape" or "obj", not both)"},
      {R"("nodes": [{"mesh": {"shape": "sphear"}}])",
       R"(shapes[0].nodes[0].mesh.shape: unknown mesh shape "sphear" (did you mean "sphere"?))"},
      {R"("nodes": [{"mesh": {"shape": "sphere", "size": 1}}])",
       R"(shapes[0].nodes[0].mesh: unknown key "size" (keys of a sphere: "shape", "radius", )"
       R"("slices", "stacks"))"},
      {R"("nodes": [{"mesh": {"shape": "sphere", "radius": 0}}])",
       R"(shapes[0].nodes[0].mesh.radius: 0 is out of range (0, 1.0000000000000001e+300])"},
      {R"("nodes": [{"mesh": {"shape": "sphere", "slices": 2}}])",
       R"(shapes[0].nodes[0].mesh.slices: 2 is out of range (3..65536))"},
      {R"("nodes": [{"mesh": {"shape": "sphere", "stacks": 1}}])",
       R"(shapes[0].nodes[0].mesh.stacks: 1 is out of range (2..65536))"},
      {R"("nodes": [{"mesh": {"shape": "sphere", "slices": 1000, "stacks": 1000}}])",
       R"(shapes[0].nodes[0].mesh: the mesh would have 2000000 triangles, more than 1000000)"},
      {R"("nodes": [{"mesh": {"shape": "teapot", "grid": 200}}])",
       R"(shapes[0].nodes[0].mesh: the mesh would have 2560000 triangles, more than 1000000)"},
      {R"("nodes": [{"mesh": {"shape": "cylinder", "base_radius": 0, "top_radius": 0}}])",
       R"(shapes[0].nodes[0].mesh: a cylinder needs a nonzero base_radius or top_radius)"},
      {R"("nodes": [{"mesh": {"shape": "disk", "inner_radius": 1, "outer_radius": 1}}])",
       R"(shapes[0].nodes[0].mesh: a disk needs inner_radius < outer_radius)"},
      {R"("nodes": [{"mesh": {"shape": "cube", "size": -1}}])",
       R"(shapes[0].nodes[0].mesh.size: -1 is out of range (0, 1.0000000000000001e+300])"},
      {R"("nodes": [{"mesh": {"obj": ""}}])",
       R"(shapes[0].nodes[0].mesh.obj: expected the path of an OBJ file, got "")"},
      {R"("nodes": [{"mesh": {"obj": "a.obj", "crease_angle": 181}}])",
       R"(shapes[0].nodes[0].mesh.crease_angle: 181 is out of range [0, 180])"},
      {R"("nodes": [{"mesh": {"obj": "a.obj", "radius": 1}}])",
       R"(shapes[0].nodes[0].mesh: unknown key "radius" (keys of an OBJ mesh: "obj", )"
       R"("crease_angle"))"},
  };
  for (const BadCase& c : cases)
    EXPECT_EQ(error_of(scene3d(c.keys)), std::string("s.json: ") + c.message) << c.keys;
}

// A chain of `depth` nodes, each the only child of the one before.
std::string chain(int depth, const std::string& mesh = "") {
  std::string text;
  for (int k = 0; k < depth; ++k)
    text += R"({"name": "n)" + std::to_string(k) + R"(")" + mesh + R"(, "children": [)";
  for (int k = 0; k < depth; ++k)
    text += "]}";
  return text;
}

TEST(Scene3dParse, LimitsOnNestingNodesAndTriangles) {
  EXPECT_EQ(error_of(scene3d(R"("nodes": [)" + chain(kMaxNodeDepth) + "]")), "ok");
  std::string too_deep = error_of(scene3d(R"("nodes": [)" + chain(kMaxNodeDepth + 1) + "]"));
  EXPECT_NE(too_deep.find("nodes nest more than 32 levels deep"), std::string::npos) << too_deep;
  EXPECT_EQ(too_deep.rfind("s.json: shapes[0].nodes[0].children[0]", 0), 0u) << too_deep;

  // Deep input far past the limit is refused without recursion.
  std::string very_deep = error_of(scene3d(R"("nodes": [)" + chain(20000) + "]"));
  EXPECT_NE(very_deep.find("nodes nest more than 32 levels deep"), std::string::npos);

  std::string many = R"("nodes": [)";
  for (std::size_t k = 0; k <= kMaxNodes; ++k)
    many += (k ? ", " : "") + std::string("{}");
  many += "]";
  EXPECT_EQ(error_of(scene3d(many)), "s.json: shapes[0].nodes[4096]: more than 4096 nodes");

  // Each mesh is within bounds, all of them together are not.
  std::string heavy = R"("nodes": [)";
  const std::string sphere = R"({"mesh": {"shape": "sphere", "slices": 1000, "stacks": 500}})";
  for (int k = 0; k < 5; ++k)
    heavy += (k ? ", " : "") + sphere;
  heavy += "]";
  EXPECT_EQ(error_of(scene3d(heavy)),
            "s.json: shapes[0].nodes[4].mesh: the shape's meshes would have more than 4000000 "
            "triangles in all");
}

// The local matrix of a node's OPs, composed by hand as GL calls: M = T1 T2 ...
TEST(Scene3dHierarchy, OpsComposeLikeGlCalls) {
  const Scene3dShape s = parsed(R"("nodes": [{"transform": [
      {"translate": [1, 2, 3]}, {"rotate": [30, 0, 1, 1]}, {"scale": [2, 3, 4]}, {"scale": 0.5}]}])");
  const Mat4 expected = render3d::gl_translate(1, 2, 3) * *render3d::gl_rotate(30, 0, 1, 1) *
                        render3d::gl_scale(2, 3, 4) * render3d::gl_scale(0.5, 0.5, 0.5);
  EXPECT_EQ(s.nodes.at(0).transform, expected);
  // The last OP acts first on a point: (1, 0, 0) is scaled to (0.5, 0, 0), then to
  // (1, 0, 0), turned a quarter about z to (0, 1, 0), then moved to (1, 3, 3).
  const Scene3dShape q = parsed(R"("nodes": [{"transform": [
      {"translate": [1, 2, 3]}, {"rotate": [90, 0, 0, 1]}, {"scale": [2, 3, 4]}, {"scale": 0.5}]}])");
  const Point3d p = q.nodes.at(0).transform.apply(Point3d{1, 0, 0});
  EXPECT_NEAR(p.x, 1, 1e-12);
  EXPECT_NEAR(p.y, 3, 1e-12);
  EXPECT_NEAR(p.z, 3, 1e-12);
}

// Random trees: every node's world matrix is the product of the local matrices on its path
// from the root (built here from the GL builders, independently of the loader), and the
// nodes come in pre-order.
TEST(Scene3dHierarchy, WorldIsParentTimesChildOnRandomTrees) {
  test_support::Rng rng{20261213};
  for (int trial = 0; trial < 300; ++trial) {
    // Build a random tree as text and keep each node's path of local matrices.
    std::vector<std::vector<Mat4>> expected_paths;  // in pre-order
    std::string text;
    // An explicit stack of open child lists: how many children each still has to write.
    struct Open {
      int left;
      std::vector<Mat4> path;
    };
    std::vector<Open> open;
    open.push_back({int(1 + rng.below(3)), {}});
    text += "[";
    bool first = true;
    while (!open.empty()) {
      if (open.back().left == 0) {
        open.pop_back();
        text += open.empty() ? "]" : "]}";
        first = false;
        continue;
      }
      --open.back().left;
      if (!first) text += ", ";
      first = false;
      const double tx = rng.uniform(-5, 5), ty = rng.uniform(-5, 5), tz = rng.uniform(-5, 5);
      const double angle = rng.uniform(-180, 180);
      const double ax = rng.uniform(-1, 1), ay = rng.uniform(-1, 1), az = rng.uniform(0.1, 1);
      const double sx = rng.uniform(0.2, 3), sy = rng.uniform(0.2, 3), sz = rng.uniform(0.2, 3);
      char buf[512];
      std::snprintf(buf, sizeof buf,
                    R"({"transform": [{"rotate": [%.17g, %.17g, %.17g, %.17g]}, )"
                    R"({"translate": [%.17g, %.17g, %.17g]}, {"scale": [%.17g, %.17g, %.17g]}])",
                    angle, ax, ay, az, tx, ty, tz, sx, sy, sz);
      text += buf;
      std::vector<Mat4> path = open.back().path;
      path.push_back(*render3d::gl_rotate(angle, ax, ay, az) * render3d::gl_translate(tx, ty, tz) *
                     render3d::gl_scale(sx, sy, sz));
      expected_paths.push_back(path);
      const int children = open.size() < 6 ? int(rng.below(4)) : 0;
      if (children > 0) {
        text += R"(, "children": [)";
        open.push_back({children, path});
        first = true;
      } else {
        text += "}";
      }
    }
    const Scene3dShape s = parsed(R"("nodes": )" + text);
    ASSERT_EQ(s.nodes.size(), expected_paths.size()) << text;
    const std::vector<Mat4> world = world_transforms(s);
    for (std::size_t k = 0; k < s.nodes.size(); ++k) {
      // The parent is the node whose path is this one's minus the last matrix.
      const std::vector<Mat4>& path = expected_paths[k];
      if (path.size() == 1) {
        EXPECT_EQ(s.nodes[k].parent, -1);
      } else {
        ASSERT_GE(s.nodes[k].parent, 0);
        ASSERT_LT(std::size_t(s.nodes[k].parent), k);  // parents come first
        EXPECT_EQ(expected_paths[std::size_t(s.nodes[k].parent)].size(), path.size() - 1);
        EXPECT_EQ(world[k], world[std::size_t(s.nodes[k].parent)] * s.nodes[k].transform);
      }
      Mat4 product = Mat4::identity();
      for (const Mat4& m : path)
        product = product * m;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
          EXPECT_NEAR(world[k](r, c), product(r, c), 1e-9 * (1 + std::fabs(product(r, c))));
    }
  }
}

TEST(Scene3dHierarchy, AppearanceIsInherited) {
  const Scene3dShape s = parsed(R"(
      "materials": {"red": {"diffuse": "#ff0000"}, "blue": {"diffuse": "#0000ff"}},
      "nodes": [{"material": "red", "children": [
                   {"children": [{"color": "#00ff00", "children": [{}]}]},
                   {"back_material": "blue", "children": [{"material": "blue"}]}]},
                {}])");
  ASSERT_EQ(s.nodes.size(), 7u);
  const RgbaF red{1, 0, 0, 1}, blue{0, 0, 1, 1};
  const RgbaF grey = render3d::Material{}.diffuse;
  EXPECT_EQ(s.nodes[0].front.diffuse, red);
  EXPECT_EQ(s.nodes[1].front.diffuse, red);  // inherited
  EXPECT_TRUE(s.nodes[1].lit);
  EXPECT_FALSE(s.nodes[2].lit);  // unlit from here down
  EXPECT_EQ(s.nodes[2].color, (Rgba8{0, 255, 0, 255}));
  EXPECT_FALSE(s.nodes[3].lit);
  EXPECT_EQ(s.nodes[3].color, (Rgba8{0, 255, 0, 255}));
  EXPECT_EQ(s.nodes[4].front.diffuse, red);
  EXPECT_EQ(s.nodes[4].back.diffuse, blue);
  EXPECT_EQ(s.nodes[5].front.diffuse, blue);
  EXPECT_EQ(s.nodes[5].back.diffuse, blue);
  EXPECT_EQ(s.nodes[6].front.diffuse, grey);  // a root again: GL's default material
  EXPECT_TRUE(s.nodes[6].lit);
  EXPECT_EQ(s.nodes[1].parent, 0);
  EXPECT_EQ(s.nodes[2].parent, 1);
  EXPECT_EQ(s.nodes[4].parent, 0);
  EXPECT_EQ(s.nodes[3].parent, 2);
  EXPECT_EQ(s.nodes[5].parent, 4);
  EXPECT_EQ(s.nodes[3].place, "nodes[0].children[0].children[0].children[0]");
}

TEST(Scene3dHierarchy, CameraMatricesAreGlus) {
  const Scene3dShape s = parsed(R"("camera": {"fovy": 60, "near": 1, "far": 20,
      "eye": [3, 4, 5], "center": [0, 1, 0], "up": [0, 1, 0]}, "nodes": [])");
  EXPECT_EQ(*view_matrix(s.camera),
            *render3d::glu_look_at(Point3d{3, 4, 5}, Point3d{0, 1, 0}, Vec3d{0, 1, 0}));
  EXPECT_EQ(*projection_matrix(s.camera, 2.0), *render3d::glu_perspective(60, 2.0, 1, 20));
  const Scene3dShape o = parsed(R"("camera": {"projection": "orthographic", "left": -4,
      "right": 4, "bottom": -3, "top": 3, "near": 1, "far": 9}, "nodes": [])");
  EXPECT_EQ(*projection_matrix(o.camera, 5.0), *render3d::gl_ortho(-4, 4, -3, 3, 1, 9));
}

// Lights are given in world coordinates and end in eye coordinates, moved by the view
// matrix (the upper 3x3 for directions), as GL does for lights set after gluLookAt.
TEST(Scene3dLighting, LightsMoveWithTheViewMatrix) {
  const Scene3dShape s = parsed(R"(
      "camera": {"eye": [4, 3, 2], "center": [0, 0.5, 0], "up": [0, 1, 0]},
      "lights": [{"type": "directional", "direction": [1, -2, 0.5]},
                 {"type": "point", "position": [1, 2, 3], "attenuation": [1, 0.1, 0.01]},
                 {"type": "spot", "position": [-1, 4, 0], "spot_direction": [0.5, -1, 0],
                  "spot_cutoff": 20, "spot_exponent": 3}],
      "nodes": [])");
  const Mat4 view = *view_matrix(s.camera);
  const render3d::LightingState state = lighting_state(s, view);
  auto expect_near = [](render3d::Vec4 a, render3d::Vec4 b) {
    EXPECT_NEAR(a.x, b.x, 1e-12);
    EXPECT_NEAR(a.y, b.y, 1e-12);
    EXPECT_NEAR(a.z, b.z, 1e-12);
    EXPECT_EQ(a.w, b.w);
  };
  // Direction towards the light: minus the way it travels.
  expect_near(state.lights[0].position, render3d::apply(view, {-1, 2, -0.5, 0}));
  expect_near(state.lights[1].position, render3d::apply(view, {1, 2, 3, 1}));
  expect_near(state.lights[2].position, render3d::apply(view, {-1, 4, 0, 1}));
  const Vec3d spot = view.apply(Vec3d{0.5, -1, 0});
  EXPECT_NEAR(state.lights[2].spot_direction.x, spot.x, 1e-12);
  EXPECT_NEAR(state.lights[2].spot_direction.y, spot.y, 1e-12);
  EXPECT_NEAR(state.lights[2].spot_direction.z, spot.z, 1e-12);
  EXPECT_EQ(state.lights[1].linear_attenuation, 0.1);
  EXPECT_EQ(state.lights[1].quadratic_attenuation, 0.01);
  EXPECT_EQ(state.lights[2].spot_cutoff, 20);
  EXPECT_EQ(state.lights[2].spot_exponent, 3);
  for (int k = 0; k < 3; ++k)
    EXPECT_TRUE(state.lights[std::size_t(k)].enabled);
  for (int k = 3; k < render3d::kMaxLights; ++k)
    EXPECT_FALSE(state.lights[std::size_t(k)].enabled);

  // The default headlight is GL's light 0 in eye coordinates: towards +z.
  const Scene3dShape h = parsed(R"("camera": {"eye": [4, 3, 2]}, "nodes": [])");
  const render3d::LightingState head = lighting_state(h, *view_matrix(h.camera));
  const double n = std::sqrt(16.0 + 9 + 4);
  expect_near(head.lights[0].position, {0, 0, n, 0});
}

// The bounds the loader checks are bounds: the meshes built have no more triangles.
TEST(Scene3dParse, TriangleBoundsHoldForTheBuiltMeshes) {
  test_support::Rng rng{5};
  for (int trial = 0; trial < 200; ++trial) {
    const int a = int(3 + rng.below(40)), b = int(2 + rng.below(20));
    const MeshSpec specs[] = {SphereMesh{1, a, b},           CubeMesh{1},
                              CylinderMesh{1, 0.5, 2, a, b}, ConeMesh{1, 2, a, b},
                              DiskMesh{0.25, 1, a, b},       TorusMesh{0.2, 1, a, b + 1},
                              TeapotMesh{1, 1 + b % 6}};
    for (const MeshSpec& spec : specs) {
      auto mesh = std::visit(
          [](const auto& m) -> Result<render3d::Mesh> {
            using T = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<T, SphereMesh>)
              return render3d::make_sphere(m.radius, m.slices, m.stacks);
            else if constexpr (std::is_same_v<T, CubeMesh>)
              return render3d::make_cube(m.size);
            else if constexpr (std::is_same_v<T, CylinderMesh>)
              return render3d::make_cylinder(m.base_radius, m.top_radius, m.height, m.slices,
                                             m.stacks);
            else if constexpr (std::is_same_v<T, ConeMesh>)
              return render3d::make_cone(m.base_radius, m.height, m.slices, m.stacks);
            else if constexpr (std::is_same_v<T, DiskMesh>)
              return render3d::make_disk(m.inner_radius, m.outer_radius, m.slices, m.loops);
            else if constexpr (std::is_same_v<T, TorusMesh>)
              return render3d::make_torus(m.inner_radius, m.outer_radius, m.sides, m.rings);
            else if constexpr (std::is_same_v<T, TeapotMesh>)
              return render3d::make_teapot(m.size, m.grid);
            else
              return make_error("no OBJ here");
          },
          spec);
      ASSERT_TRUE(mesh.ok()) << mesh.error().message;
      EXPECT_LE(mesh->triangle_count(), triangle_bound(spec)) << spec.index();
    }
  }
}

// ---- Rendering ----

Image render(const std::string& json, int threads = 0, const std::string& source = "s.json") {
  auto scene = parse_scene(json, source);
  EXPECT_TRUE(scene.ok()) << scene.error().message;
  if (!scene) return *Image::create(1, 1);
  RenderOptions options;
  options.threads = threads;
  auto image = render_scene(*scene, options);
  EXPECT_TRUE(image.ok()) << image.error().message;
  return image ? std::move(*image) : *Image::create(1, 1);
}

std::string render_error(const std::string& json) {
  auto scene = parse_scene(json, "s.json");
  if (!scene) return scene.error().message;
  auto image = render_scene(*scene);
  return image ? "ok" : image.error().message;
}

// A white highlight on a black sphere, seen along -z through an orthographic camera: the
// brightest pixels are where the normal is the half vector H = normalize(L + V), V = +z.
TEST(Scene3dRender, HighlightWhereTheHalfVectorPredicts) {
  const double kPi = std::acos(-1.0);
  test_support::Rng rng{77};
  for (const char* model : {"half_vector", "reflection_vector"}) {
    for (int trial = 0; trial < 6; ++trial) {
      // A light towards the viewer's half space, away from the silhouette.
      const double theta = rng.uniform(0, 2 * kPi), tilt = rng.uniform(0.15, 0.6) * kPi / 2;
      const double lx = std::sin(tilt) * std::cos(theta), ly = std::sin(tilt) * std::sin(theta);
      const double lz = std::cos(tilt);
      char light[256];
      std::snprintf(light, sizeof light,
                    R"({"type": "directional", "direction": [%.17g, %.17g, %.17g]})", -lx, -ly,
                    -lz);
      const std::string shape = scene3d(
          R"("camera": {"projection": "orthographic", "left": -1.5, "right": 1.5,
              "bottom": -1.5, "top": 1.5, "near": 1, "far": 10},
             "background": "#000000", "shading": "phong", "specular_model": ")" +
          std::string(model) + R"(", "light_model": {"ambient": "#000000"}, "lights": [)" + light +
          R"(], "nodes": [{"mesh": {"shape": "sphere", "slices": 96, "stacks": 48},
             "material": {"ambient": "#000000", "diffuse": "#000000",
                          "specular": "#ffffff", "shininess": 128}}])");
      const Image image = render(document(shape, 128, 128));
      int best = -1;
      double si = 0, sj = 0, n = 0;
      for (int j = 0; j < 128; ++j)
        for (int i = 0; i < 128; ++i)
          best = std::max<int>(best, image.at(i, j).r);
      for (int j = 0; j < 128; ++j)
        for (int i = 0; i < 128; ++i)
          if (image.at(i, j).r == best) si += i + 0.5, sj += j + 0.5, n += 1;
      const double hx = lx, hy = ly, hz = lz + 1, h = std::sqrt(hx * hx + hy * hy + hz * hz);
      const double scale = 128 / 3.0;  // pixels per unit
      EXPECT_GE(best, 240) << model;   // the peak falls between pixel centres
      EXPECT_NEAR(si / n, 64 + scale * hx / h, 1.5) << model << " light " << light;
      EXPECT_NEAR(sj / n, 64 + scale * hy / h, 1.5) << model << " light " << light;
    }
  }
}

// Two unlit cubes: the near one (red) hides the far one (green), though the far one is
// drawn last; without the depth test the last drawn wins.
TEST(Scene3dRender, DepthHidesTheFartherNode) {
  auto scene_with = [](const std::string& depth) {
    return document(scene3d(R"("background": "#000000", )" + depth + R"("nodes": [
        {"transform": [{"translate": [0, 0, 1]}], "mesh": {"shape": "cube"}, "color": "#ff0000"},
        {"transform": [{"translate": [0, 0, -1]}], "mesh": {"shape": "cube", "size": 2},
         "color": "#00ff00"}])"));
  };
  const Image with_depth = render(scene_with(""));
  const Image without = render(scene_with(R"("depth_test": false, )"));
  EXPECT_EQ(with_depth.at(32, 32), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(without.at(32, 32), (Rgba8{0, 255, 0, 255}));
  // Beside the small cube the big one shows in both.
  EXPECT_EQ(with_depth.at(32 + 13, 32), (Rgba8{0, 255, 0, 255}));
  EXPECT_EQ(without.at(32 + 13, 32), (Rgba8{0, 255, 0, 255}));
}

// A disk faces +z (counter-clockwise seen from the camera on +z); turned half a turn it
// shows its back.
TEST(Scene3dRender, CullingRemovesBackFaces) {
  auto centre = [](const std::string& cull, const std::string& face, double turn) {
    char ops[96];
    std::snprintf(ops, sizeof ops, R"([{"rotate": [%g, 0, 1, 0]}])", turn);
    const Image image = render(document(scene3d(R"("cull": ")" + cull + R"(", "front_face": ")" +
                                                face + R"(", "nodes": [
          {"transform": )" + ops + R"(, "mesh": {"shape": "disk"}, "color": "#ffffff"}])")));
    return image.at(32, 32);
  };
  const Rgba8 white{255, 255, 255, 255}, canvas{0, 0, 0, 255};
  EXPECT_EQ(centre("none", "ccw", 0), white);
  EXPECT_EQ(centre("none", "ccw", 180), white);
  EXPECT_EQ(centre("back", "ccw", 0), white);
  EXPECT_EQ(centre("back", "ccw", 180), canvas);
  EXPECT_EQ(centre("front", "ccw", 0), canvas);
  EXPECT_EQ(centre("front", "ccw", 180), white);
  EXPECT_EQ(centre("back", "cw", 0), canvas);
  EXPECT_EQ(centre("back", "cw", 180), white);
  EXPECT_EQ(centre("front_and_back", "ccw", 0), canvas);
  EXPECT_EQ(centre("front_and_back", "ccw", 180), canvas);
}

// The region, the background and enclosing clips decide which canvas pixels change.
TEST(Scene3dRender, RegionBackgroundAndClip) {
  const std::string nodes = R"("nodes": [{"mesh": {"shape": "sphere"}, "color": "#ffffff"}])";
  const std::string canvas = R"({"canvas": {"width": 64, "height": 64, "background": "#0000ff"},
      "shapes": [)";
  // No background: only the sphere's pixels change.
  const Image over = render(canvas + scene3d(nodes) + "]}");
  EXPECT_EQ(over.at(0, 0), (Rgba8{0, 0, 255, 255}));
  EXPECT_EQ(over.at(32, 32), (Rgba8{255, 255, 255, 255}));
  // A background fills the region, and only the region.
  const Image boxed = render(
      canvas + scene3d(R"("region": [8, 16, 40, 48], "background": "#ff0000", )" + nodes) + "]}");
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      const bool inside = i >= 8 && i < 40 && j >= 16 && j < 48;
      if (!inside) {
        EXPECT_EQ(boxed.at(i, j), (Rgba8{0, 0, 255, 255})) << i << " " << j;
      }
    }
  EXPECT_EQ(boxed.at(8, 16), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(boxed.at(24, 32), (Rgba8{255, 255, 255, 255}));
  // A clip window narrows it; a group does not move it.
  const Image clipped =
      render(canvas + R"({"type": "group", "transform": [{"translate": [5, 5]}],
      "shapes": [{"type": "clip", "window": [20, 0, 64, 64], "shapes": [)" +
             scene3d(R"("region": [8, 16, 40, 48], "background": "#ff0000", )" + nodes) + "]}]}]}");
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i)
      EXPECT_EQ(clipped.at(i, j), i >= 20 ? boxed.at(i, j) : over.at(0, 0)) << i << " " << j;
}

// A region partly off the canvas shows the same pixels as the whole region drawn on a
// larger canvas: the picture is cropped, not squeezed.
TEST(Scene3dRender, RegionOffTheCanvasIsCropped) {
  const std::string keys =
      R"("background": "#202020", "nodes": [{"transform": [{"rotate": [30, 1, 1, 0]}],
          "mesh": {"shape": "torus"}, "material": {"diffuse": "#c08040"}}])";
  const Image whole = render(document(scene3d(R"("region": [0, 0, 96, 80], )" + keys), 96, 80));
  const Image cropped =
      render(document(scene3d(R"("region": [-40, -24, 56, 56], )" + keys), 48, 40));
  int differing = 0;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 48; ++i)
      differing += !(cropped.at(i, j) == whole.at(i + 40, j + 24));
  EXPECT_EQ(differing, 0);
}

// The perspective's aspect ratio is the region's: a sphere in a wide region stays round.
TEST(Scene3dRender, AspectRatioIsTheRegions) {
  const Image image =
      render(document(scene3d(R"("region": [0, 0, 120, 40], "nodes": [{"mesh": {"shape": "sphere",
          "slices": 64, "stacks": 32}, "color": "#ffffff"}])"),
                      120, 40));
  int imin = 1000, imax = -1, jmin = 1000, jmax = -1;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 120; ++i)
      if (image.at(i, j).r == 255) {
        imin = std::min(imin, i), imax = std::max(imax, i);
        jmin = std::min(jmin, j), jmax = std::max(jmax, j);
      }
  ASSERT_GE(imax, 0);
  EXPECT_NEAR(imax - imin, jmax - jmin, 1);
  EXPECT_NEAR((imin + imax + 1) / 2.0, 60, 1);
  EXPECT_NEAR((jmin + jmax + 1) / 2.0, 20, 1);
}

TEST(Scene3dRender, SameBytesForAnyThreadCount) {
  const std::string scene = document(scene3d(R"("shading": "smooth", "nodes": [
      {"mesh": {"shape": "teapot", "grid": 6}, "material": {"specular": "#ffffff",
       "shininess": 20}, "transform": [{"rotate": [20, 1, 0, 0]}]}])"),
                                     96, 72);
  const Image one = render(scene, 1);
  EXPECT_TRUE(one == render(scene, 2));
  EXPECT_TRUE(one == render(scene, 5));
}

TEST(Scene3dRender, ObjFilesLoadRelativeToTheScene) {
  const auto folder =
      std::filesystem::temp_directory_path() /
      ("rastrum-scene3d-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "quad.obj") << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n";
  const std::string scene = document(scene3d(R"("camera": {"projection": "orthographic",
      "left": -2, "right": 2, "bottom": -2, "top": 2}, "nodes": [{"mesh": {"obj": "quad.obj"},
      "color": "#00ff00"}])"));
  const Image image = render(scene, 0, (folder / "quad.json").string());
  EXPECT_EQ(image.at(32, 32), (Rgba8{0, 255, 0, 255}));
  EXPECT_EQ(image.at(16, 16), (Rgba8{0, 255, 0, 255}));  // a corner, (-1, -1)
  EXPECT_EQ(image.at(15, 15), (Rgba8{0, 0, 0, 255}));
  std::filesystem::remove_all(folder);

  EXPECT_EQ(
      render_error(document(scene3d(R"("nodes": [{}, {"mesh": {"obj": "/nonexistent/x.obj"}}])"))),
      "shapes[0]: nodes[1].mesh: /nonexistent/x.obj: no such file");
  EXPECT_EQ(render_error(document(scene3d(R"("nodes": [{"mesh": {"obj": "/dev/null"}}])"))),
            "shapes[0]: nodes[0].mesh: /dev/null: not a regular file");
}

// The example scenes render; the sun's centre is its emission colour exactly (black
// ambient and diffuse), at the pixel the camera's matrices put the origin.
TEST(Scene3dRender, ExampleScenes) {
  auto read = [](const std::string& name) {
    std::ifstream in(std::string(RASTRUM_EXAMPLE_SCENES) + "/" + name, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  for (const char* name : {"robot_arm.json", "planets.json", "skinned_arm.json"}) {
    const std::string text = read(name);
    ASSERT_FALSE(text.empty()) << name;
    auto scene = parse_scene(text, std::string(RASTRUM_EXAMPLE_SCENES) + "/" + name);
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    auto image = render_scene(*scene);
    ASSERT_TRUE(image.ok()) << image.error().message;
    std::size_t changed = 0;
    for (int j = 0; j < image->height(); ++j)
      for (int i = 0; i < image->width(); ++i)
        changed += !(image->at(i, j) == scene->canvas.background);
    EXPECT_GT(changed, std::size_t(image->width()) * std::size_t(image->height()) / 20) << name;
    if (std::string(name) == "planets.json") {
      const auto& shape = std::get<Scene3dShape>(scene->shapes[0]);
      const double aspect = double(image->width()) / image->height();
      const Mat4 clip = *projection_matrix(shape.camera, aspect) * *view_matrix(shape.camera);
      const Point3d ndc = render3d::project(render3d::apply(clip, {0, 0, 0, 1}));
      const int i = int(std::floor((ndc.x + 1) * image->width() / 2));
      const int j = int(std::floor((ndc.y + 1) * image->height() / 2));
      EXPECT_EQ(image->at(i, j), (Rgba8{0xff, 0xc2, 0x3a, 255}));
    }
  }
}

}  // namespace
}  // namespace rastrum::scene
