// GLU's quadrics (sphere, cylinder, disk) and GLUT's solids (cube, cone, torus) as indexed
// triangle meshes. Each surface is a grid of (rows + 1) x (columns + 1) vertices; the seam
// column repeats the first one's position with its own texture coordinate, and triangles
// that a collapsed ring (a pole, an apex, a disk's centre) makes degenerate are left out.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "rastrum/render3d/mesh.hpp"

namespace rastrum::render3d {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMaxTriangles = 1e7;

void add_vertex(Mesh& mesh, double x, double y, double z, double nx, double ny, double nz, double s,
                double t) {
  mesh.positions.insert(mesh.positions.end(), {float(x), float(y), float(z)});
  const double length = std::sqrt(nx * nx + ny * ny + nz * nz);
  mesh.normals.insert(mesh.normals.end(),
                      {float(nx / length), float(ny / length), float(nz / length)});
  mesh.texcoords.insert(mesh.texcoords.end(), {float(s), float(t)});
}

void add_triangle(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

bool positive(double v) {
  return std::isfinite(v) && v > 0;
}

Status check_size(const char* shape, const char* name, double value) {
  if (!positive(value))
    return make_error(std::string(shape) + ": " + name + " must be a positive finite number, not " +
                      std::to_string(value));
  return {};
}

Status check_count(const char* shape, const char* name, int value, int minimum) {
  if (value < minimum)
    return make_error(std::string(shape) + ": " + name + " must be at least " +
                      std::to_string(minimum) + ", not " + std::to_string(value));
  return {};
}

Status check_triangles(const char* shape, double triangles) {
  if (triangles > kMaxTriangles)
    return make_error(std::string(shape) + ": " + std::to_string(triangles) +
                      " triangles is more than the limit of 10^7");
  return {};
}

// The angle of column `i` of `slices`; the seam column is exactly angle 0 again, so its
// positions equal the first column's.
double slice_angle(int i, int slices) {
  return i == slices ? 0.0 : kTwoPi * i / slices;
}

// Index of grid vertex (row, column) in a grid with `columns` + 1 vertices per row.
std::uint32_t grid_index(std::uint32_t base, int row, int column, int columns) {
  return base + std::uint32_t(row * (columns + 1) + column);
}

// Appends the disk r_in <= r <= r_out in the plane z, facing +z (or -z when `down`),
// with GLU's texture coordinates (0.5 + x / (2 r_out), 0.5 + y / (2 r_out)).
void append_disk(Mesh& mesh, double inner, double outer, double z, int slices, int loops,
                 bool down) {
  const std::uint32_t base = std::uint32_t(mesh.vertex_count());
  for (int l = 0; l <= loops; ++l) {
    const double r = l == loops ? outer : inner + (outer - inner) * l / loops;
    for (int i = 0; i <= slices; ++i) {
      const double a = slice_angle(i, slices);
      const double sa = std::sin(a), ca = std::cos(a);
      add_vertex(mesh, r * sa, r * ca, z, 0, 0, down ? -1 : 1, 0.5 + sa * r / (2 * outer),
                 0.5 + ca * r / (2 * outer));
    }
  }
  for (int l = 0; l < loops; ++l) {
    const bool collapsed_inner = l == 0 && inner == 0;
    for (int i = 0; i < slices; ++i) {
      const std::uint32_t a = grid_index(base, l, i, slices);
      const std::uint32_t b = grid_index(base, l, i + 1, slices);
      const std::uint32_t c = grid_index(base, l + 1, i + 1, slices);
      const std::uint32_t d = grid_index(base, l + 1, i, slices);
      // Angle grows clockwise seen from +z, so (a, b, c) turns counter-clockwise.
      if (!collapsed_inner) down ? add_triangle(mesh, a, c, b) : add_triangle(mesh, a, b, c);
      down ? add_triangle(mesh, a, d, c) : add_triangle(mesh, a, c, d);
    }
  }
}

// gluCylinder's side surface: ring j at z = height j / stacks with the radius interpolated,
// vertex (r sin a, r cos a, z), normal along (sin a, cos a, (base - top) / height).
void append_cylinder_side(Mesh& mesh, double base_radius, double top_radius, double height,
                          int slices, int stacks) {
  const std::uint32_t base = std::uint32_t(mesh.vertex_count());
  const double nz = (base_radius - top_radius) / height;
  for (int j = 0; j <= stacks; ++j) {
    const double f = double(j) / stacks;
    const double r = j == stacks ? top_radius : base_radius + (top_radius - base_radius) * f;
    const double z = j == stacks ? height : height * f;
    for (int i = 0; i <= slices; ++i) {
      const double a = slice_angle(i, slices);
      const double sa = std::sin(a), ca = std::cos(a);
      add_vertex(mesh, r * sa, r * ca, z, sa, ca, nz, double(i) / slices, f);
    }
  }
  for (int j = 0; j < stacks; ++j) {
    const bool collapsed_bottom = j == 0 && base_radius == 0;
    const bool collapsed_top = j == stacks - 1 && top_radius == 0;
    for (int i = 0; i < slices; ++i) {
      const std::uint32_t a = grid_index(base, j, i, slices);
      const std::uint32_t b = grid_index(base, j + 1, i, slices);
      const std::uint32_t c = grid_index(base, j + 1, i + 1, slices);
      const std::uint32_t d = grid_index(base, j, i + 1, slices);
      if (!collapsed_top) add_triangle(mesh, a, b, c);
      if (!collapsed_bottom) add_triangle(mesh, a, c, d);
    }
  }
}

}  // namespace

Result<Mesh> make_sphere(double radius, int slices, int stacks) {
  if (Status s = check_size("sphere", "radius", radius); !s) return s.error();
  if (Status s = check_count("sphere", "slices", slices, 3); !s) return s.error();
  // One stack would be a single degenerate band from pole to pole.
  if (Status s = check_count("sphere", "stacks", stacks, 2); !s) return s.error();
  if (Status s = check_triangles("sphere", 2.0 * slices * (stacks - 1.0)); !s) return s.error();
  Mesh mesh;
  // gluSphere: rho from the +z pole, vertex (-sin theta sin rho, cos theta sin rho, cos rho);
  // s = j / slices, t = 1 - i / stacks.
  for (int i = 0; i <= stacks; ++i) {
    const double rho = std::numbers::pi * i / stacks;
    const double sin_rho = (i == 0 || i == stacks) ? 0.0 : std::sin(rho);
    const double cos_rho = i == 0 ? 1.0 : i == stacks ? -1.0 : std::cos(rho);
    for (int j = 0; j <= slices; ++j) {
      const double theta = slice_angle(j, slices);
      const double x = -std::sin(theta) * sin_rho, y = std::cos(theta) * sin_rho, z = cos_rho;
      add_vertex(mesh, radius * x, radius * y, radius * z, x, y, z, double(j) / slices,
                 1.0 - double(i) / stacks);
    }
  }
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = grid_index(0, i, j, slices);
      const std::uint32_t b = grid_index(0, i + 1, j, slices);
      const std::uint32_t c = grid_index(0, i + 1, j + 1, slices);
      const std::uint32_t d = grid_index(0, i, j + 1, slices);
      if (i != stacks - 1) add_triangle(mesh, a, b, c);
      if (i != 0) add_triangle(mesh, a, c, d);
    }
  }
  return mesh;
}

