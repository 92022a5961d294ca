#include "rastrum/render3d/mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "support/splitmix.hpp"

namespace rastrum::render3d {
namespace {

using test_support::Rng;

constexpr double kPi = std::numbers::pi;

struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 sub(V3 a, V3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double dot(V3 a, V3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
double len(V3 a) {
  return std::sqrt(dot(a, a));
}

V3 position(const Mesh& m, std::size_t v) {
  return {m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]};
}
V3 normal(const Mesh& m, std::size_t v) {
  return {m.normals[3 * v], m.normals[3 * v + 1], m.normals[3 * v + 2]};
}
V3 corner(const Mesh& m, std::size_t t, int k) {
  return position(m, m.indices[3 * t + std::size_t(k)]);
}
V3 face_cross(const Mesh& m, std::size_t t) {
  const V3 a = corner(m, t, 0), b = corner(m, t, 1), c = corner(m, t, 2);
  return cross(sub(b, a), sub(c, a));
}

double surface_area(const Mesh& m) {
  double area = 0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    area += len(face_cross(m, t)) / 2;
  return area;
}

// Divergence theorem: the signed volume is the sum of the tetrahedra (0, a, b, c).
double enclosed_volume(const Mesh& m) {
  double volume = 0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    volume += dot(corner(m, t, 0), cross(corner(m, t, 1), corner(m, t, 2))) / 6;
  return volume;
}

// Vertex ids after welding equal positions (+0 and -0 alike).
std::vector<int> weld(const Mesh& m) {
  std::map<std::tuple<float, float, float>, int> ids;
  std::vector<int> out(m.vertex_count());
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const auto key = std::make_tuple(m.positions[3 * v] + 0.0f, m.positions[3 * v + 1] + 0.0f,
                                     m.positions[3 * v + 2] + 0.0f);
    out[v] = ids.try_emplace(key, int(ids.size())).first->second;
  }
  return out;
}

struct EdgeCensus {
  std::size_t boundary = 0;      // used by one triangle
  std::size_t manifold = 0;      // used twice in opposite directions
  std::size_t inconsistent = 0;  // anything else
};
EdgeCensus census(const Mesh& m) {
  const std::vector<int> id = weld(m);
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = id[m.indices[3 * t + std::size_t(k)]];
      const int b = id[m.indices[3 * t + std::size_t((k + 1) % 3)]];
      ++directed[{a, b}];
    }
  EdgeCensus c;
  std::set<std::pair<int, int>> seen;
  for (const auto& [edge, count] : directed) {
    const std::pair<int, int> key = std::minmax(edge.first, edge.second);
    if (!seen.insert(key).second) continue;
    const auto reverse = directed.find({edge.second, edge.first});
    const int back = reverse == directed.end() ? 0 : reverse->second;
    if (count == 1 && back == 1)
      ++c.manifold;
    else if (count + back == 1)
      ++c.boundary;
    else
      ++c.inconsistent;
  }
  return c;
}

void expect_closed(const Mesh& m) {
  const EdgeCensus c = census(m);
  EXPECT_EQ(c.boundary, 0u);
  EXPECT_EQ(c.inconsistent, 0u);
  EXPECT_GT(c.manifold, 0u);
}

void expect_unit_normals(const Mesh& m) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (std::size_t v = 0; v < m.vertex_count(); ++v)
    ASSERT_NEAR(len(normal(m, v)), 1.0, 1e-6) << "vertex " << v;
}

// Every corner's normal on the front side of its (non-degenerate) triangle.
void expect_normals_agree_with_winding(const Mesh& m, double min_fraction = 1.0) {
  std::size_t agree = 0, total = 0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const V3 f = face_cross(m, t);
    if (len(f) < 1e-12) continue;
    for (int k = 0; k < 3; ++k) {
      ++total;
      if (dot(f, normal(m, m.indices[3 * t + std::size_t(k)])) > 0) ++agree;
    }
  }
  ASSERT_GT(total, 0u);
  EXPECT_GE(double(agree), min_fraction * double(total)) << agree << " of " << total;
}

void expect_texcoords_in_unit_square(const Mesh& m) {
  ASSERT_EQ(m.texcoords.size(), 2 * m.vertex_count());
  for (float s : m.texcoords) {
    EXPECT_GE(s, -1e-6f);
    EXPECT_LE(s, 1.0f + 1e-6f);
  }
}

// The area of a regular n-gon inscribed in a circle of radius r.
double polygon_area(int n, double r) {
  return 0.5 * n * r * r * std::sin(2 * kPi / n);
}

// --- Sphere ---

TEST(Sphere, CountsInvariantsAndOutwardUnitNormals) {
  for (auto [radius, slices, stacks] :
       {std::tuple{1.0, 3, 2}, {2.5, 16, 8}, {1.0, 64, 32}, {0.5, 7, 5}, {3.0, 5, 17}}) {
    SCOPED_TRACE(testing::Message() << radius << " " << slices << " " << stacks);
    Result<Mesh> r = make_sphere(radius, slices, stacks);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Mesh& m = *r;
    ASSERT_TRUE(check_mesh(m).ok());
    EXPECT_EQ(m.vertex_count(), std::size_t((stacks + 1) * (slices + 1)));
    EXPECT_EQ(m.triangle_count(), std::size_t(2 * slices * (stacks - 1)));
    expect_unit_normals(m);
    expect_texcoords_in_unit_square(m);
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      const V3 p = position(m, v);
      EXPECT_NEAR(len(p), radius, 1e-6 * radius);
      EXPECT_GT(dot(normal(m, v), p), 0.999 * radius);
    }
    expect_normals_agree_with_winding(m);
    expect_closed(m);
  }
}

