// The animated parts of the scene3d loader: meshes given as arrays, skins, clips and
// glTF files. They are read after the node tree, since they name nodes (and glTF files add
// nodes that clips may name).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rastrum/anim/keyframes.hpp"
#include "rastrum/anim/skinning.hpp"
#include "rastrum/gltf/gltf.hpp"
#include "rastrum/render3d/transform3d.hpp"
#include "scene/parse_p.hpp"
#include "scene/scene3d_p.hpp"
#include "scene/suggest_p.hpp"

namespace rastrum::scene {

using namespace parse_detail;

namespace {

constexpr std::size_t kMaxDataVertices = 1'000'000;

// [a, b, c, ...] of exactly n finite numbers.
template <std::size_t N>
Result<std::array<double, N>> get_numbers(const json& v, std::string_view path,
                                          std::string_view form) {
  if (!v.is_array() || v.size() != N) return expected(path, form, v);
  std::array<double, N> out{};
  for (std::size_t k = 0; k < N; ++k) {
    auto d = get_finite(v[k], index(path, k));
    if (!d) return d.error();
    out[k] = *d;
  }
  return out;
}

Status read_nonnegative(const json& object, std::string_view path, std::string_view key,
                        double& out) {
  if (const json* v = find(object, key)) {
    auto d = get_finite(*v, join(path, key));
    if (!d) return d.error();
    if (*d < 0) return fail(join(path, key), describe(*v) + " is negative");
    out = *d;
  }
  return {};
}

// Smooth normals, area-weighted, one per vertex (vertices are never split: their joints and
// weights stay theirs).
void add_smooth_normals(render3d::Mesh& mesh) {
  const std::size_t n = mesh.vertex_count();
  std::vector<double> sum(3 * n, 0.0);
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    double p[3][3];
    for (int c = 0; c < 3; ++c)
      for (int a = 0; a < 3; ++a)
        p[c][a] = mesh.positions[3 * i[c] + std::size_t(a)];
    const double u[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double w[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    const double f[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                         u[0] * w[1] - u[1] * w[0]};
    for (int c = 0; c < 3; ++c)
      for (int a = 0; a < 3; ++a)
        sum[3 * i[c] + std::size_t(a)] += f[a];
  }
  mesh.normals.resize(3 * n);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = sum[3 * k], y = sum[3 * k + 1], z = sum[3 * k + 2];
    const double length = std::sqrt(x * x + y * y + z * z);
    const bool ok = length > 0 && std::isfinite(length);
    mesh.normals[3 * k] = ok ? float(x / length) : 0.0f;
    mesh.normals[3 * k + 1] = ok ? float(y / length) : 0.0f;
    mesh.normals[3 * k + 2] = ok ? float(z / length) : 1.0f;
  }
}

// The node names of the shape: a name given to two nodes is ambiguous when it is used.
class NodeNames {
 public:
  explicit NodeNames(const Scene3dShape& shape) {
    for (std::size_t k = 0; k < shape.nodes.size(); ++k) {
      const std::string& name = shape.nodes[k].name;
      if (name.empty()) continue;
      auto [it, inserted] = index_.emplace(name, int(k));
      if (!inserted) it->second = -1;
    }
  }
  Result<int> find(const json& v, std::string_view path) const {
    if (!v.is_string()) return expected(path, "a node name", v);
    const auto& name = v.get_ref<const std::string&>();
    if (auto it = index_.find(name); it != index_.end()) {
      if (it->second < 0) return fail(path, "more than one node is named " + quote(name));
      return it->second;
    }
    std::vector<std::string_view> names;
    for (const auto& entry : index_)
      names.push_back(entry.first);
    std::string message = "no node is named " + quote(name);
    if (auto hint = detail::closest_match(name, std::span<const std::string_view>(names)))
      message += " (did you mean " + quote(*hint) + "?)";
    return fail(path, message);
  }

