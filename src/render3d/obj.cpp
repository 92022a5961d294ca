// Wavefront OBJ through tinyobjloader. A first pass over the text checks what the loader
// accepts silently (numbers that do not parse, indices past the vertices defined, the
// triangle budget) so that such errors name their line; tinyobjloader then parses and
// triangulates, and the (v, vt, vn) triples of the faces become the mesh's vertices.
#include <tiny_obj_loader.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <new>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "rastrum/render3d/mesh.hpp"

namespace rastrum::render3d {
namespace {

constexpr std::uint64_t kMaxTriangles = 10'000'000;
constexpr std::uint64_t kMaxFileBytes = std::uint64_t(1) << 30;

// Splits at "\n", "\r\n" and a lone "\r", as tinyobjloader does, so line numbers agree.
template <class Visit>
void for_each_line(std::string_view text, Visit&& visit) {
  std::size_t start = 0, number = 1;
  while (start < text.size()) {
    std::size_t end = start;
    while (end < text.size() && text[end] != '\n' && text[end] != '\r')
      ++end;
    visit(text.substr(start, end - start), number);
    if (end < text.size() && text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n')
      ++end;
    start = end + 1;
    ++number;
  }
}

std::vector<std::string_view> tokens_of(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
      ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t')
      ++j;
    if (j > i) tokens.push_back(line.substr(i, j - i));
    i = j;
  }
  return tokens;
}

bool is_number(std::string_view token) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  double value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size() && std::isfinite(value);
}

bool parse_index(std::string_view token, long long& value) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size();
}

struct Counts {
  std::uint64_t v = 0, vt = 0, vn = 0;
};

// One reference of a face corner ("3", "3/1", "3//2", "3/1/2"): each index present must
// be non-zero and name an element that exists (a negative one counts back from the last
// element defined so far, a positive one may refer anywhere in the file).
std::string check_corner(std::string_view token, const Counts& so_far, const Counts& total) {
  std::array<std::string_view, 3> parts{};
  int count = 0;
  std::size_t start = 0;
  for (;;) {
    const std::size_t slash = token.find('/', start);
    if (count == 3) return "face corner '" + std::string(token) + "' has more than three parts";
    parts[count++] = token.substr(start, slash == std::string_view::npos ? slash : slash - start);
    if (slash == std::string_view::npos) break;
    start = slash + 1;
  }
  const std::array<const char*, 3> names{"vertex", "texture coordinate", "normal"};
  const std::array<std::uint64_t, 3> before{so_far.v, so_far.vt, so_far.vn};
  const std::array<std::uint64_t, 3> all{total.v, total.vt, total.vn};
  for (int k = 0; k < count; ++k) {
    if (parts[k].empty()) {
      if (k == 0) return "face corner '" + std::string(token) + "' has no vertex index";
      continue;
    }
    long long index = 0;
    if (!parse_index(parts[k], index))
      return std::string(names[k]) + " index '" + std::string(parts[k]) + "' is not an integer";
    const bool in_range = index > 0 ? std::uint64_t(index) <= all[k]
                                    : index < 0 && std::uint64_t(-(index + 1)) < before[k];
    if (!in_range)
      return std::string(names[k]) + " index " + std::to_string(index) + " is out of range (" +
             std::to_string(index < 0 ? before[k] : all[k]) + " defined)";
  }
  return {};
}

std::string located(std::string_view name, std::size_t line, const std::string& what) {
  return std::string(name) + ":" + std::to_string(line) + ": " + what;
}

