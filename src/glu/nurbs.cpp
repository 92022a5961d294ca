// GLU NURBS curves and surfaces: the object, its properties and callbacks, the begin/end
// state machine, sampling by the five sampling methods, trimming, and the output either as
// GL 1.1 immediate-mode primitives (GLU_NURBS_RENDERER) or through the GLU 1.3 callbacks
// (GLU_NURBS_TESSELLATOR).
//
// Evaluation is de Boor's algorithm on the B-spline form (nurbs_eval.hpp); the parameter
// grid is global (every span of a surface shares its rows and columns), so neighbouring
// patches share their vertices and the mesh has no cracks. A trimmed surface is cut cell
// by cell: inside a grid cell that trim edges cross, horizontal sweeps between the edges'
// event levels split the kept region (positive winding of the trim loops) into trapezoids.
#include <GL/glu.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <new>
#include <vector>

#include "glu/glu_p.hpp"
#include "glu/nurbs_eval.hpp"

namespace {

using rastrum_glu_nurbs::kMaxDim;
using rastrum_glu_nurbs::Patch;
using rastrum_glu_nurbs::SpanBounds;
using rastrum_glu_nurbs::Spline;

// Step counts are bounded so that one call's work stays bounded whatever the tolerance.
constexpr int kMaxSpanSteps = 512;      // per knot span and direction
constexpr int kMaxGridSteps = 2048;     // per direction over a whole surface
constexpr int kUnmappedSteps = 64;      // a span with a control point behind the eye
constexpr int kMaxTrimSpanSteps = 256;  // per knot span of a NURBS trimming curve

enum class Scope { none, curve, surface, trim };
enum class Role { vertex, normal, color, texture, index, trim };

struct TypeInfo {
  Role role = Role::vertex;
  int dim = 0;
  bool rational = false;
};

bool curve_type(GLenum type, TypeInfo* info) {
  switch (type) {
    case GL_MAP1_VERTEX_3:
      *info = {Role::vertex, 3, false};
      return true;
    case GL_MAP1_VERTEX_4:
      *info = {Role::vertex, 4, true};
      return true;
    case GL_MAP1_NORMAL:
      *info = {Role::normal, 3, false};
      return true;
    case GL_MAP1_COLOR_4:
      *info = {Role::color, 4, false};
      return true;
    case GL_MAP1_INDEX:
      *info = {Role::index, 1, false};
      return true;
    case GL_MAP1_TEXTURE_COORD_1:
      *info = {Role::texture, 1, false};
      return true;
    case GL_MAP1_TEXTURE_COORD_2:
      *info = {Role::texture, 2, false};
      return true;
    case GL_MAP1_TEXTURE_COORD_3:
      *info = {Role::texture, 3, false};
      return true;
    case GL_MAP1_TEXTURE_COORD_4:
      *info = {Role::texture, 4, false};
      return true;
    case GLU_MAP1_TRIM_2:
      *info = {Role::trim, 2, false};
      return true;
    case GLU_MAP1_TRIM_3:
      *info = {Role::trim, 3, true};
      return true;
    default:
      return false;
  }
}

bool surface_type(GLenum type, TypeInfo* info) {
  switch (type) {
    case GL_MAP2_VERTEX_3:
      *info = {Role::vertex, 3, false};
      return true;
    case GL_MAP2_VERTEX_4:
      *info = {Role::vertex, 4, true};
      return true;
    case GL_MAP2_NORMAL:
      *info = {Role::normal, 3, false};
      return true;
    case GL_MAP2_COLOR_4:
      *info = {Role::color, 4, false};
      return true;
    case GL_MAP2_INDEX:
      *info = {Role::index, 1, false};
      return true;
    case GL_MAP2_TEXTURE_COORD_1:
      *info = {Role::texture, 1, false};
      return true;
    case GL_MAP2_TEXTURE_COORD_2:
      *info = {Role::texture, 2, false};
      return true;
    case GL_MAP2_TEXTURE_COORD_3:
      *info = {Role::texture, 3, false};
      return true;
    case GL_MAP2_TEXTURE_COORD_4:
      *info = {Role::texture, 4, false};
      return true;
    default:
      return false;
  }
}

struct CurvePart {
  TypeInfo info;
  Spline spline;
};
struct SurfacePart {
  TypeInfo info;
  Patch patch;
};
// One piece of a trimming loop: a polyline (u, v pairs) or a NURBS curve in the domain.
struct TrimPiece {
  std::vector<double> polyline;
  bool nurbs = false;
  bool rational = false;
  Spline spline;
};

struct Pt {
  double u, v;
};
struct Edge {
  Pt a, b;
};

// One output vertex with whatever attributes the maps give it.
struct Vertex {
  double pos[3] = {0, 0, 0};
  double normal[3] = {0, 0, 0};
  double color[4] = {0, 0, 0, 0};
  double tex[4] = {0, 0, 0, 0};
  bool has_normal = false, has_color = false;
  int tex_dim = 0;
};

using BeginFn = void(GLAPIENTRY*)(GLenum);
using ArrayFn = void(GLAPIENTRY*)(GLfloat*);
using EndFn = void(GLAPIENTRY*)();
using BeginDataFn = void(GLAPIENTRY*)(GLenum, void*);
using ArrayDataFn = void(GLAPIENTRY*)(GLfloat*, void*);
using EndDataFn = void(GLAPIENTRY*)(void*);
using ErrorFn = void(GLAPIENTRY*)(GLenum);

}  // namespace

