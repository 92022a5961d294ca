// glutSolid* and glutWire*: the GLUT and freeglut shapes in immediate mode, faces
// counter-clockwise seen from outside, with GLUT's sizes and axes.
//
// The regular solids are built from their duals: every face normal of a convex solid
// centred at the origin points at a vertex of its dual, and the face is the set of
// vertices farthest along that normal, ordered by angle around it.
#include <GL/freeglut.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "rastrum/render3d/mesh.hpp"

namespace {

struct V3 {
  double x, y, z;
};
V3 operator-(V3 a, V3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V3 operator+(V3 a, V3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
V3 operator*(double s, V3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
double dot(V3 a, V3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V3 unit(V3 a) {
  return (1.0 / std::sqrt(dot(a, a))) * a;
}

struct Face {
  V3 normal;
  std::vector<V3> corners;  // counter-clockwise about the normal
};

struct Solid {
  std::vector<Face> faces;
};

// Every sign combination of (sx a, sy b, sz c) with the signs allowed where a value is 0
// collapsed, in a fixed order.
void add_signed(std::vector<V3>& out, double a, double b, double c) {
  for (int sx : {1, -1})
    for (int sy : {1, -1})
      for (int sz : {1, -1}) {
        if ((a == 0 && sx < 0) || (b == 0 && sy < 0) || (c == 0 && sz < 0)) continue;
        out.push_back({sx * a, sy * b, sz * c});
      }
}

// (a, b, c) and its two cyclic rotations, every sign.
void add_cyclic(std::vector<V3>& out, double a, double b, double c) {
  add_signed(out, a, b, c);
  add_signed(out, b, c, a);
  add_signed(out, c, a, b);
}

Solid solid_from_dual(const std::vector<V3>& vertices, const std::vector<V3>& dual) {
  Solid solid;
  for (const V3& direction : dual) {
    const V3 n = unit(direction);
    double farthest = -1e300;
    for (const V3& v : vertices)
      farthest = std::max(farthest, dot(v, n));
    Face face;
    face.normal = n;
    V3 centre{0, 0, 0};
    for (const V3& v : vertices) {
      if (dot(v, n) > farthest - 1e-9) face.corners.push_back(v);
    }
    for (const V3& v : face.corners)
      centre = centre + v;
    centre = (1.0 / double(face.corners.size())) * centre;
    const V3 u = unit(face.corners[0] - centre);
    const V3 w = cross(n, u);
    std::sort(face.corners.begin(), face.corners.end(), [&](V3 a, V3 b) {
      return std::atan2(dot(a - centre, w), dot(a - centre, u)) <
             std::atan2(dot(b - centre, w), dot(b - centre, u));
    });
    solid.faces.push_back(std::move(face));
  }
  return solid;
}

constexpr double kPhi = std::numbers::phi;

const Solid& tetrahedron() {
  // Radius sqrt(3): alternate corners of the cube [-1, 1]^3; its dual is the other four.
  static const Solid solid = solid_from_dual({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}},
                                             {{-1, -1, -1}, {-1, 1, 1}, {1, -1, 1}, {1, 1, -1}});
  return solid;
}

const Solid& cube() {
  static const Solid solid = [] {
    std::vector<V3> corners, axes;
    add_signed(corners, 1, 1, 1);
    add_cyclic(axes, 1, 0, 0);
    return solid_from_dual(corners, axes);
  }();
  return solid;
}

const Solid& octahedron() {
  static const Solid solid = [] {
    std::vector<V3> axes, corners;
    add_cyclic(axes, 1, 0, 0);
    add_signed(corners, 1, 1, 1);
    return solid_from_dual(axes, corners);
  }();
  return solid;
}

std::vector<V3> icosahedron_vertices() {
  std::vector<V3> vertices;
  add_cyclic(vertices, 0, 1, kPhi);
  for (V3& v : vertices)
    v = unit(v);  // radius 1
  return vertices;
}

std::vector<V3> dodecahedron_vertices() {
  std::vector<V3> vertices;
  // Radius sqrt(3), the dual of the icosahedron above: its face normals point at the
  // icosahedron's vertices and the other way round.
  add_signed(vertices, 1, 1, 1);
  add_cyclic(vertices, 0, kPhi, 1 / kPhi);
  return vertices;
}

const Solid& icosahedron() {
  static const Solid solid = solid_from_dual(icosahedron_vertices(), dodecahedron_vertices());
  return solid;
}

const Solid& dodecahedron() {
  static const Solid solid = solid_from_dual(dodecahedron_vertices(), icosahedron_vertices());
  return solid;
}

const Solid& rhombic_dodecahedron() {
  // Four-valent corners on the axes at 1, three-valent ones at (+-1/2, +-1/2, +-1/2); the
  // face normals point at the edge midpoints of a cube, the cuboctahedron's vertices.
  static const Solid solid = [] {
    std::vector<V3> vertices, normals;
    add_cyclic(vertices, 1, 0, 0);
    add_signed(vertices, 0.5, 0.5, 0.5);
    add_cyclic(normals, 1, 1, 0);
    return solid_from_dual(vertices, normals);
  }();
  return solid;
}

void vertex(V3 p) {
  glVertex3d(p.x, p.y, p.z);
}
void normal(V3 n) {
  glNormal3d(n.x, n.y, n.z);
}

void draw_solid(const Solid& solid, double scale) {
  for (const Face& face : solid.faces) {
    glBegin(face.corners.size() == 3   ? GL_TRIANGLES
            : face.corners.size() == 4 ? GL_QUADS
                                       : GL_POLYGON);
    normal(face.normal);
    for (const V3& corner : face.corners)
      vertex(scale * corner);
    glEnd();
  }
}

void draw_wire(const Solid& solid, double scale) {
  for (const Face& face : solid.faces) {
    glBegin(GL_LINE_LOOP);
    normal(face.normal);
    for (const V3& corner : face.corners)
      vertex(scale * corner);
    glEnd();
  }
}

// cos and sin of 2 pi k / n for k = 0..n, the last equal to the first exactly.
struct Circle {
  std::vector<double> c, s;
  explicit Circle(int n, double turn = 2 * std::numbers::pi) {
    const int count = std::max(n, 1);
    c.resize(std::size_t(count) + 1);
    s.resize(std::size_t(count) + 1);
    for (int k = 0; k < count; ++k) {
      const double angle = turn * k / count;
      c[std::size_t(k)] = std::cos(angle);
      s[std::size_t(k)] = std::sin(angle);
    }
    c[std::size_t(count)] = turn == 2 * std::numbers::pi ? c[0] : std::cos(turn);
    s[std::size_t(count)] = turn == 2 * std::numbers::pi ? s[0] : std::sin(turn);
  }
};

// Rings of a surface of revolution about z: ring k has radius r[k] at height z[k] and
// normal (nr[k] cos, nr[k] sin, nz[k]); solid bands are quad strips, upper ring first so
// that faces turn counter-clockwise seen from outside.
struct Profile {
  std::vector<double> r, z, nr, nz;
};

void draw_revolution_solid(const Profile& p, int slices) {
  const Circle circle(slices);
  for (std::size_t k = 0; k + 1 < p.r.size(); ++k) {
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      const double c = circle.c[std::size_t(j)], s = circle.s[std::size_t(j)];
      for (std::size_t ring : {k + 1, k}) {
        glNormal3d(p.nr[ring] * c, p.nr[ring] * s, p.nz[ring]);
        glVertex3d(p.r[ring] * c, p.r[ring] * s, p.z[ring]);
      }
    }
    glEnd();
  }
}

// Circles at every ring of non-zero radius and lines along the profile at every slice.
void draw_revolution_wire(const Profile& p, int slices) {
  const Circle circle(slices);
  for (std::size_t k = 0; k < p.r.size(); ++k) {
    if (p.r[k] == 0) continue;
    glBegin(GL_LINE_LOOP);
    for (int j = 0; j < slices; ++j) {
      const double c = circle.c[std::size_t(j)], s = circle.s[std::size_t(j)];
      glNormal3d(p.nr[k] * c, p.nr[k] * s, p.nz[k]);
      glVertex3d(p.r[k] * c, p.r[k] * s, p.z[k]);
    }
    glEnd();
  }
  for (int j = 0; j < slices; ++j) {
    const double c = circle.c[std::size_t(j)], s = circle.s[std::size_t(j)];
    glBegin(GL_LINE_STRIP);
    for (std::size_t k = 0; k < p.r.size(); ++k) {
      glNormal3d(p.nr[k] * c, p.nr[k] * s, p.nz[k]);
      glVertex3d(p.r[k] * c, p.r[k] * s, p.z[k]);
    }
    glEnd();
  }
}

// A disk of radius r at height z facing +z (up) or -z, as a fan from the centre.
void draw_disk(double radius, double z, bool up, int slices) {
  const Circle circle(slices);
  glBegin(GL_TRIANGLE_FAN);
  glNormal3d(0, 0, up ? 1 : -1);
  glVertex3d(0, 0, z);
  for (int j = 0; j <= slices; ++j) {
    const std::size_t k = std::size_t(up ? j : slices - j);
    glVertex3d(radius * circle.c[k], radius * circle.s[k], z);
  }
  glEnd();
}

Profile sphere_profile(double radius, int stacks) {
  // From the north pole (z = radius) to the south pole.
  Profile p;
  const Circle half(stacks, std::numbers::pi);
  for (int i = 0; i <= stacks; ++i) {
    const double s = i == stacks ? 0 : half.s[std::size_t(i)];
    const double c = i == stacks ? -1 : half.c[std::size_t(i)];
    p.r.push_back(radius * s);
    p.z.push_back(radius * c);
    p.nr.push_back(s);
    p.nz.push_back(c);
  }
  // Rings run downward here: reverse them so the solid's strips go upper ring first.
  std::reverse(p.r.begin(), p.r.end());
  std::reverse(p.z.begin(), p.z.end());
  std::reverse(p.nr.begin(), p.nr.end());
  std::reverse(p.nz.begin(), p.nz.end());
  return p;
}

Profile cone_profile(double base, double height, int stacks) {
  Profile p;
  const double length = std::hypot(base, height);
  const double nr = length > 0 ? height / length : 1, nz = length > 0 ? base / length : 0;
  for (int k = 0; k <= stacks; ++k) {
    const double t = double(k) / stacks;
    p.r.push_back(k == stacks ? 0 : base * (1 - t));
    p.z.push_back(height * t);
    p.nr.push_back(nr);
    p.nz.push_back(nz);
  }
  return p;
}

Profile cylinder_profile(double radius, double height, int stacks) {
  Profile p;
  for (int k = 0; k <= stacks; ++k) {
    p.r.push_back(radius);
    p.z.push_back(k == stacks ? height : height * k / stacks);
    p.nr.push_back(1);
    p.nz.push_back(0);
  }
  return p;
}

bool valid_counts(GLint slices, GLint stacks) {
  return slices >= 1 && stacks >= 1 && slices <= 1 << 16 && stacks <= 1 << 16;
}

void torus(double inner, double outer, int sides, int rings, bool solid) {
  if (sides < 1 || rings < 1 || sides > 1 << 16 || rings > 1 << 16) return;
  const Circle around(rings), tube(sides);
  auto emit = [&](int i, int j) {
    const double ct = around.c[std::size_t(i)], st = around.s[std::size_t(i)];
    const double cp = tube.c[std::size_t(j)], sp = tube.s[std::size_t(j)];
    const double distance = outer + inner * cp;
    glNormal3d(cp * ct, cp * st, sp);
    glVertex3d(distance * ct, distance * st, inner * sp);
  };
  if (solid) {
    for (int i = 0; i < rings; ++i) {
      glBegin(GL_QUAD_STRIP);
      for (int j = 0; j <= sides; ++j) {
        emit(i, j);
        emit(i + 1, j);
      }
      glEnd();
    }
    return;
  }
  for (int i = 0; i < rings; ++i) {
    glBegin(GL_LINE_LOOP);
    for (int j = 0; j < sides; ++j)
      emit(i, j);
    glEnd();
  }
  for (int j = 0; j < sides; ++j) {
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < rings; ++i)
      emit(i, j);
    glEnd();
  }
}

// The Utah teapot from render3d's tessellation of Newell's patches: 32 patches of
// (grid + 1)^2 vertices, row by row. The wire form draws the patches' grid lines.
void teapot(double size, int grid, bool solid) {
  auto mesh = rastrum::render3d::make_teapot(size, grid);
  if (!mesh) return;
  const auto& pos = mesh->positions;
  const auto& nor = mesh->normals;
  auto emit = [&](std::size_t v) {
    glNormal3f(nor[3 * v], nor[3 * v + 1], nor[3 * v + 2]);
    glVertex3f(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]);
  };
  const std::size_t side = std::size_t(grid) + 1;
  if (solid || mesh->vertex_count() != 32 * side * side) {
    glBegin(solid ? GL_TRIANGLES : GL_LINES);
    for (std::size_t t = 0; t < mesh->triangle_count(); ++t) {
      const std::uint32_t* tri = &mesh->indices[3 * t];
      if (solid) {
        for (int k = 0; k < 3; ++k)
          emit(tri[k]);
      } else {
        for (int k = 0; k < 3; ++k) {
          emit(tri[k]);
          emit(tri[(k + 1) % 3]);
        }
      }
    }
    glEnd();
    return;
  }
  for (std::size_t patch = 0; patch < 32; ++patch) {
    const std::size_t base = patch * side * side;
    for (std::size_t row = 0; row < side; ++row) {
      glBegin(GL_LINE_STRIP);
      for (std::size_t col = 0; col < side; ++col)
        emit(base + row * side + col);
      glEnd();
      glBegin(GL_LINE_STRIP);
      for (std::size_t col = 0; col < side; ++col)
        emit(base + col * side + row);
      glEnd();
    }
  }
}

}  // namespace

