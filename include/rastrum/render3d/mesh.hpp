// Indexed triangle meshes: built-in shapes and OBJ files.
//
// A Mesh is laid out as the renderer's vertex arrays want it: one entry per vertex in each
// array (positions and normals 3 floats, texture coordinates 2, colours 4, the optional
// arrays empty or full length), and three indices per triangle, counter-clockwise seen from
// outside (GL's default front face).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "rastrum/core/result.hpp"

namespace rastrum::render3d {

struct Mesh {
  std::vector<float> positions;        // x y z per vertex
  std::vector<float> normals;          // unit, x y z per vertex; empty or full
  std::vector<float> texcoords;        // s t per vertex; empty or full
  std::vector<float> colors;           // r g b a per vertex; empty or full
  std::vector<std::uint32_t> indices;  // 3 per triangle

  std::size_t vertex_count() const { return positions.size() / 3; }
  std::size_t triangle_count() const { return indices.size() / 3; }
};

// Checks the invariants above (array lengths, indices in range, finite values).
Status check_mesh(const Mesh& mesh);

// Per-vertex normals from the faces: each face's normal (area-weighted) is shared by the
// face's corners whose faces meet at an angle of at most `crease_angle_deg`; corners across
// a sharper crease get their own vertex. 0 gives faceted normals, 180 smooth ones.
Mesh with_generated_normals(const Mesh& mesh, double crease_angle_deg);

// Built-in shapes, centred at the origin, with normals and texture coordinates, following
// GLU and GLUT's conventions (axis along z for cylinder, cone and disk; the torus around
// z). Errors name a parameter out of range (sizes <= 0, fewer than 3 slices, fewer than 1
// stack or loop, more than 10^7 triangles).
Result<Mesh> make_sphere(double radius, int slices, int stacks);
Result<Mesh> make_cube(double size);
// gluCylinder: base radius at z = 0, top radius at z = height; open ends.
Result<Mesh> make_cylinder(double base_radius, double top_radius, double height, int slices,
                           int stacks);
// glutSolidCone: base radius at z = 0, apex at z = height, closed base.
Result<Mesh> make_cone(double base_radius, double height, int slices, int stacks);
// gluDisk: the annulus inner <= r <= outer in the plane z = 0, facing +z.
Result<Mesh> make_disk(double inner_radius, double outer_radius, int slices, int loops);
// glutSolidTorus: tube radius `inner_radius`, centre circle radius `outer_radius`.
Result<Mesh> make_torus(double inner_radius, double outer_radius, int sides, int rings);
// The Utah teapot from Newell's 32 bicubic Bezier patches, each tessellated into
// `grid` x `grid` quads, scaled as glutSolidTeapot(size).
Result<Mesh> make_teapot(double size, int grid);

struct ObjOptions {
  // Used when the file has no normals, or some faces lack them.
  double crease_angle_deg = 30;
};
// An OBJ file through tinyobjloader; polygons are triangulated; errors name the file and
// what was wrong with it.
Result<Mesh> load_obj(const std::string& path, const ObjOptions& options = {});
Result<Mesh> parse_obj(std::string_view text, const ObjOptions& options = {});

}  // namespace rastrum::render3d