struct GLUnurbs {
  // Properties, with GLU's defaults.
  GLfloat sampling_tolerance = 50.0f;
  GLfloat parametric_tolerance = 0.5f;
  GLfloat u_step = 100.0f, v_step = 100.0f;
  GLenum sampling_method = GLU_PATH_LENGTH;
  GLenum display_mode = GLU_FILL;
  GLenum mode = GLU_NURBS_RENDERER;
  bool culling = false;
  bool auto_load = true;
  GLfloat model[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  GLfloat proj[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  GLint viewport[4] = {0, 0, 1, 1};

  ErrorFn error = nullptr;
  BeginFn begin = nullptr;
  ArrayFn vertex = nullptr, normal = nullptr, color = nullptr, texcoord = nullptr;
  EndFn end = nullptr;
  BeginDataFn begin_data = nullptr;
  ArrayDataFn vertex_data = nullptr, normal_data = nullptr, color_data = nullptr,
              texcoord_data = nullptr;
  EndDataFn end_data = nullptr;
  void* user_data = nullptr;

  // The object being described.
  Scope scope = Scope::none;
  bool failed = false;  // an error inside the current curve or surface: it is not drawn
  std::vector<CurvePart> curves;
  std::vector<SurfacePart> surfaces;
  std::vector<std::vector<TrimPiece>> loops;
  std::vector<TrimPiece> loop;  // the loop between gluBeginTrim and gluEndTrim
};

namespace {

void report(GLUnurbs* n, GLenum code) {
  if (n->error) n->error(code);
}
// Reports GLU_NURBS_ERRORk and spoils the object being described.
void fail(GLUnurbs* n, int k) {
  n->failed = true;
  report(n, GLenum(GLU_NURBS_ERROR1 + k - 1));
}

// --- output ----------------------------------------------------------------------------

class Output {
 public:
  explicit Output(GLUnurbs* n) : n_(n), gl_(n->mode == GLU_NURBS_RENDERER) {}

  void begin(GLenum primitive) {
    if (gl_)
      glBegin(primitive);
    else if (n_->begin_data)
      n_->begin_data(primitive, n_->user_data);
    else if (n_->begin)
      n_->begin(primitive);
  }
  void end() {
    if (gl_)
      glEnd();
    else if (n_->end_data)
      n_->end_data(n_->user_data);
    else if (n_->end)
      n_->end();
  }
  void vertex(const Vertex& v) {
    GLfloat f[4];
    if (v.has_normal) {
      to_float(v.normal, 3, f);
      if (gl_)
        glNormal3f(f[0], f[1], f[2]);
      else
        send(n_->normal_data, n_->normal, f);
    }
    if (v.has_color) {
      to_float(v.color, 4, f);
      if (gl_)
        glColor4f(f[0], f[1], f[2], f[3]);
      else
        send(n_->color_data, n_->color, f);
    }
    if (v.tex_dim > 0) {
      to_float(v.tex, v.tex_dim, f);
      if (gl_) {
        switch (v.tex_dim) {
          case 1:
            glTexCoord1f(f[0]);
            break;
          case 2:
            glTexCoord2f(f[0], f[1]);
            break;
          case 3:
            glTexCoord3f(f[0], f[1], f[2]);
            break;
          default:
            glTexCoord4f(f[0], f[1], f[2], f[3]);
            break;
        }
      } else {
        send(n_->texcoord_data, n_->texcoord, f);
      }
    }
    to_float(v.pos, 3, f);
    if (gl_)
      glVertex3f(f[0], f[1], f[2]);
    else
      send(n_->vertex_data, n_->vertex, f);
  }

 private:
  static void to_float(const double* d, int count, GLfloat* f) {
    for (int i = 0; i < count; ++i)
      f[i] = static_cast<GLfloat>(d[i]);
  }
  void send(ArrayDataFn with_data, ArrayFn plain, GLfloat* f) {
    if (with_data)
      with_data(f, n_->user_data);
    else if (plain)
      plain(f);
  }
  GLUnurbs* n_;
  bool gl_;
};

// GL's evaluators, through which classic GLU draws, leave the current normal, colour and
// texture coordinates alone; so does the renderer: it restores those that it sent.
class KeepCurrent {
 public:
  KeepCurrent(const GLUnurbs* n, bool normal, bool color, bool tex)
      : active_(n->mode == GLU_NURBS_RENDERER), normal_(normal), color_(color), tex_(tex) {
    if (!active_) return;
    if (normal_) glGetFloatv(GL_CURRENT_NORMAL, n_);
    if (color_) glGetFloatv(GL_CURRENT_COLOR, c_);
    if (tex_) glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t_);
  }
  ~KeepCurrent() {
    if (!active_) return;
    if (normal_) glNormal3f(n_[0], n_[1], n_[2]);
    if (color_) glColor4f(c_[0], c_[1], c_[2], c_[3]);
    if (tex_) glTexCoord4f(t_[0], t_[1], t_[2], t_[3]);
  }
  KeepCurrent(const KeepCurrent&) = delete;
  KeepCurrent& operator=(const KeepCurrent&) = delete;

 private:
  bool active_, normal_, color_, tex_;
  GLfloat n_[3] = {0, 0, 1}, c_[4] = {1, 1, 1, 1}, t_[4] = {0, 0, 0, 1};
};

template <class Parts>
bool has_role(const Parts& parts, Role role) {
  for (const auto& p : parts)
    if (p.info.role == role) return true;
  return false;
}

// Convex polygons of a trimmed surface's row (grid cells and the trapezoids cut from them),
// three or four vertices each, counter-clockwise in the domain.
struct Polygons {
  std::vector<Vertex> vertices;
  std::vector<int> sizes;
  void add(std::initializer_list<Vertex> polygon) {
    vertices.insert(vertices.end(), polygon);
    sizes.push_back(int(polygon.size()));
  }
  void clear() {
    vertices.clear();
    sizes.clear();
  }
};

// GLU_FILL sends the polygons as fans of triangles, GLU_OUTLINE_POLYGON as their outlines.
void emit_polygons(GLUnurbs* n, Output& out, const Polygons& polys) {
  if (polys.sizes.empty()) return;
  const bool outline = n->display_mode == GLU_OUTLINE_POLYGON;
  if (!outline) out.begin(GL_TRIANGLES);
  std::size_t first = 0;
  for (int size : polys.sizes) {
    const Vertex* p = &polys.vertices[first];
    if (outline) {
      out.begin(GL_LINE_LOOP);
      for (int k = 0; k < size; ++k)
        out.vertex(p[k]);
      out.end();
    } else {
      for (int k = 1; k + 1 < size; ++k) {
        out.vertex(p[0]);
        out.vertex(p[k]);
        out.vertex(p[k + 1]);
      }
    }
    first += std::size_t(size);
  }
  if (!outline) out.end();
}

// --- sampling ----------------------------------------------------------------------------

// The sampling method and, for the window-space methods, proj * model and the viewport.
struct Sampler {
  GLenum method = GLU_PATH_LENGTH;
  double tolerance = 50.0;
  double step_u = 100.0, step_v = 100.0;
  double m[16] = {};  // column-major proj * model
  double vp[4] = {};

  bool window() const { return method == GLU_PATH_LENGTH || method == GLU_PARAMETRIC_ERROR; }
  bool length_method() const {
    return method == GLU_PATH_LENGTH || method == GLU_OBJECT_PATH_LENGTH;
  }

  void clip(const double* p4, double* c) const {
    for (int r = 0; r < 4; ++r)
      c[r] = m[r] * p4[0] + m[4 + r] * p4[1] + m[8 + r] * p4[2] + m[12 + r] * p4[3];
  }

  // Where the sampling measures a control point (dim values, homogeneous when rational):
  // object coordinates, or window x, y. False when the point has no image.
  bool map(const double* c, int dim, bool rational, double* out) const {
    double p[4] = {0, 0, 0, 1};
    const int cart = rational ? dim - 1 : dim;
    for (int e = 0; e < cart && e < 3; ++e)
      p[e] = c[e];
    if (rational) {
      const double w = c[dim - 1];
      if (!(w != 0.0)) return false;
      for (int e = 0; e < 3; ++e)
        p[e] /= w;
    }
    if (!window()) {
      for (int e = 0; e < 3; ++e)
        out[e] = p[e];
      return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
    }
    double cl[4];
    clip(p, cl);
    if (!(cl[3] > 0.0)) return false;
    out[0] = (cl[0] / cl[3] + 1.0) * 0.5 * vp[2];
    out[1] = (cl[1] / cl[3] + 1.0) * 0.5 * vp[3];
    out[2] = 0.0;
    return std::isfinite(out[0]) && std::isfinite(out[1]);
  }

  // Steps for a span of parameter length `length` with derivative bounds b.
  int steps(const SpanBounds& b, double length, double domain_step) const {
    double count;
    if (method == GLU_DOMAIN_DISTANCE)
      count = domain_step * length;
    else if (length_method())
      count = length * b.speed / tolerance;
    else
      count = length * std::sqrt(b.accel / (8.0 * tolerance));
    if (!(count < kMaxSpanSteps)) return kMaxSpanSteps;
    return std::max(1, int(std::ceil(count)));
  }
};

void load_matrices(GLUnurbs* n) {
  if (!n->auto_load) return;
  glGetFloatv(GL_MODELVIEW_MATRIX, n->model);
  glGetFloatv(GL_PROJECTION_MATRIX, n->proj);
  glGetIntegerv(GL_VIEWPORT, n->viewport);
}

Sampler make_sampler(GLUnurbs* n) {
  Sampler s;
  s.method = n->sampling_method;
  s.tolerance = s.length_method() ? n->sampling_tolerance : n->parametric_tolerance;
  s.step_u = n->u_step;
  s.step_v = n->v_step;
  if (s.window() || n->culling) {
    load_matrices(n);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) {
        double sum = 0.0;
        for (int k = 0; k < 4; ++k)
          sum += double(n->proj[k * 4 + r]) * double(n->model[c * 4 + k]);
        s.m[c * 4 + r] = sum;
      }
    for (int i = 0; i < 4; ++i)
      s.vp[i] = n->viewport[i];
  }
  return s;
}

// Whether every control point lies outside one clip plane (the convex hull then does too).
bool culled(const Sampler& s, const double* points, std::size_t count, int dim, bool rational) {
  int outside[6] = {0, 0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < count; ++i) {
    const double* c = points + i * dim;
    double p[4] = {c[0], c[1], c[2], rational ? c[3] : 1.0};
    double cl[4];
    s.clip(p, cl);
    for (int axis = 0; axis < 3; ++axis) {
      outside[2 * axis] += cl[axis] > cl[3];
      outside[2 * axis + 1] += cl[axis] < -cl[3];
    }
  }
  for (int plane = 0; plane < 6; ++plane)
    if (std::size_t(outside[plane]) == count) return true;
  return false;
}

// Mapped control points of a curve (3 values each) and whether each has an image.
struct Mapped {
  std::vector<double> xyz;
  std::vector<char> ok;
  const double* at(int i) const { return &xyz[std::size_t(i) * 3]; }
};

template <class Ctrl>
Mapped map_points(const Sampler& s, int count, int dim, bool rational, Ctrl ctrl) {
  Mapped m;
  m.xyz.assign(std::size_t(count) * 3, 0.0);
  m.ok.assign(std::size_t(count), 0);
  for (int i = 0; i < count; ++i)
    m.ok[i] = s.map(ctrl(i), dim, rational, &m.xyz[std::size_t(i) * 3]);
  return m;
}

// Steps for span k of a curve whose mapped control points are m.
int span_steps(const Sampler& s, const double* t, int order, int k, const Mapped& m,
               double domain_step) {
  for (int i = k - order + 1; i <= k; ++i)
    if (!m.ok[i]) return kUnmappedSteps;
  const SpanBounds b = rastrum_glu_nurbs::span_bounds(t, order, k, [&](int i) { return m.at(i); });
  return s.steps(b, t[k + 1] - t[k], domain_step);
}

// The parameters of a grid along one knot vector, `steps[k]` equal steps in span k.
std::vector<double> grid_params(const std::vector<double>& t, int order, std::vector<int> steps) {
  const int count = int(t.size()) - order;
  long total = 0;
  for (int k = order - 1; k < count; ++k)
    if (t[k] < t[k + 1]) total += steps[k];
  if (total > kMaxGridSteps) {
    const double scale = double(kMaxGridSteps) / double(total);
    for (int k = order - 1; k < count; ++k)
      steps[k] = std::max(1, int(steps[k] * scale));
  }
  std::vector<double> params;
  for (int k = order - 1; k < count; ++k) {
    if (!(t[k] < t[k + 1])) continue;
    for (int i = 0; i < steps[k]; ++i)
      params.push_back(t[k] + (t[k + 1] - t[k]) * double(i) / double(steps[k]));
  }
  params.push_back(t[count]);
  return params;
}

double clamp_to(double x, double lo, double hi) {
  return std::min(std::max(x, lo), hi);
}

// --- curves ------------------------------------------------------------------------------

const CurvePart* find_vertex_curve(const std::vector<CurvePart>& parts) {
  const CurvePart* found = nullptr;
  for (const CurvePart& p : parts)
    if (p.info.role == Role::vertex) {
      if (found) return nullptr;
      found = &p;
    }
  return found;
}

Vertex curve_vertex(const std::vector<CurvePart>& parts, double u) {
  Vertex v;
  for (const CurvePart& p : parts) {
    const Spline& s = p.spline;
    double value[kMaxDim];
    rastrum_glu_nurbs::evaluate(s, clamp_to(u, s.lo(), s.hi()), value, nullptr);
    switch (p.info.role) {
      case Role::vertex: {
        const double w = p.info.rational ? value[3] : 1.0;
        for (int e = 0; e < 3; ++e)
          v.pos[e] = value[e] / w;
        break;
      }
      case Role::normal:
        std::copy(value, value + 3, v.normal);
        v.has_normal = true;
        break;
      case Role::color:
        std::copy(value, value + 4, v.color);
        v.has_color = true;
        break;
      case Role::texture:
        std::copy(value, value + p.info.dim, v.tex);
        v.tex_dim = p.info.dim;
        break;
      default:
        break;
    }
  }
  return v;
}

void draw_curve(GLUnurbs* n) {
  const CurvePart* vp = find_vertex_curve(n->curves);
  if (!vp) {
    fail(n, 8);  // no vertex map, or more than one
    return;
  }
  const Spline& s = vp->spline;
  const Sampler sampler = make_sampler(n);
  if (n->culling &&
      culled(sampler, s.points.data(), std::size_t(s.count()), s.dim, vp->info.rational))
    return;
  const Mapped m =
      map_points(sampler, s.count(), s.dim, vp->info.rational, [&](int i) { return s.point(i); });
  std::vector<int> steps(s.knots.size(), 1);
  for (int k = s.order - 1; k < s.count(); ++k)
    if (s.knots[k] < s.knots[k + 1])
      steps[k] = span_steps(sampler, s.knots.data(), s.order, k, m, sampler.step_u);
  const std::vector<double> params = grid_params(s.knots, s.order, steps);
  const KeepCurrent keep(n, has_role(n->curves, Role::normal), has_role(n->curves, Role::color),
                         has_role(n->curves, Role::texture));
  Output out(n);
  out.begin(GL_LINE_STRIP);
  for (double u : params)
    out.vertex(curve_vertex(n->curves, u));
  out.end();
}

// --- surfaces ----------------------------------------------------------------------------

struct SurfaceEval {
  const std::vector<SurfacePart>* parts;
  bool auto_normal;