TEST(Sphere, FollowsGluOrientationAndTextureConvention) {
  const Mesh m = *make_sphere(1.0, 8, 4);
  // Row 0 is the +z pole with t = 1; column 0 points along +y, column 1 turns towards -x.
  EXPECT_FLOAT_EQ(m.positions[2], 1.0f);
  EXPECT_FLOAT_EQ(m.texcoords[1], 1.0f);
  const std::size_t row1 = 9;
  EXPECT_NEAR(m.positions[3 * row1], 0.0, 1e-7);
  EXPECT_GT(m.positions[3 * row1 + 1], 0.5f);
  EXPECT_LT(m.positions[3 * (row1 + 1)], 0.0f);
  EXPECT_FLOAT_EQ(m.texcoords[2 * (row1 + 1)], 1.0f / 8);
  EXPECT_FLOAT_EQ(m.positions.back(), -1.0f);  // the last row is the -z pole, with t = 0
  EXPECT_FLOAT_EQ(m.texcoords.back(), 0.0f);
}

TEST(Sphere, VolumeAndAreaConvergeToTheClosedForms) {
  const double radius = 1.5;
  double previous_volume_error = 1e9, previous_area_error = 1e9;
  for (int n : {8, 16, 32, 64, 128, 256}) {
    const Mesh m = *make_sphere(radius, 2 * n, n);
    const double volume_error = 4.0 / 3.0 * kPi * std::pow(radius, 3) - enclosed_volume(m);
    const double area_error = 4 * kPi * radius * radius - surface_area(m);
    EXPECT_GT(volume_error, 0);  // inscribed: always inside the sphere
    EXPECT_GT(area_error, 0);
    EXPECT_LT(volume_error, previous_volume_error / 3.5);  // second order: about /4 per doubling
    EXPECT_LT(area_error, previous_area_error / 3.5);
    previous_volume_error = volume_error;
    previous_area_error = area_error;
  }
  EXPECT_LT(previous_volume_error, 1e-3);
}

// --- Cube ---

TEST(Cube, FacetedClosedAndExact) {
  for (double size : {1.0, 0.25, 3.0}) {
    const Mesh m = *make_cube(size);
    ASSERT_TRUE(check_mesh(m).ok());
    EXPECT_EQ(m.vertex_count(), 24u);
    EXPECT_EQ(m.triangle_count(), 12u);
    expect_unit_normals(m);
    expect_texcoords_in_unit_square(m);
    expect_normals_agree_with_winding(m);
    expect_closed(m);
    EXPECT_NEAR(enclosed_volume(m), size * size * size, 1e-12);
    EXPECT_NEAR(surface_area(m), 6 * size * size, 1e-12);
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      const V3 p = position(m, v), n = normal(m, v);
      EXPECT_DOUBLE_EQ(dot(p, n), size / 2);  // on its face's plane, normal outward
      EXPECT_DOUBLE_EQ(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}), size / 2);
    }
    std::set<std::vector<float>> positions;
    for (std::size_t v = 0; v < m.vertex_count(); ++v)
      positions.insert({m.positions.begin() + 3 * std::ptrdiff_t(v),
                        m.positions.begin() + 3 * std::ptrdiff_t(v) + 3});
    EXPECT_EQ(positions.size(), 8u);
  }
}

// --- Cylinder, disk, cone ---

// Closes a cylinder with a disk at each end (the bottom's winding reversed, the top's
// lifted) so that the divergence theorem applies.
Mesh capped(const Mesh& side, double base_radius, double top_radius, double height, int slices) {
  Mesh m = side;
  auto add = [&](const Mesh& d, bool reverse, double z) {
    const std::uint32_t offset = std::uint32_t(m.vertex_count());
    for (std::size_t v = 0; v < d.vertex_count(); ++v)
      m.positions.insert(m.positions.end(), {d.positions[3 * v], d.positions[3 * v + 1], float(z)});
    for (std::size_t t = 0; t < d.triangle_count(); ++t) {
      const std::uint32_t a = d.indices[3 * t], b = d.indices[3 * t + 1], c = d.indices[3 * t + 2];
      if (reverse)
        m.indices.insert(m.indices.end(), {a + offset, c + offset, b + offset});
      else
        m.indices.insert(m.indices.end(), {a + offset, b + offset, c + offset});
    }
  };
  m.normals.clear();
  m.texcoords.clear();
  if (base_radius > 0) add(*make_disk(0, base_radius, slices, 1), true, 0.0);
  if (top_radius > 0) add(*make_disk(0, top_radius, slices, 1), false, height);
  return m;
}

TEST(Cylinder, CountsNormalsAndExactFrustumVolume) {
  for (auto [base, top, height, slices, stacks] : {std::tuple{1.0, 1.0, 2.0, 3, 1},
                                                   {1.0, 0.5, 1.0, 12, 4},
                                                   {0.5, 2.0, 3.0, 40, 7},
                                                   {1.0, 0.0, 1.0, 9, 3},
                                                   {0.0, 1.5, 2.0, 10, 2}}) {
    SCOPED_TRACE(testing::Message()
                 << base << " " << top << " " << height << " " << slices << " " << stacks);
    Result<Mesh> r = make_cylinder(base, top, height, slices, stacks);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Mesh& m = *r;
    ASSERT_TRUE(check_mesh(m).ok());
    EXPECT_EQ(m.vertex_count(), std::size_t((stacks + 1) * (slices + 1)));
    const int collapsed = (base == 0 ? 1 : 0) + (top == 0 ? 1 : 0);
    EXPECT_EQ(m.triangle_count(), std::size_t(2 * slices * stacks - collapsed * slices));
    expect_unit_normals(m);
    expect_texcoords_in_unit_square(m);
    expect_normals_agree_with_winding(m);
    // Open at each end with a non-zero radius.
    EXPECT_EQ(census(m).boundary, std::size_t((2 - collapsed) * slices));
    EXPECT_EQ(census(m).inconsistent, 0u);
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      const V3 p = position(m, v), n = normal(m, v);
      EXPECT_GT(n.x * p.x + n.y * p.y, -1e-9);  // away from the axis
      EXPECT_GE(p.z, 0.0);
      EXPECT_LE(p.z, height + 1e-6);
      // gluCylinder's normal: (sin, cos) direction with z = (base - top) / height scaled.
      const double radial = std::hypot(n.x, n.y);
      EXPECT_NEAR(n.z, radial * (base - top) / height, 1e-6);
    }
    // The polyhedron is a frustum of a pyramid on regular polygons (its side quads are
    // planar trapezoids): V = h (A1 + A2 + sqrt(A1 A2)) / 3.
    const Mesh closed = capped(m, base, top, height, slices);
    expect_closed(closed);
    const double a1 = polygon_area(slices, base), a2 = polygon_area(slices, top);
    EXPECT_NEAR(enclosed_volume(closed), height * (a1 + a2 + std::sqrt(a1 * a2)) / 3,
                1e-6 * height * (a1 + a2));
  }
}

