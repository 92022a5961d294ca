// One quadric drawing: which shape, the quadric's modes and the shape's parameters. The same
// cases are drawn by rastrum's GLU in the tests and by Mesa's GLU in the reference
// programs, which read them as one line of text each.
#pragma once

#include <string>
#include <vector>

namespace glu_test {

enum class Shape { sphere, cylinder, disk, partial_disk };

struct QuadricCase {
  Shape shape = Shape::sphere;
  int draw_style = 0;   // GLU_FILL, GLU_LINE, GLU_POINT, GLU_SILHOUETTE
  int normals = 0;      // GLU_NONE, GLU_FLAT, GLU_SMOOTH
  int orientation = 0;  // GLU_OUTSIDE, GLU_INSIDE
  int texture = 0;      // GL_FALSE or GL_TRUE
  // sphere: radius; cylinder: base, top, height; disks: inner, outer, start, sweep.
  double a = 0, b = 0, c = 0, d = 0;
  // sphere and cylinder: slices, stacks; disks: slices, loops.
  int slices = 0, stacks = 0;
};

std::string to_line(const QuadricCase& q);
// false when the line does not hold a case.
bool from_line(const std::string& line, QuadricCase& q);

// A new quadric set to the case's modes, the shape drawn, the quadric deleted. Returns
// the last error the quadric's GLU_ERROR callback reported (0 when none).
int draw_quadric(const QuadricCase& q);

// Whether Mesa's GLU reads table entries it never set for this case (its normals then
// depend on what earlier calls left on the stack): flat normals of points and silhouettes
// of spheres and cylinders, and the south pole's normal of an untextured smooth sphere
// with more stacks than slices. Only the normals are affected.
bool mesa_normals_undefined(const QuadricCase& q);

// Every style, normal mode, orientation and texture setting for each shape, over a few
// parametrisations (including the degenerate ones GLU accepts).
std::vector<QuadricCase> all_mode_cases();
// Modes GLU refuses (each case sets one bad mode, which GLU reports as GLU_INVALID_ENUM
// and ignores, keeping the default).
std::vector<QuadricCase> invalid_enum_cases();
// Arguments GLU refuses (negative sizes, too few slices, ...).
std::vector<QuadricCase> invalid_cases();

}  // namespace glu_test
