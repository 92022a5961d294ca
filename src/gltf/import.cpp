// glTF 2.0 import. tinygltf parses the JSON and the GLB container and decodes data: URIs;
// everything else (accessor bounds, types, indices, the node trees, skins, animations) is
// checked here, without trusting what tinygltf let through. docs/gltf.md describes the
// mapping and the limits.
#include "rastrum/gltf/gltf.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <utility>

#include "rastrum/anim/quaternion.hpp"

#include <tiny_gltf.h>

namespace rastrum::gltf {
namespace {

namespace tg = tinygltf;

constexpr int kMaxJsonDepth = 64;
constexpr std::uint64_t kMaxVertices = 3 * kMaxTriangles;  // over all primitives

std::string str(std::size_t v) {
  return std::to_string(v);
}
std::string str(int v) {
  return std::to_string(v);
}

// ---------------------------------------------------------------------------------------
// Input checks made before tinygltf sees the bytes.

// The deepest nesting of arrays and objects in JSON text (strings skipped). tinygltf
// converts `extras` and `extensions` recursively, so deep nesting is refused up front.
int json_depth(const char* text, std::size_t size) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > kMaxJsonDepth) return deepest;
    } else if (c == ']' || c == '}') {
      if (depth > 0) --depth;
    }
  }
  return deepest;
}

std::uint32_t le32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
         (std::uint32_t(p[3]) << 24);
}

// The GLB container: header, JSON chunk, optional BIN chunk, all inside the bytes given.
// On success `json` and `json_size` locate the JSON chunk.
Status check_glb(std::span<const std::uint8_t> bytes, const std::string& name, const char** json,
                 std::size_t* json_size) {
  auto fail = [&](const std::string& what) { return make_error(name + ": " + what); };
  if (bytes.size() < 20) return fail("a GLB file is at least 20 bytes; this one is shorter");
  const std::uint32_t version = le32(bytes.data() + 4);
  const std::uint32_t length = le32(bytes.data() + 8);
  const std::uint32_t json_length = le32(bytes.data() + 12);
  const std::uint32_t json_type = le32(bytes.data() + 16);
  if (version != 2) return fail("GLB version " + std::to_string(version) + ", expected 2");
  if (length > bytes.size())
    return fail("the GLB header gives a length of " + std::to_string(length) +
                " bytes, but the file has " + str(bytes.size()) + " (truncated?)");
  if (json_type != 0x4E4F534Au) return fail("the first GLB chunk is not JSON");
  const std::uint64_t json_end = 20ull + json_length;
  if (json_length == 0 || json_end > length)
    return fail("the GLB JSON chunk's length " + std::to_string(json_length) +
                " runs past the file's end");
  if (json_end < length) {
    if (json_end + 8 > length) return fail("the GLB BIN chunk's header is cut off");
    const std::uint32_t bin_length = le32(bytes.data() + json_end);
    const std::uint32_t bin_type = le32(bytes.data() + json_end + 4);
    if (bin_type != 0x004E4942u) return fail("the second GLB chunk is not BIN");
    if (json_end + 8 + bin_length > length)
      return fail("the GLB BIN chunk's length " + std::to_string(bin_length) +
                  " runs past the file's end");
    if (bin_length < 4 || bin_length % 4 != 0)
      return fail("the GLB BIN chunk's length " + std::to_string(bin_length) +
                  " is not a positive multiple of 4");
  }
  *json = reinterpret_cast<const char*>(bytes.data() + 20);
  *json_size = json_length;
  return {};
}

// ---------------------------------------------------------------------------------------
// tinygltf callbacks: files only inside base_dir, bounded in size; images not decoded.

struct FsState {
  std::string base_dir;  // "" refuses every file
  std::string refused;   // why the last file was refused
};

// The part of `path` below base_dir, when it names a file inside it: relative, without
// "..", "." or empty components (tinygltf joins base_dir + "/" + uri).
bool inside_base(const FsState& fs, const std::string& path, std::string* rel) {
  if (fs.base_dir.empty()) return false;
  const std::string prefix = fs.base_dir.back() == '/' ? fs.base_dir : fs.base_dir + "/";
  if (path.size() <= prefix.size() || path.compare(0, prefix.size(), prefix) != 0) return false;
  *rel = path.substr(prefix.size());
  if (rel->empty() || (*rel)[0] == '/' || rel->find('\\') != std::string::npos) return false;
  std::size_t start = 0;
  while (start <= rel->size()) {
    std::size_t end = rel->find('/', start);
    if (end == std::string::npos) end = rel->size();
    const std::string part = rel->substr(start, end - start);
    if (part.empty() || part == "." || part == "..") return false;
    start = end + 1;
  }
  return true;
}

// Images are not imported, so image files are not read at all: tinygltf takes a missing
// image as a warning, not an error.
bool image_file(const std::string& path) {
  const auto dot = path.rfind('.');
  if (dot == std::string::npos) return false;
  std::string ext = path.substr(dot + 1);
  for (char& c : ext)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == "png" || ext == "jpg" || ext == "jpeg" || ext == "ktx2" || ext == "webp" ||
         ext == "gif" || ext == "bmp";
}

bool fs_exists(const std::string& path, void* user) {
  auto* fs = static_cast<FsState*>(user);
  if (image_file(path)) return false;
  std::string rel;
  if (!inside_base(*fs, path, &rel)) {
    fs->refused = fs->base_dir.empty()
                      ? "external files are not read when importing from memory"
                      : "external files must lie inside the file's folder (no absolute "
                        "paths, no \"..\")";
    return false;
  }
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::string fs_expand(const std::string& path, void*) {
  return path;
}

bool fs_read(std::vector<unsigned char>* out, std::string* err, const std::string& path,
             void* user) {
  auto* fs = static_cast<FsState*>(user);
  std::string rel;
  if (!inside_base(*fs, path, &rel)) {
    if (err) *err += "refused";
    return false;
  }
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxFileBytes) {
    fs->refused = ec ? "cannot read it" : "it is larger than " + str(kMaxFileBytes) + " bytes";
    if (err) *err += fs->refused;
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (err) *err += "cannot open";
    return false;
  }
  out->resize(std::size_t(size));
  if (size > 0) in.read(reinterpret_cast<char*>(out->data()), std::streamsize(size));
  if (!in) {
    out->clear();
    if (err) *err += "cannot read";
    return false;
  }
  return true;
}