Result<Mesh> make_cube(double size) {
  if (Status s = check_size("cube", "size", size); !s) return s.error();
  Mesh mesh;
  const double h = size / 2;
  // Face k (axis k / 2, sign by parity) spans u = +-e[axis + 1] and v = e[axis + 2] with
  // u x v the outward normal, so the corners (-u-v, u-v, u+v, -u+v) turn counter-clockwise.
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2;
    const double sign = face % 2 == 0 ? 1.0 : -1.0;
    double n[3] = {0, 0, 0}, u[3] = {0, 0, 0}, v[3] = {0, 0, 0};
    n[axis] = sign;
    u[(axis + 1) % 3] = sign;
    v[(axis + 2) % 3] = 1;
    const std::uint32_t base = std::uint32_t(mesh.vertex_count());
    const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
      double p[3];
      for (int k = 0; k < 3; ++k)
        p[k] = h * (n[k] + c[0] * u[k] + c[1] * v[k]);
      add_vertex(mesh, p[0], p[1], p[2], n[0], n[1], n[2], (c[0] + 1) / 2, (c[1] + 1) / 2);
    }
    add_triangle(mesh, base, base + 1, base + 2);
    add_triangle(mesh, base, base + 2, base + 3);
  }
  return mesh;
}

Result<Mesh> make_cylinder(double base_radius, double top_radius, double height, int slices,
                           int stacks) {
  const bool radii_ok = std::isfinite(base_radius) && std::isfinite(top_radius) &&
                        base_radius >= 0 && top_radius >= 0 && (base_radius > 0 || top_radius > 0);
  if (!radii_ok)
    return make_error("cylinder: the radii must be finite, non-negative and not both zero, not " +
                      std::to_string(base_radius) + " and " + std::to_string(top_radius));
  if (Status s = check_size("cylinder", "height", height); !s) return s.error();
  if (Status s = check_count("cylinder", "slices", slices, 3); !s) return s.error();
  if (Status s = check_count("cylinder", "stacks", stacks, 1); !s) return s.error();
  if (Status s = check_triangles("cylinder", 2.0 * slices * stacks); !s) return s.error();
  Mesh mesh;
  append_cylinder_side(mesh, base_radius, top_radius, height, slices, stacks);
  return mesh;
}