extern "C" {

void glutSolidSphere(GLdouble radius, GLint slices, GLint stacks) {
  if (!valid_counts(slices, stacks)) return;
  draw_revolution_solid(sphere_profile(radius, stacks), slices);
}
void glutWireSphere(GLdouble radius, GLint slices, GLint stacks) {
  if (!valid_counts(slices, stacks)) return;
  draw_revolution_wire(sphere_profile(radius, stacks), slices);
}
void glutSolidCone(GLdouble base, GLdouble height, GLint slices, GLint stacks) {
  if (!valid_counts(slices, stacks)) return;
  draw_disk(base, 0, false, slices);
  draw_revolution_solid(cone_profile(base, height, stacks), slices);
}
void glutWireCone(GLdouble base, GLdouble height, GLint slices, GLint stacks) {
  if (!valid_counts(slices, stacks)) return;
  draw_revolution_wire(cone_profile(base, height, stacks), slices);
}
void glutSolidCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks) {
  if (!valid_counts(slices, stacks)) return;
  draw_disk(radius, 0, false, slices);
  draw_revolution_solid(cylinder_profile(radius, height, stacks), slices);
  draw_disk(radius, height, true, slices);
}
void glutWireCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks) {
  if (!valid_counts(slices, stacks)) return;
  draw_revolution_wire(cylinder_profile(radius, height, stacks), slices);
}
void glutSolidCube(GLdouble size) {
  draw_solid(cube(), size / 2);
}
void glutWireCube(GLdouble size) {
  draw_wire(cube(), size / 2);
}
void glutSolidTorus(GLdouble innerRadius, GLdouble outerRadius, GLint sides, GLint rings) {
  torus(innerRadius, outerRadius, sides, rings, true);
}
void glutWireTorus(GLdouble innerRadius, GLdouble outerRadius, GLint sides, GLint rings) {
  torus(innerRadius, outerRadius, sides, rings, false);
}
void glutSolidTetrahedron(void) {
  draw_solid(tetrahedron(), 1);
}
void glutWireTetrahedron(void) {
  draw_wire(tetrahedron(), 1);
}
void glutSolidOctahedron(void) {
  draw_solid(octahedron(), 1);
}
void glutWireOctahedron(void) {
  draw_wire(octahedron(), 1);
}
void glutSolidIcosahedron(void) {
  draw_solid(icosahedron(), 1);
}
void glutWireIcosahedron(void) {
  draw_wire(icosahedron(), 1);
}
void glutSolidDodecahedron(void) {
  draw_solid(dodecahedron(), 1);
}
void glutWireDodecahedron(void) {
  draw_wire(dodecahedron(), 1);
}
void glutSolidRhombicDodecahedron(void) {
  draw_solid(rhombic_dodecahedron(), 1);
}
void glutWireRhombicDodecahedron(void) {
  draw_wire(rhombic_dodecahedron(), 1);
}
void glutSolidTeapot(GLdouble size) {
  teapot(size, 14, true);
}
void glutWireTeapot(GLdouble size) {
  teapot(size, 10, false);
}

}  // extern "C"