// The checks tinyobjloader leaves out; empty when the text passes.
std::string precheck(std::string_view text, std::string_view name) {
  Counts total;
  for_each_line(text, [&](std::string_view line, std::size_t) {
    const std::vector<std::string_view> t = tokens_of(line);
    if (t.empty()) return;
    if (t[0] == "v") ++total.v;
    if (t[0] == "vt") ++total.vt;
    if (t[0] == "vn") ++total.vn;
  });
  Counts so_far;
  std::uint64_t triangles = 0, faces = 0;
  std::string error;
  for_each_line(text, [&](std::string_view line, std::size_t number) {
    if (!error.empty()) return;
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    std::vector<std::string_view> t = tokens_of(line);
    if (t.empty()) return;
    const std::string_view keyword = t[0];
    auto check_numbers = [&](std::size_t minimum, std::size_t maximum) {
      const std::size_t n = t.size() - 1;
      if (n < minimum || n > maximum) {
        std::string what = "'";
        what.append(keyword).append("' takes ").append(std::to_string(minimum));
        if (minimum != maximum) what.append(" to ").append(std::to_string(maximum));
        what.append(" numbers, not ").append(std::to_string(n));
        error = located(name, number, what);
        return;
      }
      for (std::size_t k = 1; k < t.size(); ++k)
        if (!is_number(t[k])) {
          std::string what = "'";
          what.append(t[k]).append("' is not a finite number");
          error = located(name, number, what);
          return;
        }
    };
    if (keyword == "v") {
      check_numbers(3, 7);
      ++so_far.v;
    } else if (keyword == "vt") {
      check_numbers(1, 3);
      ++so_far.vt;
    } else if (keyword == "vn") {
      check_numbers(3, 3);
      ++so_far.vn;
    } else if (keyword == "f") {
      if (t.size() < 4) {
        error = located(name, number, "a face needs at least 3 corners");
        return;
      }
      for (std::size_t k = 1; k < t.size(); ++k) {
        const std::string what = check_corner(t[k], so_far, total);
        if (!what.empty()) {
          error = located(name, number, what);
          return;
        }
      }
      ++faces;
      triangles += t.size() - 3;
      if (triangles > kMaxTriangles)
        error = located(name, number, "more than the limit of 10^7 triangles");
    }
  });
  if (error.empty() && faces == 0) error = std::string(name) + ": no faces";
  return error;
}

struct Corner {
  int v, vt, vn;
  bool operator==(const Corner&) const = default;
};
struct CornerHash {
  std::size_t operator()(const Corner& c) const {
    std::uint64_t h = std::uint32_t(c.v);
    h = h * 0x9e3779b97f4a7c15ull ^ std::uint32_t(c.vt);
    h = h * 0x9e3779b97f4a7c15ull ^ std::uint32_t(c.vn);
    return std::size_t(h ^ (h >> 32));
  }
};

// Vertices made from corners, one per distinct (v, vt, vn).
struct MeshBuilder {
  Mesh mesh;
  std::unordered_map<Corner, std::uint32_t, CornerHash> ids;

  void add(const Corner& corner, const tinyobj::attrib_t& attrib, bool texcoords, bool colors) {
    auto [it, inserted] = ids.try_emplace(corner, std::uint32_t(mesh.vertex_count()));
    if (inserted) {
      const std::size_t v = std::size_t(corner.v);
      mesh.positions.insert(mesh.positions.end(),
                            {float(attrib.vertices[3 * v]), float(attrib.vertices[3 * v + 1]),
                             float(attrib.vertices[3 * v + 2])});
      if (corner.vn >= 0) {
        const std::size_t n = std::size_t(corner.vn);
        const double x = attrib.normals[3 * n], y = attrib.normals[3 * n + 1],
                     z = attrib.normals[3 * n + 2];
        const double length = std::sqrt(x * x + y * y + z * z);
        mesh.normals.insert(mesh.normals.end(),
                            {float(x / length), float(y / length), float(z / length)});
      }
      if (texcoords) {
        if (corner.vt >= 0) {
          const std::size_t t = std::size_t(corner.vt);
          mesh.texcoords.insert(mesh.texcoords.end(), {float(attrib.texcoords[2 * t]),
                                                       float(attrib.texcoords[2 * t + 1])});
        } else {
          mesh.texcoords.insert(mesh.texcoords.end(), {0.0f, 0.0f});
        }
      }
      if (colors)
        mesh.colors.insert(mesh.colors.end(),
                           {float(attrib.colors[3 * v]), float(attrib.colors[3 * v + 1]),
                            float(attrib.colors[3 * v + 2]), 1.0f});
    }
    mesh.indices.push_back(it->second);
  }
};

bool usable_normal(const tinyobj::attrib_t& attrib, int index) {
  if (index < 0 || 3 * std::size_t(index) + 2 >= attrib.normals.size()) return false;
  const double x = attrib.normals[3 * std::size_t(index)];
  const double y = attrib.normals[3 * std::size_t(index) + 1];
  const double z = attrib.normals[3 * std::size_t(index) + 2];
  const double length = std::sqrt(x * x + y * y + z * z);
  return length > 0 && std::isfinite(length);
}