 private:
  std::map<std::string, int, std::less<>> index_;
};

Result<anim::Loop> get_loop(const json& v, std::string_view path) {
  auto k = get_choice(v, path, "loop mode", {"once", "repeat", "ping_pong"});
  if (!k) return k.error();
  constexpr anim::Loop kLoops[] = {anim::Loop::once, anim::Loop::repeat, anim::Loop::ping_pong};
  return kLoops[*k];
}

Result<anim::WeightPolicy> get_weight_policy(const json& v, std::string_view path) {
  auto k = get_choice(v, path, "weight policy", {"normalize", "reject"});
  if (!k) return k.error();
  return *k == 0 ? anim::WeightPolicy::normalize : anim::WeightPolicy::reject;
}

// A key's value for the track's path, into anim::Key's layout.
Result<std::array<double, 4>> get_key_value(const json& v, std::string_view path,
                                            anim::TrackPath what) {
  if (what == anim::TrackPath::rotation) {
    if (v.is_object()) {
      if (auto s = check_keys(v, path, {"quaternion"}, "a rotation"); !s) return s.error();
      auto q = require(v, path, "quaternion");
      if (!q) return q.error();
      auto xyzw = get_numbers<4>(**q, join(path, "quaternion"), "[x, y, z, w]");
      if (!xyzw) return xyzw.error();
      const auto& a = *xyzw;
      if (a[0] == 0 && a[1] == 0 && a[2] == 0 && a[3] == 0)
        return fail(join(path, "quaternion"), "expected a nonzero quaternion");
      return a;
    }
    auto a = get_numbers<4>(v, path, "[degrees, x, y, z] or {\"quaternion\": [x, y, z, w]}");
    if (!a) return a.error();
    const auto& r = *a;
    if (r[1] == 0 && r[2] == 0 && r[3] == 0)
      return fail(path, "expected a nonzero rotation axis, got [0, 0, 0]");
    const anim::Quat q = anim::from_axis_angle(r[0], {r[1], r[2], r[3]});
    return std::array<double, 4>{q.x, q.y, q.z, q.w};
  }
  if (what == anim::TrackPath::scale && v.is_number()) {
    auto s = get_finite(v, path);
    if (!s) return s.error();
    return std::array<double, 4>{*s, *s, *s, 0};
  }
  auto t =
      get_numbers<3>(v, path, what == anim::TrackPath::scale ? "s or [sx, sy, sz]" : "[x, y, z]");
  if (!t) return t.error();
  return std::array<double, 4>{(*t)[0], (*t)[1], (*t)[2], 0};
}

Result<std::array<double, 4>> get_tangent(const json& v, std::string_view path,
                                          anim::TrackPath what) {
  if (what == anim::TrackPath::rotation) return get_numbers<4>(v, path, "[x, y, z, w]");
  auto t = get_numbers<3>(v, path, "[x, y, z]");
  if (!t) return t.error();
  return std::array<double, 4>{(*t)[0], (*t)[1], (*t)[2], 0};
}

Result<anim::Track> parse_channel(const json& v, std::string_view path, const NodeNames& names,
                                  std::size_t& keys_left) {
  if (!v.is_object()) return expected(path, "a channel object", v);
  if (auto s = check_keys(v, path, {"node", "path", "interpolation", "keys"}, "a channel"); !s)
    return s.error();
  anim::Track track;
  auto node = require(v, path, "node");
  if (!node) return node.error();
  auto n = names.find(**node, join(path, "node"));
  if (!n) return n.error();
  track.node = *n;
  auto what = require(v, path, "path");
  if (!what) return what.error();
  auto k =
      get_choice(**what, join(path, "path"), "channel path", {"translation", "rotation", "scale"});
  if (!k) return k.error();
  constexpr anim::TrackPath kPaths[] = {anim::TrackPath::translation, anim::TrackPath::rotation,
                                        anim::TrackPath::scale};
  track.path = kPaths[*k];
  if (const json* interpolation = find(v, "interpolation")) {
    auto i = get_choice(*interpolation, join(path, "interpolation"), "interpolation",
                        {"step", "linear", "cubic"});
    if (!i) return i.error();
    constexpr anim::Interpolation kModes[] = {
        anim::Interpolation::step, anim::Interpolation::linear, anim::Interpolation::cubic};
    track.interpolation = kModes[*i];
  }
  const bool cubic = track.interpolation == anim::Interpolation::cubic;
  auto keys = require(v, path, "keys");
  if (!keys) return keys.error();
  const std::string kp = join(path, "keys");
  if (!(*keys)->is_array() || (*keys)->empty())
    return expected(kp, "a non-empty array of keys", **keys);
  if ((*keys)->size() > keys_left)
    return fail(kp, "more than " + std::to_string(kMaxKeys) + " keys in the shape's animations");
  keys_left -= (*keys)->size();
  std::optional<bool> with_tangents;
  for (std::size_t j = 0; j < (*keys)->size(); ++j) {
    const json& key_value = (**keys)[j];
    const std::string p = index(kp, j);
    if (!key_value.is_object()) return expected(p, "a key object", key_value);
    if (cubic) {
      if (auto s = check_keys(key_value, p, {"time", "value", "in_tangent", "out_tangent"},
                              "a cubic key");
          !s)
        return s.error();
    } else if (auto s = check_keys(key_value, p, {"time", "value"}, "a key"); !s) {
      return s.error();
    }
    anim::Key key;
    auto time = require(key_value, p, "time");
    if (!time) return time.error();
    auto t = get_finite(**time, join(p, "time"));
    if (!t) return t.error();
    if (*t < 0) return fail(join(p, "time"), describe(**time) + " is negative");
    if (j > 0 && !(*t > track.keys.back().time))
      return fail(join(p, "time"), "key times must increase strictly");
    key.time = *t;
    auto value = require(key_value, p, "value");
    if (!value) return value.error();
    auto val = get_key_value(**value, join(p, "value"), track.path);
    if (!val) return val.error();
    key.value = *val;
    if (cubic) {
      const json* in = find(key_value, "in_tangent");
      const json* out = find(key_value, "out_tangent");
      if (bool(in) != bool(out))
        return fail(p, "a cubic key gives both \"in_tangent\" and \"out_tangent\", or neither");
      if (with_tangents && *with_tangents != bool(in))
        return fail(p, "either every key of a cubic channel gives tangents, or none does");
      with_tangents = bool(in);
      if (in) {
        auto a = get_tangent(*in, join(p, "in_tangent"), track.path);
        if (!a) return a.error();
        auto b = get_tangent(*out, join(p, "out_tangent"), track.path);
        if (!b) return b.error();
        key.in_tangent = *a;
        key.out_tangent = *b;
      }
    }
    track.keys.push_back(key);
  }
  if (cubic && with_tangents && !*with_tangents) anim::set_catmull_rom_tangents(track);
  if (Status s = anim::check_track(track); !s) return fail(path, s.message());
  return track;
}

Result<anim::Clip> parse_clip(const json& v, std::string_view path, const NodeNames& names,
                              std::size_t& keys_left) {
  if (!v.is_object()) return expected(path, "an animation object", v);
  if (auto s = check_keys(v, path, {"name", "start", "speed", "duration", "loop", "channels"},
                          "an animation");
      !s)
    return s.error();
  anim::Clip clip;
  if (const json* name = find(v, "name")) {
    if (!name->is_string()) return expected(join(path, "name"), "a string", *name);
    clip.name = name->get<std::string>();
  }
  if (const json* start = find(v, "start")) {
    auto d = get_finite(*start, join(path, "start"));
    if (!d) return d.error();
    clip.start = *d;
  }
  if (const json* speed = find(v, "speed")) {
    auto d = get_finite(*speed, join(path, "speed"));
    if (!d) return d.error();
    if (!(*d > 0)) return fail(join(path, "speed"), describe(*speed) + " is not > 0");
    clip.speed = *d;
  }
  if (const json* loop = find(v, "loop")) {
    auto l = get_loop(*loop, join(path, "loop"));
    if (!l) return l.error();
    clip.loop = *l;
  }
  auto channels = require(v, path, "channels");
  if (!channels) return channels.error();
  const std::string cp = join(path, "channels");
  if (!(*channels)->is_array()) return expected(cp, "an array of channels", **channels);
  for (std::size_t k = 0; k < (*channels)->size(); ++k) {
    auto track = parse_channel((**channels)[k], index(cp, k), names, keys_left);
    if (!track) return track.error();
    clip.tracks.push_back(std::move(*track));
  }
  clip.duration = anim::end_time(clip);
  if (auto s = read_nonnegative(v, path, "duration", clip.duration); !s) return s.error();
  if (clip.loop != anim::Loop::once && !(clip.duration > 0))
    return fail(path, "a repeating animation needs a duration > 0");
  if (Status s = anim::check_clip(clip); !s) return fail(path, s.message());
  return clip;
}

Status parse_skin(const json& v, std::string_view path, std::size_t node_index,
                  const NodeNames& names, Scene3dShape& shape) {
  if (!v.is_object()) return expected(path, "a skin object with \"joints\"", v);
  if (auto s = check_keys(v, path, {"joints", "inverse_bind_matrices", "weights"}, "a skin"); !s)
    return s;
  Node3d& node = shape.nodes[node_index];
  DataMesh* data = node.mesh ? std::get_if<DataMesh>(&*node.mesh) : nullptr;
  if (!data || !data->weights)
    return fail(path, "a skinned node needs a mesh of arrays with \"joints\" and \"weights\"");
  auto joints = require(v, path, "joints");
  if (!joints) return joints.error();
  const std::string jp = join(path, "joints");
  if (!(*joints)->is_array() || (*joints)->empty())
    return expected(jp, "a non-empty array of node names", **joints);
  if ((*joints)->size() > anim::kMaxJoints)
    return fail(jp, "more than " + std::to_string(anim::kMaxJoints) + " joints");
  Skin3d skin;
  for (std::size_t k = 0; k < (*joints)->size(); ++k) {
    auto n = names.find((**joints)[k], index(jp, k));
    if (!n) return n.error();
    skin.joints.push_back(*n);
  }
  if (const json* matrices = find(v, "inverse_bind_matrices")) {
    const std::string mp = join(path, "inverse_bind_matrices");
    if (!matrices->is_array() || matrices->size() != skin.joints.size())
      return fail(mp, "expected one matrix per joint (" + std::to_string(skin.joints.size()) + ")");
    for (std::size_t k = 0; k < matrices->size(); ++k) {
      auto m = get_numbers<16>((*matrices)[k], index(mp, k), "16 numbers, row by row");
      if (!m) return m.error();
      Mat4 matrix;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
          matrix.m[r][c] = (*m)[std::size_t(4 * r + c)];
      skin.inverse_bind.push_back(matrix);
    }
  } else {
    // By default the mesh is modelled in the rest pose: each joint's rest world matrix, inverted.
    const std::vector<Mat4> world = world_transforms(shape);
    for (std::size_t k = 0; k < skin.joints.size(); ++k) {
      auto inverse = render3d::inverse(world[std::size_t(skin.joints[k])]);
      if (!inverse)
        return fail(index(jp, k), "the joint's rest matrix is singular, so it has no inverse");
      skin.inverse_bind.push_back(*inverse);
    }
  }
  anim::WeightPolicy policy = anim::WeightPolicy::normalize;
  if (const json* w = find(v, "weights")) {
    auto p = get_weight_policy(*w, join(path, "weights"));
    if (!p) return p.error();
    policy = *p;
  }
  anim::SkinWeights weights = *data->weights;
  if (Status s =
          anim::prepare_weights(weights, data->mesh->vertex_count(), skin.joints.size(), policy);
      !s)
    return fail(
        std::string(path.substr(0, path.size() - std::string_view(".skin").size())) + ".mesh",
        s.message());
  data->weights = std::make_shared<const anim::SkinWeights>(std::move(weights));
  node.skin = int(shape.skins.size());
  shape.skins.push_back(std::move(skin));
  return {};
}

std::string resolve_path(std::string_view folder, const std::string& file) {
  if (folder.empty() || std::filesystem::path(file).is_absolute()) return file;
  return (std::filesystem::path(folder) / file).string();
}

Status expand_gltf(const json& v, std::string_view path, std::size_t node_index,
                   std::string_view folder, std::uint64_t& triangles, Scene3dShape& shape) {
  std::string file;
  gltf::ImportOptions options;
  anim::Loop loop = anim::Loop::once;
  const json* animations = nullptr;
  std::string file_path = std::string(path);
  if (v.is_string()) {
    file = v.get<std::string>();
  } else if (v.is_object()) {
    if (auto s = check_keys(v, path, {"file", "scene", "animations", "loop", "weights"},
                            "a glTF reference");
        !s)
      return s;
    auto f = require(v, path, "file");
    if (!f) return f.error();
    file_path = join(path, "file");
    if (!(*f)->is_string()) return expected(file_path, "the path of a glTF file", **f);
    file = (*f)->get<std::string>();
    if (const json* scene = find(v, "scene")) {
      auto n = get_integer(*scene, join(path, "scene"), 0, 1 << 20);
      if (!n) return n.error();
      options.scene = int(*n);
    }
    animations = find(v, "animations");
    if (const json* l = find(v, "loop")) {
      auto mode = get_loop(*l, join(path, "loop"));
      if (!mode) return mode.error();
      loop = *mode;
    }
    if (const json* w = find(v, "weights")) {
      auto p = get_weight_policy(*w, join(path, "weights"));
      if (!p) return p.error();
      options.weights = *p;
    }
  } else {
    return expected(path, "a glTF file name or {\"file\": ...}", v);
  }
  if (file.empty() || file.find('\0') != std::string::npos)
    return fail(file_path, "expected the path of a glTF file");
  auto asset = gltf::import_file(resolve_path(folder, file), options);
  if (!asset) return fail(file_path, asset.error().message);

  // Which animations play: all by default, none for false, or those named.
  std::vector<bool> plays(asset->animations.size(), true);
  if (animations) {
    const std::string ap = join(path, "animations");
    if (animations->is_boolean()) {
      plays.assign(plays.size(), animations->get<bool>());
    } else if (animations->is_array()) {
      plays.assign(plays.size(), false);
      for (std::size_t k = 0; k < animations->size(); ++k) {
        const json& name = (*animations)[k];
        if (!name.is_string()) return expected(index(ap, k), "an animation name", name);
        bool found = false;
        for (std::size_t a = 0; a < asset->animations.size(); ++a)
          if (asset->animations[a].name == name.get_ref<const std::string&>())
            plays[a] = found = true;
        if (!found)
          return fail(index(ap, k),
                      "the file has no animation named " + quote(name.get<std::string>()));
      }
    } else {
      return expected(ap, "true, false or an array of animation names", *animations);
    }
  }

  const std::size_t base = shape.nodes.size();
  std::size_t primitives = 0;
  for (const gltf::Node& n : asset->nodes)
    if (n.mesh >= 0) primitives += asset->meshes[std::size_t(n.mesh)].primitives.size();
  if (base + asset->nodes.size() + primitives > kMaxNodes)
    return fail(file_path, "the file's nodes would make more than " + std::to_string(kMaxNodes) +
                               " nodes in the shape");
  const int skin_base = int(shape.skins.size());
  const std::string place = shape.nodes[node_index].place + ".gltf";
  for (std::size_t k = 0; k < asset->nodes.size(); ++k) {
    const gltf::Node& n = asset->nodes[k];
    Node3d node;
    node.name = n.name;
    node.parent = n.parent < 0 ? int(node_index) : int(base) + n.parent;
    if (n.has_matrix)
      node.transform = n.matrix;
    else
      node.trs = n.trs;
    node.place = place + ": nodes[" + std::to_string(k) + "]";
    shape.nodes.push_back(std::move(node));
  }
  for (std::size_t k = 0; k < asset->nodes.size(); ++k) {
    const gltf::Node& n = asset->nodes[k];
    if (n.mesh < 0) continue;
    const gltf::Mesh& mesh = asset->meshes[std::size_t(n.mesh)];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const gltf::Primitive& primitive = mesh.primitives[p];
      triangles += primitive.mesh.triangle_count();
      if (triangles > kMaxShapeTriangles)
        return fail(file_path, "the shape's meshes would have more than " +
                                   std::to_string(kMaxShapeTriangles) + " triangles in all");
      Node3d node;
      node.parent = int(base + k);
      DataMesh data;
      data.mesh = std::make_shared<const render3d::Mesh>(primitive.mesh);
      if (primitive.skinned && n.skin >= 0) {
        data.weights = std::make_shared<const anim::SkinWeights>(primitive.weights);
        node.skin = skin_base + n.skin;
      }
      node.mesh = MeshSpec{std::move(data)};
      if (primitive.material >= 0)
        node.front = node.back = asset->materials[std::size_t(primitive.material)].gl;
      node.place =
          place + ": meshes[" + std::to_string(n.mesh) + "].primitives[" + std::to_string(p) + "]";
      shape.nodes.push_back(std::move(node));
    }
  }
  for (const gltf::Skin& s : asset->skins) {
    Skin3d skin;
    for (int joint : s.joints)
      skin.joints.push_back(int(base) + joint);
    skin.inverse_bind = s.skeleton.inverse_bind;
    shape.skins.push_back(std::move(skin));
  }
  for (std::size_t a = 0; a < asset->animations.size(); ++a) {
    if (!plays[a]) continue;
    if (shape.clips.size() == kMaxClips)
      return fail(file_path, "more than " + std::to_string(kMaxClips) + " animations in the shape");
    anim::Clip clip = asset->animations[a];
    for (anim::Track& track : clip.tracks)
      track.node += int(base);
    clip.loop = loop;
    if (loop != anim::Loop::once && !(clip.duration > 0))
      return fail(file_path, "animation " + quote(clip.name) + " has no duration to repeat");
    shape.clips.push_back(std::move(clip));
  }
  return {};
}

}  // namespace

