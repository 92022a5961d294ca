// Evaluators (GL 1.5 section 5.1): Bezier maps of one and two variables, evaluated with
// the Bernstein basis, their grids and meshes.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

#include "gl/state_p.hpp"

namespace rastrum::gl {

namespace {

// The default value of each kind, which is also its one initial control point (GL 1.5
// table 6.16): white, index 1, the normal (0, 0, 1), texture coordinates (0, 0, 0, 1) and
// the origin.
constexpr double kDefaults[kEvalKinds][4] = {{1, 1, 1, 1}, {1, 0, 0, 0}, {0, 0, 1, 0},
                                             {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1},
                                             {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}};

struct MapTarget {
  int dimensions = 1;
  int kind = 0;
};

std::optional<MapTarget> map_target(GLenum target) {
  if (target >= GL_MAP1_COLOR_4 && target <= GL_MAP1_VERTEX_4) {
    return MapTarget{1, int(target - GL_MAP1_COLOR_4)};
  }
  if (target >= GL_MAP2_COLOR_4 && target <= GL_MAP2_VERTEX_4) {
    return MapTarget{2, int(target - GL_MAP2_COLOR_4)};
  }
  return std::nullopt;
}

EvalMap& map_of(Context::State& s, MapTarget t) {
  return t.dimensions == 1 ? s.eval_maps.map1[std::size_t(t.kind)]
                           : s.eval_maps.map2[std::size_t(t.kind)];
}

// The error glMap1 or glMap2 records for these arguments, or GL_NO_ERROR. Validation never
// reads the control points, so a call that fails it may be compiled without them.
GLenum map_error(GLenum target, int dimensions, double u1, double u2, GLint ustride, GLint uorder,
                 double v1, double v2, GLint vstride, GLint vorder) {
  const auto t = map_target(target);
  if (!t || t->dimensions != dimensions) return GL_INVALID_ENUM;
  const int k = kEvalComponents[std::size_t(t->kind)];
  if (u1 == u2 || uorder < 1 || uorder > kMaxEvalOrder || ustride < k) return GL_INVALID_VALUE;
  if (dimensions == 2 && (v1 == v2 || vorder < 1 || vorder > kMaxEvalOrder || vstride < k)) {
    return GL_INVALID_VALUE;
  }
  return GL_NO_ERROR;
}

}  // namespace

// The Bernstein basis of degree n = order - 1 at t: basis[i] = C(n, i) t^i (1 - t)^(n - i),
// and, when `derivative` is not null, the derivatives of the basis by t, from
// d/dt B(n, i) = n (B(n - 1, i - 1) - B(n - 1, i)).
void bernstein(int order, double t, double* basis, double* derivative) {
  const int n = order - 1;
  const double s = 1 - t;
  std::array<double, kMaxEvalOrder> tp{}, sp{};
  tp[0] = sp[0] = 1;
  for (int i = 1; i <= n; ++i) {
    tp[std::size_t(i)] = tp[std::size_t(i - 1)] * t;
    sp[std::size_t(i)] = sp[std::size_t(i - 1)] * s;
  }
  // C(n, i) * (n - i) / (i + 1) is C(n, i + 1), an integer below 2^53: exact in double.
  double binomial = 1;
  for (int i = 0; i <= n; ++i) {
    basis[i] = binomial * tp[std::size_t(i)] * sp[std::size_t(n - i)];
    binomial = binomial * (n - i) / (i + 1);
  }
  if (derivative == nullptr) return;
  if (n == 0) {
    derivative[0] = 0;
    return;
  }
  std::array<double, kMaxEvalOrder> lower{};
  binomial = 1;
  for (int i = 0; i < n; ++i) {
    lower[std::size_t(i)] = binomial * tp[std::size_t(i)] * sp[std::size_t(n - 1 - i)];
    binomial = binomial * (n - 1 - i) / (i + 1);
  }
  for (int i = 0; i <= n; ++i) {
    const double left = i > 0 ? lower[std::size_t(i - 1)] : 0;
    const double right = i < n ? lower[std::size_t(i)] : 0;
    derivative[i] = n * (left - right);
  }
}

Evaluated evaluate_map(const EvalMap& m, int k, double u, double v, bool derivatives) {
  std::array<double, kMaxEvalOrder> bu{}, bv{}, dbu{}, dbv{};
  const double tu = (u - m.u1) / (m.u2 - m.u1);
  bernstein(m.uorder, tu, bu.data(), derivatives ? dbu.data() : nullptr);
  if (m.vorder > 1 || derivatives) {
    const double tv = (v - m.v1) / (m.v2 - m.v1);
    bernstein(m.vorder, tv, bv.data(), derivatives ? dbv.data() : nullptr);
  } else {
    bv[0] = 1;
  }
  Evaluated e;
  for (int j = 0; j < m.vorder; ++j) {
    for (int i = 0; i < m.uorder; ++i) {
      const double* p = &m.points[std::size_t((j * m.uorder + i) * k)];
      const double w = bu[std::size_t(i)] * bv[std::size_t(j)];
      for (int c = 0; c < k; ++c)
        e.value[std::size_t(c)] += w * p[c];
      if (derivatives) {
        const double wu = dbu[std::size_t(i)] * bv[std::size_t(j)];
        const double wv = bu[std::size_t(i)] * dbv[std::size_t(j)];
        for (int c = 0; c < k; ++c) {
          e.du[std::size_t(c)] += wu * p[c];
          e.dv[std::size_t(c)] += wv * p[c];
        }
      }
    }
  }
  if (derivatives) {
    // By u and v rather than by the normalized parameters: a reversed domain turns the
    // derivative round, and with it the sign of an automatic normal.
    for (int c = 0; c < k; ++c) {
      e.du[std::size_t(c)] /= m.u2 - m.u1;
      e.dv[std::size_t(c)] /= m.v2 - m.v1;
    }
  }
  return e;
}

// GL 1.5 section 5.1 requires the exact end of glEvalMesh's and glEvalPoint's grids.
double grid_value(long long i, int n, double a, double b) {
  if (i == n) return b;
  return double(i) * ((b - a) / n) + a;
}

EvalVertex evaluate_vertex(const EvalAttribs& attribs, bool auto_normal_enabled,
                           const EvalMaps& all_maps, int dimensions, double u, double v,
                           const Vec3d& current_normal, const RgbaF& current_color,
                           const render3d::Vec4& current_texcoord) {
  EvalVertex out;
  const auto& enabled = dimensions == 1 ? attribs.map1_enabled : attribs.map2_enabled;
  const auto& maps = dimensions == 1 ? all_maps.map1 : all_maps.map2;
  // Without a vertex map nothing is sent at all.
  int vertex_kind = -1;
  if (enabled[kEvalVertex4]) {
    vertex_kind = kEvalVertex4;
  } else if (enabled[kEvalVertex3]) {
    vertex_kind = kEvalVertex3;
  }
  if (vertex_kind < 0) return out;
  out.sent = true;
  out.color = current_color;
  out.normal = current_normal;
  out.texcoord = current_texcoord;
  auto eval = [&](int kind, bool derivatives) {
    return evaluate_map(maps[std::size_t(kind)], kEvalComponents[std::size_t(kind)], u, v,
                        derivatives);
  };
  if (enabled[kEvalColor4]) {
    const auto c = eval(kEvalColor4, false).value;
    out.color = {float(c[0]), float(c[1]), float(c[2]), float(c[3])};
  }
  // The index map is kept and evaluated in colour index mode only; this context is RGBA.
  if (enabled[kEvalNormal]) {
    const auto n = eval(kEvalNormal, false).value;
    out.normal = {n[0], n[1], n[2]};
  }
  // Only the texture map with the most coordinates counts; the coordinates it lacks are
  // as glTexCoord fills them in (t = r = 0, q = 1).
  for (int kind = kEvalTexture4; kind >= kEvalTexture1; --kind) {
    if (!enabled[std::size_t(kind)]) continue;
    const auto t = eval(kind, false).value;
    const int k = kEvalComponents[std::size_t(kind)];
    out.texcoord = {t[0], k > 1 ? t[1] : 0, k > 2 ? t[2] : 0, k > 3 ? t[3] : 1};
    break;
  }
  const bool auto_normal = dimensions == 2 && auto_normal_enabled;
  const Evaluated p = eval(vertex_kind, auto_normal);
  const double w = vertex_kind == kEvalVertex4 ? p.value[3] : 1;
  if (auto_normal) {
    // The normal is the cross product of the partial derivatives of (x, y, z) / w; for a
    // rational map d(x / w) = (w dx - x dw) / w^2, whose common factor 1 / w^2 is positive
    // and leaves the normalized direction alone.
    std::array<double, 3> a{}, b{};
    for (std::size_t i = 0; i < 3; ++i) {
      a[i] = vertex_kind == kEvalVertex4 ? w * p.du[i] - p.value[i] * p.du[3] : p.du[i];
      b[i] = vertex_kind == kEvalVertex4 ? w * p.dv[i] - p.value[i] * p.dv[3] : p.dv[i];
    }
    const Vec3d m{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    const double length = std::sqrt(m.x * m.x + m.y * m.y + m.z * m.z);
    // A degenerate point (a collapsed edge of a patch) has no normal: it gets (0, 0, 0),
    // as Mesa gives it.
    out.normal = length > 0 ? Vec3d{m.x / length, m.y / length, m.z / length} : Vec3d{0, 0, 0};
  }
  out.position = {float(p.value[0]), float(p.value[1]), float(p.value[2]), float(w)};
  return out;
}

namespace {

// The most vertices one glEvalMesh may send (a 4096 x 4096 grid): a mesh past it would
// take gigabytes and minutes, and is refused with GL_OUT_OF_MEMORY instead.
constexpr long long kMaxMeshVertices = 1LL << 24;

// The vertices of a mesh over index ranges [i1, i2] x [j1, j2] (empty ones count 0), in
// double so that the product of two 32-bit ranges cannot overflow.
double mesh_vertices(long long i1, long long i2, long long j1, long long j2) {
  const double ni = std::max(0.0, double(i2) - double(i1) + 1);
  const double nj = std::max(0.0, double(j2) - double(j1) + 1);
  return ni * nj;
}

// While alive, the commands an evaluator issues itself (glBegin, glEvalCoord, glEnd) are
// executed and not compiled: the evaluator command was compiled already. Recording is off
// whenever a list executes, which is what this borrows.
class InternalCommands {
 public:
  explicit InternalCommands(Context::State& s) : s_(s) { ++s_.replay_depth; }
  ~InternalCommands() { --s_.replay_depth; }
  InternalCommands(const InternalCommands&) = delete;
  InternalCommands& operator=(const InternalCommands&) = delete;

 private:
  Context::State& s_;
};

// Evaluates the enabled maps of one dimension and sends the vertex, with the evaluated
// attributes in place of the current ones, which stay as they are.
void eval_coord(Context::State& s, int dimensions, double u, double v) {
  if (!s.inside_begin_end) return;  // a vertex outside glBegin/glEnd does nothing
  const render3d::RenderState& rs = s.server.rs;
  const EvalVertex e =
      evaluate_vertex(s.server.eval, s.server.auto_normal, s.eval_maps, dimensions, u, v,
                      rs.current_normal, rs.current_color, rs.current_texcoord);
  if (e.sent) append_vertex(s, e.position.data(), e.normal, e.color, e.texcoord);
}

template <class T>
void store_map(Context::State& s, GLenum target, int dimensions, double u1, double u2,
               GLint ustride, GLint uorder, double v1, double v2, GLint vstride, GLint vorder,
               const T* points) {
  if (s.refuse_inside_begin_end()) return;
  const GLenum error =
      map_error(target, dimensions, u1, u2, ustride, uorder, v1, v2, vstride, vorder);
  if (error != GL_NO_ERROR) return s.set_error(error);
  const MapTarget t = *map_target(target);
  const int k = kEvalComponents[std::size_t(t.kind)];
  EvalMap& m = map_of(s, t);
  m.uorder = uorder;
  m.vorder = dimensions == 2 ? vorder : 1;
  m.u1 = u1;
  m.u2 = u2;
  m.v1 = dimensions == 2 ? v1 : 0;
  m.v2 = dimensions == 2 ? v2 : 1;
  m.points.assign(std::size_t(m.uorder * m.vorder * k), 0);
  for (int j = 0; j < m.vorder; ++j) {
    for (int i = 0; i < m.uorder; ++i) {
      const T* p = points + std::size_t(i) * std::size_t(ustride) +
                   std::size_t(j) * std::size_t(dimensions == 2 ? vstride : 0);
      for (int c = 0; c < k; ++c)
        m.points[std::size_t((j * m.uorder + i) * k + c)] = double(p[c]);
    }
  }
}

// The control points of a valid map call packed as they are stored: u stride k, v stride
// uorder * k.
template <class T>
std::vector<double> pack_points(int k, GLint ustride, GLint uorder, GLint vstride, GLint vorder,
                                const T* points) {
  std::vector<double> packed(std::size_t(uorder * vorder * k));
  for (int j = 0; j < vorder; ++j)
    for (int i = 0; i < uorder; ++i)
      for (int c = 0; c < k; ++c)
        packed[std::size_t((j * uorder + i) * k + c)] =
            double(points[std::size_t(i) * std::size_t(ustride) +
                          std::size_t(j) * std::size_t(vstride) + std::size_t(c)]);
  return packed;
}

// Compiles a glMap call: a valid one with its points copied now (GL copies client data at
// compile time), an invalid one as given without points, to fail again when executed.
template <class T>
bool record_map(Context::State& s, GLenum target, int dimensions, double u1, double u2,
                GLint ustride, GLint uorder, double v1, double v2, GLint vstride, GLint vorder,
                const T* points) {
  if (!s.recording()) return false;
  if (map_error(target, dimensions, u1, u2, ustride, uorder, v1, v2, vstride, vorder) !=
      GL_NO_ERROR) {
    return record(s, [=](Context& c) {
      const GLdouble* none = nullptr;
      if (dimensions == 1) {
        c.Map1(target, u1, u2, ustride, uorder, none);
      } else {
        c.Map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, none);
      }
    });
  }
  const int k = kEvalComponents[std::size_t(map_target(target)->kind)];
  const GLint packed_vorder = dimensions == 2 ? vorder : 1;
  std::vector<double> packed =
      pack_points(k, ustride, uorder, dimensions == 2 ? vstride : 0, packed_vorder, points);
  return record(s, [=, packed = std::move(packed)](Context& c) {
    if (dimensions == 1) {
      c.Map1(target, u1, u2, k, uorder, packed.data());
    } else {
      c.Map2(target, u1, u2, k, uorder, v1, v2, k * uorder, vorder, packed.data());
    }
  });
}

template <class T>
T converted(double x) {
  if constexpr (std::is_same_v<T, GLint>) {
    // Rounded to the nearest integer, as glGetIntegerv rounds (NaN gives 0).
    if (std::isnan(x)) return 0;
    const double r = std::floor(x + 0.5);
    return GLint(std::clamp(r, double(std::numeric_limits<GLint>::min()),
                            double(std::numeric_limits<GLint>::max())));
  } else {
    return T(x);
  }
}

template <class T>
void get_map(Context::State& s, GLenum target, GLenum query, T* v) {
  if (s.refuse_inside_begin_end()) return;
  const auto t = map_target(target);
  if (!t) return s.set_error(GL_INVALID_ENUM);
  const EvalMap& m = map_of(s, *t);
  switch (query) {
    case GL_COEFF:
      for (std::size_t i = 0; i < m.points.size(); ++i)
        v[i] = converted<T>(m.points[i]);
      break;
    case GL_ORDER:
      v[0] = converted<T>(m.uorder);
      if (t->dimensions == 2) v[1] = converted<T>(m.vorder);
      break;
    case GL_DOMAIN:
      v[0] = converted<T>(m.u1);
      v[1] = converted<T>(m.u2);
      if (t->dimensions == 2) {
        v[2] = converted<T>(m.v1);
        v[3] = converted<T>(m.v2);
      }
      break;
    default:
      s.set_error(GL_INVALID_ENUM);
      break;
  }
}

}  // namespace

EvalMaps::EvalMaps() {
  for (int kind = 0; kind < kEvalKinds; ++kind) {
    const int k = kEvalComponents[std::size_t(kind)];
    for (auto* maps : {&map1, &map2}) {
      EvalMap& m = (*maps)[std::size_t(kind)];
      m.points.assign(kDefaults[kind], kDefaults[kind] + k);
    }
  }
}

bool* eval_capability_flag(Server& v, GLenum cap) {
  if (cap >= GL_MAP1_COLOR_4 && cap <= GL_MAP1_VERTEX_4) {
    return &v.eval.map1_enabled[cap - GL_MAP1_COLOR_4];
  }
  if (cap >= GL_MAP2_COLOR_4 && cap <= GL_MAP2_VERTEX_4) {
    return &v.eval.map2_enabled[cap - GL_MAP2_COLOR_4];
  }
  return nullptr;
}

void Context::Map1(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order,
                   const GLfloat* points) {
  State& s = *state_;
  if (record_map(s, target, 1, u1, u2, stride, order, 0, 1, 0, 1, points)) return;
  store_map(s, target, 1, u1, u2, stride, order, 0, 1, 0, 1, points);
}

void Context::Map1(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order,
                   const GLdouble* points) {
  State& s = *state_;
  if (record_map(s, target, 1, u1, u2, stride, order, 0, 1, 0, 1, points)) return;
  store_map(s, target, 1, u1, u2, stride, order, 0, 1, 0, 1, points);
}

void Context::Map2(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder,
                   GLdouble v1, GLdouble v2, GLint vstride, GLint vorder, const GLfloat* points) {
  State& s = *state_;
  if (record_map(s, target, 2, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points)) {
    return;
  }
  store_map(s, target, 2, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}

void Context::Map2(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder,
                   GLdouble v1, GLdouble v2, GLint vstride, GLint vorder, const GLdouble* points) {
  State& s = *state_;
  if (record_map(s, target, 2, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points)) {
    return;
  }
  store_map(s, target, 2, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}

void Context::GetMap(GLenum target, GLenum query, GLdouble* v) {
  get_map(*state_, target, query, v);
}
void Context::GetMap(GLenum target, GLenum query, GLfloat* v) {
  get_map(*state_, target, query, v);
}
void Context::GetMap(GLenum target, GLenum query, GLint* v) {
  get_map(*state_, target, query, v);
}

void Context::EvalCoord1(GLdouble u) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.EvalCoord1(u); })) return;
  eval_coord(s, 1, u, 0);
}

