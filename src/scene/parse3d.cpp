// The loader of the "scene3d" shape: camera, lights, materials and the node hierarchy.
//
// As in the rest of the loader, unknown keys are checked first, then the known keys in the
// order the format lists them, so the error reported does not depend on key order. The
// node tree is read with an explicit stack and flattened in pre-order.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rastrum/core/image.hpp"
#include "rastrum/render3d/transform3d.hpp"
#include "rastrum/scene/scene.hpp"
#include "scene/parse_p.hpp"
#include "scene/scene3d_p.hpp"
#include "scene/suggest_p.hpp"

namespace rastrum::scene {
namespace {

using namespace parse_detail;

Result<std::array<double, 3>> get_triple(const json& v, std::string_view path) {
  if (!v.is_array() || v.size() != 3) return expected(path, "[x, y, z]", v);
  std::array<double, 3> out{};
  for (std::size_t k = 0; k < 3; ++k) {
    auto d = get_finite(v[k], index(path, k));
    if (!d) return d.error();
    out[k] = *d;
  }
  return out;
}
Result<Point3d> get_point3(const json& v, std::string_view path) {
  auto t = get_triple(v, path);
  if (!t) return t.error();
  return Point3d{(*t)[0], (*t)[1], (*t)[2]};
}
// A direction: [x, y, z], not zero.
Result<Vec3d> get_direction(const json& v, std::string_view path) {
  auto t = get_triple(v, path);
  if (!t) return t.error();
  if ((*t)[0] == 0 && (*t)[1] == 0 && (*t)[2] == 0)
    return fail(path, "expected a nonzero direction, got [0, 0, 0]");
  return Vec3d{(*t)[0], (*t)[1], (*t)[2]};
}

// A number in [lo, hi] (open at an end when the flag says so).
Result<double> get_number_in(const json& v, std::string_view path, double lo, double hi,
                             bool open_lo = false, bool open_hi = false) {
  auto d = get_finite(v, path);
  if (!d) return d.error();
  if (*d < lo || *d > hi || (open_lo && *d == lo) || (open_hi && *d == hi)) {
    char range[96];
    std::snprintf(range, sizeof range, "%s%.17g, %.17g%s", open_lo ? "(" : "[", lo, hi,
                  open_hi ? ")" : "]");
    return fail(path, describe(v) + " is out of range " + range);
  }
  return *d;
}

// Reads `key` of `object` when present; absent keys keep the default already in `out`.
Status read_number_in(const json& object, std::string_view path, std::string_view key, double& out,
                      double lo, double hi, bool open_lo = false, bool open_hi = false) {
  if (const json* v = find(object, key)) {
    auto d = get_number_in(*v, join(path, key), lo, hi, open_lo, open_hi);
    if (!d) return d.error();
    out = *d;
  }
  return {};
}
Status read_int(const json& object, std::string_view path, std::string_view key, int& out, int lo,
                int hi) {
  if (const json* v = find(object, key)) {
    auto n = get_integer(*v, join(path, key), lo, hi);
    if (!n) return n.error();
    out = int(*n);
  }
  return {};
}
Status read_bool(const json& object, std::string_view path, std::string_view key, bool& out) {
  if (const json* v = find(object, key)) {
    auto b = get_bool(*v, join(path, key));
    if (!b) return b.error();
    out = *b;
  }
  return {};
}
Status read_float_color(const json& object, std::string_view path, std::string_view key,
                        RgbaF& out) {
  if (const json* v = find(object, key)) {
    auto c = get_color(*v, join(path, key));
    if (!c) return c.error();
    out = to_float(*c);
  }
  return {};
}

constexpr double kHuge = 1e300;  // "any finite size"

Result<Camera3d> parse_camera(const json& v, std::string_view path) {
  if (!v.is_object()) return expected(path, "a camera object", v);
  Camera3d camera;
  if (const json* p = find(v, "projection")) {
    auto k =
        get_choice(*p, join(path, "projection"), "projection", {"perspective", "orthographic"});
    if (!k) return k.error();
    camera.projection = *k == 0 ? Projection::perspective : Projection::orthographic;
  }
  const bool perspective = camera.projection == Projection::perspective;
  if (perspective) {
    if (auto s = check_keys(v, path, {"projection", "fovy", "near", "far", "eye", "center", "up"},
                            "a perspective camera");
        !s)
      return s.error();
  } else {
    if (auto s = check_keys(
            v, path,
            {"projection", "left", "right", "bottom", "top", "near", "far", "eye", "center", "up"},
            "an orthographic camera");
        !s)
      return s.error();
  }
  if (perspective) {
    if (auto s = read_number_in(v, path, "fovy", camera.fovy_deg, 0, 180, true, true); !s)
      return s.error();
  } else {
    double* sides[] = {&camera.left, &camera.right, &camera.bottom, &camera.top};
    const char* names[] = {"left", "right", "bottom", "top"};
    for (int k = 0; k < 4; ++k) {
      auto side = require(v, path, names[k]);
      if (!side) return side.error();
      auto d = get_finite(**side, join(path, names[k]));
      if (!d) return d.error();
      *sides[k] = *d;
    }
    if (camera.left == camera.right) return fail(join(path, "right"), "expected right != left");
    if (camera.bottom == camera.top) return fail(join(path, "top"), "expected top != bottom");
  }
  const double lowest = perspective ? 0 : -kHuge;
  if (auto s = read_number_in(v, path, "near", camera.near_plane, lowest, kHuge, perspective); !s)
    return s.error();
  if (auto s = read_number_in(v, path, "far", camera.far_plane, lowest, kHuge, perspective); !s)
    return s.error();
  if (perspective && !(camera.near_plane < camera.far_plane))
    return fail(join(path, "far"), "expected far > near for a perspective camera");
  if (camera.near_plane == camera.far_plane) return fail(join(path, "far"), "expected far != near");
  if (const json* e = find(v, "eye")) {
    auto p = get_point3(*e, join(path, "eye"));
    if (!p) return p.error();
    camera.eye = *p;
  }
  if (const json* c = find(v, "center")) {
    auto p = get_point3(*c, join(path, "center"));
    if (!p) return p.error();
    camera.center = *p;
  }
  if (const json* u = find(v, "up")) {
    auto d = get_direction(*u, join(path, "up"));
    if (!d) return d.error();
    camera.up = *d;
  }
  if (auto view = view_matrix(camera); !view) return fail(path, view.error().message);
  if (auto projection = projection_matrix(camera, 1.0); !projection)
    return fail(path, projection.error().message);
  return camera;
}

Result<render3d::LightModel> parse_light_model(const json& v, std::string_view path) {
  if (!v.is_object()) return expected(path, "a light model object", v);
  if (auto s = check_keys(v, path, {"ambient", "local_viewer", "two_side", "separate_specular"},
                          "a light model");
      !s)
    return s.error();
  render3d::LightModel model;
  if (auto s = read_float_color(v, path, "ambient", model.ambient); !s) return s.error();
  if (auto s = read_bool(v, path, "local_viewer", model.local_viewer); !s) return s.error();
  if (auto s = read_bool(v, path, "two_side", model.two_side); !s) return s.error();
  if (auto s = read_bool(v, path, "separate_specular", model.separate_specular); !s)
    return s.error();
  return model;
}

Result<Light3d> parse_light(const json& v, std::string_view path) {
  if (!v.is_object()) return expected(path, "a light object with a \"type\"", v);
  auto type = require(v, path, "type");
  if (!type) return type.error();
  auto k = get_choice(**type, join(path, "type"), "light type", {"directional", "point", "spot"});
  if (!k) return k.error();
  Light3d light;
  light.type = *k == 0 ? LightType::directional : *k == 1 ? LightType::point : LightType::spot;
  Status keys;
  switch (light.type) {
    case LightType::directional:
      keys = check_keys(v, path, {"type", "direction", "ambient", "diffuse", "specular"},
                        "a directional light");
      break;
    case LightType::point:
      keys =
          check_keys(v, path, {"type", "position", "ambient", "diffuse", "specular", "attenuation"},
                     "a point light");
      break;
    case LightType::spot:
      keys = check_keys(v, path,
                        {"type", "position", "ambient", "diffuse", "specular", "attenuation",
                         "spot_direction", "spot_exponent", "spot_cutoff"},
                        "a spot light");
      break;
  }
  if (!keys) return keys.error();
  if (light.type == LightType::directional) {
    auto d = require(v, path, "direction");
    if (!d) return d.error();
    auto direction = get_direction(**d, join(path, "direction"));
    if (!direction) return direction.error();
    light.direction = *direction;
  } else {
    auto p = require(v, path, "position");
    if (!p) return p.error();
    auto position = get_point3(**p, join(path, "position"));
    if (!position) return position.error();
    light.position = *position;
  }
  if (auto s = read_float_color(v, path, "ambient", light.ambient); !s) return s.error();
  if (auto s = read_float_color(v, path, "diffuse", light.diffuse); !s) return s.error();
  if (auto s = read_float_color(v, path, "specular", light.specular); !s) return s.error();
  if (const json* a = find(v, "attenuation")) {
    const std::string ap = join(path, "attenuation");
    if (!a->is_array() || a->size() != 3) return expected(ap, "[constant, linear, quadratic]", *a);
    double k3[3];
    for (std::size_t c = 0; c < 3; ++c) {
      auto d = get_number_in((*a)[c], index(ap, c), 0, kHuge);
      if (!d) return d.error();
      k3[c] = *d;
    }
    if (k3[0] == 0 && k3[1] == 0 && k3[2] == 0)
      return fail(ap, "expected at least one nonzero coefficient, got [0, 0, 0]");
    light.constant_attenuation = k3[0];
    light.linear_attenuation = k3[1];
    light.quadratic_attenuation = k3[2];
  }
  if (light.type == LightType::spot) {
    auto d = require(v, path, "spot_direction");
    if (!d) return d.error();
    auto direction = get_direction(**d, join(path, "spot_direction"));
    if (!direction) return direction.error();
    light.spot_direction = *direction;
    if (auto s = read_number_in(v, path, "spot_exponent", light.spot_exponent, 0, 128); !s)
      return s.error();
    auto c = require(v, path, "spot_cutoff");
    if (!c) return c.error();
    auto cutoff = get_number_in(**c, join(path, "spot_cutoff"), 0, 90);
    if (!cutoff) return cutoff.error();
    light.spot_cutoff = *cutoff;
  }
  return light;
}

Result<render3d::Material> parse_material(const json& v, std::string_view path) {
  if (!v.is_object()) return expected(path, "a material object", v);
  if (auto s = check_keys(v, path, {"ambient", "diffuse", "specular", "emission", "shininess"},
                          "a material");
      !s)
    return s.error();
  render3d::Material m;
  if (auto s = read_float_color(v, path, "ambient", m.ambient); !s) return s.error();
  if (auto s = read_float_color(v, path, "diffuse", m.diffuse); !s) return s.error();
  if (auto s = read_float_color(v, path, "specular", m.specular); !s) return s.error();
  if (auto s = read_float_color(v, path, "emission", m.emission); !s) return s.error();
  if (auto s = read_number_in(v, path, "shininess", m.shininess, 0, 128); !s) return s.error();
  return m;
}

using MaterialTable = std::map<std::string, render3d::Material, std::less<>>;

Result<MaterialTable> parse_materials(const json& v, std::string_view path) {
  if (!v.is_object()) return expected(path, "an object of named materials", v);
  MaterialTable table;
  for (auto it = v.begin(); it != v.end(); ++it) {
    if (it.key().empty()) return fail(path, "a material name must not be empty");
    auto m = parse_material(it.value(), join(path, it.key()));
    if (!m) return m.error();
    table.emplace(it.key(), *m);
  }
  return table;
}

// A node's "material" or "back_material": a name from "materials" or an inline material.
Result<render3d::Material> get_node_material(const json& v, std::string_view path,
                                             const MaterialTable& table) {
  if (v.is_object()) return parse_material(v, path);
  if (!v.is_string()) return expected(path, "a material name or a material object", v);
  const auto& name = v.get_ref<const std::string&>();
  if (auto it = table.find(name); it != table.end()) return it->second;
  std::string message = "unknown material " + quote(name);
  std::vector<std::string_view> names;
  for (const auto& entry : table)
    names.push_back(entry.first);
  if (auto hint = detail::closest_match(name, std::span<const std::string_view>(names)))
    message += " (did you mean " + quote(*hint) + "?)";
  else if (names.empty())
    message += " (the scene defines no \"materials\")";
  return fail(path, message);
}

Result<Mat4> parse_node_op(const json& v, std::string_view path) {
  static const Keys kOps = {"translate", "rotate", "scale"};
  if (!v.is_object() || v.size() != 1)
    return expected(path, "an object with one OP (" + list_names(kOps, "or") + ")", v);
  const std::string& op = v.begin().key();
  const json& arg = v.begin().value();
  const std::string p = join(path, op);
  if (op == "translate") {
    auto t = get_triple(arg, p);
    if (!t) return t.error();
    return render3d::gl_translate((*t)[0], (*t)[1], (*t)[2]);
  }
  if (op == "rotate") {
    if (!arg.is_array() || arg.size() != 4) return expected(p, "[degrees, x, y, z]", arg);
    double a[4];
    for (std::size_t k = 0; k < 4; ++k) {
      auto d = get_finite(arg[k], index(p, k));
      if (!d) return d.error();
      a[k] = *d;
    }
    auto r = render3d::gl_rotate(a[0], a[1], a[2], a[3]);
    if (!r) return fail(p, r.error().message);
    return *r;
  }
  if (op == "scale") {
    if (arg.is_number()) {
      auto s = get_finite(arg, p);
      if (!s) return s.error();
      return render3d::gl_scale(*s, *s, *s);
    }
    auto t = get_triple(arg, p);
    if (!t) return expected(p, "a number s or [sx, sy, sz]", arg);
    return render3d::gl_scale((*t)[0], (*t)[1], (*t)[2]);
  }
  std::string message = "unknown transform " + quote(op);
  if (auto hint = detail::closest_match(op, kOps))
    message += " (did you mean " + quote(*hint) + "?)";
  else
    message += " (expected " + list_names(kOps, "or") + ")";
  return fail(path, message);
}

// A positive finite size, or an integer count, read into a mesh's field.
struct SizeKey {
  std::string_view key;
  double* target;
  bool may_be_zero = false;
};
struct CountKey {
  std::string_view key;
  int* target;
  int lo;
};

// The keys of each built-in mesh.
const Keys kSphereKeys = {"shape", "radius", "slices", "stacks"};
const Keys kCubeKeys = {"shape", "size"};
const Keys kCylinderKeys = {"shape", "base_radius", "top_radius", "height", "slices", "stacks"};
const Keys kConeKeys = {"shape", "base_radius", "height", "slices", "stacks"};
const Keys kDiskKeys = {"shape", "inner_radius", "outer_radius", "slices", "loops"};
const Keys kTorusKeys = {"shape", "inner_radius", "outer_radius", "sides", "rings"};
const Keys kTeapotKeys = {"shape", "size", "grid"};

constexpr int kMaxMeshCount = 1 << 16;  // slices, stacks, ...: the triangle bound decides

Result<MeshSpec> parse_mesh(const json& v, std::string_view path) {
  if (!v.is_object()) return expected(path, "a mesh object with \"shape\" or \"obj\"", v);
  const json* obj = find(v, "obj");
  const json* shape = find(v, "shape");
  if (!obj && !shape && find(v, "positions")) return parse_data_mesh(v, path);
  if (obj && shape) return fail(path, "a mesh has either \"shape\" or \"obj\", not both");
  if (obj) {
    if (auto s = check_keys(v, path, {"obj", "crease_angle"}, "an OBJ mesh"); !s) return s.error();
    const std::string op = join(path, "obj");
    if (!obj->is_string() || obj->get_ref<const std::string&>().empty())
      return expected(op, "the path of an OBJ file", *obj);
    ObjMesh mesh;
    mesh.path = obj->get<std::string>();
    if (mesh.path.find('\0') != std::string::npos)
      return fail(op, "a file path must not contain NUL characters");
    if (auto s = read_number_in(v, path, "crease_angle", mesh.crease_angle_deg, 0, 180); !s)
      return s.error();
    return MeshSpec{std::move(mesh)};
  }
  if (!shape) return fail(path, "missing key \"shape\" (or \"obj\")");
  static const Keys kShapes = {"sphere", "cube", "cylinder", "cone", "disk", "torus", "teapot"};
  auto k = get_choice(*shape, join(path, "shape"), "mesh shape", kShapes);
  if (!k) return k.error();
  MeshSpec spec;
  std::vector<SizeKey> sizes;
  std::vector<CountKey> counts;
  const Keys* keys = nullptr;
  switch (*k) {
    case 0: {
      auto& m = spec.emplace<SphereMesh>();
      keys = &kSphereKeys;
      sizes = {{"radius", &m.radius}};
      counts = {{"slices", &m.slices, 3}, {"stacks", &m.stacks, 2}};
      break;
    }
    case 1: {
      auto& m = spec.emplace<CubeMesh>();
      keys = &kCubeKeys;
      sizes = {{"size", &m.size}};
      break;
    }
    case 2: {
      auto& m = spec.emplace<CylinderMesh>();
      keys = &kCylinderKeys;
      sizes = {{"base_radius", &m.base_radius, true},
               {"top_radius", &m.top_radius, true},
               {"height", &m.height}};
      counts = {{"slices", &m.slices, 3}, {"stacks", &m.stacks, 1}};
      break;
    }
    case 3: {
      auto& m = spec.emplace<ConeMesh>();
      keys = &kConeKeys;
      sizes = {{"base_radius", &m.base_radius}, {"height", &m.height}};
      counts = {{"slices", &m.slices, 3}, {"stacks", &m.stacks, 1}};
      break;
    }
    case 4: {
      auto& m = spec.emplace<DiskMesh>();
      keys = &kDiskKeys;
      sizes = {{"inner_radius", &m.inner_radius, true}, {"outer_radius", &m.outer_radius}};
      counts = {{"slices", &m.slices, 3}, {"loops", &m.loops, 1}};
      break;
    }
    case 5: {
      auto& m = spec.emplace<TorusMesh>();
      keys = &kTorusKeys;
      sizes = {{"inner_radius", &m.inner_radius}, {"outer_radius", &m.outer_radius}};
      counts = {{"sides", &m.sides, 3}, {"rings", &m.rings, 3}};
      break;
    }
    default: {
      auto& m = spec.emplace<TeapotMesh>();
      keys = &kTeapotKeys;
      sizes = {{"size", &m.size}};
      counts = {{"grid", &m.grid, 1}};
      break;
    }
  }
  const std::string owner = "a " + (*shape).get<std::string>();
  if (auto s = check_keys(v, path, *keys, owner); !s) return s.error();
  for (const SizeKey& size : sizes)
    if (auto s = read_number_in(v, path, size.key, *size.target, 0, kHuge, !size.may_be_zero); !s)
      return s.error();
  for (const CountKey& count : counts)
    if (auto s = read_int(v, path, count.key, *count.target, count.lo, kMaxMeshCount); !s)
      return s.error();
  if (const auto* cylinder = std::get_if<CylinderMesh>(&spec);
      cylinder && cylinder->base_radius == 0 && cylinder->top_radius == 0)
    return fail(path, "a cylinder needs a nonzero base_radius or top_radius");
  if (const auto* disk = std::get_if<DiskMesh>(&spec);
      disk && !(disk->inner_radius < disk->outer_radius))
    return fail(path, "a disk needs inner_radius < outer_radius");
  if (const std::uint64_t triangles = triangle_bound(spec); triangles > kMaxMeshTriangles)
    return fail(path, "the mesh would have " + std::to_string(triangles) +
                          " triangles, more than " + std::to_string(kMaxMeshTriangles));
  return spec;
}

// What a node inherits from its parent: lit with front and back materials, or unlit.
struct Appearance {
  bool lit = true;
  render3d::Material front, back;
  Rgba8 color{255, 255, 255, 255};
};

Status parse_node(const json& v, const std::string& path, const MaterialTable& materials,
                  const Appearance& inherited, Node3d& node, Appearance& appearance) {
  if (!v.is_object()) return expected(path, "a node object", v);
  if (auto s = check_keys(v, path,
                          {"name", "transform", "mesh", "material", "back_material", "color",
                           "skin", "gltf", "children"},
                          "a node");
      !s)
    return s.error();
  if (const json* name = find(v, "name")) {
    if (!name->is_string()) return expected(join(path, "name"), "a string", *name);
    node.name = name->get<std::string>();
  }
  if (const json* ops = find(v, "transform")) {
    const std::string tp = join(path, "transform");
    if (!ops->is_array()) return expected(tp, "an array of OPs", *ops);
    for (std::size_t k = 0; k < ops->size(); ++k) {
      auto m = parse_node_op((*ops)[k], index(tp, k));
      if (!m) return m.error();
      node.transform = node.transform * *m;  // as GL calls: the last OP acts first
    }
  }
  if (const json* mesh = find(v, "mesh")) {
    auto m = parse_mesh(*mesh, join(path, "mesh"));
    if (!m) return m.error();
    node.mesh = std::move(*m);
  }
  appearance = inherited;
  const json* material = find(v, "material");
  const json* back = find(v, "back_material");
  const json* color = find(v, "color");
  if (color && (material || back))
    return fail(path,
                "a node is lit (\"material\", \"back_material\") or unlit (\"color\"), not both");
  if (material) {
    auto m = get_node_material(*material, join(path, "material"), materials);
    if (!m) return m.error();
    appearance.lit = true;
    appearance.front = appearance.back = *m;
  }
  if (back) {
    auto m = get_node_material(*back, join(path, "back_material"), materials);
    if (!m) return m.error();
    if (!appearance.lit) appearance.front = render3d::Material{};
    appearance.lit = true;
    appearance.back = *m;
  }
  if (color) {
    auto c = get_color(*color, join(path, "color"));
    if (!c) return c.error();
    appearance.lit = false;
    appearance.color = *c;
  }
  node.lit = appearance.lit;
  node.front = appearance.front;
  node.back = appearance.back;
  node.color = appearance.color;
  if (const json* children = find(v, "children"); children && !children->is_array())
    return expected(join(path, "children"), "an array of nodes", *children);
  return {};
}

// The node tree, depth first with an explicit stack, into `shape.nodes` in pre-order.
Status parse_nodes(const json& v, std::string_view path, const MaterialTable& materials,
                   Scene3dShape& shape, std::vector<PendingNodeKey>& gltf_nodes,
                   std::vector<PendingNodeKey>& skins, std::uint64_t& triangles) {
  if (!v.is_array()) return expected(path, "an array of nodes", v);
  struct Frame {
    const json* list;
    std::size_t next;
    int parent;
    std::string path;  // of the list
    Appearance appearance;
  };
  std::vector<Frame> stack;
  stack.push_back({&v, 0, -1, std::string(path), Appearance{}});
  while (!stack.empty()) {
    Frame& frame = stack.back();
    if (frame.next == frame.list->size()) {
      stack.pop_back();
      continue;
    }
    const std::size_t k = frame.next++;
    const std::string node_path = index(frame.path, k);
    if (shape.nodes.size() == kMaxNodes)
      return fail(node_path, "more than " + std::to_string(kMaxNodes) + " nodes");
    Node3d node;
    node.parent = frame.parent;
    node.place = node_path.substr(node_path.find("nodes"));
    Appearance appearance;
    const Appearance inherited = frame.appearance;  // copied: push_back below may move it
    const json& value = (*frame.list)[k];
    if (auto s = parse_node(value, node_path, materials, inherited, node, appearance); !s) return s;
    if (node.mesh) {
      triangles += triangle_bound(*node.mesh);
      if (triangles > kMaxShapeTriangles)
        return fail(join(node_path, "mesh"), "the shape's meshes would have more than " +
                                                 std::to_string(kMaxShapeTriangles) +
                                                 " triangles in all");
    }
    shape.nodes.push_back(std::move(node));
    if (const json* gltf = find(value, "gltf"))
      gltf_nodes.push_back({shape.nodes.size() - 1, gltf, join(node_path, "gltf")});
    if (const json* skin = find(value, "skin"))
      skins.push_back({shape.nodes.size() - 1, skin, join(node_path, "skin")});
    const json* children = find(value, "children");
    if (children && !children->empty()) {
      if (stack.size() >= std::size_t(kMaxNodeDepth))
        return fail(join(node_path, "children"),
                    "nodes nest more than " + std::to_string(kMaxNodeDepth) + " levels deep");
      stack.push_back(
          {children, 0, int(shape.nodes.size() - 1), join(node_path, "children"), appearance});
    }
  }
  return {};
}

}  // namespace

Result<Scene3dShape> parse_scene3d(const json& v, std::string_view path, std::string_view folder) {
  if (auto s = check_keys(v, path,
                          {"type", "region", "camera", "background", "depth_test", "shading",
                           "cull", "front_face", "light_model", "specular_model", "lights",
                           "materials", "nodes", "animations", "skinning"},
                          "a scene3d");
      !s)
    return s.error();
  Scene3dShape shape;
  if (const json* region = find(v, "region")) {
    const std::string rp = join(path, "region");
    if (!region->is_array() || region->size() != 4)
      return expected(rp, "[xmin, ymin, xmax, ymax]", *region);
    std::int64_t r[4];
    for (std::size_t k = 0; k < 4; ++k) {
      auto n = get_integer((*region)[k], index(rp, k), -kMaxImageSide, 2 * kMaxImageSide);
      if (!n) return n.error();
      r[k] = *n;
    }
    if (r[0] >= r[2] || r[1] >= r[3])
      return fail(rp, "expected xmin < xmax and ymin < ymax, got " + describe(*region));
    shape.whole_canvas = false;
    shape.xmin = r[0], shape.ymin = r[1], shape.xmax = r[2], shape.ymax = r[3];
  }
  if (const json* camera = find(v, "camera")) {
    auto c = parse_camera(*camera, join(path, "camera"));
    if (!c) return c.error();
    shape.camera = *c;
  }
  if (const json* background = find(v, "background"); background && !background->is_null()) {
    if (!background->is_string() && !background->is_array())
      return expected(join(path, "background"), "a colour or null", *background);
    auto c = get_color(*background, join(path, "background"));
    if (!c) return c.error();
    shape.background = *c;
  }
  if (auto s = read_bool(v, path, "depth_test", shape.depth_test); !s) return s.error();
  if (const json* shading = find(v, "shading")) {
    auto k = get_choice(*shading, join(path, "shading"), "shading", {"flat", "smooth", "phong"});
    if (!k) return k.error();
    constexpr render3d::ShadeModel kModels[] = {
        render3d::ShadeModel::flat, render3d::ShadeModel::smooth, render3d::ShadeModel::phong};
    shape.shading = kModels[*k];
  }
  if (const json* cull = find(v, "cull")) {
    auto k = get_choice(*cull, join(path, "cull"), "culling",
                        {"none", "back", "front", "front_and_back"});
    if (!k) return k.error();
    constexpr render3d::Faces kFaces[] = {render3d::Faces::back, render3d::Faces::back,
                                          render3d::Faces::front, render3d::Faces::front_and_back};
    shape.cull = *k != 0;
    shape.cull_faces = kFaces[*k];
  }
  if (const json* face = find(v, "front_face")) {
    auto k = get_choice(*face, join(path, "front_face"), "front face", {"ccw", "cw"});
    if (!k) return k.error();
    shape.front_face = *k == 0 ? render3d::FrontFace::ccw : render3d::FrontFace::cw;
  }
  if (const json* model = find(v, "light_model")) {
    auto m = parse_light_model(*model, join(path, "light_model"));
    if (!m) return m.error();
    shape.light_model = *m;
  }
  if (const json* model = find(v, "specular_model")) {
    auto k = get_choice(*model, join(path, "specular_model"), "specular model",
                        {"half_vector", "reflection_vector"});
    if (!k) return k.error();
    shape.specular_model =
        *k == 0 ? render3d::SpecularModel::half_vector : render3d::SpecularModel::reflection_vector;
  }
  if (const json* lights = find(v, "lights")) {
    const std::string lp = join(path, "lights");
    if (!lights->is_array()) return expected(lp, "an array of lights", *lights);
    if (lights->size() > std::size_t(render3d::kMaxLights))
      return fail(lp, "at most " + std::to_string(render3d::kMaxLights) + " lights, got " +
                          std::to_string(lights->size()));
    for (std::size_t k = 0; k < lights->size(); ++k) {
      auto light = parse_light((*lights)[k], index(lp, k));
      if (!light) return light.error();
      shape.lights.push_back(*light);
    }
  } else {
    // No "lights": one white headlight, travelling along the view direction.
    Light3d headlight;
    headlight.direction = shape.camera.center - shape.camera.eye;
    shape.lights.push_back(headlight);
  }
  MaterialTable materials;
  if (const json* table = find(v, "materials")) {
    auto t = parse_materials(*table, join(path, "materials"));
    if (!t) return t.error();
    materials = std::move(*t);
  }
  auto nodes = require(v, path, "nodes");
  if (!nodes) return nodes.error();
  std::vector<PendingNodeKey> gltf_nodes, skins;
  std::uint64_t triangles = 0;
  if (auto s =
          parse_nodes(**nodes, join(path, "nodes"), materials, shape, gltf_nodes, skins, triangles);
      !s)
    return s.error();
  if (auto s = parse_animated_parts(v, path, folder, gltf_nodes, skins, triangles, shape); !s)
    return s.error();
  return shape;
}

void resolve_obj_paths(std::vector<Shape>& shapes, std::string_view source_name) {
  if (source_name.empty() || source_name.front() == '<') return;  // "<stdin>": the working folder
  const std::filesystem::path folder = std::filesystem::path(source_name).parent_path();
  if (folder.empty()) return;
  std::vector<std::vector<Shape>*> pending = {&shapes};
  while (!pending.empty()) {
    std::vector<Shape>* list = pending.back();
    pending.pop_back();
    for (Shape& shape : *list) {
      if (auto* clip = std::get_if<ClipShape>(&shape)) pending.push_back(&clip->shapes);
      if (auto* group = std::get_if<GroupShape>(&shape)) pending.push_back(&group->shapes);
      if (auto* scene3d = std::get_if<Scene3dShape>(&shape))
        for (Node3d& node : scene3d->nodes)
          if (auto* obj = node.mesh ? std::get_if<ObjMesh>(&*node.mesh) : nullptr)
            if (std::filesystem::path(obj->path).is_relative())
              obj->path = (folder / obj->path).string();
    }
  }
}

}  // namespace rastrum::scene
