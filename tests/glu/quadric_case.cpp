#include "quadric_case.hpp"

#include <GL/glu.h>

#include <cstdio>
#include <sstream>

namespace glu_test {

std::string to_line(const QuadricCase& q) {
  char text[512];
  std::snprintf(text, sizeof text, "%d %d %d %d %d %a %a %a %a %d %d", static_cast<int>(q.shape),
                q.draw_style, q.normals, q.orientation, q.texture, q.a, q.b, q.c, q.d, q.slices,
                q.stacks);
  return text;
}

bool from_line(const std::string& line, QuadricCase& q) {
  int shape = 0;
  const int fields = std::sscanf(line.c_str(), "%d %d %d %d %d %la %la %la %la %d %d", &shape,
                                 &q.draw_style, &q.normals, &q.orientation, &q.texture, &q.a, &q.b,
                                 &q.c, &q.d, &q.slices, &q.stacks);
  if (fields != 11 || shape < 0 || shape > 3) return false;
  q.shape = static_cast<Shape>(shape);
  return true;
}

namespace {

int g_last_error = 0;

void GLAPIENTRY record_error(GLenum error) {
  g_last_error = static_cast<int>(error);
}

}  // namespace

int draw_quadric(const QuadricCase& q) {
  g_last_error = 0;
  GLUquadric* quadric = gluNewQuadric();
  if (!quadric) return GLU_OUT_OF_MEMORY;
  gluQuadricCallback(quadric, GLU_ERROR, reinterpret_cast<void(GLAPIENTRY*)()>(&record_error));
  gluQuadricDrawStyle(quadric, static_cast<GLenum>(q.draw_style));
  gluQuadricNormals(quadric, static_cast<GLenum>(q.normals));
  gluQuadricOrientation(quadric, static_cast<GLenum>(q.orientation));
  gluQuadricTexture(quadric, static_cast<GLboolean>(q.texture));
  switch (q.shape) {
    case Shape::sphere:
      gluSphere(quadric, q.a, q.slices, q.stacks);
      break;
    case Shape::cylinder:
      gluCylinder(quadric, q.a, q.b, q.c, q.slices, q.stacks);
      break;
    case Shape::disk:
      gluDisk(quadric, q.a, q.b, q.slices, q.stacks);
      break;
    case Shape::partial_disk:
      gluPartialDisk(quadric, q.a, q.b, q.slices, q.stacks, q.c, q.d);
      break;
  }
  gluDeleteQuadric(quadric);
  return g_last_error;
}

bool mesa_normals_undefined(const QuadricCase& q) {
  const bool round = q.shape == Shape::sphere || q.shape == Shape::cylinder;
  if (round && q.normals == GLU_FLAT &&
      (q.draw_style == GLU_POINT || q.draw_style == GLU_SILHOUETTE))
    return true;
  const int slices = q.slices < 239 ? q.slices : 239;
  const int stacks = q.stacks < 239 ? q.stacks : 239;
  return q.shape == Shape::sphere && q.draw_style == GLU_FILL && q.normals == GLU_SMOOTH &&
         !q.texture && stacks > slices;
}

namespace {

QuadricCase make(Shape shape, double a, double b, double c, double d, int slices, int stacks) {
  QuadricCase q;
  q.shape = shape;
  q.a = a;
  q.b = b;
  q.c = c;
  q.d = d;
  q.slices = slices;
  q.stacks = stacks;
  return q;
}

}  // namespace

std::vector<QuadricCase> all_mode_cases() {
  const std::vector<QuadricCase> shapes = {
      make(Shape::sphere, 0.8, 0, 0, 0, 16, 12),
      make(Shape::sphere, 0.7, 0, 0, 0, 5, 2),
      make(Shape::sphere, 0.9, 0, 0, 0, 2, 1),
      make(Shape::sphere, 0.0, 0, 0, 0, 7, 3),
      make(Shape::cylinder, 0.6, 0.3, 1.2, 0, 14, 5),
      make(Shape::cylinder, 0.0, 0.7, 0.8, 0, 9, 3),
      make(Shape::cylinder, 0.5, 0.0, 0.9, 0, 3, 1),
      make(Shape::cylinder, 0.4, 0.8, 0.0, 0, 6, 2),
      make(Shape::disk, 0.3, 0.85, 0, 0, 15, 4),
      make(Shape::disk, 0.0, 0.8, 0, 0, 7, 3),
      make(Shape::disk, 0.0, 0.8, 0, 0, 5, 1),
      make(Shape::disk, 0.5, 0.5, 0, 0, 6, 2),
      make(Shape::partial_disk, 0.25, 0.9, 30, 240, 13, 3),
      make(Shape::partial_disk, 0.0, 0.8, -45, 100, 6, 2),
      make(Shape::partial_disk, 0.0, 0.8, 10, 360, 8, 1),
      make(Shape::partial_disk, 0.2, 0.7, 200, -130, 5, 4),
      make(Shape::partial_disk, 0.3, 0.8, 0, 500, 9, 2),
      make(Shape::partial_disk, 0.1, 0.9, 90, 0, 4, 2),
  };
  const int styles[] = {GLU_FILL, GLU_LINE, GLU_POINT, GLU_SILHOUETTE};
  const int normal_modes[] = {GLU_NONE, GLU_FLAT, GLU_SMOOTH};
  const int orientations[] = {GLU_OUTSIDE, GLU_INSIDE};
  std::vector<QuadricCase> cases;
  for (const QuadricCase& shape : shapes)
    for (int style : styles)
      for (int normals : normal_modes)
        for (int orientation : orientations)
          for (int texture = 0; texture < 2; ++texture) {
            QuadricCase q = shape;
            q.draw_style = style;
            q.normals = normals;
            q.orientation = orientation;
            q.texture = texture;
            cases.push_back(q);
          }
  return cases;
}

std::vector<QuadricCase> invalid_enum_cases() {
  std::vector<QuadricCase> cases;
  const int bad_values[] = {0, GLU_SMOOTH, GLU_FILL, GLU_OUTSIDE, GLU_INSIDE + 1, -1};
  for (int shape = 0; shape < 4; ++shape)
    for (int field = 0; field < 3; ++field)
      for (int bad : bad_values) {
        QuadricCase q = make(static_cast<Shape>(shape), 0.3, 0.8, 20, 200, 7, 3);
        q.draw_style = GLU_FILL;
        q.normals = GLU_SMOOTH;
        q.orientation = GLU_OUTSIDE;
        int& mode = field == 0 ? q.draw_style : field == 1 ? q.normals : q.orientation;
        const bool valid = field == 0   ? (bad >= GLU_POINT && bad <= GLU_SILHOUETTE)
                           : field == 1 ? (bad >= GLU_SMOOTH && bad <= GLU_NONE)
                                        : (bad == GLU_OUTSIDE || bad == GLU_INSIDE);
        if (valid) continue;
        mode = bad;
        cases.push_back(q);
      }
  return cases;
}

std::vector<QuadricCase> invalid_cases() {
  std::vector<QuadricCase> cases = {
      make(Shape::sphere, -0.5, 0, 0, 0, 8, 8),
      make(Shape::sphere, 0.5, 0, 0, 0, 1, 8),
      make(Shape::sphere, 0.5, 0, 0, 0, 8, 0),
      make(Shape::sphere, 0.5, 0, 0, 0, -3, -3),
      make(Shape::cylinder, -1, 1, 1, 0, 8, 2),
      make(Shape::cylinder, 1, -1, 1, 0, 8, 2),
      make(Shape::cylinder, 1, 1, -1, 0, 8, 2),
      make(Shape::cylinder, 1, 1, 1, 0, 1, 2),
      make(Shape::cylinder, 1, 1, 1, 0, 8, 0),
      make(Shape::cylinder, 0, 0, 0, 0, 8, 2),
      make(Shape::disk, -0.1, 1, 0, 0, 8, 2),
      make(Shape::disk, 0.5, 0.2, 0, 0, 8, 2),
      make(Shape::disk, 0.1, 1, 0, 0, 1, 2),
      make(Shape::disk, 0.1, 1, 0, 0, 8, 0),
      make(Shape::partial_disk, -1, 1, 0, 90, 8, 2),
      make(Shape::partial_disk, 0.6, 0.5, 0, 90, 8, 2),
      make(Shape::partial_disk, 0, 1, 0, 90, 1, 2),
      make(Shape::partial_disk, 0, 1, 0, 90, 8, 0),
  };
  for (QuadricCase& q : cases) {
    q.draw_style = GLU_FILL;
    q.normals = GLU_SMOOTH;
    q.orientation = GLU_OUTSIDE;
  }
  return cases;
}

}  // namespace glu_test