  Vertex at(double u, double v) const {
    Vertex out;
    for (const SurfacePart& p : *parts) {
      const Patch& s = p.patch;
      const double pu = clamp_to(u, s.knots_u[s.order_u - 1], s.knots_u[s.count_u()]);
      const double pv = clamp_to(v, s.knots_v[s.order_v - 1], s.knots_v[s.count_v()]);
      double value[kMaxDim], du[kMaxDim], dv[kMaxDim];
      const bool derivs = p.info.role == Role::vertex && auto_normal;
      rastrum_glu_nurbs::evaluate(s, pu, pv, value, derivs ? du : nullptr, derivs ? dv : nullptr);
      switch (p.info.role) {
        case Role::vertex: {
          const double w = p.info.rational ? value[3] : 1.0;
          for (int e = 0; e < 3; ++e)
            out.pos[e] = value[e] / w;
          if (derivs && !out.has_normal) {
            // Cartesian partial derivatives (the quotient rule for rational maps) and
            // their cross product, as GL_AUTO_NORMAL gives.
            double su[3], sv[3];
            for (int e = 0; e < 3; ++e) {
              su[e] = du[e];
              sv[e] = dv[e];
              if (p.info.rational) {
                su[e] = (du[e] - out.pos[e] * du[3]) / w;
                sv[e] = (dv[e] - out.pos[e] * dv[3]) / w;
              }
            }
            out.normal[0] = su[1] * sv[2] - su[2] * sv[1];
            out.normal[1] = su[2] * sv[0] - su[0] * sv[2];
            out.normal[2] = su[0] * sv[1] - su[1] * sv[0];
            out.has_normal = true;
          }
          break;
        }
        case Role::normal:
          std::copy(value, value + 3, out.normal);
          out.has_normal = true;
          break;
        case Role::color:
          std::copy(value, value + 4, out.color);
          out.has_color = true;
          break;
        case Role::texture:
          std::copy(value, value + p.info.dim, out.tex);
          out.tex_dim = p.info.dim;
          break;
        default:
          break;
      }
    }
    return out;
  }
};

// Steps per knot span along u (along_u) or v of a surface: the largest that any row (or
// column) of control points asks for, so that one grid serves every patch.
std::vector<int> surface_steps(const Sampler& sampler, const Patch& s, bool rational,
                               bool along_u) {
  const std::vector<double>& t = along_u ? s.knots_u : s.knots_v;
  const int order = along_u ? s.order_u : s.order_v;
  const int count = along_u ? s.count_u() : s.count_v();
  const int lines = along_u ? s.count_v() : s.count_u();
  std::vector<int> steps(t.size(), 1);
  for (int line = 0; line < lines; ++line) {
    const Mapped m = map_points(sampler, count, s.dim, rational, [&](int i) {
      return along_u ? s.point(i, line) : s.point(line, i);
    });
    for (int k = order - 1; k < count; ++k)
      if (t[k] < t[k + 1])
        steps[k] = std::max(steps[k], span_steps(sampler, t.data(), order, k, m,
                                                 along_u ? sampler.step_u : sampler.step_v));
  }
  return steps;
}

// Samples one trimming piece into domain points (the first and last included).
void sample_piece(const TrimPiece& piece, double tolerance, std::vector<Pt>& out) {
  if (!piece.nurbs) {
    for (std::size_t i = 0; i + 1 < piece.polyline.size(); i += 2)
      out.push_back({piece.polyline[i], piece.polyline[i + 1]});
    return;
  }
  const Spline& s = piece.spline;
  Sampler domain;
  domain.method = GLU_OBJECT_PARAMETRIC_ERROR;
  domain.tolerance = tolerance;
  const Mapped m =
      map_points(domain, s.count(), s.dim, piece.rational, [&](int i) { return s.point(i); });
  for (int k = s.order - 1; k < s.count(); ++k) {
    if (!(s.knots[k] < s.knots[k + 1])) continue;
    int steps = span_steps(domain, s.knots.data(), s.order, k, m, 0.0);
    steps = std::min(std::max(steps, 1), kMaxTrimSpanSteps);
    for (int i = 0; i < steps; ++i) {
      double value[kMaxDim];
      rastrum_glu_nurbs::evaluate(
          s, s.knots[k] + (s.knots[k + 1] - s.knots[k]) * double(i) / double(steps), value,
          nullptr);
      const double w = piece.rational ? value[2] : 1.0;
      out.push_back({value[0] / w, value[1] / w});
    }
  }
  double value[kMaxDim];
  rastrum_glu_nurbs::evaluate(s, s.hi(), value, nullptr);
  const double w = piece.rational ? value[2] : 1.0;
  out.push_back({value[0] / w, value[1] / w});
}

double edge_u(const Edge& e, double v) {
  if (v == e.a.v) return e.a.u;
  if (v == e.b.v) return e.b.u;
  return e.a.u + (v - e.a.v) * (e.b.u - e.a.u) / (e.b.v - e.a.v);
}

// The part of a segment inside a closed rectangle (Liang and Barsky's parametric clip).
bool clip_segment(const Edge& e, double u0, double u1, double v0, double v1, Edge* out) {
  double t0 = 0.0, t1 = 1.0;
  const double du = e.b.u - e.a.u, dv = e.b.v - e.a.v;
  auto side = [&](double p, double q) {  // keeps p t <= q
    if (p == 0.0) return q >= 0.0;
    const double r = q / p;
    if (p < 0.0) {
      if (r > t1) return false;
      t0 = std::max(t0, r);
    } else {
      if (r < t0) return false;
      t1 = std::min(t1, r);
    }
    return true;
  };
  if (!side(-du, e.a.u - u0) || !side(du, u1 - e.a.u) || !side(-dv, e.a.v - v0) ||
      !side(dv, v1 - e.a.v))
    return false;
  auto at = [&](double t) {
    if (t == 0.0) return e.a;
    if (t == 1.0) return e.b;
    return Pt{e.a.u + t * du, e.a.v + t * dv};
  };
  out->a = at(t0);
  out->b = at(t1);
  out->a = {clamp_to(out->a.u, u0, u1), clamp_to(out->a.v, v0, v1)};
  out->b = {clamp_to(out->b.u, u0, u1), clamp_to(out->b.v, v0, v1)};
  return true;
}

struct Crossing {
  double u;
  int delta;  // the change of winding number when passing it towards +u
  int edge;
};

// Where the edges cross the level v (half-open, so a vertex on it counts once).
void crossings_at(const std::vector<Edge>& edges, const std::vector<int>& which, double v,
                  std::vector<Crossing>& out) {
  out.clear();
  for (int idx : which) {
    const Edge& e = edges[idx];
    if ((e.a.v <= v) == (e.b.v <= v)) continue;
    // A loop that runs counter-clockwise goes down on its left side.
    out.push_back({edge_u(e, v), e.b.v < e.a.v ? 1 : -1, idx});
  }
  std::sort(out.begin(), out.end(), [](const Crossing& a, const Crossing& b) { return a.u < b.u; });
}

// The trapezoid between levels a and b (bl, br below, tl, tr above): a quadrilateral, a
// triangle where one side has shrunk to a point, or nothing.
void add_trapezoid(const SurfaceEval& ev, Pt bl, Pt br, Pt tr, Pt tl, Polygons& polys) {
  const bool bottom = br.u > bl.u, top = tr.u > tl.u;
  if (bottom && top)
    polys.add({ev.at(bl.u, bl.v), ev.at(br.u, br.v), ev.at(tr.u, tr.v), ev.at(tl.u, tl.v)});
  else if (bottom)
    polys.add({ev.at(bl.u, bl.v), ev.at(br.u, br.v), ev.at(tr.u, tr.v)});
  else if (top)
    polys.add({ev.at(bl.u, bl.v), ev.at(tr.u, tr.v), ev.at(tl.u, tl.v)});
}

// The kept part of a cell that trim edges cross, as trapezoids between event levels.
void cut_cell(const SurfaceEval& ev, const std::vector<Edge>& edges,
              const std::vector<int>& row_edges, const std::vector<int>& cell_edges, double u0,
              double u1, double v0, double v1, Polygons& polys) {
  std::vector<Edge> pieces;
  std::vector<double> levels = {v0, v1};
  for (int idx : cell_edges) {
    Edge piece;
    if (!clip_segment(edges[idx], u0, u1, v0, v1, &piece)) continue;
    pieces.push_back(piece);
    levels.push_back(piece.a.v);
    levels.push_back(piece.b.v);
  }
  // Crossing trim edges change their order: their crossings are event levels too.
  for (std::size_t i = 0; i < pieces.size(); ++i)
    for (std::size_t j = i + 1; j < pieces.size(); ++j) {
      const Edge& p = pieces[i];
      const Edge& q = pieces[j];
      const double rx = p.b.u - p.a.u, ry = p.b.v - p.a.v;
      const double sx = q.b.u - q.a.u, sy = q.b.v - q.a.v;
      const double den = rx * sy - ry * sx;
      if (den == 0.0) continue;
      const double t = ((q.a.u - p.a.u) * sy - (q.a.v - p.a.v) * sx) / den;
      const double w = ((q.a.u - p.a.u) * ry - (q.a.v - p.a.v) * rx) / den;
      if (t > 0.0 && t < 1.0 && w > 0.0 && w < 1.0) levels.push_back(p.a.v + t * ry);
    }
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  std::vector<Crossing> xs;
  for (std::size_t l = 0; l + 1 < levels.size(); ++l) {
    const double a = levels[l], b = levels[l + 1];
    if (a < v0 || b > v1 || !(b > a)) continue;
    crossings_at(edges, row_edges, 0.5 * (a + b), xs);
    int winding = 0;
    std::size_t c = 0;
    for (; c < xs.size() && xs[c].u < u0; ++c)
      winding += xs[c].delta;
    // The interval from `left` (an edge, or -1 for the cell's side) to the next boundary.
    int left = -1;
    auto side_u = [&](int edge, double v, double fallback) {
      return edge < 0 ? fallback : clamp_to(edge_u(edges[edge], v), u0, u1);
    };
    for (;; ++c) {
      const bool last = c >= xs.size() || xs[c].u > u1;
      const int right = last ? -1 : xs[c].edge;
      if (winding > 0) {
        const Pt bl{side_u(left, a, u0), a}, tl{side_u(left, b, u0), b};
        const Pt br{side_u(right, a, u1), a}, tr{side_u(right, b, u1), b};
        add_trapezoid(ev, bl, br, tr, tl, polys);
      }
      if (last) break;
      winding += xs[c].delta;
      left = right;
    }
  }
}

bool build_trim_edges(GLUnurbs* n, double tolerance, double scale, std::vector<Edge>& edges) {
  const double eps = 1e-5 * scale;
  auto near = [&](Pt a, Pt b) {
    return std::fabs(a.u - b.u) <= eps && std::fabs(a.v - b.v) <= eps;
  };
  bool counter_clockwise = false;
  for (const std::vector<TrimPiece>& loop : n->loops) {
    std::vector<Pt> pts;
    for (const TrimPiece& piece : loop) {
      std::vector<Pt> part;
      sample_piece(piece, tolerance, part);
      for (const Pt& p : part)
        if (!std::isfinite(p.u) || !std::isfinite(p.v)) {
          fail(n, 18);  // a NURBS trimming curve through w = 0, or with NaN
          return false;
        }
      if (part.empty()) continue;
      if (!pts.empty()) {
        if (!near(pts.back(), part.front())) {
          fail(n, 31);  // the pieces of a loop do not connect
          return false;
        }
        pts.pop_back();
      }
      pts.insert(pts.end(), part.begin(), part.end());
    }
    if (pts.size() < 2 || !near(pts.back(), pts.front())) {
      fail(n, 31);  // the loop does not close
      return false;
    }
    pts.back() = pts.front();
    const std::size_t before = edges.size();
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
      if (pts[i].u != pts[i + 1].u || pts[i].v != pts[i + 1].v)
        edges.push_back({pts[i], pts[i + 1]});
    if (edges.size() == before) {
      fail(n, 18);  // a loop that is a single point
      return false;
    }
    double area = 0.0;
    for (std::size_t i = before; i < edges.size(); ++i)
      area += edges[i].a.u * edges[i].b.v - edges[i].b.u * edges[i].a.v;
    counter_clockwise |= area > 0.0;
  }
  // Holes with no outer loop would keep nothing: the loops are misoriented.
  if (!counter_clockwise) {
    fail(n, 28);
    return false;
  }
  return true;
}

const SurfacePart* find_vertex_surface(const std::vector<SurfacePart>& parts) {
  const SurfacePart* found = nullptr;
  for (const SurfacePart& p : parts)
    if (p.info.role == Role::vertex) {
      if (found) return nullptr;
      found = &p;
    }
  return found;
}

void outline_patch(Output& out, const SurfaceEval& ev, const Patch& s,
                   const std::vector<double>& gu, const std::vector<double>& gv,
                   const std::vector<Edge>& edges) {
  if (!edges.empty()) {
    // The trimming curves, mapped onto the surface, one line strip per run of edges.
    std::size_t i = 0;
    while (i < edges.size()) {
      out.begin(GL_LINE_STRIP);
      out.vertex(ev.at(edges[i].a.u, edges[i].a.v));
      for (;;) {
        out.vertex(ev.at(edges[i].b.u, edges[i].b.v));
        const bool joined = i + 1 < edges.size() && edges[i + 1].a.u == edges[i].b.u &&
                            edges[i + 1].a.v == edges[i].b.v;
        ++i;
        if (!joined) break;
      }
      out.end();
    }
    return;
  }
  // The knot lines: the boundaries of the surface's patches.
  auto knot_values = [](const std::vector<double>& t, int order, int count) {
    std::vector<double> k;
    for (int i = order - 1; i <= count; ++i)
      if (k.empty() || t[i] != k.back()) k.push_back(t[i]);
    return k;
  };
  for (double v : knot_values(s.knots_v, s.order_v, s.count_v())) {
    out.begin(GL_LINE_STRIP);
    for (double u : gu)
      out.vertex(ev.at(u, v));
    out.end();
  }
  for (double u : knot_values(s.knots_u, s.order_u, s.count_u())) {
    out.begin(GL_LINE_STRIP);
    for (double v : gv)
      out.vertex(ev.at(u, v));
    out.end();
  }
}

void draw_surface(GLUnurbs* n) {
  const SurfacePart* vp = find_vertex_surface(n->surfaces);
  if (!vp) {
    fail(n, 8);  // no vertex map, or more than one
    return;
  }
  const Patch& s = vp->patch;
  const Sampler sampler = make_sampler(n);
  if (n->culling &&
      culled(sampler, s.points.data(), std::size_t(s.count_u()) * std::size_t(s.count_v()), s.dim,
             vp->info.rational))
    return;
  const std::vector<double> gu =
      grid_params(s.knots_u, s.order_u, surface_steps(sampler, s, vp->info.rational, true));
  const std::vector<double> gv =
      grid_params(s.knots_v, s.order_v, surface_steps(sampler, s, vp->info.rational, false));
  const int nu = int(gu.size()) - 1, nv = int(gv.size()) - 1;

  std::vector<Edge> edges;
  if (!n->loops.empty()) {
    double cell = gu.back() - gu.front();
    for (int i = 0; i < nu; ++i)
      cell = std::min(cell, gu[i + 1] - gu[i]);
    for (int j = 0; j < nv; ++j)
      cell = std::min(cell, gv[j + 1] - gv[j]);
    const double scale = std::max({1.0, std::fabs(gu.front()), std::fabs(gu.back()),
                                   std::fabs(gv.front()), std::fabs(gv.back())});
    if (!build_trim_edges(n, 0.25 * cell, scale, edges)) return;
  }

  SurfaceEval ev{&n->surfaces, true};
  const bool has_normal_map = has_role(n->surfaces, Role::normal);
  // GL draws classic GLU's surfaces through evaluators, whose automatic normals are on
  // only with GL_AUTO_NORMAL; the tessellator's callbacks always get them.
  if (!has_normal_map && n->mode == GLU_NURBS_RENDERER)
    ev.auto_normal = glIsEnabled(GL_AUTO_NORMAL) != GL_FALSE;

  const KeepCurrent keep(n, has_normal_map || ev.auto_normal, has_role(n->surfaces, Role::color),
                         has_role(n->surfaces, Role::texture));
  Output out(n);
  if (n->display_mode == GLU_OUTLINE_PATCH) {
    outline_patch(out, ev, s, gu, gv, edges);
    return;
  }

  std::vector<Vertex> lower(gu.size()), upper(gu.size());
  for (int i = 0; i <= nu; ++i)
    upper[i] = ev.at(gu[i], gv[0]);

  if (n->loops.empty() && n->display_mode == GLU_OUTLINE_POLYGON) {
    // The grid's quadrilaterals, as the lines of a GL_LINE mesh: every row, every column.
    for (int j = 0; j <= nv; ++j) {
      out.begin(GL_LINE_STRIP);
      for (int i = 0; i <= nu; ++i)
        out.vertex(ev.at(gu[i], gv[j]));
      out.end();
    }
    for (int i = 0; i <= nu; ++i) {
      out.begin(GL_LINE_STRIP);
      for (int j = 0; j <= nv; ++j)
        out.vertex(ev.at(gu[i], gv[j]));
      out.end();
    }
    return;
  }
  if (n->loops.empty()) {
    for (int j = 0; j < nv; ++j) {
      std::swap(lower, upper);
      for (int i = 0; i <= nu; ++i)
        upper[i] = ev.at(gu[i], gv[j + 1]);
      out.begin(GL_TRIANGLE_STRIP);
      for (int i = 0; i <= nu; ++i) {
        out.vertex(upper[i]);
        out.vertex(lower[i]);
      }
      out.end();
    }
    return;
  }

  // Rows of cells: the edges that meet each row, then each cell's own edges.
  std::vector<std::vector<int>> rows(static_cast<std::size_t>(nv));
  for (int idx = 0; idx < int(edges.size()); ++idx) {
    const double lo = std::min(edges[idx].a.v, edges[idx].b.v);
    const double hi = std::max(edges[idx].a.v, edges[idx].b.v);
    if (hi < gv.front() || lo > gv.back()) continue;
    int j0 = int(std::upper_bound(gv.begin(), gv.end(), lo) - gv.begin()) - 2;
    int j1 = int(std::lower_bound(gv.begin(), gv.end(), hi) - gv.begin());
    j0 = std::max(j0, 0);
    j1 = std::min(j1, nv - 1);
    for (int j = j0; j <= j1; ++j)
      rows[j].push_back(idx);
  }
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(nu));
  std::vector<Crossing> mid;
  Polygons polys;
  for (int j = 0; j < nv; ++j) {
    std::swap(lower, upper);
    for (int i = 0; i <= nu; ++i)
      upper[i] = ev.at(gu[i], gv[j + 1]);
    const double v0 = gv[j], v1 = gv[j + 1];
    for (std::vector<int>& c : cells)
      c.clear();
    for (int idx : rows[j]) {
      Edge part;
      if (!clip_segment(edges[idx], gu.front(), gu.back(), v0, v1, &part)) continue;
      const double lo = std::min(part.a.u, part.b.u), hi = std::max(part.a.u, part.b.u);
      int i0 = int(std::upper_bound(gu.begin(), gu.end(), lo) - gu.begin()) - 2;
      int i1 = int(std::lower_bound(gu.begin(), gu.end(), hi) - gu.begin());
      i0 = std::max(i0, 0);
      i1 = std::min(i1, nu - 1);
      for (int i = i0; i <= i1; ++i)
        cells[i].push_back(idx);
    }
    crossings_at(edges, rows[j], 0.5 * (v0 + v1), mid);
    polys.clear();
    int winding = 0;
    std::size_t c = 0;
    for (int i = 0; i < nu; ++i) {
      if (!cells[i].empty()) {
        cut_cell(ev, edges, rows[j], cells[i], gu[i], gu[i + 1], v0, v1, polys);
        continue;
      }
      const double centre = 0.5 * (gu[i] + gu[i + 1]);
      for (; c < mid.size() && mid[c].u < centre; ++c)
        winding += mid[c].delta;
      if (winding > 0) {
        polys.add({lower[i], lower[i + 1], upper[i + 1], upper[i]});
      }
    }
    emit_polygons(n, out, polys);
  }
}