Result<Mesh> make_cone(double base_radius, double height, int slices, int stacks) {
  if (Status s = check_size("cone", "base radius", base_radius); !s) return s.error();
  if (Status s = check_size("cone", "height", height); !s) return s.error();
  if (Status s = check_count("cone", "slices", slices, 3); !s) return s.error();
  if (Status s = check_count("cone", "stacks", stacks, 1); !s) return s.error();
  if (Status s = check_triangles("cone", 2.0 * slices * stacks); !s) return s.error();
  Mesh mesh;
  append_cylinder_side(mesh, base_radius, 0.0, height, slices, stacks);
  append_disk(mesh, 0.0, base_radius, 0.0, slices, 1, /*down=*/true);
  return mesh;
}

Result<Mesh> make_disk(double inner_radius, double outer_radius, int slices, int loops) {
  if (!std::isfinite(inner_radius) || inner_radius < 0)
    return make_error("disk: inner radius must be finite and non-negative, not " +
                      std::to_string(inner_radius));
  if (!std::isfinite(outer_radius) || !(outer_radius > inner_radius))
    return make_error("disk: outer radius must be finite and greater than the inner radius, not " +
                      std::to_string(outer_radius));
  if (Status s = check_count("disk", "slices", slices, 3); !s) return s.error();
  if (Status s = check_count("disk", "loops", loops, 1); !s) return s.error();
  if (Status s = check_triangles("disk", 2.0 * slices * loops); !s) return s.error();
  Mesh mesh;
  append_disk(mesh, inner_radius, outer_radius, 0.0, slices, loops, /*down=*/false);
  return mesh;
}

Result<Mesh> make_torus(double inner_radius, double outer_radius, int sides, int rings) {
  if (Status s = check_size("torus", "inner radius", inner_radius); !s) return s.error();
  if (Status s = check_size("torus", "outer radius", outer_radius); !s) return s.error();
  if (Status s = check_count("torus", "sides", sides, 3); !s) return s.error();
  if (Status s = check_count("torus", "rings", rings, 3); !s) return s.error();
  if (Status s = check_triangles("torus", 2.0 * sides * rings); !s) return s.error();
  Mesh mesh;
  // glutSolidTorus: psi = 2 pi j / rings around z, phi = -2 pi i / sides around the tube;
  // vertex (cos psi (R + r cos phi), sin psi (R + r cos phi), r sin phi).
  for (int j = 0; j <= rings; ++j) {
    const double psi = slice_angle(j, rings);
    const double cpsi = std::cos(psi), spsi = std::sin(psi);
    for (int i = 0; i <= sides; ++i) {
      const double phi = -slice_angle(i, sides);
      const double cphi = std::cos(phi), sphi = std::sin(phi);
      const double ring = outer_radius + cphi * inner_radius;
      add_vertex(mesh, cpsi * ring, spsi * ring, sphi * inner_radius, cpsi * cphi, spsi * cphi,
                 sphi, double(j) / rings, double(i) / sides);
    }
  }
  for (int j = 0; j < rings; ++j) {
    for (int i = 0; i < sides; ++i) {
      const std::uint32_t a = grid_index(0, j, i, sides);
      const std::uint32_t b = grid_index(0, j, i + 1, sides);
      const std::uint32_t c = grid_index(0, j + 1, i + 1, sides);
      const std::uint32_t d = grid_index(0, j + 1, i, sides);
      add_triangle(mesh, a, b, c);
      add_triangle(mesh, a, c, d);
    }
  }
  return mesh;
}

}  // namespace rastrum::render3d