TEST(Cylinder, LateralAreaConvergesToTheConicalFrustum) {
  const double base = 1.0, top = 0.4, height = 2.0;
  const double slant = std::hypot(height, base - top);
  for (int slices : {64, 256, 1024}) {
    const Mesh m = *make_cylinder(base, top, height, slices, 3);
    const double exact = kPi * (base + top) * slant;
    EXPECT_LT(exact - surface_area(m), 30.0 / (double(slices) * slices) * exact);
    EXPECT_GT(exact - surface_area(m), 0);
  }
}

TEST(Disk, CountsAreaAndOrientation) {
  for (auto [inner, outer, slices, loops] :
       {std::tuple{0.0, 1.0, 3, 1}, {0.0, 2.0, 16, 4}, {0.5, 1.0, 10, 3}, {1.0, 3.0, 33, 1}}) {
    SCOPED_TRACE(testing::Message() << inner << " " << outer << " " << slices << " " << loops);
    const Mesh m = *make_disk(inner, outer, slices, loops);
    ASSERT_TRUE(check_mesh(m).ok());
    EXPECT_EQ(m.vertex_count(), std::size_t((loops + 1) * (slices + 1)));
    EXPECT_EQ(m.triangle_count(), std::size_t(2 * slices * loops - (inner == 0 ? slices : 0)));
    expect_unit_normals(m);
    expect_texcoords_in_unit_square(m);
    for (std::size_t t = 0; t < m.triangle_count(); ++t)
      EXPECT_GT(face_cross(m, t).z, 0);  // counter-clockwise seen from +z
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      EXPECT_EQ(normal(m, v).z, 1.0);
      // gluDisk's texture coordinates: 0.5 + (x, y) / (2 outer).
      EXPECT_NEAR(m.texcoords[2 * v], 0.5 + m.positions[3 * v] / (2 * outer), 1e-6);
      EXPECT_NEAR(m.texcoords[2 * v + 1], 0.5 + m.positions[3 * v + 1] / (2 * outer), 1e-6);
    }
    EXPECT_NEAR(surface_area(m), polygon_area(slices, outer) - polygon_area(slices, inner),
                1e-6 * outer * outer);
    EXPECT_EQ(census(m).inconsistent, 0u);
  }
}

TEST(Cone, ClosedWithExactPyramidVolume) {
  for (auto [base, height, slices, stacks] :
       {std::tuple{1.0, 2.0, 3, 1}, {0.5, 1.0, 20, 5}, {2.0, 0.5, 64, 2}}) {
    SCOPED_TRACE(testing::Message() << base << " " << height << " " << slices << " " << stacks);
    const Mesh m = *make_cone(base, height, slices, stacks);
    ASSERT_TRUE(check_mesh(m).ok());
    EXPECT_EQ(m.vertex_count(), std::size_t((stacks + 3) * (slices + 1)));
    EXPECT_EQ(m.triangle_count(), std::size_t(2 * slices * stacks));
    expect_unit_normals(m);
    expect_texcoords_in_unit_square(m);
    expect_normals_agree_with_winding(m);
    expect_closed(m);
    EXPECT_NEAR(enclosed_volume(m), polygon_area(slices, base) * height / 3, 1e-6);
    // Outward: every vertex normal points away from an interior point on the axis.
    const V3 inside{0, 0, height / 4};
    for (std::size_t v = 0; v < m.vertex_count(); ++v)
      EXPECT_GT(dot(normal(m, v), sub(position(m, v), inside)), 0);
  }
}

TEST(Cone, VolumeConvergesToTheRoundCone) {
  for (int slices : {256, 1024}) {
    const Mesh m = *make_cone(1.0, 3.0, slices, 2);
    const double exact = kPi * 3.0 / 3;
    EXPECT_LT(std::abs(enclosed_volume(m) - exact), 30.0 / (double(slices) * slices) * exact);
  }
}

// --- Torus ---

TEST(Torus, ClosedOutwardAndConvergent) {
  for (auto [r, R, sides, rings] :
       {std::tuple{0.25, 1.0, 3, 3}, {0.5, 2.0, 12, 24}, {0.1, 0.4, 7, 40}, {1.0, 3.0, 30, 5}}) {
    SCOPED_TRACE(testing::Message() << r << " " << R << " " << sides << " " << rings);
    const Mesh m = *make_torus(r, R, sides, rings);
    ASSERT_TRUE(check_mesh(m).ok());
    EXPECT_EQ(m.vertex_count(), std::size_t((rings + 1) * (sides + 1)));
    EXPECT_EQ(m.triangle_count(), std::size_t(2 * rings * sides));
    expect_unit_normals(m);
    expect_texcoords_in_unit_square(m);
    expect_normals_agree_with_winding(m);
    expect_closed(m);
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      const V3 p = position(m, v);
      const double rho = std::hypot(p.x, p.y);
      const V3 centre{p.x * R / rho, p.y * R / rho, 0};
      const V3 out = sub(p, centre);
      EXPECT_NEAR(len(out), r, 1e-5);
      EXPECT_GT(dot(normal(m, v), out), 0.999 * r);
    }
  }
  // glutSolidTorus: the first vertex at (R + r, 0, 0), the tube angle turning towards -z.
  const Mesh m = *make_torus(0.5, 2.0, 8, 8);
  EXPECT_FLOAT_EQ(m.positions[0], 2.5f);
  EXPECT_LT(m.positions[5], 0.0f);
  double previous = 1e9;
  for (int n : {16, 32, 64, 128}) {
    const Mesh t = *make_torus(0.5, 2.0, n, 2 * n);
    const double volume = 2 * kPi * kPi * 2.0 * 0.25;
    const double error = std::abs(volume - enclosed_volume(t));
    EXPECT_LT(error, previous / 3.5);
    previous = error;
    EXPECT_NEAR(surface_area(t), 4 * kPi * kPi * 2.0 * 0.5, 120.0 / (double(n) * n));
  }
  EXPECT_LT(previous, 6e-3);
}

