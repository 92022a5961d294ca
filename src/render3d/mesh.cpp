// Mesh invariants and per-vertex normals generated from faces with a crease angle.
#include "rastrum/render3d/mesh.hpp"

#include "rastrum/core/vec.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <unordered_map>

namespace rastrum::render3d {
namespace {

// The core's 3D vectors, with its dot, cross and length.
using Vec3 = Vec3d;

Vec3 position_of(const Mesh& mesh, std::uint32_t vertex) {
  const float* p = &mesh.positions[3 * std::size_t(vertex)];
  return {p[0], p[1], p[2]};
}

// A position as a hashable key; +0 and -0 are the same point.
struct PositionKey {
  std::array<std::uint32_t, 3> bits;
  bool operator==(const PositionKey&) const = default;
};
struct PositionKeyHash {
  std::size_t operator()(const PositionKey& k) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::uint32_t b : k.bits)
      h = (h ^ b) * 0x100000001b3ull;
    return std::size_t(h ^ (h >> 29));
  }
};
PositionKey position_key(const float* p) {
  return {{std::bit_cast<std::uint32_t>(p[0] + 0.0f), std::bit_cast<std::uint32_t>(p[1] + 0.0f),
           std::bit_cast<std::uint32_t>(p[2] + 0.0f)}};
}

// An output vertex: the source vertex it copies and the normal it gets.
struct CornerKey {
  std::uint32_t source;
  std::array<std::uint32_t, 3> normal_bits;
  bool operator==(const CornerKey&) const = default;
};
struct CornerKeyHash {
  std::size_t operator()(const CornerKey& k) const {
    std::uint64_t h = 0xcbf29ce484222325ull ^ k.source;
    for (std::uint32_t b : k.normal_bits)
      h = (h ^ b) * 0x100000001b3ull;
    return std::size_t(h ^ (h >> 31));
  }
};

// Above this many faces at one position, the all-pairs comparison gives way to greedy
// clustering (at most kMaxClusters groups), which keeps the cost linear in the valence.
constexpr std::size_t kExactValence = 128;
constexpr std::size_t kMaxClusters = 64;

Vec3 unit_or(Vec3 v, Vec3 fallback) {
  const double magnitude = length(v);
  if (!(magnitude > 0) || !std::isfinite(magnitude)) return fallback;
  return {v.x / magnitude, v.y / magnitude, v.z / magnitude};
}

}  // namespace

Status check_mesh(const Mesh& mesh) {
  if (mesh.positions.size() % 3 != 0)
    return make_error("mesh: positions hold " + std::to_string(mesh.positions.size()) +
                      " floats, not a multiple of 3");
  const std::size_t vertices = mesh.vertex_count();
  if (vertices > std::size_t(UINT32_MAX))
    return make_error("mesh: more vertices than 32-bit indices can name");
  auto check_array = [&](const std::vector<float>& array, std::size_t per_vertex,
                         const char* name) -> Status {
    if (!array.empty() && array.size() != per_vertex * vertices)
      return make_error(std::string("mesh: ") + name + " hold " + std::to_string(array.size()) +
                        " floats, expected 0 or " + std::to_string(per_vertex * vertices));
    for (std::size_t i = 0; i < array.size(); ++i)
      if (!std::isfinite(array[i]))
        return make_error(std::string("mesh: ") + name + " value " + std::to_string(i) +
                          " is not finite");
    return {};
  };
  if (Status s = check_array(mesh.positions, 3, "positions"); !s) return s;
  if (Status s = check_array(mesh.normals, 3, "normals"); !s) return s;
  if (Status s = check_array(mesh.texcoords, 2, "texture coordinates"); !s) return s;
  if (Status s = check_array(mesh.colors, 4, "colours"); !s) return s;
  if (mesh.indices.size() % 3 != 0)
    return make_error("mesh: " + std::to_string(mesh.indices.size()) +
                      " indices, not a multiple of 3");
  for (std::size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= vertices)
      return make_error("mesh: index " + std::to_string(i) + " is " +
                        std::to_string(mesh.indices[i]) + ", beyond the " +
                        std::to_string(vertices) + " vertices");
  return {};
}