// --- input -------------------------------------------------------------------------------

// Copies a knot vector and control points after checking them; the n of
// GLU_NURBS_ERRORn, or 0.
int read_spline(GLint knot_count, const GLfloat* knots, GLint stride, const GLfloat* ctl,
                GLint order, int dim, Spline* s) {
  if (knot_count < 0) return 33;
  if (order < 1 || order > rastrum_glu_nurbs::kMaxOrder) return 1;
  if (knot_count < 2 * order) return 2;
  if (!knots || !ctl) return 36;
  if (stride < dim) return 34;
  s->order = order;
  s->dim = dim;
  s->knots.assign(knots, knots + knot_count);
  if (int e = rastrum_glu_nurbs::knot_vector_error(s->knots.data(), knot_count, order)) return e;
  const int count = knot_count - order;
  s->points.resize(std::size_t(count) * std::size_t(dim));
  for (int i = 0; i < count; ++i)
    for (int e = 0; e < dim; ++e)
      s->points[std::size_t(i) * dim + e] = ctl[std::size_t(i) * std::size_t(stride) + e];
  return 0;
}

void reset_object(GLUnurbs* n) {
  n->failed = false;
  n->curves.clear();
  n->surfaces.clear();
  n->loops.clear();
  n->loop.clear();
}