TEST(Shapes, RejectParametersOutOfRange) {
  EXPECT_FALSE(make_sphere(0, 8, 8).ok());
  EXPECT_FALSE(make_sphere(-1, 8, 8).ok());
  EXPECT_FALSE(make_sphere(NAN, 8, 8).ok());
  EXPECT_FALSE(make_sphere(1, 2, 8).ok());
  EXPECT_FALSE(make_sphere(1, 8, 1).ok());
  EXPECT_FALSE(make_sphere(1, 100000, 100000).ok());
  EXPECT_FALSE(make_cube(0).ok());
  EXPECT_FALSE(make_cube(INFINITY).ok());
  EXPECT_FALSE(make_cylinder(0, 0, 1, 8, 1).ok());
  EXPECT_FALSE(make_cylinder(-1, 1, 1, 8, 1).ok());
  EXPECT_FALSE(make_cylinder(1, 1, 0, 8, 1).ok());
  EXPECT_FALSE(make_cylinder(1, 1, 1, 8, 0).ok());
  EXPECT_FALSE(make_cone(1, 1, 2, 1).ok());
  EXPECT_FALSE(make_cone(0, 1, 8, 1).ok());
  EXPECT_FALSE(make_disk(1, 1, 8, 1).ok());
  EXPECT_FALSE(make_disk(-0.5, 1, 8, 1).ok());
  EXPECT_FALSE(make_disk(0, 1, 8, 0).ok());
  EXPECT_FALSE(make_torus(0, 1, 8, 8).ok());
  EXPECT_FALSE(make_torus(0.5, 1, 2, 8).ok());
  EXPECT_FALSE(make_teapot(0, 4).ok());
  EXPECT_FALSE(make_teapot(1, 0).ok());
  EXPECT_FALSE(make_teapot(1, 1000).ok());
  const Result<Mesh> r = make_sphere(1, 2, 8);
  EXPECT_NE(r.error().message.find("slices"), std::string::npos) << r.error().message;
}

// --- Teapot ---

// Largest x on the spout's lip: its outermost control column has x = 3.3, 3.525, 3.45,
// 3.2 (in the data's units), a cubic whose maximum is where the derivative's quadratic
// vanishes.
double spout_max_x() {
  const double p0 = 3.3, p1 = 3.525, p2 = 3.45, p3 = 3.2;
  // x'(t) / 3 = a t^2 + b t + c.
  const double a = (p3 - 3 * p2 + 3 * p1 - p0), b = 2 * (p2 - 2 * p1 + p0), c = p1 - p0;
  const double t = (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
  const double s = 1 - t;
  return s * s * s * p0 + 3 * s * s * t * p1 + 3 * s * t * t * p2 + t * t * t * p3;
}

TEST(Teapot, CountsAndGlutPlacement) {
  for (int grid : {1, 2, 5, 8}) {
    for (double size : {1.0, 2.0}) {
      SCOPED_TRACE(testing::Message() << "grid " << grid << " size " << size);
      const Mesh m = *make_teapot(size, grid);
      ASSERT_TRUE(check_mesh(m).ok());
      EXPECT_EQ(m.vertex_count(), std::size_t(32 * (grid + 1) * (grid + 1)));
      // 32 patches of 2 grid^2 triangles, less one per quad along the 8 collapsed edges.
      EXPECT_EQ(m.triangle_count(), std::size_t(64 * grid * grid - 8 * grid));
      expect_unit_normals(m);
      expect_texcoords_in_unit_square(m);
      std::array<double, 3> lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
      for (std::size_t v = 0; v < m.vertex_count(); ++v)
        for (int k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], double(m.positions[3 * v + std::size_t(k)]));
          hi[k] = std::max(hi[k], double(m.positions[3 * v + std::size_t(k)]));
        }
      // Data extents: x from the handle's -3 to the spout, y (depth) +-2, z from 0 to the
      // knob's 3.15; glutSolidTeapot maps (x, y, z) to (x, z - 1.5, -y) size / 2.
      const double h = size / 2;
      EXPECT_NEAR(lo[0], -3.0 * h, 1e-6);
      EXPECT_LE(hi[0], spout_max_x() * h + 1e-6);
      EXPECT_NEAR(lo[1], -1.5 * h, 1e-6);
      EXPECT_NEAR(hi[1], 1.65 * h, 1e-6);
      EXPECT_NEAR(lo[2], -2.0 * h, 1e-6);
      EXPECT_NEAR(hi[2], 2.0 * h, 1e-6);
      if (grid >= 8) {
        EXPECT_NEAR(hi[0], spout_max_x() * h, 2e-3 * h);
      }
    }
  }
}