Mesh with_generated_normals(const Mesh& mesh, double crease_angle_deg) {
  // The function has no error channel; a mesh that breaks the invariants comes back as is.
  if (!check_mesh(mesh)) return mesh;
  const double crease =
      std::isnan(crease_angle_deg) ? 0.0 : std::clamp(crease_angle_deg, 0.0, 180.0);
  const double cos_limit = std::cos(crease * std::numbers::pi / 180.0);
  const bool smooth_everything = crease >= 180.0;

  const std::size_t triangles = mesh.triangle_count();
  // Area-weighted face normals (the cross product's length is twice the area) and units.
  std::vector<Vec3> weighted(triangles), unit(triangles);
  std::vector<char> usable(triangles, 0);
  for (std::size_t t = 0; t < triangles; ++t) {
    const Vec3 a = position_of(mesh, mesh.indices[3 * t]);
    const Vec3 b = position_of(mesh, mesh.indices[3 * t + 1]);
    const Vec3 c = position_of(mesh, mesh.indices[3 * t + 2]);
    weighted[t] = cross(b - a, c - a);
    const double magnitude = length(weighted[t]);
    if (magnitude > 0 && std::isfinite(magnitude)) {
      usable[t] = 1;
      unit[t] = {weighted[t].x / magnitude, weighted[t].y / magnitude, weighted[t].z / magnitude};
    }
  }

  // Corners grouped by position: position ids, then the faces incident to each (CSR).
  std::unordered_map<PositionKey, std::uint32_t, PositionKeyHash> position_ids;
  position_ids.reserve(mesh.vertex_count());
  std::vector<std::uint32_t> corner_position(mesh.indices.size());
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    const PositionKey key = position_key(&mesh.positions[3 * std::size_t(mesh.indices[i])]);
    auto [it, inserted] = position_ids.try_emplace(key, std::uint32_t(position_ids.size()));
    corner_position[i] = it->second;
  }
  const std::size_t positions = position_ids.size();
  std::vector<std::size_t> first(positions + 1, 0);
  for (std::size_t i = 0; i < corner_position.size(); ++i)
    if (usable[i / 3]) ++first[corner_position[i] + 1];
  for (std::size_t p = 0; p < positions; ++p)
    first[p + 1] += first[p];
  std::vector<std::uint32_t> incident(first[positions]);
  std::vector<std::size_t> corner_slot(corner_position.size(), 0);  // its face's slot
  {
    std::vector<std::size_t> fill(first.begin(), first.end() - 1);
    for (std::size_t i = 0; i < corner_position.size(); ++i)
      if (usable[i / 3]) {
        corner_slot[i] = fill[corner_position[i]];
        incident[fill[corner_position[i]]++] = std::uint32_t(i / 3);
      }
  }

  // Greedy clusters for high-valence positions: each face joins the first cluster whose
  // founding normal is within the crease angle of its own (or the closest when full).
  std::vector<std::uint32_t> cluster_of_incident(incident.size(), 0);
  std::vector<Vec3> cluster_sum;
  std::vector<std::size_t> cluster_first(positions + 1, 0);
  for (std::size_t p = 0; p < positions; ++p) {
    cluster_first[p] = cluster_sum.size();
    const std::size_t valence = first[p + 1] - first[p];
    if (valence <= kExactValence) continue;
    std::vector<Vec3> founders;
    for (std::size_t k = first[p]; k < first[p + 1]; ++k) {
      const std::uint32_t face = incident[k];
      std::size_t chosen = founders.size();
      double best = -2;
      std::size_t best_index = 0;
      for (std::size_t c = 0; c < founders.size(); ++c) {
        const double d = dot(founders[c], unit[face]);
        if (smooth_everything || d >= cos_limit) {
          chosen = c;
          break;
        }
        if (d > best) best = d, best_index = c;
      }
      if (chosen == founders.size()) {
        if (founders.size() < kMaxClusters) {
          founders.push_back(unit[face]);
          cluster_sum.push_back({});
        } else {
          chosen = best_index;
        }
      }
      cluster_of_incident[k] = std::uint32_t(chosen);
      Vec3& sum = cluster_sum[cluster_first[p] + chosen];
      sum = sum + weighted[face];
    }
  }
  cluster_first[positions] = cluster_sum.size();

  auto corner_normal = [&](std::size_t corner) -> Vec3 {
    const std::size_t face = corner / 3;
    const std::uint32_t p = corner_position[corner];
    Vec3 sum;
    if (!usable[face]) {
      // A degenerate face takes the smooth normal of the faces around its corner.
      for (std::size_t k = first[p]; k < first[p + 1]; ++k)
        sum = sum + weighted[incident[k]];
      return unit_or(sum, {0, 0, 1});
    }
    const std::size_t valence = first[p + 1] - first[p];
    if (valence > kExactValence)
      return unit_or(cluster_sum[cluster_first[p] + cluster_of_incident[corner_slot[corner]]],
                     unit[face]);
    for (std::size_t k = first[p]; k < first[p + 1]; ++k) {
      const std::uint32_t other = incident[k];
      if (other == face || smooth_everything || dot(unit[face], unit[other]) >= cos_limit)
        sum = sum + weighted[other];
    }
    return unit_or(sum, unit[face]);
  };

  Mesh out;
  const bool has_texcoords = !mesh.texcoords.empty();
  const bool has_colors = !mesh.colors.empty();
  std::unordered_map<CornerKey, std::uint32_t, CornerKeyHash> output_ids;
  output_ids.reserve(mesh.indices.size());
  out.indices.reserve(mesh.indices.size());
  for (std::size_t corner = 0; corner < mesh.indices.size(); ++corner) {
    const Vec3 n = corner_normal(corner);
    const std::array<float, 3> nf{float(n.x), float(n.y), float(n.z)};
    const std::uint32_t source = mesh.indices[corner];
    const CornerKey key{source,
                        {std::bit_cast<std::uint32_t>(nf[0]), std::bit_cast<std::uint32_t>(nf[1]),
                         std::bit_cast<std::uint32_t>(nf[2])}};
    auto [it, inserted] = output_ids.try_emplace(key, std::uint32_t(out.vertex_count()));
    if (inserted) {
      const std::size_t s = source;
      out.positions.insert(out.positions.end(), mesh.positions.begin() + 3 * s,
                           mesh.positions.begin() + 3 * s + 3);
      out.normals.insert(out.normals.end(), nf.begin(), nf.end());
      if (has_texcoords)
        out.texcoords.insert(out.texcoords.end(), mesh.texcoords.begin() + 2 * s,
                             mesh.texcoords.begin() + 2 * s + 2);
      if (has_colors)
        out.colors.insert(out.colors.end(), mesh.colors.begin() + 4 * s,
                          mesh.colors.begin() + 4 * s + 4);
    }
    out.indices.push_back(it->second);
  }
  return out;
}

}  // namespace rastrum::render3d