void begin_curve(GLUnurbs* n) {
  switch (n->scope) {
    case Scope::curve:
      report(n, GLU_NURBS_ERROR6);
      return;
    case Scope::surface:
      report(n, GLU_NURBS_ERROR27);
      return;
    case Scope::trim:
      report(n, GLU_NURBS_ERROR16);
      return;
    case Scope::none:
      break;
  }
  reset_object(n);
  n->scope = Scope::curve;
}

void end_curve(GLUnurbs* n) {
  if (n->scope != Scope::curve) {
    report(n, GLU_NURBS_ERROR7);
    return;
  }
  n->scope = Scope::none;
  if (!n->failed && !n->curves.empty()) draw_curve(n);
  reset_object(n);
}

void begin_surface(GLUnurbs* n) {
  switch (n->scope) {
    case Scope::curve:
      report(n, GLU_NURBS_ERROR6);
      return;
    case Scope::surface:
      report(n, GLU_NURBS_ERROR27);
      return;
    case Scope::trim:
      report(n, GLU_NURBS_ERROR16);
      return;
    case Scope::none:
      break;
  }
  reset_object(n);
  n->scope = Scope::surface;
}

void end_surface(GLUnurbs* n) {
  if (n->scope == Scope::trim) {
    report(n, GLU_NURBS_ERROR12);
    return;
  }
  if (n->scope != Scope::surface) {
    report(n, GLU_NURBS_ERROR13);
    return;
  }
  n->scope = Scope::none;
  if (!n->failed && !n->surfaces.empty()) draw_surface(n);
  reset_object(n);
}