TEST(Teapot, SurfaceIsConsistentlyOrientedWithMatchingPatchEdges) {
  for (int grid : {2, 3, 6}) {
    SCOPED_TRACE(grid);
    const Mesh m = *make_teapot(1.0, grid);
    const EdgeCensus c = census(m);
    EXPECT_EQ(c.inconsistent, 0u);
    // Open edges: the rim's inner edge and the lid's outer edge (4 patches each), and the
    // two ends of the handle and of the spout (2 patches each).
    EXPECT_EQ(c.boundary, std::size_t(16 * grid));
    expect_normals_agree_with_winding(m, 0.95);
  }
}

TEST(Teapot, PatchCornersMeetOtherPatches) {
  const int grid = 4;
  const Mesh m = *make_teapot(1.0, grid);
  const std::size_t per_patch = std::size_t((grid + 1) * (grid + 1));
  ASSERT_EQ(m.vertex_count(), 32 * per_patch);
  auto corners_of = [&](std::size_t patch) {
    const std::size_t base = patch * per_patch;
    return std::array<std::size_t, 4>{base, base + std::size_t(grid),
                                      base + std::size_t(grid * (grid + 1)), base + per_patch - 1};
  };
  for (std::size_t patch = 0; patch < 32; ++patch)
    for (std::size_t v : corners_of(patch)) {
      const V3 p = position(m, v);
      bool shared = false;
      for (std::size_t other = 0; other < 32 && !shared; ++other) {
        if (other == patch) continue;
        for (std::size_t w : corners_of(other))
          if (len(sub(p, position(m, w))) == 0) shared = true;
      }
      EXPECT_TRUE(shared) << "patch " << patch << " corner " << v;
    }
}

TEST(Teapot, NormalsPointOutwardIncludingTheCollapsedPoles) {
  const Mesh m = *make_teapot(1.0, 10);
  // Centroid of the vertices, then the share of normals pointing away from it.
  V3 centroid;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const V3 p = position(m, v);
    centroid = {centroid.x + p.x, centroid.y + p.y, centroid.z + p.z};
  }
  const double n = double(m.vertex_count());
  centroid = {centroid.x / n, centroid.y / n, centroid.z / n};
  std::size_t away = 0;
  for (std::size_t v = 0; v < m.vertex_count(); ++v)
    if (dot(normal(m, v), sub(position(m, v), centroid)) > 0) ++away;
  EXPECT_GT(double(away), 0.75 * n);
  // The knob's top and the bottom's centre: the collapsed rows' normals are the limits,
  // straight up and straight down.
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const V3 p = position(m, v);
    if (std::abs(p.x) + std::abs(p.z) > 0) continue;
    if (p.y == float(0.5 * (3.15 - 1.5))) {
      EXPECT_GT(normal(m, v).y, 0.999) << v;
    }
    if (p.y == float(-0.75)) {
      EXPECT_LT(normal(m, v).y, -0.999) << v;
    }
  }
}

TEST(Teapot, ScalesLinearlyWithSize) {
  const Mesh a = *make_teapot(1.0, 3), b = *make_teapot(2.5, 3);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i)
    EXPECT_NEAR(b.positions[i], 2.5 * a.positions[i], 1e-5);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.indices, b.indices);
}

// --- Generated normals ---

// The cube as 8 shared positions and 12 triangles, without normals.
Mesh welded_cube() {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.insert(m.positions.end(),
                       {(i & 1) ? 0.5f : -0.5f, (i & 2) ? 0.5f : -0.5f, (i & 4) ? 0.5f : -0.5f});
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {1, 3, 7, 5}, {0, 4, 6, 2}};
  for (const auto& q : quads)
    m.indices.insert(m.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
  return m;
}

TEST(GeneratedNormals, CubeCreaseSplitsOrSmooths) {
  const Mesh cube = welded_cube();
  ASSERT_TRUE(check_mesh(cube).ok());
  ASSERT_NEAR(enclosed_volume(cube), 1.0, 1e-12);
  const Mesh faceted = with_generated_normals(cube, 30);
  EXPECT_EQ(faceted.vertex_count(), 24u);
  EXPECT_EQ(faceted.triangle_count(), 12u);
  expect_unit_normals(faceted);
  for (std::size_t v = 0; v < faceted.vertex_count(); ++v) {
    const V3 nn = normal(faceted, v);
    EXPECT_DOUBLE_EQ(std::abs(nn.x) + std::abs(nn.y) + std::abs(nn.z), 1.0);
    EXPECT_DOUBLE_EQ(dot(nn, position(faceted, v)), 0.5);
  }
  const Mesh smooth = with_generated_normals(cube, 180);
  EXPECT_EQ(smooth.vertex_count(), 8u);
  expect_unit_normals(smooth);
  for (std::size_t v = 0; v < 8; ++v) {
    const V3 nn = normal(smooth, v), p = position(smooth, v);
    // Outward, within the octant of the corner.
    EXPECT_GT(nn.x * p.x, 0);
    EXPECT_GT(nn.y * p.y, 0);
    EXPECT_GT(nn.z * p.z, 0);
  }
  EXPECT_EQ(with_generated_normals(cube, 0).vertex_count(), 24u);
  EXPECT_EQ(with_generated_normals(cube, 89).vertex_count(), 24u);
  EXPECT_EQ(with_generated_normals(cube, 91).vertex_count(), 8u);
}

// Brute force: for every corner, sum the area-weighted normals of all triangles with a
// corner at the same position whose normal is within the angle of this face's normal.
std::optional<V3> brute_force_normal(const Mesh& m, std::size_t t, int k, double crease_deg) {
  const V3 p = corner(m, t, k);
  const V3 f = face_cross(m, t);
  const double cos_limit = std::cos(crease_deg * kPi / 180);
  V3 sum;
  for (std::size_t u = 0; u < m.triangle_count(); ++u) {
    bool touches = false;
    for (int j = 0; j < 3; ++j) {
      const V3 q = corner(m, u, j);
      if (q.x == p.x && q.y == p.y && q.z == p.z) touches = true;
    }
    const V3 g = face_cross(m, u);
    if (!touches || len(g) == 0) continue;
    const double cos_angle = dot(f, g) / (len(f) * len(g));
    // An angle at the crease itself could go either way with rounding.
    if (u != t && std::abs(cos_angle - cos_limit) < 1e-9) return std::nullopt;
    if (u == t || cos_angle >= cos_limit) sum = {sum.x + g.x, sum.y + g.y, sum.z + g.z};
  }
  const double l = len(sum);
  return V3{sum.x / l, sum.y / l, sum.z / l};
}

