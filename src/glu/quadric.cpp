// GLU quadrics: spheres, cylinders, disks and partial disks as GL 1.1 immediate-mode
// primitives.
//
// The tessellation is the classic one of SGI's GLU (and so of Mesa's): slice i sits at the
// angle 2 pi i / slices measured from +y towards +x (x = r sin, y = r cos), stacks and
// loops are equal steps of height or radius, and the values are computed in single
// precision in the same order, so that the vertices, normals and texture coordinates
// (and therefore the pictures) agree with that library's to the bit.
#include <GL/glu.h>

#include <array>
#include <cmath>
#include <new>

#include "glu/glu_p.hpp"

struct GLUquadric {
  GLenum draw_style = GLU_FILL;
  GLenum normals = GLU_SMOOTH;
  GLenum orientation = GLU_OUTSIDE;
  GLboolean texture = GL_FALSE;
  void(GLAPIENTRY* error_callback)(GLenum) = nullptr;
};

namespace {

constexpr double kPi = 3.14159265358979323846;
// Slices (and sphere stacks) beyond this are drawn as this many, as classic GLU does; it
// bounds the work of one call and the size of the angle tables.
constexpr int kMaxSubdivisions = 239;
using AngleTable = std::array<float, kMaxSubdivisions + 1>;
// Cylinder stacks and disk loops beyond this are drawn as this many (classic GLU has no
// limit): it bounds one call's work and keeps every loop counter far from overflow.
constexpr int kMaxRings = 1 << 16;

// The angles are stored in single precision and their sines taken in double, as in
// classic GLU; the tables hold the results rounded to single precision.
float sin_f(double angle) {
  return static_cast<float>(std::sin(double(angle)));
}
float cos_f(double angle) {
  return static_cast<float>(std::cos(double(angle)));
}

void report(const GLUquadric* quadric, GLenum error) {
  if (quadric->error_callback) quadric->error_callback(error);
}

bool outside(const GLUquadric* quadric) {
  return quadric->orientation == GLU_OUTSIDE;
}
bool textured(const GLUquadric* quadric) {
  return quadric->texture != GL_FALSE;
}

// --- cylinder ------------------------------------------------------------------------

void draw_cylinder(const GLUquadric* q, double base, double top, double height, int slices,
                   int stacks) {
  const float delta_radius = static_cast<float>(base - top);
  const float length =
      static_cast<float>(std::sqrt(double(delta_radius * delta_radius) + height * height));
  if (length == 0.0f) {
    report(q, GLU_INVALID_VALUE);
    return;
  }
  const float sign = outside(q) ? 1.0f : -1.0f;
  const float xy_normal_ratio = static_cast<float>(height / length);
  // Classic GLU turns the side normals inward for GLU_INSIDE but keeps their z part.
  const float z_normal = delta_radius / length;

  // sin/cos of each slice's angle; the same scaled to the side's normal; the same at the
  // middle of the face ending at slice i (flat normals).
  AngleTable sin_vertex{}, cos_vertex{}, sin_normal{}, cos_normal{}, sin_face{}, cos_face{};
  for (int i = 0; i < slices; ++i) {
    const float angle = static_cast<float>(2 * kPi * i / slices);
    sin_vertex[i] = sin_f(angle);
    cos_vertex[i] = cos_f(angle);
    sin_normal[i] = static_cast<float>(sign * xy_normal_ratio * std::sin(double(angle)));
    cos_normal[i] = static_cast<float>(sign * xy_normal_ratio * std::cos(double(angle)));
    const float face_angle = static_cast<float>(2 * kPi * (i - 0.5) / slices);
    sin_face[i] = static_cast<float>(sign * xy_normal_ratio * std::sin(double(face_angle)));
    cos_face[i] = static_cast<float>(sign * xy_normal_ratio * std::cos(double(face_angle)));
  }
  sin_vertex[slices] = sin_vertex[0];
  cos_vertex[slices] = cos_vertex[0];
  sin_normal[slices] = sin_normal[0];
  cos_normal[slices] = cos_normal[0];
  sin_face[slices] = sin_face[0];
  cos_face[slices] = cos_face[0];

  const auto radius_at = [&](int j) {
    return static_cast<float>(base - delta_radius * (static_cast<float>(j) / stacks));
  };
  const auto z_at = [&](int j) { return static_cast<float>(j * height / stacks); };
  const auto s_at = [&](int i) { return 1 - static_cast<float>(i) / slices; };
  const auto t_at = [&](int j) { return static_cast<float>(j) / stacks; };
  const auto vertex = [&](int i, int j) {
    const float radius = radius_at(j);
    if (textured(q)) glTexCoord2f(s_at(i), t_at(j));
    glVertex3f(radius * sin_vertex[i], radius * cos_vertex[i], z_at(j));
  };
  const auto normal = [&](int i) {
    if (q->normals == GLU_SMOOTH) glNormal3f(sin_normal[i], cos_normal[i], z_normal);
    if (q->normals == GLU_FLAT) glNormal3f(sin_face[i], cos_face[i], z_normal);
  };
  // Normals of the lines along the side: horizontal and, flat or smooth, at the line's own
  // angle, as in classic GLU.
  const auto line_normal = [&](int i) {
    if (q->normals != GLU_NONE) glNormal3f(sin_normal[i], cos_normal[i], 0.0f);
  };
  const auto ring = [&](int j) {
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= slices; ++i) {
      normal(i);
      vertex(i, j);
    }
    glEnd();
  };
  const auto side_lines = [&] {
    for (int i = 0; i < slices; ++i) {
      line_normal(i);
      glBegin(GL_LINE_STRIP);
      for (int j = 0; j <= stacks; ++j)
        vertex(i, j);
      glEnd();
    }
  };