bool fs_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is not supported";
  return false;
}

bool skip_image(tg::Image*, const int, std::string*, std::string*, int, int, const unsigned char*,
                int, void* user) {
  *static_cast<bool*>(user) = true;
  return true;
}

// ---------------------------------------------------------------------------------------
// Accessors.

int component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2:
      return 4;
    case TINYGLTF_TYPE_MAT3:
      return 9;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "an unknown type";
  }
}

const char* component_name(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return "FLOAT";
    default:
      return "an unknown component type";
  }
}

// What an attribute (or other use) accepts.
struct Spec {
  std::vector<int> types;  // TINYGLTF_TYPE_*
  bool float_ok = true;
  bool normalized_ok = false;         // UNSIGNED_BYTE/UNSIGNED_SHORT with normalized: true
  bool signed_normalized_ok = false;  // BYTE/SHORT with normalized: true
  bool integer_ok = false;            // UNSIGNED_BYTE/UNSIGNED_SHORT, not normalized
  bool uint_ok = false;               // UNSIGNED_INT, not normalized (indices)
};

// An accessor whose layout has been checked: element i, component c is at
// base + i * stride + c * component size.
struct View {
  const std::uint8_t* base = nullptr;  // null: all zeros (no buffer view)
  std::size_t count = 0;
  std::size_t stride = 0;
  int components = 0;
  int component_type = 0;
  bool normalized = false;
};

double read_component(const View& v, std::size_t i, int c) {
  if (!v.base) return 0;
  const std::uint8_t* p =
      v.base + i * v.stride + std::size_t(c) * std::size_t(component_size(v.component_type));
  switch (v.component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double x = double(std::int8_t(p[0]));
      return v.normalized ? std::max(x / 127.0, -1.0) : x;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return v.normalized ? p[0] / 255.0 : double(p[0]);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double x = double(std::int16_t(std::uint16_t(p[0] | (p[1] << 8))));
      return v.normalized ? std::max(x / 32767.0, -1.0) : x;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const double x = double(std::uint16_t(p[0] | (p[1] << 8)));
      return v.normalized ? x / 65535.0 : x;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return double(le32(p));
    default: {
      const std::uint32_t bits = le32(p);
      float f;
      std::memcpy(&f, &bits, 4);
      return double(f);
    }
  }
}

struct Importer {
  const tg::Model& m;
  std::string name;
  ImportOptions options;
  Asset asset;
  std::vector<int> node_map;  // glTF node index -> Asset::nodes index, or -1
  std::uint64_t vertices = 0, triangles = 0, keys = 0;
  std::set<std::string> warned;

  Error fail(const std::string& place, const std::string& what) const {
    return make_error(name + ": " + place + ": " + what);
  }
  void warn(const std::string& text) {
    if (warned.insert(text).second) asset.warnings.push_back(text);
  }