TEST(GeneratedNormals, MatchBruteForceOnRandomMeshes) {
  Rng rng{20261213};
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Mesh m;
    const int vertices = 4 + int(rng.below(12));
    // Positions on a coarse grid, some repeated, so that corners share positions.
    for (int v = 0; v < vertices; ++v) {
      const std::size_t source = v > 3 && rng.below(4) == 0 ? rng.below(std::size_t(v)) : 99;
      for (int k = 0; k < 3; ++k)
        m.positions.push_back(source != 99 ? m.positions[3 * source + std::size_t(k)]
                                           : float(int(rng.below(5)) - 2));
    }
    const int triangles = 1 + int(rng.below(20));
    for (int t = 0; t < triangles; ++t)
      for (int k = 0; k < 3; ++k)
        m.indices.push_back(std::uint32_t(rng.below(std::size_t(vertices))));
    ASSERT_TRUE(check_mesh(m).ok());
    const double crease = std::array<double, 5>{0, 23.7, 47.3, 95.1, 137.9}[rng.below(5)];
    const Mesh out = with_generated_normals(m, crease);
    ASSERT_TRUE(check_mesh(out).ok());
    ASSERT_EQ(out.triangle_count(), m.triangle_count());
    expect_unit_normals(out);
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
      if (len(face_cross(m, t)) == 0) continue;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = out.indices[3 * t + std::size_t(k)];
        // Same position as the source corner.
        const V3 p = corner(m, t, k), q = position(out, v);
        ASSERT_EQ(std::make_tuple(p.x, p.y, p.z), std::make_tuple(q.x, q.y, q.z));
        const std::optional<V3> oracle = brute_force_normal(m, t, k, crease);
        if (!oracle) continue;
        const V3 expected = *oracle;
        const V3 got = normal(out, v);
        EXPECT_NEAR(got.x, expected.x, 1e-6);
        EXPECT_NEAR(got.y, expected.y, 1e-6);
        EXPECT_NEAR(got.z, expected.z, 1e-6);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 4000);
}

TEST(GeneratedNormals, SmoothSphereRecoversAnalyticNormalsAndKeepsAttributes) {
  Mesh sphere = *make_sphere(2.0, 24, 12);
  const std::vector<float> analytic = sphere.normals;
  sphere.normals.clear();
  const Mesh smooth = with_generated_normals(sphere, 180);
  // Every vertex but the two poles' seam copies, which no triangle uses.
  EXPECT_EQ(smooth.vertex_count(), sphere.vertex_count() - 2);
  ASSERT_EQ(smooth.texcoords.size(), 2 * smooth.vertex_count());
  for (std::size_t v = 0; v < smooth.vertex_count(); ++v) {
    const V3 p = position(smooth, v);
    EXPECT_GT(dot(normal(smooth, v), p) / len(p), 0.99);
  }
  // Faceted: each corner carries its own face's normal.
  const Mesh faceted = with_generated_normals(sphere, 0);
  for (std::size_t t = 0; t < faceted.triangle_count(); ++t) {
    const V3 f = face_cross(faceted, t);
    for (int k = 0; k < 3; ++k)
      EXPECT_GT(dot(normal(faceted, faceted.indices[3 * t + std::size_t(k)]), f) / len(f),
                1 - 1e-6);
  }
}

TEST(GeneratedNormals, DegenerateFacesAndHighValenceFans) {
  // A fan of many triangles around one centre (beyond the all-pairs limit), plus a
  // degenerate triangle at the centre.
  Mesh fan;
  const int n = 500;
  fan.positions = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    fan.positions.insert(fan.positions.end(),
                         {float(std::cos(a)), float(std::sin(a)), float(0.3 * std::sin(3 * a))});
  }
  for (int i = 0; i < n; ++i)
    fan.indices.insert(fan.indices.end(),
                       {0, std::uint32_t(1 + i), std::uint32_t(1 + (i + 1) % n)});
  fan.indices.insert(fan.indices.end(), {0, 0, 1});
  for (double crease : {0.0, 10.0, 60.0, 180.0}) {
    const Mesh out = with_generated_normals(fan, crease);
    ASSERT_TRUE(check_mesh(out).ok());
    expect_unit_normals(out);
    EXPECT_EQ(out.triangle_count(), fan.triangle_count());
    for (std::size_t v = 0; v < out.vertex_count(); ++v)
      EXPECT_GT(normal(out, v).z, 0) << crease;
  }
  // 180 degrees: the centre is one vertex, with the brute-force smooth normal.
  const Mesh smooth = with_generated_normals(fan, 180);
  const std::optional<V3> centre_normal = brute_force_normal(fan, 0, 0, 180);
  ASSERT_TRUE(centre_normal.has_value());
  EXPECT_NEAR(normal(smooth, smooth.indices[0]).x, centre_normal->x, 1e-6);
  EXPECT_NEAR(normal(smooth, smooth.indices[0]).y, centre_normal->y, 1e-6);
  EXPECT_NEAR(normal(smooth, smooth.indices[0]).z, centre_normal->z, 1e-6);
  int centres = 0;
  for (std::size_t v = 0; v < smooth.vertex_count(); ++v)
    if (len(position(smooth, v)) == 0) ++centres;
  EXPECT_EQ(centres, 1);
  // A mesh that breaks the invariants comes back unchanged.
  Mesh broken = fan;
  broken.indices.push_back(12345);
  broken.indices.push_back(0);
  broken.indices.push_back(1);
  EXPECT_EQ(with_generated_normals(broken, 30).indices, broken.indices);
}