Result<MeshSpec> parse_data_mesh(const json& v, std::string_view path) {
  if (auto s = check_keys(v, path, {"positions", "normals", "triangles", "joints", "weights"},
                          "a mesh of arrays");
      !s)
    return s.error();
  render3d::Mesh mesh;
  auto positions = require(v, path, "positions");
  if (!positions) return positions.error();
  const std::string pp = join(path, "positions");
  if (!(*positions)->is_array() || (*positions)->empty())
    return expected(pp, "a non-empty array of [x, y, z]", **positions);
  const std::size_t n = (*positions)->size();
  if (n > kMaxDataVertices)
    return fail(pp, "more than " + std::to_string(kMaxDataVertices) + " vertices");
  mesh.positions.reserve(3 * n);
  for (std::size_t k = 0; k < n; ++k) {
    auto p = get_numbers<3>((**positions)[k], index(pp, k), "[x, y, z]");
    if (!p) return p.error();
    for (double c : *p) {
      if (std::abs(c) > 3.4e38) return fail(index(pp, k), "a coordinate beyond the range of float");
      mesh.positions.push_back(float(c));
    }
  }
  auto triangles = require(v, path, "triangles");
  if (!triangles) return triangles.error();
  const std::string tp = join(path, "triangles");
  if (!(*triangles)->is_array()) return expected(tp, "an array of [a, b, c]", **triangles);
  if ((*triangles)->size() > kMaxMeshTriangles)
    return fail(tp, "more than " + std::to_string(kMaxMeshTriangles) + " triangles");
  for (std::size_t k = 0; k < (*triangles)->size(); ++k) {
    const json& t = (**triangles)[k];
    if (!t.is_array() || t.size() != 3) return expected(index(tp, k), "[a, b, c]", t);
    for (std::size_t c = 0; c < 3; ++c) {
      auto i = get_integer(t[c], index(index(tp, k), c), 0, std::int64_t(n) - 1);
      if (!i) return i.error();
      mesh.indices.push_back(std::uint32_t(*i));
    }
  }
  if (const json* normals = find(v, "normals")) {
    const std::string np = join(path, "normals");
    if (!normals->is_array() || normals->size() != n)
      return fail(np, "expected one normal per position (" + std::to_string(n) + ")");
    for (std::size_t k = 0; k < n; ++k) {
      auto d = get_numbers<3>((*normals)[k], index(np, k), "[x, y, z]");
      if (!d) return d.error();
      const double length = std::sqrt((*d)[0] * (*d)[0] + (*d)[1] * (*d)[1] + (*d)[2] * (*d)[2]);
      if (!(length > 0) || !std::isfinite(length))
        return fail(index(np, k), "expected a nonzero normal");
      for (double c : *d)
        mesh.normals.push_back(float(c / length));
    }
  } else {
    add_smooth_normals(mesh);
  }
  const json* joints = find(v, "joints");
  const json* weights = find(v, "weights");
  if (bool(joints) != bool(weights))
    return fail(path, "a skinned mesh gives both \"joints\" and \"weights\"");
  DataMesh data;
  if (joints) {
    const std::string jp = join(path, "joints"), wp = join(path, "weights");
    if (!joints->is_array() || joints->size() != n)
      return fail(jp, "expected one list of joints per position (" + std::to_string(n) + ")");
    if (!weights->is_array() || weights->size() != n)
      return fail(wp, "expected one list of weights per position (" + std::to_string(n) + ")");
    anim::SkinWeights skin;
    skin.joints.resize(n);
    skin.weights.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const json& j = (*joints)[k];
      const json& w = (*weights)[k];
      const std::size_t count = j.is_array() ? j.size() : 0;
      if (count < 1 || count > std::size_t(anim::kMaxJointsPerVertex))
        return expected(index(jp, k), "an array of 1 to 4 joint indices", j);
      if (!w.is_array() || w.size() != count)
        return fail(index(wp, k), "expected " + std::to_string(count) +
                                      " weights, one per joint of joints[" + std::to_string(k) +
                                      "]");
      skin.joints[k].fill(0);
      skin.weights[k].fill(0);
      for (std::size_t c = 0; c < count; ++c) {
        auto i = get_integer(j[c], index(index(jp, k), c), 0, 65535);
        if (!i) return i.error();
        auto x = get_finite(w[c], index(index(wp, k), c));
        if (!x) return x.error();
        if (*x < 0) return fail(index(index(wp, k), c), describe(w[c]) + " is negative");
        skin.joints[k][c] = std::uint16_t(*i);
        skin.weights[k][c] = float(*x);
      }
    }
    data.weights = std::make_shared<const anim::SkinWeights>(std::move(skin));
  }
  data.mesh = std::make_shared<const render3d::Mesh>(std::move(mesh));
  return MeshSpec{std::move(data)};
}