  // Checks accessor `index` against `spec` and its buffer view and buffer.
  Result<View> view(int index, const std::string& place, const Spec& spec) const {
    if (index < 0 || std::size_t(index) >= m.accessors.size())
      return fail(place, "accessor " + str(index) + " does not exist (the file has " +
                             str(m.accessors.size()) + ")");
    const tg::Accessor& a = m.accessors[std::size_t(index)];
    const std::string acc = "accessor " + str(index);
    if (a.sparse.isSparse)
      return fail(place, acc + " is sparse; sparse accessors are not supported");
    const int csize = component_size(a.componentType);
    const int comps = component_count(a.type);
    if (csize == 0) return fail(place, acc + " has an unknown component type");
    if (comps == 0) return fail(place, acc + " has an unknown type");
    if (std::find(spec.types.begin(), spec.types.end(), a.type) == spec.types.end())
      return fail(place, acc + " is " + type_name(a.type) + ", which this use does not accept");
    const int ct = a.componentType;
    bool ok = false;
    if (ct == TINYGLTF_COMPONENT_TYPE_FLOAT)
      ok = spec.float_ok;
    else if (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
             ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
      ok = a.normalized ? spec.normalized_ok : spec.integer_ok || spec.uint_ok;
    else if (ct == TINYGLTF_COMPONENT_TYPE_BYTE || ct == TINYGLTF_COMPONENT_TYPE_SHORT)
      ok = a.normalized && spec.signed_normalized_ok;
    else if (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      ok = !a.normalized && spec.uint_ok;
    if (!ok)
      return fail(place, acc + " has components of type " + component_name(ct) +
                             (a.normalized ? " (normalized)" : "") +
                             ", which this use does not accept");
    if (a.count == 0) return fail(place, acc + " has no elements");
    if (a.count > std::size_t(UINT32_MAX))
      return fail(place, acc + " has " + str(a.count) + " elements, too many");
    View v;
    v.count = a.count;
    v.components = comps;
    v.component_type = ct;
    v.normalized = a.normalized;
    const std::uint64_t element = std::uint64_t(csize) * std::uint64_t(comps);
    if (a.bufferView < 0) return v;  // glTF: all zeros
    if (std::size_t(a.bufferView) >= m.bufferViews.size())
      return fail(place,
                  acc + " names buffer view " + str(a.bufferView) + ", which does not exist");
    const tg::BufferView& bv = m.bufferViews[std::size_t(a.bufferView)];
    const std::string bvn = "buffer view " + str(a.bufferView);
    if (bv.buffer < 0 || std::size_t(bv.buffer) >= m.buffers.size())
      return fail(place, bvn + " names buffer " + str(bv.buffer) + ", which does not exist");
    const tg::Buffer& b = m.buffers[std::size_t(bv.buffer)];
    const std::uint64_t stride = bv.byteStride == 0 ? element : std::uint64_t(bv.byteStride);
    if (stride < element)
      return fail(place, bvn + "'s byte stride " + str(bv.byteStride) + " is less than " + acc +
                             "'s element size " + std::to_string(element));
    if (stride > 252) return fail(place, bvn + "'s byte stride is over 252");
    if (bv.byteOffset > b.data.size() || bv.byteLength > b.data.size() - bv.byteOffset)
      return fail(place, bvn + " reads past the end of buffer " + str(bv.buffer));
    const std::uint64_t end =
        std::uint64_t(a.byteOffset) + stride * (std::uint64_t(a.count) - 1) + element;
    if (a.byteOffset > bv.byteLength || end > bv.byteLength)
      return fail(place, acc + " reads past the end of " + bvn);
    v.base = b.data.data() + bv.byteOffset + a.byteOffset;
    v.stride = std::size_t(stride);
    return v;
  }

  // All components of a float-valued accessor (normalized integers converted), checked
  // to be finite.
  // `limit` bounds how many elements are read (the first ones).
  Result<std::vector<float>> floats(int index, const std::string& place, const Spec& spec,
                                    int* components = nullptr, std::size_t limit = SIZE_MAX) const {
    auto v = view(index, place, spec);
    if (!v) return v.error();
    const std::size_t count = std::min(v->count, limit);
    std::vector<float> out;
    out.reserve(count * std::size_t(v->components));
    for (std::size_t i = 0; i < count; ++i)
      for (int c = 0; c < v->components; ++c) {
        const double x = read_component(*v, i, c);
        if (!std::isfinite(x) || std::fabs(x) > double(std::numeric_limits<float>::max()))
          return fail(place,
                      "accessor " + str(index) + " element " + str(i) + " is not a finite number");
        out.push_back(float(x));
      }
    if (components) *components = v->components;
    return out;
  }

  Status import_all() {
    if (m.nodes.size() > kMaxNodes)
      return make_error(name + ": " + str(m.nodes.size()) + " nodes, more than the limit of " +
                        str(kMaxNodes));
    if (m.skins.size() > kMaxNodes || m.meshes.size() > kMaxNodes ||
        m.materials.size() > kMaxNodes || m.animations.size() > kMaxNodes)
      return make_error(name + ": more meshes, materials, skins or animations than " +
                        str(kMaxNodes));
    for (const std::string& ext : m.extensionsRequired) {
      if (ext.rfind("KHR_materials_", 0) == 0 || ext == "KHR_texture_transform")
        warn("extension " + ext + " is required by the file but ignored");
      else
        return make_error(name + ": the file requires extension " + ext +
                          ", which is not supported");
    }
    for (const std::string& ext : m.extensionsUsed)
      warn("extension " + ext + " is ignored");
    if (!m.images.empty() || !m.textures.empty()) warn("textures and images are not imported");
    if (!m.cameras.empty()) warn("cameras are not imported");
    if (!m.lights.empty()) warn("lights are not imported");
    if (Status s = materials(); !s) return s;
    if (Status s = meshes(); !s) return s;
    if (Status s = nodes(); !s) return s;
    if (Status s = skins(); !s) return s;
    if (Status s = animations(); !s) return s;
    return {};
  }

  // -------------------------------------------------------------------------------------
  // Materials: pbrMetallicRoughness onto GL's model (docs/gltf.md gives the reasoning).

  Status materials() {
    for (std::size_t i = 0; i < m.materials.size(); ++i) {
      const tg::Material& src = m.materials[i];
      const std::string place = "materials[" + str(i) + "]";
      const auto& pbr = src.pbrMetallicRoughness;
      std::vector<double> base_factor = pbr.baseColorFactor, emissive = src.emissiveFactor;
      if (base_factor.empty()) base_factor = {1, 1, 1, 1};
      if (emissive.empty()) emissive = {0, 0, 0};
      if (base_factor.size() != 4) return fail(place, "baseColorFactor must have 4 numbers");
      if (emissive.size() != 3) return fail(place, "emissiveFactor must have 3 numbers");
      auto unit = [](double x) { return std::isfinite(x) ? std::clamp(x, 0.0, 1.0) : 0.0; };
      double base[4];
      for (int c = 0; c < 4; ++c)
        base[c] = unit(base_factor[std::size_t(c)]);
      const double metallic = unit(pbr.metallicFactor);
      const double roughness = unit(pbr.roughnessFactor);
      Material out;
      out.name = src.name;
      render3d::Material& gl = out.gl;
      const float alpha = float(base[3]);
      gl.diffuse = {float(base[0] * (1 - metallic)), float(base[1] * (1 - metallic)),
                    float(base[2] * (1 - metallic)), alpha};
      gl.ambient = gl.diffuse;
      gl.specular = {float(0.04 + (base[0] - 0.04) * metallic),
                     float(0.04 + (base[1] - 0.04) * metallic),
                     float(0.04 + (base[2] - 0.04) * metallic), alpha};
      gl.emission = {float(unit(emissive[0])), float(unit(emissive[1])), float(unit(emissive[2])),
                     alpha};
      // Beckmann roughness alpha = roughness^2 against the Blinn-Phong exponent with the
      // same highlight width: n = 2 / alpha^2 - 2.
      const double a = roughness * roughness;
      gl.shininess = a > 0 ? std::clamp(2 / (a * a) - 2, 0.0, 128.0) : 128.0;
      out.double_sided = src.doubleSided;
      if (src.alphaMode == "BLEND")
        out.blend = true;
      else if (src.alphaMode == "MASK")
        warn(place + ": alphaMode MASK is imported as OPAQUE");
      else if (src.alphaMode != "OPAQUE" && !src.alphaMode.empty())
        return fail(place, "unknown alphaMode \"" + src.alphaMode + "\"");
      if (pbr.baseColorTexture.index >= 0 || pbr.metallicRoughnessTexture.index >= 0 ||
          src.normalTexture.index >= 0 || src.occlusionTexture.index >= 0 ||
          src.emissiveTexture.index >= 0)
        warn("textures and images are not imported");
      for (const auto& ext : src.extensions)
        warn("material extension " + ext.first + " is ignored");
      asset.materials.push_back(std::move(out));
    }
    return {};
  }

  // -------------------------------------------------------------------------------------
  // Meshes.

  // The vertex and triangle counts the accessors announce, summed before anything is read.
  Status budget() {
    auto count_of = [&](int accessor) -> std::uint64_t {
      return accessor >= 0 && std::size_t(accessor) < m.accessors.size()
                 ? std::uint64_t(m.accessors[std::size_t(accessor)].count)
                 : 0;
    };
    for (std::size_t i = 0; i < m.meshes.size(); ++i)
      for (std::size_t p = 0; p < m.meshes[i].primitives.size(); ++p) {
        const tg::Primitive& prim = m.meshes[i].primitives[p];
        if (prim.mode < TINYGLTF_MODE_TRIANGLES) continue;
        const std::string place = "meshes[" + str(i) + "].primitives[" + str(p) + "]";
        auto it = prim.attributes.find("POSITION");
        const std::uint64_t n = it == prim.attributes.end() ? 0 : count_of(it->second);
        const std::uint64_t corners = prim.indices >= 0 ? count_of(prim.indices) : n;
        vertices += n;
        triangles +=
            prim.mode == TINYGLTF_MODE_TRIANGLES ? corners / 3 : (corners >= 3 ? corners - 2 : 0);
        if (vertices > kMaxVertices)
          return fail(place, "more than " + std::to_string(kMaxVertices) +
                                 " vertices over all meshes, beyond the limit");
        if (triangles > kMaxTriangles)
          return fail(place, "more than " + std::to_string(kMaxTriangles) +
                                 " triangles over all meshes, beyond the limit");
      }
    return {};
  }

  Status meshes() {
    if (Status s = budget(); !s) return s;
    for (std::size_t i = 0; i < m.meshes.size(); ++i) {
      const tg::Mesh& src = m.meshes[i];
      Mesh out;
      out.name = src.name;
      for (std::size_t p = 0; p < src.primitives.size(); ++p) {
        const std::string place = "meshes[" + str(i) + "].primitives[" + str(p) + "]";
        Primitive prim;
        bool skip = false;
        if (Status s = primitive(src.primitives[p], place, prim, skip); !s) return s;
        if (!skip) out.primitives.push_back(std::move(prim));
      }
      if (!src.weights.empty()) warn("morph targets are not imported");
      asset.meshes.push_back(std::move(out));
    }
    return {};
  }

  Status primitive(const tg::Primitive& src, const std::string& place, Primitive& out, bool& skip) {
    const int mode = src.mode;
    if (mode >= TINYGLTF_MODE_POINTS && mode <= TINYGLTF_MODE_LINE_STRIP) {
      warn(place + ": points and lines are not imported");
      skip = true;
      return {};
    }
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN)
      return fail(place, "unknown mode " + str(mode));
    if (src.material < -1 || src.material >= int(asset.materials.size()))
      return fail(place, "material " + str(src.material) + " does not exist");
    out.material = src.material;
    if (!src.targets.empty()) warn("morph targets are not imported");

    auto attr = [&](const char* key) {
      auto it = src.attributes.find(key);
      return it == src.attributes.end() ? -2 : it->second;
    };
    for (const auto& a : src.attributes) {
      const std::string& k = a.first;
      if (k != "POSITION" && k != "NORMAL" && k != "TEXCOORD_0" && k != "COLOR_0" &&
          k != "JOINTS_0" && k != "WEIGHTS_0")
        warn("attribute " + k + " is ignored");
    }
    const int position = attr("POSITION");
    if (position == -2) return fail(place, "the POSITION attribute is missing");
    auto pos_view = view(position, place + ".attributes.POSITION", Spec{{TINYGLTF_TYPE_VEC3}});
    if (!pos_view) return pos_view.error();
    const std::size_t n = pos_view->count;

    // Indices, then triangles.
    std::vector<std::uint32_t> idx;
    std::size_t count = n;
    View iv;
    if (src.indices >= 0) {
      Spec is{{TINYGLTF_TYPE_SCALAR}};
      is.float_ok = false;
      is.integer_ok = true;
      is.uint_ok = true;
      auto v = view(src.indices, place + ".indices", is);
      if (!v) return v.error();
      iv = *v;
      count = iv.count;
    } else if (src.indices < -1) {
      return fail(place, "accessor " + str(src.indices) + " does not exist");
    }
    std::uint64_t tris = 0;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      if (count % 3 != 0)
        return fail(place, str(count) + " vertices for TRIANGLES, not a multiple of 3");
      tris = count / 3;
    } else {
      tris = count >= 3 ? count - 2 : 0;
    }
    render3d::Mesh mesh;
    auto load = [&](const char* key, int index, const Spec& spec, std::vector<float>& dst,
                    int* comps) -> Status {
      const std::string at = place + ".attributes." + key;
      auto v = view(index, at, spec);
      if (!v) return v.error();
      if (v->count != n)
        return fail(at, "accessor " + str(index) + " has " + str(v->count) +
                            " elements, but POSITION has " + str(n));
      auto values = floats(index, at, spec, comps);
      if (!values) return values.error();
      dst = std::move(*values);
      return {};
    };
    if (Status s = load("POSITION", position, Spec{{TINYGLTF_TYPE_VEC3}}, mesh.positions, nullptr);
        !s)
      return s;
    if (int k = attr("NORMAL"); k != -2) {
      if (Status s = load("NORMAL", k, Spec{{TINYGLTF_TYPE_VEC3}}, mesh.normals, nullptr); !s)
        return s;
      for (std::size_t v = 0; v < n; ++v) {
        float* q = &mesh.normals[3 * v];
        const double len =
            std::sqrt(double(q[0]) * q[0] + double(q[1]) * q[1] + double(q[2]) * q[2]);
        if (len > 0 && std::isfinite(len)) {
          for (int c = 0; c < 3; ++c)
            q[c] = float(q[c] / len);
        } else {
          q[0] = 0, q[1] = 0, q[2] = 1;
        }
      }
    }
    Spec uv{{TINYGLTF_TYPE_VEC2}};
    uv.normalized_ok = true;
    if (int k = attr("TEXCOORD_0"); k != -2)
      if (Status s = load("TEXCOORD_0", k, uv, mesh.texcoords, nullptr); !s) return s;
    Spec color{{TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}};
    color.normalized_ok = true;
    if (int k = attr("COLOR_0"); k != -2) {
      std::vector<float> c;
      int comps = 0;
      if (Status s = load("COLOR_0", k, color, c, &comps); !s) return s;
      mesh.colors.resize(4 * n);
      for (std::size_t v = 0; v < n; ++v)
        for (int j = 0; j < 4; ++j)
          mesh.colors[4 * v + std::size_t(j)] =
              j < comps ? c[std::size_t(comps) * v + std::size_t(j)] : 1.0f;
    }
    const int joints = attr("JOINTS_0"), weights = attr("WEIGHTS_0");
    if ((joints == -2) != (weights == -2))
      return fail(place, "JOINTS_0 and WEIGHTS_0 must come together");
    if (joints != -2) {
      Spec js{{TINYGLTF_TYPE_VEC4}};
      js.float_ok = false;
      js.integer_ok = true;
      std::vector<float> j, w;
      if (Status s = load("JOINTS_0", joints, js, j, nullptr); !s) return s;
      Spec ws{{TINYGLTF_TYPE_VEC4}};
      ws.normalized_ok = true;
      if (Status s = load("WEIGHTS_0", weights, ws, w, nullptr); !s) return s;
      out.skinned = true;
      out.weights.joints.resize(n);
      out.weights.weights.resize(n);
      for (std::size_t v = 0; v < n; ++v)
        for (std::size_t c = 0; c < 4; ++c) {
          out.weights.joints[v][c] = std::uint16_t(j[4 * v + c]);
          out.weights.weights[v][c] = w[4 * v + c];
        }
      // Joint indices are checked against the skin that uses the mesh, not here.
      constexpr std::size_t kAnyJoint = std::size_t(1) << 16;
      if (Status s = anim::prepare_weights(out.weights, n, kAnyJoint, options.weights); !s) {
        // "skin weights: vertex 3: ..." -> "vertex 3: ...": the place says whose weights.
        std::string message = s.message();
        if (const std::size_t at = message.find("vertex "); at != std::string::npos)
          message = message.substr(at);
        return fail(place + ".attributes.WEIGHTS_0", message);
      }
    }

    idx.resize(count);
    for (std::size_t k = 0; k < count; ++k) {
      if (src.indices >= 0) {
        const double x = read_component(iv, k, 0);
        if (x >= double(n))
          return fail(place + ".indices", "index " + str(k) + " is " +
                                              std::to_string(std::uint64_t(x)) + ", beyond the " +
                                              str(n) + " vertices");
        idx[k] = std::uint32_t(x);
      } else {
        idx[k] = std::uint32_t(k);
      }
    }
    mesh.indices.reserve(3 * tris);
    for (std::uint64_t t = 0; t < tris; ++t) {
      const std::size_t i = std::size_t(t);
      std::uint32_t a, b, c;
      if (mode == TINYGLTF_MODE_TRIANGLES) {
        a = idx[3 * i], b = idx[3 * i + 1], c = idx[3 * i + 2];
      } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        // glTF: {v_i, v_(i + 1 + i % 2), v_(i + 2 - i % 2)}, as GL's strips.
        a = idx[i], b = idx[i + 1 + i % 2], c = idx[i + 2 - i % 2];
      } else {
        a = idx[0], b = idx[i + 1], c = idx[i + 2];
      }
      mesh.indices.push_back(a);
      mesh.indices.push_back(b);
      mesh.indices.push_back(c);
    }
    if (mesh.normals.empty()) flat_normals(mesh, out);
    if (Status s = render3d::check_mesh(mesh); !s) return fail(place, s.message());
    out.mesh = std::move(mesh);
    return {};
  }

  // Faceted normals, as glTF prescribes without NORMAL: every triangle gets its own three
  // vertices.
  static void flat_normals(render3d::Mesh& mesh, Primitive& prim) {
    render3d::Mesh flat;
    anim::SkinWeights w;
    const std::size_t corners = mesh.indices.size();
    flat.positions.reserve(3 * corners);
    flat.normals.reserve(3 * corners);
    for (std::size_t k = 0; k < corners; ++k) {
      const std::size_t v = mesh.indices[k];
      for (int c = 0; c < 3; ++c)
        flat.positions.push_back(mesh.positions[3 * v + std::size_t(c)]);
      if (!mesh.texcoords.empty())
        for (int c = 0; c < 2; ++c)
          flat.texcoords.push_back(mesh.texcoords[2 * v + std::size_t(c)]);
      if (!mesh.colors.empty())
        for (int c = 0; c < 4; ++c)
          flat.colors.push_back(mesh.colors[4 * v + std::size_t(c)]);
      if (prim.skinned) {
        w.joints.push_back(prim.weights.joints[v]);
        w.weights.push_back(prim.weights.weights[v]);
      }
      flat.indices.push_back(std::uint32_t(k));
    }
    for (std::size_t t = 0; t < corners / 3; ++t) {
      const float* p = &flat.positions[9 * t];
      const double ux = double(p[3]) - p[0], uy = double(p[4]) - p[1], uz = double(p[5]) - p[2];
      const double vx = double(p[6]) - p[0], vy = double(p[7]) - p[1], vz = double(p[8]) - p[2];
      double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
      const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
      if (len > 0 && std::isfinite(len)) {
        nx /= len, ny /= len, nz /= len;
      } else {
        nx = 0, ny = 0, nz = 1;
      }
      for (int k = 0; k < 3; ++k) {
        flat.normals.push_back(float(nx));
        flat.normals.push_back(float(ny));
        flat.normals.push_back(float(nz));
      }
    }
    mesh = std::move(flat);
    if (prim.skinned) prim.weights = std::move(w);
  }

  // -------------------------------------------------------------------------------------
  // Nodes: the chosen scene's trees in pre-order, walked with an explicit stack.

  Status nodes() {
    const std::size_t count = m.nodes.size();
    for (std::size_t i = 0; i < count; ++i)
      for (int c : m.nodes[i].children)
        if (c < 0 || std::size_t(c) >= count)
          return fail("nodes[" + str(i) + "]", "child " + str(c) + " does not exist");
    std::vector<int> roots;
    std::string scene_place;
    int scene = options.scene;
    if (scene < -1) return make_error(name + ": scene " + str(scene) + " does not exist");
    if (scene == -1) scene = m.defaultScene >= 0 ? m.defaultScene : (m.scenes.empty() ? -1 : 0);
    if (scene >= 0) {
      if (std::size_t(scene) >= m.scenes.size())
        return make_error(name + ": scene " + str(scene) + " does not exist (the file has " +
                          str(m.scenes.size()) + ")");
      scene_place = "scenes[" + str(scene) + "]";
      roots = m.scenes[std::size_t(scene)].nodes;
      for (int r : roots)
        if (r < 0 || std::size_t(r) >= count)
          return fail(scene_place, "node " + str(r) + " does not exist");
    } else {
      // No scene: every node that is nobody's child is a root.
      std::vector<char> child(count, 0);
      for (const auto& n : m.nodes)
        for (int c : n.children)
          child[std::size_t(c)] = 1;
      for (std::size_t i = 0; i < count; ++i)
        if (!child[i]) roots.push_back(int(i));
      scene_place = "nodes";
    }
    node_map.assign(count, -1);
    std::vector<std::pair<int, int>> stack;  // (glTF node, new parent)
    for (auto it = roots.rbegin(); it != roots.rend(); ++it)
      stack.emplace_back(*it, -1);
    while (!stack.empty()) {
      const auto [src_index, parent] = stack.back();
      stack.pop_back();
      const std::string place = "nodes[" + str(src_index) + "]";
      if (node_map[std::size_t(src_index)] >= 0)
        return fail(place, "is reached twice from " + scene_place + " (the nodes must form trees)");
      const int index = int(asset.nodes.size());
      node_map[std::size_t(src_index)] = index;
      const tg::Node& src = m.nodes[std::size_t(src_index)];
      Node out;
      out.name = src.name;
      out.parent = parent;
      if (Status s = transform(src, place, out); !s) return s;
      if (src.mesh < -1 || src.mesh >= int(asset.meshes.size()))
        return fail(place, "mesh " + str(src.mesh) + " does not exist");
      if (src.skin < -1 || src.skin >= int(m.skins.size()))
        return fail(place, "skin " + str(src.skin) + " does not exist");
      out.mesh = src.mesh;
      out.skin = src.skin;
      if (src.camera >= 0) warn("cameras are not imported");
      asset.nodes.push_back(std::move(out));
      for (auto it = src.children.rbegin(); it != src.children.rend(); ++it)
        stack.emplace_back(*it, index);
    }
    return {};
  }

  Status transform(const tg::Node& src, const std::string& place, Node& out) const {
    auto finite = [](const std::vector<double>& v) {
      return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    };
    if (!finite(src.matrix) || !finite(src.translation) || !finite(src.rotation) ||
        !finite(src.scale))
      return fail(place, "the transform has a number that is not finite");
    if (!src.matrix.empty()) {
      if (src.matrix.size() != 16) return fail(place, "matrix must have 16 numbers");
      out.has_matrix = true;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
          out.matrix.m[std::size_t(r)][std::size_t(c)] = src.matrix[std::size_t(c * 4 + r)];
      return {};
    }
    if (!src.translation.empty()) {
      if (src.translation.size() != 3) return fail(place, "translation must have 3 numbers");
      out.trs.translation = {src.translation[0], src.translation[1], src.translation[2]};
    }
    if (!src.rotation.empty()) {
      if (src.rotation.size() != 4) return fail(place, "rotation must have 4 numbers");
      const anim::Quat q{src.rotation[3], src.rotation[0], src.rotation[1], src.rotation[2]};
      if (!(anim::norm(q) > 0)) return fail(place, "rotation is the zero quaternion");
      out.trs.rotation = q;
    }
    if (!src.scale.empty()) {
      if (src.scale.size() != 3) return fail(place, "scale must have 3 numbers");
      out.trs.scale = {src.scale[0], src.scale[1], src.scale[2]};
    }
    out.matrix = anim::to_matrix(out.trs);
    return {};
  }

  // -------------------------------------------------------------------------------------
  // Skins.

  Status skins() {
    for (std::size_t i = 0; i < m.skins.size(); ++i) {
      const tg::Skin& src = m.skins[i];
      const std::string place = "skins[" + str(i) + "]";
      Skin out;
      out.name = src.name;
      if (src.joints.empty()) return fail(place, "a skin needs at least one joint");
      if (src.joints.size() > anim::kMaxJoints)
        return fail(place, str(src.joints.size()) + " joints, more than the limit of " +
                               str(anim::kMaxJoints));
      std::vector<int> position(asset.nodes.size(), -1);  // new node -> joint
      for (std::size_t j = 0; j < src.joints.size(); ++j) {
        const int g = src.joints[j];
        if (g < 0 || std::size_t(g) >= m.nodes.size())
          return fail(place,
                      "joint " + str(j) + " names node " + str(g) + ", which does not exist");
        const int node = node_map[std::size_t(g)];
        if (node < 0)
          return fail(place,
                      "joint " + str(j) + " (nodes[" + str(g) + "]) is not in the imported scene");
        if (position[std::size_t(node)] >= 0)
          return fail(place, "joint " + str(j) + " (nodes[" + str(g) + "]) is listed twice");
        position[std::size_t(node)] = int(j);
        out.joints.push_back(node);
      }
      for (std::size_t j = 0; j < out.joints.size(); ++j) {
        int p = asset.nodes[std::size_t(out.joints[j])].parent;
        while (p >= 0 && position[std::size_t(p)] < 0)
          p = asset.nodes[std::size_t(p)].parent;
        const int parent = p >= 0 ? position[std::size_t(p)] : -1;
        if (parent > int(j))
          return fail(place, "joint " + str(j) + "'s parent joint " + str(parent) +
                                 " comes after it (joints must list parents first)");
        out.skeleton.parents.push_back(parent);
      }
      out.skeleton.inverse_bind.assign(out.joints.size(), Mat4::identity());
      if (src.inverseBindMatrices >= 0) {
        const std::string at = place + ".inverseBindMatrices";
        auto iv = view(src.inverseBindMatrices, at, Spec{{TINYGLTF_TYPE_MAT4}});
        if (!iv) return iv.error();
        if (iv->count < out.joints.size())
          return fail(at, "accessor " + str(src.inverseBindMatrices) + " has " + str(iv->count) +
                              " matrices for " + str(out.joints.size()) + " joints");
        auto v = floats(src.inverseBindMatrices, at, Spec{{TINYGLTF_TYPE_MAT4}}, nullptr,
                        out.joints.size());
        if (!v) return v.error();
        for (std::size_t j = 0; j < out.joints.size(); ++j)
          for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c)
              out.skeleton.inverse_bind[j].m[std::size_t(r)][std::size_t(c)] =
                  (*v)[16 * j + std::size_t(c * 4 + r)];
      } else if (src.inverseBindMatrices < -1) {
        return fail(place, "accessor " + str(src.inverseBindMatrices) + " does not exist");
      }
      asset.skins.push_back(std::move(out));
    }
    // Every skinned primitive's joints must exist in the skin of each node that uses it.
    for (std::size_t n = 0; n < asset.nodes.size(); ++n) {
      const Node& node = asset.nodes[n];
      if (node.mesh < 0) continue;
      const Mesh& mesh = asset.meshes[std::size_t(node.mesh)];
      for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
        const Primitive& prim = mesh.primitives[p];
        if (!prim.skinned) continue;
        const std::string place = "meshes[" + str(node.mesh) + "].primitives[" + str(p) + "]";
        if (node.skin < 0) {
          warn(place + ": skinned, but drawn by a node without a skin");
          continue;
        }
        const std::size_t joints = asset.skins[std::size_t(node.skin)].joints.size();
        for (std::size_t v = 0; v < prim.weights.joints.size(); ++v)
          for (int c = 0; c < 4; ++c)
            if (prim.weights.weights[v][std::size_t(c)] > 0 &&
                prim.weights.joints[v][std::size_t(c)] >= joints)
              return fail(place + ".attributes.JOINTS_0",
                          "vertex " + str(v) + " names joint " +
                              str(int(prim.weights.joints[v][std::size_t(c)])) + ", but skin " +
                              str(node.skin) + " has " + str(joints) + " joints");
      }
    }
    return {};
  }

  // -------------------------------------------------------------------------------------
  // Animations.

  Status animations() {
    for (std::size_t i = 0; i < m.animations.size(); ++i) {
      const tg::Animation& src = m.animations[i];
      const std::string aplace = "animations[" + str(i) + "]";
      anim::Clip clip;
      clip.name = src.name;
      clip.loop = anim::Loop::once;
      for (std::size_t k = 0; k < src.channels.size(); ++k) {
        const tg::AnimationChannel& ch = src.channels[k];
        const std::string place = aplace + ".channels[" + str(k) + "]";
        anim::Track track;
        if (ch.target_path == "translation")
          track.path = anim::TrackPath::translation;
        else if (ch.target_path == "rotation")
          track.path = anim::TrackPath::rotation;
        else if (ch.target_path == "scale")
          track.path = anim::TrackPath::scale;
        else if (ch.target_path == "weights") {
          warn(place + ": morph target weights are not animated");
          continue;
        } else {
          return fail(place, "unknown target path \"" + ch.target_path + "\"");
        }
        if (ch.target_node < 0) {
          warn(place + ": a channel without a target node is ignored");
          continue;
        }
        if (std::size_t(ch.target_node) >= m.nodes.size())
          return fail(place, "node " + str(ch.target_node) + " does not exist");
        const int node = node_map[std::size_t(ch.target_node)];
        if (node < 0) {
          warn(place + ": animates a node outside the imported scene; ignored");
          continue;
        }
        if (asset.nodes[std::size_t(node)].has_matrix)
          return fail(place, "animates nodes[" + str(ch.target_node) +
                                 "], which has a matrix (glTF forbids it)");
        track.node = node;
        if (ch.sampler < 0 || std::size_t(ch.sampler) >= src.samplers.size())
          return fail(place, "sampler " + str(ch.sampler) + " does not exist");
        const tg::AnimationSampler& s = src.samplers[std::size_t(ch.sampler)];
        const std::string splace = aplace + ".samplers[" + str(ch.sampler) + "]";
        int per_key = 1;
        if (s.interpolation == "LINEAR" || s.interpolation.empty())
          track.interpolation = anim::Interpolation::linear;
        else if (s.interpolation == "STEP")
          track.interpolation = anim::Interpolation::step;
        else if (s.interpolation == "CUBICSPLINE") {
          track.interpolation = anim::Interpolation::cubic;
          per_key = 3;
        } else {
          return fail(splace, "unknown interpolation \"" + s.interpolation + "\"");
        }
        auto in_view = view(s.input, splace + ".input", Spec{{TINYGLTF_TYPE_SCALAR}});
        if (!in_view) return in_view.error();
        keys += in_view->count;
        if (keys > kMaxKeys)
          return fail(splace, "more than " + std::to_string(kMaxKeys) +
                                  " keys over all animations, beyond the limit");
        auto times = floats(s.input, splace + ".input", Spec{{TINYGLTF_TYPE_SCALAR}});
        if (!times) return times.error();
        const bool rotation = track.path == anim::TrackPath::rotation;
        Spec out_spec{{rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3}};
        if (rotation) out_spec.normalized_ok = out_spec.signed_normalized_ok = true;
        auto out_view = view(s.output, splace + ".output", out_spec);
        if (!out_view) return out_view.error();
        const std::size_t nkeys = times->size();
        if (out_view->count != nkeys * std::size_t(per_key))
          return fail(splace, "output accessor " + str(s.output) + " has " + str(out_view->count) +
                                  " elements for " + str(nkeys) + " keys" +
                                  (per_key == 3 ? " (CUBICSPLINE needs 3 per key)" : ""));
        auto values = floats(s.output, splace + ".output", out_spec);
        if (!values) return values.error();
        const std::size_t comps = rotation ? 4 : 3;
        track.keys.resize(nkeys);
        for (std::size_t t = 0; t < nkeys; ++t) {
          anim::Key& key = track.keys[t];
          key.time = (*times)[t];
          if (t > 0 && !(key.time > track.keys[t - 1].time))
            return fail(splace + ".input", "key " + str(t) + "'s time does not increase");
          auto get = [&](std::size_t element, std::array<double, 4>& dst) {
            for (std::size_t c = 0; c < comps; ++c)
              dst[c] = (*values)[element * comps + c];
          };
          if (per_key == 3) {
            get(3 * t, key.in_tangent);
            get(3 * t + 1, key.value);
            get(3 * t + 2, key.out_tangent);
          } else {
            get(t, key.value);
          }
        }
        if (Status st = anim::check_track(track); !st) return fail(splace, st.message());
        clip.tracks.push_back(std::move(track));
      }
      clip.duration = anim::end_time(clip);
      asset.animations.push_back(std::move(clip));
    }
    return {};
  }
};