TEST(CheckMesh, RejectsBrokenInvariants) {
  Mesh m = *make_cube(1);
  EXPECT_TRUE(check_mesh(m).ok());
  Mesh a = m;
  a.positions.push_back(0);
  EXPECT_FALSE(check_mesh(a).ok());
  Mesh b = m;
  b.normals.pop_back();
  EXPECT_FALSE(check_mesh(b).ok());
  Mesh c = m;
  c.texcoords.push_back(0);
  EXPECT_FALSE(check_mesh(c).ok());
  Mesh d = m;
  d.colors.assign(3, 1.0f);
  EXPECT_FALSE(check_mesh(d).ok());
  Mesh e = m;
  e.indices[5] = 24;
  EXPECT_FALSE(check_mesh(e).ok());
  Mesh f = m;
  f.indices.pop_back();
  EXPECT_FALSE(check_mesh(f).ok());
  Mesh g = m;
  g.positions[4] = NAN;
  EXPECT_FALSE(check_mesh(g).ok());
  Mesh h = m;
  h.colors.assign(4 * m.vertex_count(), 0.5f);
  EXPECT_TRUE(check_mesh(h).ok());
  EXPECT_TRUE(check_mesh(Mesh{}).ok());
}

// --- OBJ ---

std::string data_path(const char* name) {
  return std::string(RASTRUM_MESH_TEST_DATA) + "/" + name;
}

TEST(Obj, CubeWithoutNormalsFacetedOrSmooth) {
  Result<Mesh> faceted = load_obj(data_path("cube_quads.obj"));
  ASSERT_TRUE(faceted.ok()) << faceted.error().message;
  EXPECT_EQ(faceted->triangle_count(), 12u);
  EXPECT_EQ(faceted->vertex_count(), 24u);
  EXPECT_TRUE(faceted->texcoords.empty());
  expect_unit_normals(*faceted);
  expect_closed(*faceted);
  EXPECT_NEAR(enclosed_volume(*faceted), 1.0, 1e-9);
  for (std::size_t v = 0; v < 24; ++v)
    EXPECT_DOUBLE_EQ(dot(normal(*faceted, v), position(*faceted, v)), 0.5);

  Result<Mesh> smooth = load_obj(data_path("cube_quads.obj"), {.crease_angle_deg = 180});
  ASSERT_TRUE(smooth.ok()) << smooth.error().message;
  EXPECT_EQ(smooth->vertex_count(), 8u);
  EXPECT_EQ(smooth->triangle_count(), 12u);
  for (std::size_t v = 0; v < 8; ++v)
    EXPECT_GT(dot(normal(*smooth, v), position(*smooth, v)), 0.5);
}

TEST(Obj, CubeWithNormalsAndTextureCoordinates) {
  Result<Mesh> r = load_obj(data_path("cube_normals.obj"), {.crease_angle_deg = 180});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Mesh& m = *r;
  // 24 distinct (v, vt, vn) triples; the file's normals kept whatever the crease angle.
  EXPECT_EQ(m.vertex_count(), 24u);
  EXPECT_EQ(m.triangle_count(), 12u);
  ASSERT_EQ(m.texcoords.size(), 48u);
  expect_unit_normals(m);
  expect_normals_agree_with_winding(m);
  expect_closed(m);
  for (std::size_t v = 0; v < 24; ++v)
    EXPECT_DOUBLE_EQ(dot(normal(m, v), position(m, v)), 0.5);
}

TEST(Obj, AttributeCombinationsAndRelativeIndices) {
  const std::string head =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 2\n";
  struct Case {
    const char* face;
    bool texcoords;
  };
  for (const Case& c :
       {Case{"f 1 2 3 4\n", false}, Case{"f 1/1 2/2 3/3 4/4\n", true},
        Case{"f 1//1 2//1 3//1 4//1\n", false}, Case{"f 1/1/1 2/2/1 3/3/1 4/4/1\n", true},
        Case{"f -4/-4/-1 -3/-3/-1 -2/-2/-1 -1/-1/-1\n", true}, Case{"f -4 -3 -2 -1\n", false}}) {
    SCOPED_TRACE(c.face);
    Result<Mesh> r = parse_obj(head + c.face);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->triangle_count(), 2u);
    EXPECT_EQ(r->vertex_count(), 4u);
    EXPECT_EQ(r->texcoords.empty(), !c.texcoords);
    expect_unit_normals(*r);
    for (std::size_t v = 0; v < 4; ++v) {
      EXPECT_FLOAT_EQ(r->normals[3 * v + 2], 1.0f);
      if (c.texcoords) {
        EXPECT_FLOAT_EQ(r->texcoords[2 * v], r->positions[3 * v]);
        EXPECT_FLOAT_EQ(r->texcoords[2 * v + 1], r->positions[3 * v + 1]);
      }
    }
    EXPECT_NEAR(surface_area(*r), 1.0, 1e-9);
  }
  // Relative indices count back from the elements defined so far.
  Result<Mesh> rel = parse_obj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nv 6 5 5\n"
      "v 5 6 5\nf -3 -2 -1\n");
  ASSERT_TRUE(rel.ok()) << rel.error().message;
  ASSERT_EQ(rel->triangle_count(), 2u);
  EXPECT_FLOAT_EQ(corner(*rel, 1, 0).x, 5.0f);
}