void Context::EvalCoord2(GLdouble u, GLdouble v) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.EvalCoord2(u, v); })) return;
  eval_coord(s, 2, u, v);
}

void Context::MapGrid1(GLint un, GLdouble u1, GLdouble u2) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.MapGrid1(un, u1, u2); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (un <= 0) return s.set_error(GL_INVALID_VALUE);
  EvalAttribs& e = s.server.eval;
  e.grid1_n = un;
  e.grid1_u1 = u1;
  e.grid1_u2 = u2;
}

void Context::MapGrid2(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.MapGrid2(un, u1, u2, vn, v1, v2); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (un <= 0 || vn <= 0) return s.set_error(GL_INVALID_VALUE);
  EvalAttribs& e = s.server.eval;
  e.grid2_nu = un;
  e.grid2_u1 = u1;
  e.grid2_u2 = u2;
  e.grid2_nv = vn;
  e.grid2_v1 = v1;
  e.grid2_v2 = v2;
}

void Context::EvalMesh1(GLenum mode, GLint i1, GLint i2) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.EvalMesh1(mode, i1, i2); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (mode != GL_POINT && mode != GL_LINE) return s.set_error(GL_INVALID_ENUM);
  if (mesh_vertices(i1, i2, 0, 0) > double(kMaxMeshVertices)) {
    return s.set_error(GL_OUT_OF_MEMORY);
  }
  const EvalAttribs e = s.server.eval;
  InternalCommands internal(s);
  Begin(mode == GL_POINT ? GL_POINTS : GL_LINE_STRIP);
  // 64-bit counters: i2 may be INT_MAX.
  for (long long i = i1; i <= i2; ++i)
    eval_coord(s, 1, grid_value(i, e.grid1_n, e.grid1_u1, e.grid1_u2), 0);
  End();
}