std::string first_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
    text.pop_back();
  return text;
}

Result<Asset> import_bytes(std::span<const std::uint8_t> bytes, const std::string& base_dir,
                           const std::string& name, const ImportOptions& options) {
  if (bytes.empty()) return make_error(name + ": the file is empty");
  if (bytes.size() > kMaxFileBytes)
    return make_error(name + ": the file is larger than " + str(kMaxFileBytes) + " bytes");
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  const char* json = reinterpret_cast<const char*>(bytes.data());
  std::size_t json_size = bytes.size();
  if (binary)
    if (Status s = check_glb(bytes, name, &json, &json_size); !s) return s.error();
  if (json_depth(json, json_size) > kMaxJsonDepth)
    return make_error(name + ": the JSON nests deeper than " + str(kMaxJsonDepth) + " levels");

  FsState fs{base_dir, ""};
  bool had_images = false;
  tg::TinyGLTF loader;
  loader.SetFsCallbacks(tg::FsCallbacks{&fs_exists, &fs_expand, &fs_read, &fs_write, &fs});
  loader.SetImageLoader(&skip_image, &had_images);
  loader.SetStoreOriginalJSONForExtrasAndExtensions(false);
  tg::Model model;
  std::string err, warn;
  bool ok = false;
  if (binary)
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                     static_cast<unsigned int>(bytes.size()), base_dir);
  else
    ok = loader.LoadASCIIFromString(&model, &err, &warn, json, static_cast<unsigned int>(json_size),
                                    base_dir);
  if (!ok) {
    std::string why = first_line(err.empty() ? "tinygltf cannot read it" : err);
    if (!fs.refused.empty() && err.find("File ") != std::string::npos)
      why += " (" + fs.refused + ")";
    return make_error(name + ": " + why);
  }
  Importer importer{model, name, options, {}, {}, 0, 0, 0, {}};
  if (Status s = importer.import_all(); !s) return s.error();
  if (had_images) importer.warn("textures and images are not imported");
  return std::move(importer.asset);
}

}  // namespace