TEST(Obj, PolygonsAreTriangulatedAndColoursRead) {
  std::ostringstream text;
  const int n = 7;
  for (int i = 0; i < n; ++i)
    text << "v " << std::cos(2 * kPi * i / n) << " " << std::sin(2 * kPi * i / n) << " 0 "
         << "0.5 0.25 1\n";
  text << "f";
  for (int i = 1; i <= n; ++i)
    text << " " << i;
  text << "\n";
  Result<Mesh> r = parse_obj(text.str());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->triangle_count(), std::size_t(n - 2));
  EXPECT_NEAR(surface_area(*r), polygon_area(n, 1.0), 1e-5);
  ASSERT_EQ(r->colors.size(), 4 * r->vertex_count());
  EXPECT_FLOAT_EQ(r->colors[0], 0.5f);
  EXPECT_FLOAT_EQ(r->colors[1], 0.25f);
  EXPECT_FLOAT_EQ(r->colors[3], 1.0f);
  for (std::size_t t = 0; t < r->triangle_count(); ++t)
    EXPECT_GT(face_cross(*r, t).z, 0);
}

TEST(Obj, MixedFacesKeepGivenNormalsAndGenerateTheRest) {
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
      "f 1//1 2//1 3//1\nf 1 3 4\n";
  Result<Mesh> r = parse_obj(text);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->triangle_count(), 2u);
  EXPECT_EQ(r->vertex_count(), 6u);
  expect_unit_normals(*r);
  expect_normals_agree_with_winding(*r);
}

void expect_error(const std::string& text, const std::string& fragment) {
  Result<Mesh> r = parse_obj(text);
  ASSERT_FALSE(r.ok()) << text;
  EXPECT_NE(r.error().message.find(fragment), std::string::npos)
      << "message: " << r.error().message << "\nexpected: " << fragment;
}

TEST(Obj, MalformedInputIsAnErrorNamingTheLine) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  expect_error("v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n", ":2:");
  expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0.5.5\nf 1 2 3\n", ":3:");
  expect_error("v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n", "finite");
  expect_error("v 0 0\n", ":1:");
  expect_error(tri + "vn 1 0\nf 1 2 3\n", ":4:");
  expect_error(tri + "f 1 2 4\n", ":4: vertex index 4 is out of range");
  expect_error(tri + "f 1 2 0\n", ":4:");
  expect_error(tri + "f -1 -2 -4\n", ":4:");
  expect_error(tri + "f 1/1 2/1 3/1\n", "texture coordinate index");
  expect_error(tri + "f 1//2 2//2 3//2\n", "normal index");
  expect_error(tri + "f 1 2\n", "at least 3");
  expect_error(tri + "f 1 2 a\n", ":4:");
  expect_error(tri + "f 1/2/3/4 2 3\n", ":4:");
  expect_error(tri, "no faces");
  expect_error("", "no faces");
  expect_error("# only a comment\r\n", "no faces");
  // Windows and old Mac line ends count lines the same.
  expect_error("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 5\r\n", ":4:");
  expect_error("v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 5\r", ":4:");
  EXPECT_FALSE(load_obj(testing::TempDir()).ok());  // a directory
  Result<Mesh> missing = load_obj("no/such/file.obj");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("no/such/file.obj"), std::string::npos);
  // The file's name, not "OBJ text", in errors from a file.
  const std::string path = testing::TempDir() + "rastrum_mesh_bad.obj";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fputs("v 0 0 0\nv 1 0 0\nf 1 2 3\n", f);
  std::fclose(f);
  Result<Mesh> bad = load_obj(path);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find(path + ":3:"), std::string::npos) << bad.error().message;
  std::remove(path.c_str());
}

TEST(Obj, RandomGarbageNeverCrashes) {
  Rng rng{77};
  const std::string alphabet = "vtnf /-0123456789.e#\n";
  for (int trial = 0; trial < 2000; ++trial) {
    std::string text;
    const std::size_t length = rng.below(120);
    for (std::size_t i = 0; i < length; ++i)
      text.push_back(alphabet[rng.below(alphabet.size())]);
    Result<Mesh> r = parse_obj(text);
    if (r.ok()) {
      EXPECT_TRUE(check_mesh(*r).ok());
      EXPECT_GT(r->triangle_count(), 0u);
    }
  }
}

std::string to_obj(const Mesh& m) {
  std::ostringstream out;
  out.precision(9);
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    out << "v " << m.positions[3 * v] << " " << m.positions[3 * v + 1] << " "
        << m.positions[3 * v + 2] << "\n";
    out << "vt " << m.texcoords[2 * v] << " " << m.texcoords[2 * v + 1] << "\n";
    out << "vn " << m.normals[3 * v] << " " << m.normals[3 * v + 1] << " " << m.normals[3 * v + 2]
        << "\n";
  }
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    out << "f";
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = m.indices[3 * t + std::size_t(k)] + 1;
      out << " " << i << "/" << i << "/" << i;
    }
    out << "\n";
  }
  return out.str();
}

TEST(Obj, RoundTripThroughText) {
  for (const Mesh& m : {*make_torus(0.3, 1.0, 9, 14), *make_teapot(1.0, 3), *make_cube(2.0)}) {
    Result<Mesh> back = parse_obj(to_obj(m));
    ASSERT_TRUE(back.ok()) << back.error().message;
    ASSERT_EQ(back->triangle_count(), m.triangle_count());
    for (std::size_t t = 0; t < m.triangle_count(); ++t)
      for (int k = 0; k < 3; ++k) {
        const std::size_t a = m.indices[3 * t + std::size_t(k)];
        const std::size_t b = back->indices[3 * t + std::size_t(k)];
        for (int c = 0; c < 3; ++c) {
          ASSERT_NEAR(back->positions[3 * b + std::size_t(c)], m.positions[3 * a + std::size_t(c)],
                      1e-6);
          ASSERT_NEAR(back->normals[3 * b + std::size_t(c)], m.normals[3 * a + std::size_t(c)],
                      1e-6);
        }
        for (int c = 0; c < 2; ++c)
          ASSERT_NEAR(back->texcoords[2 * b + std::size_t(c)], m.texcoords[2 * a + std::size_t(c)],
                      1e-6);
      }
  }
}

}  // namespace
}  // namespace rastrum::render3d