bool is_boolean(GLfloat value) {
  return value == 0.0f || value == 1.0f;
}

}  // namespace

extern "C" {

RASTRUM_GLU_EXPORT GLUnurbs* GLAPIENTRY gluNewNurbsRenderer(void) {
  return new (std::nothrow) GLUnurbs();
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluDeleteNurbsRenderer(GLUnurbs* nurb) {
  delete nurb;
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluNurbsProperty(GLUnurbs* nurb, GLenum property,
                                                    GLfloat value) {
  if (!nurb) return;
  const bool positive = value > 0.0f && std::isfinite(value);
  switch (property) {
    case GLU_SAMPLING_TOLERANCE:
      if (!positive) break;
      nurb->sampling_tolerance = value;
      return;
    case GLU_PARAMETRIC_TOLERANCE:
      if (!positive) break;
      nurb->parametric_tolerance = value;
      return;
    case GLU_U_STEP:
      if (!positive) break;
      nurb->u_step = value;
      return;
    case GLU_V_STEP:
      if (!positive) break;
      nurb->v_step = value;
      return;
    case GLU_SAMPLING_METHOD: {
      const GLenum m = GLenum(value);
      if (GLfloat(m) != value ||
          (m != GLU_PATH_LENGTH && m != GLU_PARAMETRIC_ERROR && m != GLU_DOMAIN_DISTANCE &&
           m != GLU_OBJECT_PATH_LENGTH && m != GLU_OBJECT_PARAMETRIC_ERROR))
        break;
      nurb->sampling_method = m;
      return;
    }
    case GLU_DISPLAY_MODE: {
      const GLenum m = GLenum(value);
      if (GLfloat(m) != value ||
          (m != GLU_FILL && m != GLU_OUTLINE_POLYGON && m != GLU_OUTLINE_PATCH))
        break;
      nurb->display_mode = m;
      return;
    }
    case GLU_NURBS_MODE: {
      const GLenum m = GLenum(value);
      if (GLfloat(m) != value || (m != GLU_NURBS_RENDERER && m != GLU_NURBS_TESSELLATOR)) break;
      nurb->mode = m;
      return;
    }
    case GLU_CULLING:
      if (!is_boolean(value)) break;
      nurb->culling = value != 0.0f;
      return;
    case GLU_AUTO_LOAD_MATRIX:
      if (!is_boolean(value)) break;
      nurb->auto_load = value != 0.0f;
      return;
    default:
      report(nurb, GLU_INVALID_ENUM);
      return;
  }
  report(nurb, GLU_INVALID_VALUE);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluGetNurbsProperty(GLUnurbs* nurb, GLenum property,
                                                       GLfloat* data) {
  if (!nurb || !data) return;
  switch (property) {
    case GLU_SAMPLING_TOLERANCE:
      *data = nurb->sampling_tolerance;
      return;
    case GLU_PARAMETRIC_TOLERANCE:
      *data = nurb->parametric_tolerance;
      return;
    case GLU_U_STEP:
      *data = nurb->u_step;
      return;
    case GLU_V_STEP:
      *data = nurb->v_step;
      return;
    case GLU_SAMPLING_METHOD:
      *data = GLfloat(nurb->sampling_method);
      return;
    case GLU_DISPLAY_MODE:
      *data = GLfloat(nurb->display_mode);
      return;
    case GLU_NURBS_MODE:
      *data = GLfloat(nurb->mode);
      return;
    case GLU_CULLING:
      *data = nurb->culling ? 1.0f : 0.0f;
      return;
    case GLU_AUTO_LOAD_MATRIX:
      *data = nurb->auto_load ? 1.0f : 0.0f;
      return;
    default:
      report(nurb, GLU_INVALID_ENUM);
      return;
  }
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluLoadSamplingMatrices(GLUnurbs* nurb, const GLfloat* model,
                                                           const GLfloat* perspective,
                                                           const GLint* view) {
  if (!nurb) return;
  if (!model || !perspective || !view) {
    report(nurb, GLU_INVALID_VALUE);
    return;
  }
  std::copy(model, model + 16, nurb->model);
  std::copy(perspective, perspective + 16, nurb->proj);
  std::copy(view, view + 4, nurb->viewport);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluNurbsCallback(GLUnurbs* nurb, GLenum which, _GLUfuncptr fn) {
  if (!nurb) return;
  switch (which) {
    case GLU_NURBS_ERROR:
      nurb->error = reinterpret_cast<ErrorFn>(fn);
      return;
    case GLU_NURBS_BEGIN:
      nurb->begin = reinterpret_cast<BeginFn>(fn);
      return;
    case GLU_NURBS_VERTEX:
      nurb->vertex = reinterpret_cast<ArrayFn>(fn);
      return;
    case GLU_NURBS_NORMAL:
      nurb->normal = reinterpret_cast<ArrayFn>(fn);
      return;
    case GLU_NURBS_COLOR:
      nurb->color = reinterpret_cast<ArrayFn>(fn);
      return;
    case GLU_NURBS_TEXTURE_COORD:
      nurb->texcoord = reinterpret_cast<ArrayFn>(fn);
      return;
    case GLU_NURBS_END:
      nurb->end = reinterpret_cast<EndFn>(fn);
      return;
    case GLU_NURBS_BEGIN_DATA:
      nurb->begin_data = reinterpret_cast<BeginDataFn>(fn);
      return;
    case GLU_NURBS_VERTEX_DATA:
      nurb->vertex_data = reinterpret_cast<ArrayDataFn>(fn);
      return;
    case GLU_NURBS_NORMAL_DATA:
      nurb->normal_data = reinterpret_cast<ArrayDataFn>(fn);
      return;
    case GLU_NURBS_COLOR_DATA:
      nurb->color_data = reinterpret_cast<ArrayDataFn>(fn);
      return;
    case GLU_NURBS_TEXTURE_COORD_DATA:
      nurb->texcoord_data = reinterpret_cast<ArrayDataFn>(fn);
      return;
    case GLU_NURBS_END_DATA:
      nurb->end_data = reinterpret_cast<EndDataFn>(fn);
      return;
    default:
      report(nurb, GLU_INVALID_ENUM);
      return;
  }
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluNurbsCallbackData(GLUnurbs* nurb, GLvoid* userData) {
  if (nurb) nurb->user_data = userData;
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluNurbsCallbackDataEXT(GLUnurbs* nurb, GLvoid* userData) {
  if (nurb) nurb->user_data = userData;
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluBeginCurve(GLUnurbs* nurb) {
  if (nurb) begin_curve(nurb);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluEndCurve(GLUnurbs* nurb) {
  if (nurb) end_curve(nurb);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluNurbsCurve(GLUnurbs* nurb, GLint knotCount, GLfloat* knots,
                                                 GLint stride, GLfloat* control, GLint order,
                                                 GLenum type) {
  if (!nurb) return;
  TypeInfo info;
  if (!curve_type(type, &info)) {
    report(nurb, GLU_NURBS_ERROR35);
    if (nurb->scope != Scope::none) nurb->failed = true;
    return;
  }
  if (nurb->scope == Scope::trim) {
    if (info.role != Role::trim) {
      fail(nurb, 14);  // a curve of the wrong type as a trimming curve
      return;
    }
    TrimPiece piece;
    piece.nurbs = true;
    piece.rational = info.rational;
    if (int e = read_spline(knotCount, knots, stride, control, order, info.dim, &piece.spline))
      fail(nurb, e);
    else
      nurb->loop.push_back(std::move(piece));
    return;
  }
  if (info.role == Role::trim) {
    report(nurb, GLU_NURBS_ERROR22);  // trimming data outside gluBeginTrim
    if (nurb->scope != Scope::none) nurb->failed = true;
    return;
  }
  if (nurb->scope == Scope::surface) {
    fail(nurb, 27);  // a curve inside a surface
    return;
  }
  // A curve by itself is its own gluBeginCurve / gluEndCurve, as in classic GLU.
  const bool implicit = nurb->scope == Scope::none;
  if (implicit) begin_curve(nurb);
  CurvePart part;
  part.info = info;
  if (int e = read_spline(knotCount, knots, stride, control, order, info.dim, &part.spline))
    fail(nurb, e);
  else
    nurb->curves.push_back(std::move(part));
  if (implicit) end_curve(nurb);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluBeginSurface(GLUnurbs* nurb) {
  if (nurb) begin_surface(nurb);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluEndSurface(GLUnurbs* nurb) {
  if (nurb) end_surface(nurb);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluNurbsSurface(GLUnurbs* nurb, GLint sKnotCount,
                                                   GLfloat* sKnots, GLint tKnotCount,
                                                   GLfloat* tKnots, GLint sStride, GLint tStride,
                                                   GLfloat* control, GLint sOrder, GLint tOrder,
                                                   GLenum type) {
  if (!nurb) return;
  if (nurb->scope == Scope::curve) {
    fail(nurb, 6);
    return;
  }
  if (nurb->scope == Scope::trim) {
    fail(nurb, 16);
    return;
  }
  TypeInfo info;
  if (!surface_type(type, &info)) {
    report(nurb, GLU_NURBS_ERROR35);
    if (nurb->scope != Scope::none) nurb->failed = true;
    return;
  }
  const bool implicit = nurb->scope == Scope::none;
  if (implicit) begin_surface(nurb);
  // Each direction is read as a curve of control points first, for the checks.
  Spline su, sv;
  int e = read_spline(sKnotCount, sKnots, sStride, control, sOrder, info.dim, &su);
  if (!e) e = read_spline(tKnotCount, tKnots, tStride, control, tOrder, info.dim, &sv);
  if (e) {
    fail(nurb, e);
  } else {
    SurfacePart part;
    part.info = info;
    Patch& p = part.patch;
    p.order_u = sOrder;
    p.order_v = tOrder;
    p.dim = info.dim;
    p.knots_u = std::move(su.knots);
    p.knots_v = std::move(sv.knots);
    const int cu = p.count_u(), cv = p.count_v();
    p.points.resize(std::size_t(cu) * std::size_t(cv) * std::size_t(info.dim));
    for (int i = 0; i < cu; ++i)
      for (int j = 0; j < cv; ++j)
        for (int d = 0; d < info.dim; ++d)
          p.points[(std::size_t(i) * std::size_t(cv) + std::size_t(j)) * info.dim + d] =
              control[std::size_t(i) * std::size_t(sStride) +
                      std::size_t(j) * std::size_t(tStride) + d];
    nurb->surfaces.push_back(std::move(part));
  }
  if (implicit) end_surface(nurb);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluBeginTrim(GLUnurbs* nurb) {
  if (!nurb) return;
  if (nurb->scope == Scope::trim) {
    report(nurb, GLU_NURBS_ERROR16);
    return;
  }
  if (nurb->scope != Scope::surface) {
    report(nurb, GLU_NURBS_ERROR15);
    return;
  }
  nurb->scope = Scope::trim;
  nurb->loop.clear();
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluEndTrim(GLUnurbs* nurb) {
  if (!nurb) return;
  if (nurb->scope != Scope::trim) {
    report(nurb, GLU_NURBS_ERROR17);
    return;
  }
  nurb->scope = Scope::surface;
  if (nurb->loop.empty()) {
    fail(nurb, 18);  // an empty trimming loop
    return;
  }
  nurb->loops.push_back(std::move(nurb->loop));
  nurb->loop.clear();
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluPwlCurve(GLUnurbs* nurb, GLint count, GLfloat* data,
                                               GLint stride, GLenum type) {
  if (!nurb) return;
  if (nurb->scope != Scope::trim) {
    report(nurb, GLU_NURBS_ERROR19);
    if (nurb->scope != Scope::none) nurb->failed = true;
    return;
  }
  if (type != GLU_MAP1_TRIM_2 && type != GLU_MAP1_TRIM_3) {
    fail(nurb, 14);
    return;
  }
  const int dim = type == GLU_MAP1_TRIM_2 ? 2 : 3;
  if (count < 0) {
    fail(nurb, 33);
    return;
  }
  if (stride < dim) {
    fail(nurb, 34);
    return;
  }
  if (!data) {
    fail(nurb, 36);
    return;
  }
  if (count < 2) {
    fail(nurb, 18);  // a polyline needs two points
    return;
  }
  TrimPiece piece;
  piece.polyline.reserve(std::size_t(count) * 2);
  for (int i = 0; i < count; ++i) {
    const GLfloat* p = data + std::size_t(i) * std::size_t(stride);
    double u = p[0], v = p[1];
    if (dim == 3) {
      if (p[2] == 0.0f) {
        fail(nurb, 18);
        return;
      }
      u /= p[2];
      v /= p[2];
    }
    if (!std::isfinite(u) || !std::isfinite(v)) {
      fail(nurb, 18);
      return;
    }
    piece.polyline.push_back(u);
    piece.polyline.push_back(v);
  }
  nurb->loop.push_back(std::move(piece));
}

}  // extern "C"