  switch (q->draw_style) {
    case GLU_FILL:
      for (int j = 0; j < stacks; ++j) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          normal(i);
          if (outside(q)) {
            vertex(i, j);
            vertex(i, j + 1);
          } else {
            vertex(i, j + 1);
            vertex(i, j);
          }
        }
        glEnd();
      }
      break;
    case GLU_POINT:
      // A point has no face: flat normals are taken as the smooth ones.
      glBegin(GL_POINTS);
      for (int i = 0; i < slices; ++i) {
        if (q->normals != GLU_NONE) glNormal3f(sin_normal[i], cos_normal[i], z_normal);
        for (int j = 0; j <= stacks; ++j)
          vertex(i, j);
      }
      glEnd();
      break;
    case GLU_LINE:
      for (int j = 1; j < stacks; ++j)
        ring(j);
      ring(0);
      ring(stacks);
      side_lines();
      break;
    case GLU_SILHOUETTE:
      ring(0);
      ring(stacks);
      side_lines();
      break;
    default:
      break;
  }
}

// --- partial disk ----------------------------------------------------------------------

void draw_partial_disk(const GLUquadric* q, double inner, double outer, int slices, int loops,
                       double start, double sweep) {
  if (sweep < -360.0) sweep = 360.0;
  if (sweep > 360.0) sweep = 360.0;
  if (sweep < 0) {
    start += sweep;
    sweep = -sweep;
  }
  const bool full_turn = sweep == 360.0;
  // Radial lines and points stand at every slice boundary; a full turn closes on itself.
  const int radial_count = full_turn ? slices : slices + 1;
  const float delta_radius = static_cast<float>(outer - inner);
  const float angle_offset = static_cast<float>(start / 180.0 * kPi);

  AngleTable sin_vertex{}, cos_vertex{};
  for (int i = 0; i <= slices; ++i) {
    const float angle = static_cast<float>(angle_offset + ((kPi * sweep) / 180.0) * i / slices);
    sin_vertex[i] = sin_f(angle);
    cos_vertex[i] = cos_f(angle);
  }
  if (full_turn) {
    sin_vertex[slices] = sin_vertex[0];
    cos_vertex[slices] = cos_vertex[0];
  }

  if (q->normals != GLU_NONE) glNormal3f(0.0f, 0.0f, outside(q) ? 1.0f : -1.0f);

  const auto radius_at = [&](int j) {
    return static_cast<float>(outer - delta_radius * (static_cast<float>(j) / loops));
  };
  const auto vertex_at = [&](int i, float radius) {
    if (textured(q)) {
      const float tex_radius = static_cast<float>(radius / outer / 2);
      glTexCoord2f(tex_radius * sin_vertex[i] + 0.5f, tex_radius * cos_vertex[i] + 0.5f);
    }
    glVertex3f(radius * sin_vertex[i], radius * cos_vertex[i], 0.0f);
  };
  const auto circle = [&](int j) {
    const float radius = radius_at(j);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= slices; ++i)
      vertex_at(i, radius);
    glEnd();
  };
  const auto spoke = [&](int i) {
    glBegin(GL_LINE_STRIP);
    for (int j = 0; j <= loops; ++j)
      vertex_at(i, radius_at(j));
    glEnd();
  };

  switch (q->draw_style) {
    case GLU_FILL: {
      int strips = loops;
      if (inner == 0.0) {
        // The innermost loop is a fan about the centre.
        strips = loops - 1;
        glBegin(GL_TRIANGLE_FAN);
        if (textured(q)) glTexCoord2f(0.5f, 0.5f);
        glVertex3f(0.0f, 0.0f, 0.0f);
        const float radius = radius_at(loops - 1);
        if (outside(q)) {
          for (int i = slices; i >= 0; --i)
            vertex_at(i, radius);
        } else {
          for (int i = 0; i <= slices; ++i)
            vertex_at(i, radius);
        }
        glEnd();
      }
      for (int j = 0; j < strips; ++j) {
        const float radius_low = radius_at(j);
        const float radius_high = radius_at(j + 1);
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          if (outside(q)) {
            vertex_at(i, radius_low);
            vertex_at(i, radius_high);
          } else {
            vertex_at(i, radius_high);
            vertex_at(i, radius_low);
          }
        }
        glEnd();
      }
      break;
    }
    case GLU_POINT:
      glBegin(GL_POINTS);
      for (int i = 0; i < radial_count; ++i)
        for (int j = 0; j <= loops; ++j)
          vertex_at(i, radius_at(j));
      glEnd();
      break;
    case GLU_LINE:
      if (inner == outer) {
        circle(0);
        break;
      }
      for (int j = 0; j <= loops; ++j)
        circle(j);
      for (int i = 0; i < radial_count; ++i)
        spoke(i);
      break;
    case GLU_SILHOUETTE:
      if (!full_turn) {
        spoke(0);
        spoke(slices);
      }
      circle(0);
      if (inner != outer) circle(loops);
      break;
    default:
      break;
  }
}