void append(Mesh& into, const Mesh& from) {
  const std::uint32_t offset = std::uint32_t(into.vertex_count());
  into.positions.insert(into.positions.end(), from.positions.begin(), from.positions.end());
  into.normals.insert(into.normals.end(), from.normals.begin(), from.normals.end());
  into.texcoords.insert(into.texcoords.end(), from.texcoords.begin(), from.texcoords.end());
  into.colors.insert(into.colors.end(), from.colors.begin(), from.colors.end());
  for (std::uint32_t i : from.indices)
    into.indices.push_back(i + offset);
}

Result<Mesh> parse_named(std::string_view text, std::string_view name, const ObjOptions& options) {
  if (std::string error = precheck(text, name); !error.empty()) return make_error(error);

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warning, error;
  bool loaded = false;
  try {
    std::istringstream stream{std::string(text)};
    loaded = tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &error, &stream,
                              /*readMatFn=*/nullptr, /*triangulate=*/true,
                              /*default_vcols_fallback=*/false);
  } catch (const std::bad_alloc&) {
    return make_error(std::string(name) + ": out of memory while parsing");
  } catch (const std::exception& e) {
    return make_error(std::string(name) + ": " + e.what());
  }
  if (!loaded) {
    while (!error.empty() && (error.back() == '\n' || error.back() == '.'))
      error.pop_back();
    return make_error(std::string(name) + ": " + (error.empty() ? "unreadable OBJ" : error));
  }

  const std::size_t vertex_count = attrib.vertices.size() / 3;
  const bool colors = !attrib.colors.empty() && attrib.colors.size() == attrib.vertices.size();
  bool texcoords = false;
  for (const tinyobj::shape_t& shape : shapes)
    for (const tinyobj::index_t& index : shape.mesh.indices)
      if (index.texcoord_index >= 0) texcoords = true;

  // Faces whose corners all carry normals keep them; the others get crease-angle normals.
  MeshBuilder given, generated;
  for (const tinyobj::shape_t& shape : shapes) {
    const std::vector<tinyobj::index_t>& indices = shape.mesh.indices;
    std::size_t at = 0;
    for (unsigned char corners : shape.mesh.num_face_vertices) {
      if (corners != 3 || at + 3 > indices.size())
        return make_error(std::string(name) + ": a face was not triangulated");
      std::array<Corner, 3> face{};
      bool has_normals = true;
      for (int k = 0; k < 3; ++k) {
        const tinyobj::index_t& index = indices[at + std::size_t(k)];
        if (index.vertex_index < 0 || std::size_t(index.vertex_index) >= vertex_count)
          return make_error(std::string(name) + ": vertex index out of range");
        if (index.texcoord_index >= 0 &&
            2 * std::size_t(index.texcoord_index) + 1 >= attrib.texcoords.size())
          return make_error(std::string(name) + ": texture coordinate index out of range");
        face[k] = {index.vertex_index, index.texcoord_index, index.normal_index};
        if (!usable_normal(attrib, index.normal_index)) has_normals = false;
      }
      at += 3;
      for (Corner& corner : face) {
        if (!has_normals) corner.vn = -1;
        (has_normals ? given : generated).add(corner, attrib, texcoords, colors);
      }
    }
  }
  if (given.mesh.indices.empty() && generated.mesh.indices.empty())
    return make_error(std::string(name) + ": no faces");

  Mesh mesh = std::move(given.mesh);
  if (!generated.mesh.indices.empty())
    append(mesh, with_generated_normals(generated.mesh, options.crease_angle_deg));
  if (Status status = check_mesh(mesh); !status)
    return make_error(std::string(name) + ": " + status.message());
  return mesh;
}

}  // namespace

Result<Mesh> parse_obj(std::string_view text, const ObjOptions& options) {
  return parse_named(text, "OBJ text", options);
}

Result<Mesh> load_obj(const std::string& path, const ObjOptions& options) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return make_error("cannot open OBJ file '" + path + "'");
  file.seekg(0, std::ios::end);
  const std::streamoff size = file.tellg();
  if (size < 0) return make_error("cannot read OBJ file '" + path + "'");
  if (std::uint64_t(size) > kMaxFileBytes)
    return make_error("OBJ file '" + path + "' is larger than 1 GiB");
  file.seekg(0, std::ios::beg);
  std::string text(std::size_t(size), '\0');
  if (!file.read(text.data(), size)) return make_error("cannot read OBJ file '" + path + "'");
  return parse_named(text, path, options);
}

}  // namespace rastrum::render3d