Status parse_animated_parts(const json& v, std::string_view path, std::string_view folder,
                            const std::vector<PendingNodeKey>& gltf_nodes,
                            const std::vector<PendingNodeKey>& skins, std::uint64_t triangles,
                            Scene3dShape& shape) {
  for (const PendingNodeKey& pending : gltf_nodes)
    if (Status s =
            expand_gltf(*pending.value, pending.path, pending.node, folder, triangles, shape);
        !s)
      return s;
  const NodeNames names(shape);
  for (const PendingNodeKey& pending : skins)
    if (Status s = parse_skin(*pending.value, pending.path, pending.node, names, shape); !s)
      return s;
  // Skins of glTF files are checked the same way as written ones.
  for (std::size_t k = 0; k < shape.skins.size(); ++k) {
    const Skin3d& skin = shape.skins[k];
    for (const Node3d& node : shape.nodes)
      if (node.skin == int(k) && node.mesh)
        if (const auto* data = std::get_if<DataMesh>(&*node.mesh); data && data->weights)
          for (const auto& j : data->weights->joints)
            for (std::uint16_t joint : j)
              if (joint >= skin.joints.size())
                return fail(join(path, node.place),
                            "a vertex names joint " + std::to_string(joint) + " of a skin with " +
                                std::to_string(skin.joints.size()) + " joints");
  }
  if (const json* animations = find(v, "animations")) {
    const std::string ap = join(path, "animations");
    if (!animations->is_array()) return expected(ap, "an array of animations", *animations);
    if (animations->size() + shape.clips.size() > kMaxClips)
      return fail(ap, "more than " + std::to_string(kMaxClips) + " animations in the shape");
    std::size_t keys_left = kMaxKeys;
    for (const anim::Clip& clip : shape.clips)
      for (const anim::Track& track : clip.tracks)
        keys_left -= std::min(keys_left, track.keys.size());
    for (std::size_t k = 0; k < animations->size(); ++k) {
      auto clip = parse_clip((*animations)[k], index(ap, k), names, keys_left);
      if (!clip) return clip.error();
      shape.clips.push_back(std::move(*clip));
    }
  }
  if (const json* skinning = find(v, "skinning")) {
    auto k = get_choice(*skinning, join(path, "skinning"), "skinning method",
                        {"linear_blend", "dual_quaternion"});
    if (!k) return k.error();
    shape.skinning =
        *k == 0 ? anim::SkinningMethod::linear_blend : anim::SkinningMethod::dual_quaternion;
  }
  return {};
}

std::string source_folder(std::string_view source_name) {
  if (source_name.empty() || source_name.front() == '<') return {};
  return std::filesystem::path(source_name).parent_path().string();
}

}  // namespace rastrum::scene