// --- sphere ----------------------------------------------------------------------------

void draw_sphere(const GLUquadric* q, double radius, int slices, int stacks) {
  const float sign = outside(q) ? 1.0f : -1.0f;
  // Around the z axis (a) and from the north pole down (b): the vertices' tables, the
  // smooth normals' and the flat normals' (at the middle of the face before each line).
  AngleTable sin_a{}, cos_a{}, sin_face_a{}, cos_face_a{};
  AngleTable sin_b{}, cos_b{}, sin_normal_b{}, cos_normal_b{}, sin_face_b{}, cos_face_b{};
  for (int i = 0; i < slices; ++i) {
    const float angle = static_cast<float>(2 * kPi * i / slices);
    sin_a[i] = sin_f(angle);
    cos_a[i] = cos_f(angle);
    const float face_angle = static_cast<float>(2 * kPi * (i - 0.5) / slices);
    sin_face_a[i] = sin_f(face_angle);
    cos_face_a[i] = cos_f(face_angle);
  }
  for (int j = 0; j <= stacks; ++j) {
    const float angle = static_cast<float>(kPi * j / stacks);
    sin_normal_b[j] = sign * sin_f(angle);
    cos_normal_b[j] = sign * cos_f(angle);
    sin_b[j] = static_cast<float>(radius * std::sin(double(angle)));
    cos_b[j] = static_cast<float>(radius * std::cos(double(angle)));
    const float face_angle = static_cast<float>(kPi * (j - 0.5) / stacks);
    sin_face_b[j] = sign * sin_f(face_angle);
    cos_face_b[j] = sign * cos_f(face_angle);
  }
  // The poles lie on the axis exactly.
  sin_b[0] = 0.0f;
  sin_b[stacks] = 0.0f;
  sin_a[slices] = sin_a[0];
  cos_a[slices] = cos_a[0];
  sin_face_a[slices] = sin_face_a[0];
  cos_face_a[slices] = cos_face_a[0];

  const auto smooth_normal = [&](int i, int j) {
    glNormal3f(sin_a[i] * sin_normal_b[j], cos_a[i] * sin_normal_b[j], cos_normal_b[j]);
  };
  const auto flat_normal = [&](int i, int j) {
    glNormal3f(sin_face_a[i] * sin_face_b[j], cos_face_a[i] * sin_face_b[j], cos_face_b[j]);
  };
  const auto texcoord = [&](int i, int j) {
    if (textured(q))
      glTexCoord2f(1 - static_cast<float>(i) / slices, 1 - static_cast<float>(j) / stacks);
  };
  const auto vertex = [&](int i, int j) {
    glVertex3f(sin_a[i] * sin_b[j], cos_a[i] * sin_b[j], cos_b[j]);
  };
  // A vertex with its smooth normal and texture coordinate.
  const auto point = [&](int i, int j) {
    if (q->normals == GLU_SMOOTH) smooth_normal(i, j);
    texcoord(i, j);
    vertex(i, j);
  };

  switch (q->draw_style) {
    case GLU_FILL: {
      int first = 0;
      int last = stacks;
      if (!textured(q)) {
        // Without texture coordinates the caps are fans about the poles.
        first = 1;
        last = stacks - 1;
        if (q->normals == GLU_SMOOTH) smooth_normal(0, 0);
        glBegin(GL_TRIANGLE_FAN);
        glVertex3f(0.0f, 0.0f, static_cast<float>(radius));
        if (outside(q)) {
          for (int i = slices; i >= 0; --i) {
            if (q->normals == GLU_SMOOTH) smooth_normal(i, 1);
            if (q->normals == GLU_FLAT && i != slices) flat_normal(i + 1, 1);
            vertex(i, 1);
          }
        } else {
          for (int i = 0; i <= slices; ++i) {
            if (q->normals == GLU_SMOOTH) smooth_normal(i, 1);
            if (q->normals == GLU_FLAT) flat_normal(i, 1);
            vertex(i, 1);
          }
        }
        glEnd();
        // Classic GLU takes the south pole's normal from slice `stacks` of its tables
        // (zero past the last slice); it differs from (0, 0, -1) by a rounding error.
        if (q->normals == GLU_SMOOTH) smooth_normal(stacks, stacks);
        glBegin(GL_TRIANGLE_FAN);
        glVertex3f(0.0f, 0.0f, static_cast<float>(-radius));
        if (outside(q)) {
          for (int i = 0; i <= slices; ++i) {
            if (q->normals == GLU_SMOOTH) smooth_normal(i, stacks - 1);
            if (q->normals == GLU_FLAT) flat_normal(i, stacks);
            vertex(i, stacks - 1);
          }
        } else {
          for (int i = slices; i >= 0; --i) {
            if (q->normals == GLU_SMOOTH) smooth_normal(i, stacks - 1);
            if (q->normals == GLU_FLAT && i != slices) flat_normal(i + 1, stacks);
            vertex(i, stacks - 1);
          }
        }
        glEnd();
      }
      for (int j = first; j < last; ++j) {
        if (q->normals == GLU_FLAT) {
          glBegin(GL_QUAD_STRIP);
          for (int i = 0; i <= slices; ++i) {
            // The normal goes with the second vertex of each pair, the one that closes
            // a quad and so gives it its flat normal.
            const int first_stack = outside(q) ? j + 1 : j;
            const int second_stack = outside(q) ? j : j + 1;
            texcoord(i, first_stack);
            vertex(i, first_stack);
            flat_normal(i, j + 1);
            texcoord(i, second_stack);
            vertex(i, second_stack);
          }
          glEnd();
          continue;
        }
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          if (outside(q)) {
            point(i, j + 1);
            point(i, j);
          } else {
            point(i, j);
            point(i, j + 1);
          }
        }
        glEnd();
      }
      break;
    }
    case GLU_POINT:
      // A point has no face: flat normals are taken as the smooth ones.
      glBegin(GL_POINTS);
      for (int j = 0; j <= stacks; ++j)
        for (int i = 0; i < slices; ++i) {
          if (q->normals != GLU_NONE) smooth_normal(i, j);
          texcoord(i, j);
          vertex(i, j);
        }
      glEnd();
      break;
    case GLU_LINE:
    case GLU_SILHOUETTE:
      // Flat normals of a line are those of the faces it borders on one side: rings take
      // the face angle around the axis, meridians the face angle down from the pole.
      for (int j = 1; j < stacks; ++j) {
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i <= slices; ++i) {
          if (q->normals == GLU_SMOOTH) smooth_normal(i, j);
          if (q->normals == GLU_FLAT)
            glNormal3f(sin_face_a[i] * sin_normal_b[j], cos_face_a[i] * sin_normal_b[j],
                       cos_normal_b[j]);
          texcoord(i, j);
          vertex(i, j);
        }
        glEnd();
      }
      for (int i = 0; i < slices; ++i) {
        glBegin(GL_LINE_STRIP);
        for (int j = 0; j <= stacks; ++j) {
          if (q->normals == GLU_SMOOTH) smooth_normal(i, j);
          if (q->normals == GLU_FLAT)
            glNormal3f(sin_a[i] * sin_face_b[j], cos_a[i] * sin_face_b[j], cos_face_b[j]);
          texcoord(i, j);
          vertex(i, j);
        }
        glEnd();
      }
      break;
    default:
      break;
  }
}

}  // namespace