void Context::EvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.EvalMesh2(mode, i1, i2, j1, j2); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) {
    return s.set_error(GL_INVALID_ENUM);
  }
  // GL_LINE sends every grid point twice, GL_FILL each row but the last twice.
  const double sent = mode == GL_POINT  ? mesh_vertices(i1, i2, j1, j2)
                      : mode == GL_LINE ? 2 * mesh_vertices(i1, i2, j1, j2)
                                        : 2 * mesh_vertices(i1, i2, j1, (long long)j2 - 1);
  if (sent > double(kMaxMeshVertices)) {
    return s.set_error(GL_OUT_OF_MEMORY);
  }
  const EvalAttribs e = s.server.eval;
  auto u_at = [&](long long i) { return grid_value(i, e.grid2_nu, e.grid2_u1, e.grid2_u2); };
  auto v_at = [&](long long j) { return grid_value(j, e.grid2_nv, e.grid2_v1, e.grid2_v2); };
  // The loops of GL 1.5 section 5.1, in its order. A row of GL_FILL is a quad strip; how
  // a quad splits into triangles is the implementation's choice, and with smooth shading
  // and filled polygons a triangle strip through the same vertices draws exactly such a
  // split, along the diagonal Mesa takes. Flat shading (whose colour a quad takes from its
  // last vertex) and outlined polygons (which show no diagonal) keep the quad strip.
  const render3d::RenderState& rs = s.server.rs;
  const bool triangles = rs.shade_model == render3d::ShadeModel::smooth &&
                         rs.polygon_mode_front == render3d::PolygonMode::fill &&
                         rs.polygon_mode_back == render3d::PolygonMode::fill;
  InternalCommands internal(s);
  if (mode == GL_FILL) {
    for (long long j = j1; j < j2; ++j) {
      Begin(triangles ? GL_TRIANGLE_STRIP : GL_QUAD_STRIP);
      for (long long i = i1; i <= i2; ++i) {
        eval_coord(s, 2, u_at(i), v_at(j));
        eval_coord(s, 2, u_at(i), v_at(j + 1));
      }
      End();
    }
  } else if (mode == GL_LINE) {
    for (long long j = j1; j <= j2; ++j) {
      Begin(GL_LINE_STRIP);
      for (long long i = i1; i <= i2; ++i)
        eval_coord(s, 2, u_at(i), v_at(j));
      End();
    }
    for (long long i = i1; i <= i2; ++i) {
      Begin(GL_LINE_STRIP);
      for (long long j = j1; j <= j2; ++j)
        eval_coord(s, 2, u_at(i), v_at(j));
      End();
    }
  } else {
    Begin(GL_POINTS);
    for (long long j = j1; j <= j2; ++j)
      for (long long i = i1; i <= i2; ++i)
        eval_coord(s, 2, u_at(i), v_at(j));
    End();
  }
}

void Context::EvalPoint1(GLint i) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.EvalPoint1(i); })) return;
  const EvalAttribs& e = s.server.eval;
  eval_coord(s, 1, grid_value(i, e.grid1_n, e.grid1_u1, e.grid1_u2), 0);
}

void Context::EvalPoint2(GLint i, GLint j) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.EvalPoint2(i, j); })) return;
  const EvalAttribs& e = s.server.eval;
  eval_coord(s, 2, grid_value(i, e.grid2_nu, e.grid2_u1, e.grid2_u2),
             grid_value(j, e.grid2_nv, e.grid2_v1, e.grid2_v2));
}

}  // namespace rastrum::gl