Result<Asset> import_memory(std::span<const std::uint8_t> bytes, const std::string& base_dir,
                            const std::string& name, const ImportOptions& options) {
  try {
    return import_bytes(bytes, base_dir, name, options);
  } catch (const std::bad_alloc&) {
    return make_error(name + ": out of memory");
  } catch (const std::exception& e) {
    return make_error(name + ": " + e.what());
  } catch (...) {
    return make_error(name + ": the file cannot be read");
  }
}

Result<Asset> import_file(const std::string& path, const ImportOptions& options) {
  try {
    const std::filesystem::path p(path);
    const std::string name = p.filename().string();
    std::error_code ec;
    const auto status = std::filesystem::status(p, ec);
    if (!std::filesystem::exists(status)) return make_error(path + ": no such file");
    if (!std::filesystem::is_regular_file(status)) return make_error(path + ": not a regular file");
    const auto size = std::filesystem::file_size(p, ec);
    if (ec) return make_error(path + ": cannot read the file");
    if (size > kMaxFileBytes)
      return make_error(name + ": the file is larger than " + str(kMaxFileBytes) + " bytes");
    std::ifstream in(p, std::ios::binary);
    if (!in) return make_error(path + ": cannot open the file");
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
    if (size > 0) in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size));
    if (!in) return make_error(path + ": cannot read the file");
    std::string dir = p.parent_path().string();
    if (dir.empty()) dir = ".";
    return import_memory(bytes, dir, name, options);
  } catch (const std::exception& e) {
    return make_error(path + ": " + e.what());
  } catch (...) {
    return make_error(path + ": the file cannot be read");
  }
}

}  // namespace rastrum::gltf