extern "C" {

RASTRUM_GLU_EXPORT GLUquadric* GLAPIENTRY gluNewQuadric(void) {
  return new (std::nothrow) GLUquadric();
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluDeleteQuadric(GLUquadric* quad) {
  delete quad;
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluQuadricCallback(GLUquadric* quad, GLenum which,
                                                      _GLUfuncptr callback) {
  if (!quad) return;
  if (which != GLU_ERROR) {
    report(quad, GLU_INVALID_ENUM);
    return;
  }
  // The callback takes the error code; GLU passes it through the generic pointer type.
  quad->error_callback = reinterpret_cast<void(GLAPIENTRY*)(GLenum)>(callback);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluQuadricDrawStyle(GLUquadric* quad, GLenum draw) {
  if (!quad) return;
  if (draw != GLU_FILL && draw != GLU_LINE && draw != GLU_POINT && draw != GLU_SILHOUETTE) {
    report(quad, GLU_INVALID_ENUM);
    return;
  }
  quad->draw_style = draw;
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluQuadricNormals(GLUquadric* quad, GLenum normal) {
  if (!quad) return;
  if (normal != GLU_SMOOTH && normal != GLU_FLAT && normal != GLU_NONE) {
    report(quad, GLU_INVALID_ENUM);
    return;
  }
  quad->normals = normal;
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluQuadricOrientation(GLUquadric* quad, GLenum orientation) {
  if (!quad) return;
  if (orientation != GLU_OUTSIDE && orientation != GLU_INSIDE) {
    report(quad, GLU_INVALID_ENUM);
    return;
  }
  quad->orientation = orientation;
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluQuadricTexture(GLUquadric* quad, GLboolean texture) {
  if (quad) quad->texture = texture;
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluSphere(GLUquadric* quad, GLdouble radius, GLint slices,
                                             GLint stacks) {
  if (!quad) return;
  if (slices >= kMaxSubdivisions) slices = kMaxSubdivisions;
  if (stacks >= kMaxSubdivisions) stacks = kMaxSubdivisions;
  if (slices < 2 || stacks < 1 || !(radius >= 0.0)) {
    report(quad, GLU_INVALID_VALUE);
    return;
  }
  draw_sphere(quad, radius, slices, stacks);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluCylinder(GLUquadric* quad, GLdouble base, GLdouble top,
                                               GLdouble height, GLint slices, GLint stacks) {
  if (!quad) return;
  if (slices >= kMaxSubdivisions) slices = kMaxSubdivisions;
  if (stacks > kMaxRings) stacks = kMaxRings;
  if (slices < 2 || stacks < 1 || !(base >= 0.0) || !(top >= 0.0) || !(height >= 0.0)) {
    report(quad, GLU_INVALID_VALUE);
    return;
  }
  draw_cylinder(quad, base, top, height, slices, stacks);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluPartialDisk(GLUquadric* quad, GLdouble inner, GLdouble outer,
                                                  GLint slices, GLint loops, GLdouble start,
                                                  GLdouble sweep) {
  if (!quad) return;
  if (slices >= kMaxSubdivisions) slices = kMaxSubdivisions;
  if (loops > kMaxRings) loops = kMaxRings;
  if (slices < 2 || loops < 1 || !(outer > 0.0) || !(inner >= 0.0) || inner > outer ||
      !std::isfinite(start) || std::isnan(sweep)) {
    report(quad, GLU_INVALID_VALUE);
    return;
  }
  draw_partial_disk(quad, inner, outer, slices, loops, start, sweep);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluDisk(GLUquadric* quad, GLdouble inner, GLdouble outer,
                                           GLint slices, GLint loops) {
  gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0);
}

}  // extern "C"
