// Lighting, rasterization and per-fragment state, the raster position and bitmaps.
#include <algorithm>
#include <cmath>

#include "gl/state_p.hpp"
#include "rastrum/render3d/lighting.hpp"

namespace rastrum::gl {

using render3d::Vec4;

namespace {

bool is_face(GLenum face) {
  return face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK;
}

RgbaF color_of(const GLfloat* p) {
  return {p[0], p[1], p[2], p[3]};
}

void put(const RgbaF& c, GLfloat* out) {
  out[0] = c.r;
  out[1] = c.g;
  out[2] = c.b;
  out[3] = c.a;
}

// How many values a glLight / glMaterial / glLightModel / glFog parameter takes; 0 for
// an unknown one.
int light_param_count(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION:
      return 4;
    case GL_SPOT_DIRECTION:
      return 3;
    case GL_SPOT_EXPONENT:
    case GL_SPOT_CUTOFF:
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      return 1;
    default:
      return 0;
  }
}

int material_param_count(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
      return 4;
    case GL_COLOR_INDEXES:
      return 3;
    case GL_SHININESS:
      return 1;
    default:
      return 0;
  }
}

int light_model_param_count(GLenum pname) {
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      return 4;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
    case GL_LIGHT_MODEL_TWO_SIDE:
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      return 1;
    default:
      return 0;
  }
}

int fog_param_count(GLenum pname) {
  switch (pname) {
    case GL_FOG_COLOR:
      return 4;
    case GL_FOG_MODE:
    case GL_FOG_DENSITY:
    case GL_FOG_START:
    case GL_FOG_END:
    case GL_FOG_INDEX:
      return 1;
    default:
      return 0;
  }
}

std::optional<render3d::BlendFactor> blend_factor_from(GLenum e) {
  using B = render3d::BlendFactor;
  switch (e) {
    case GL_ZERO:
      return B::zero;
    case GL_ONE:
      return B::one;
    case GL_SRC_COLOR:
      return B::src_color;
    case GL_ONE_MINUS_SRC_COLOR:
      return B::one_minus_src_color;
    case GL_DST_COLOR:
      return B::dst_color;
    case GL_ONE_MINUS_DST_COLOR:
      return B::one_minus_dst_color;
    case GL_SRC_ALPHA:
      return B::src_alpha;
    case GL_ONE_MINUS_SRC_ALPHA:
      return B::one_minus_src_alpha;
    case GL_DST_ALPHA:
      return B::dst_alpha;
    case GL_ONE_MINUS_DST_ALPHA:
      return B::one_minus_dst_alpha;
    case GL_CONSTANT_COLOR:
      return B::constant_color;
    case GL_ONE_MINUS_CONSTANT_COLOR:
      return B::one_minus_constant_color;
    case GL_CONSTANT_ALPHA:
      return B::constant_alpha;
    case GL_ONE_MINUS_CONSTANT_ALPHA:
      return B::one_minus_constant_alpha;
    case GL_SRC_ALPHA_SATURATE:
      return B::src_alpha_saturate;
    default:
      return std::nullopt;
  }
}

std::optional<render3d::PolygonMode> polygon_mode_from(GLenum e) {
  switch (e) {
    case GL_POINT:
      return render3d::PolygonMode::point;
    case GL_LINE:
      return render3d::PolygonMode::line;
    case GL_FILL:
      return render3d::PolygonMode::fill;
    default:
      return std::nullopt;
  }
}

}  // namespace

// ---- Lighting -------------------------------------------------------------------------

void Context::Light(GLenum light, GLenum pname, const GLfloat* params) {
  State& s = *state_;
  const int n = light_param_count(pname);
  std::array<GLfloat, 4> p{};
  std::copy_n(params, std::max(n, 0), p.begin());
  if (record(s, [=](Context& c) { c.Light(light, pname, p.data()); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + render3d::kMaxLights || n == 0) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  render3d::Light& l = s.server.rs.light.lights[light - GL_LIGHT0];
  switch (pname) {
    case GL_AMBIENT:
      l.ambient = color_of(p.data());
      break;
    case GL_DIFFUSE:
      l.diffuse = color_of(p.data());
      break;
    case GL_SPECULAR:
      l.specular = color_of(p.data());
      break;
    case GL_POSITION:
      render3d::set_light_position(l, s.modelview.top(), {p[0], p[1], p[2], p[3]});
      break;
    case GL_SPOT_DIRECTION:
      render3d::set_spot_direction(l, s.modelview.top(), {p[0], p[1], p[2]});
      break;
    case GL_SPOT_EXPONENT:
      if (!(p[0] >= 0 && p[0] <= 128)) return s.set_error(GL_INVALID_VALUE);
      l.spot_exponent = p[0];
      break;
    case GL_SPOT_CUTOFF:
      if (!((p[0] >= 0 && p[0] <= 90) || p[0] == 180)) return s.set_error(GL_INVALID_VALUE);
      l.spot_cutoff = p[0];
      break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: {
      if (!(p[0] >= 0)) return s.set_error(GL_INVALID_VALUE);
      double& a = pname == GL_CONSTANT_ATTENUATION ? l.constant_attenuation
                  : pname == GL_LINEAR_ATTENUATION ? l.linear_attenuation
                                                   : l.quadratic_attenuation;
      a = p[0];
      break;
    }
    default:
      break;
  }
}

void Context::Light(GLenum light, GLenum pname, GLfloat param) {
  if (light_param_count(pname) != 1) {
    if (state_->refuse_inside_begin_end()) return;
    state_->set_error(GL_INVALID_ENUM);
    return;
  }
  Light(light, pname, &param);
}

void Context::GetLight(GLenum light, GLenum pname, GLfloat* params) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + render3d::kMaxLights ||
      light_param_count(pname) == 0) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  const render3d::Light& l = s.server.rs.light.lights[light - GL_LIGHT0];
  switch (pname) {
    case GL_AMBIENT:
      put(l.ambient, params);
      break;
    case GL_DIFFUSE:
      put(l.diffuse, params);
      break;
    case GL_SPECULAR:
      put(l.specular, params);
      break;
    case GL_POSITION:
      params[0] = float(l.position.x);
      params[1] = float(l.position.y);
      params[2] = float(l.position.z);
      params[3] = float(l.position.w);
      break;
    case GL_SPOT_DIRECTION:
      params[0] = float(l.spot_direction.x);
      params[1] = float(l.spot_direction.y);
      params[2] = float(l.spot_direction.z);
      break;
    case GL_SPOT_EXPONENT:
      params[0] = float(l.spot_exponent);
      break;
    case GL_SPOT_CUTOFF:
      params[0] = float(l.spot_cutoff);
      break;
    case GL_CONSTANT_ATTENUATION:
      params[0] = float(l.constant_attenuation);
      break;
    case GL_LINEAR_ATTENUATION:
      params[0] = float(l.linear_attenuation);
      break;
    case GL_QUADRATIC_ATTENUATION:
      params[0] = float(l.quadratic_attenuation);
      break;
    default:
      break;
  }
}

void Context::LightModel(GLenum pname, const GLfloat* params) {
  State& s = *state_;
  const int n = light_model_param_count(pname);
  std::array<GLfloat, 4> p{};
  std::copy_n(params, std::max(n, 0), p.begin());
  if (record(s, [=](Context& c) { c.LightModel(pname, p.data()); })) return;
  if (s.refuse_inside_begin_end()) return;
  render3d::LightModel& m = s.server.rs.light.model;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      m.ambient = color_of(p.data());
      break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
      m.local_viewer = p[0] != 0;
      break;
    case GL_LIGHT_MODEL_TWO_SIDE:
      m.two_side = p[0] != 0;
      break;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
      const auto mode = GLenum(p[0]);
      if (mode == GL_SINGLE_COLOR) {
        m.separate_specular = false;
      } else if (mode == GL_SEPARATE_SPECULAR_COLOR) {
        m.separate_specular = true;
      } else {
        s.set_error(GL_INVALID_ENUM);
      }
      break;
    }
    default:
      s.set_error(GL_INVALID_ENUM);
      break;
  }
}

void Context::LightModel(GLenum pname, GLfloat param) {
  if (light_model_param_count(pname) != 1) {
    if (state_->refuse_inside_begin_end()) return;
    state_->set_error(GL_INVALID_ENUM);
    return;
  }
  LightModel(pname, &param);
}

void Context::Material(GLenum face, GLenum pname, const GLfloat* params) {
  State& s = *state_;
  const int n = material_param_count(pname);
  std::array<GLfloat, 4> p{};
  std::copy_n(params, std::max(n, 0), p.begin());
  if (record(s, [=](Context& c) { c.Material(face, pname, p.data()); })) return;
  // glMaterial is allowed between glBegin and glEnd, from the next vertex on.
  if (!is_face(face) || n == 0) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  if (s.inside_begin_end && !s.material_per_vertex) {
    s.material_per_vertex = true;
    const std::size_t so_far = s.positions.size() / 4;
    s.vertex_front.assign(so_far, s.begin_front);
    s.vertex_back.assign(so_far, s.begin_back);
  }
  if (pname == GL_SHININESS && !(p[0] >= 0 && p[0] <= 128)) {
    s.set_error(GL_INVALID_VALUE);
    return;
  }
  auto apply = [&](render3d::Material& m) {
    switch (pname) {
      case GL_AMBIENT:
        m.ambient = color_of(p.data());
        break;
      case GL_DIFFUSE:
        m.diffuse = color_of(p.data());
        break;
      case GL_SPECULAR:
        m.specular = color_of(p.data());
        break;
      case GL_EMISSION:
        m.emission = color_of(p.data());
        break;
      case GL_AMBIENT_AND_DIFFUSE:
        m.ambient = color_of(p.data());
        m.diffuse = color_of(p.data());
        break;
      case GL_SHININESS:
        m.shininess = p[0];
        break;
      default:
        break;  // colour indexes: colour-index mode is not supported
    }
  };
  if (face != GL_BACK) apply(s.server.rs.light.front);
  if (face != GL_FRONT) apply(s.server.rs.light.back);
}

void Context::Material(GLenum face, GLenum pname, GLfloat param) {
  if (pname != GL_SHININESS) {
    state_->set_error(GL_INVALID_ENUM);
    return;
  }
  Material(face, pname, &param);
}

void Context::GetMaterial(GLenum face, GLenum pname, GLfloat* params) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  if ((face != GL_FRONT && face != GL_BACK) || material_param_count(pname) == 0 ||
      pname == GL_AMBIENT_AND_DIFFUSE) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  const render3d::Material& m = face == GL_FRONT ? s.server.rs.light.front : s.server.rs.light.back;
  switch (pname) {
    case GL_AMBIENT:
      put(m.ambient, params);
      break;
    case GL_DIFFUSE:
      put(m.diffuse, params);
      break;
    case GL_SPECULAR:
      put(m.specular, params);
      break;
    case GL_EMISSION:
      put(m.emission, params);
      break;
    case GL_SHININESS:
      params[0] = float(m.shininess);
      break;
    case GL_COLOR_INDEXES:
      params[0] = 0, params[1] = 1, params[2] = 1;
      break;
    default:
      break;
  }
}

void Context::ColorMaterial(GLenum face, GLenum mode) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.ColorMaterial(face, mode); })) return;
  if (s.refuse_inside_begin_end()) return;
  using M = render3d::ColorMaterialMode;
  std::optional<M> m;
  switch (mode) {
    case GL_AMBIENT:
      m = M::ambient;
      break;
    case GL_DIFFUSE:
      m = M::diffuse;
      break;
    case GL_SPECULAR:
      m = M::specular;
      break;
    case GL_EMISSION:
      m = M::emission;
      break;
    case GL_AMBIENT_AND_DIFFUSE:
      m = M::ambient_and_diffuse;
      break;
    default:
      break;
  }
  if (!is_face(face) || !m) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  render3d::LightingState& light = s.server.rs.light;
  light.color_material_mode = *m;
  light.color_material_faces = face == GL_FRONT  ? render3d::Faces::front
                               : face == GL_BACK ? render3d::Faces::back
                                                 : render3d::Faces::front_and_back;
  s.server.color_material_face = face;
  s.server.color_material_mode = mode;
  if (light.color_material) {
    const RgbaF c = s.server.rs.current_color;
    Color(c.r, c.g, c.b, c.a);
  }
}

void Context::ShadeModel(GLenum mode) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.ShadeModel(mode); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (mode == GL_FLAT) {
    s.server.rs.shade_model = render3d::ShadeModel::flat;
  } else if (mode == GL_SMOOTH) {
    s.server.rs.shade_model = render3d::ShadeModel::smooth;
  } else {
    s.set_error(GL_INVALID_ENUM);
  }
}

void light_immediate_vertices(Context::State& s) {
  const render3d::RenderState& rs = s.server.rs;
  const Mat4& mv = s.modelview.top();
  // Normals go to eye space by the inverse transpose of the modelview.
  const std::optional<Mat4> inv = render3d::inverse(mv);
  render3d::LightingState lighting = rs.light;
  const std::size_t n = s.positions.size() / 4;
  for (std::size_t v = 0; v < n; ++v) {
    const float* p = &s.positions[4 * v];
    const float* q = &s.normals[3 * v];
    const Vec4 eye = render3d::apply(mv, Vec4{p[0], p[1], p[2], p[3]});
    Vec3d normal{q[0], q[1], q[2]};
    if (inv) {
      const Mat4& m = *inv;
      normal = {m.m[0][0] * q[0] + m.m[1][0] * q[1] + m.m[2][0] * q[2],
                m.m[0][1] * q[0] + m.m[1][1] * q[1] + m.m[2][1] * q[2],
                m.m[0][2] * q[0] + m.m[1][2] * q[1] + m.m[2][2] * q[2]};
    }
    if (rs.normalize || rs.rescale_normal) {
      const double len = std::sqrt(normal.x * normal.x + normal.y * normal.y + normal.z * normal.z);
      if (len > 0) normal = {normal.x / len, normal.y / len, normal.z / len};
    }
    lighting.front = s.vertex_front[v];
    lighting.back = s.vertex_back[v];
    float* c = &s.colors[4 * v];
    const render3d::LitColor lit =
        render3d::light_vertex(lighting, eye, normal, RgbaF{c[0], c[1], c[2], c[3]}, false);
    // Without texturing the secondary colour simply adds to the primary.
    c[0] = std::min(1.0f, lit.primary.r + lit.secondary.r);
    c[1] = std::min(1.0f, lit.primary.g + lit.secondary.g);
    c[2] = std::min(1.0f, lit.primary.b + lit.secondary.b);
    c[3] = lit.primary.a;
  }
}

// ---- Rasterization ----------------------------------------------------------------------

void Context::FrontFace(GLenum mode) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.FrontFace(mode); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (mode == GL_CCW) {
    s.server.rs.front_face = render3d::FrontFace::ccw;
  } else if (mode == GL_CW) {
    s.server.rs.front_face = render3d::FrontFace::cw;
  } else {
    s.set_error(GL_INVALID_ENUM);
  }
}

void Context::CullFace(GLenum mode) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.CullFace(mode); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (!is_face(mode)) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  s.server.cull_face_mode = mode;
  s.server.rs.cull_faces = mode == GL_FRONT  ? render3d::Faces::front
                           : mode == GL_BACK ? render3d::Faces::back
                                             : render3d::Faces::front_and_back;
}

void Context::PolygonMode(GLenum face, GLenum mode) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.PolygonMode(face, mode); })) return;
  if (s.refuse_inside_begin_end()) return;
  const auto m = polygon_mode_from(mode);
  if (!is_face(face) || !m) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  if (face != GL_BACK) s.server.rs.polygon_mode_front = *m;
  if (face != GL_FRONT) s.server.rs.polygon_mode_back = *m;
}

void Context::PolygonOffset(GLfloat factor, GLfloat units) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.PolygonOffset(factor, units); })) return;
  if (s.refuse_inside_begin_end()) return;
  s.server.rs.polygon_offset.factor = factor;
  s.server.rs.polygon_offset.units = units;
}

namespace {

// Reads a 32 x 32 bitmap stored with the unpack pixel-store state: bit x of row y is
// returned as bit x of rows[y].
std::array<std::uint32_t, 32> unpack_stipple(const GLubyte* mask, const PixelStoreModes& unpack) {
  std::array<std::uint32_t, 32> rows{};
  const int row_pixels = unpack.row_length > 0 ? unpack.row_length : 32;
  const int row_bytes_raw = (row_pixels + 7) / 8;
  const int a = std::max(unpack.alignment, 1);
  const int row_bytes = (row_bytes_raw + a - 1) / a * a;
  for (int y = 0; y < 32; ++y) {
    const GLubyte* row = mask + std::size_t(y + unpack.skip_rows) * std::size_t(row_bytes);
    std::uint32_t bits = 0;
    for (int x = 0; x < 32; ++x) {
      const int bit = x + unpack.skip_pixels;
      const GLubyte byte = row[bit / 8];
      const int shift = unpack.lsb_first ? bit % 8 : 7 - bit % 8;
      if ((byte >> shift) & 1) bits |= std::uint32_t(1) << x;
    }
    rows[std::size_t(y)] = bits;
  }
  return rows;
}

}  // namespace

void Context::PolygonStipple(const GLubyte* mask) {
  State& s = *state_;
  const auto rows = unpack_stipple(mask, s.client.unpack);  // read at compile time
  if (record(s, [=](Context& c) {
        // Replays the pattern as packed MSB-first bytes with GL's default unpacking.
        std::array<GLubyte, 128> bytes{};
        for (int y = 0; y < 32; ++y) {
          for (int x = 0; x < 32; ++x) {
            if ((rows[std::size_t(y)] >> x) & 1) {
              bytes[std::size_t(y * 4 + x / 8)] |= GLubyte(0x80 >> (x % 8));
            }
          }
        }
        const PixelStoreModes saved = c.state_->client.unpack;
        c.state_->client.unpack = PixelStoreModes{};
        c.PolygonStipple(bytes.data());
        c.state_->client.unpack = saved;
      })) {
    return;
  }
  if (s.refuse_inside_begin_end()) return;
  s.server.rs.polygon_stipple = rows;
}

void Context::GetPolygonStipple(GLubyte* mask) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  // Packed with GL's default pack state (MSB first, tightly packed rows).
  for (int y = 0; y < 32; ++y) {
    for (int b = 0; b < 4; ++b) {
      GLubyte byte = 0;
      for (int k = 0; k < 8; ++k) {
        const int x = b * 8 + k;
        const bool on = (s.server.rs.polygon_stipple[std::size_t(y)] >> x) & 1;
        const int shift = s.client.pack.lsb_first ? k : 7 - k;
        if (on) byte |= GLubyte(1 << shift);
      }
      mask[y * 4 + b] = byte;
    }
  }
}

void Context::LineStipple(GLint factor, GLushort pattern) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.LineStipple(factor, pattern); })) return;
  if (s.refuse_inside_begin_end()) return;
  s.server.rs.line_stipple_factor = std::clamp(factor, 1, 256);
  s.server.rs.line_stipple_pattern = pattern;
}

void Context::LineWidth(GLfloat width) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.LineWidth(width); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (!(width > 0)) {
    s.set_error(GL_INVALID_VALUE);
    return;
  }
  s.server.rs.line_width = std::min(double(width), kMaxLineWidth);
}

void Context::PointSize(GLfloat size) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.PointSize(size); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (!(size > 0)) {
    s.set_error(GL_INVALID_VALUE);
    return;
  }
  s.server.rs.point_size = std::min(double(size), kMaxPointSize);
}

// ---- Per-fragment operations --------------------------------------------------------------

void Context::DepthFunc(GLenum func) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.DepthFunc(func); })) return;
  if (s.refuse_inside_begin_end()) return;
  const auto f = compare_func_from(func);
  if (!f) return s.set_error(GL_INVALID_ENUM);
  s.server.rs.depth_func = *f;
}

void Context::DepthMask(GLboolean flag) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.DepthMask(flag); })) return;
  if (s.refuse_inside_begin_end()) return;
  s.server.rs.depth_mask = flag != GL_FALSE;
}

void Context::AlphaFunc(GLenum func, GLfloat ref) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.AlphaFunc(func, ref); })) return;
  if (s.refuse_inside_begin_end()) return;
  const auto f = compare_func_from(func);
  if (!f) return s.set_error(GL_INVALID_ENUM);
  s.server.rs.alpha_func = *f;
  s.server.rs.alpha_ref = std::clamp(double(ref), 0.0, 1.0);
}

void Context::BlendFunc(GLenum sfactor, GLenum dfactor) {
  BlendFuncSeparate(sfactor, dfactor, sfactor, dfactor);
}

void Context::BlendFuncSeparate(GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha,
                                GLenum dst_alpha) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.BlendFuncSeparate(src_rgb, dst_rgb, src_alpha, dst_alpha); }))
    return;
  if (s.refuse_inside_begin_end()) return;
  const auto sr = blend_factor_from(src_rgb), dr = blend_factor_from(dst_rgb);
  const auto sa = blend_factor_from(src_alpha), da = blend_factor_from(dst_alpha);
  // SRC_ALPHA_SATURATE is a source factor only.
  if (!sr || !dr || !sa || !da || dst_rgb == GL_SRC_ALPHA_SATURATE ||
      dst_alpha == GL_SRC_ALPHA_SATURATE) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  render3d::BlendState& b = s.server.rs.blend;
  b.src_rgb = *sr;
  b.dst_rgb = *dr;
  b.src_alpha = *sa;
  b.dst_alpha = *da;
  s.server.blend_src_rgb = src_rgb;
  s.server.blend_dst_rgb = dst_rgb;
  s.server.blend_src_alpha = src_alpha;
  s.server.blend_dst_alpha = dst_alpha;
}

void Context::BlendEquation(GLenum mode) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.BlendEquation(mode); })) return;
  if (s.refuse_inside_begin_end()) return;
  using E = render3d::BlendEquation;
  std::optional<E> e;
  switch (mode) {
    case GL_FUNC_ADD:
      e = E::add;
      break;
    case GL_FUNC_SUBTRACT:
      e = E::subtract;
      break;
    case GL_FUNC_REVERSE_SUBTRACT:
      e = E::reverse_subtract;
      break;
    case GL_MIN:
      e = E::min;
      break;
    case GL_MAX:
      e = E::max;
      break;
    default:
      break;
  }
  if (!e) return s.set_error(GL_INVALID_ENUM);
  s.server.rs.blend.equation_rgb = *e;
  s.server.rs.blend.equation_alpha = *e;
  s.server.blend_equation = mode;
}

void Context::BlendColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.BlendColor(r, g, b, a); })) return;
  if (s.refuse_inside_begin_end()) return;
  auto c01 = [](float v) { return std::clamp(v, 0.0f, 1.0f); };
  s.server.rs.blend.color = {c01(r), c01(g), c01(b), c01(a)};
}

void Context::LogicOp(GLenum opcode) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.LogicOp(opcode); })) return;
  if (s.refuse_inside_begin_end()) return;
  // GL_CLEAR .. GL_SET are consecutive, in the order of render3d::LogicOp.
  if (opcode < GL_CLEAR || opcode > GL_SET) return s.set_error(GL_INVALID_ENUM);
  static constexpr render3d::LogicOp kOps[16] = {
      render3d::LogicOp::clear,         render3d::LogicOp::and_op,
      render3d::LogicOp::and_reverse,   render3d::LogicOp::copy,
      render3d::LogicOp::and_inverted,  render3d::LogicOp::noop,
      render3d::LogicOp::xor_op,        render3d::LogicOp::or_op,
      render3d::LogicOp::nor,           render3d::LogicOp::equiv,
      render3d::LogicOp::invert,        render3d::LogicOp::or_reverse,
      render3d::LogicOp::copy_inverted, render3d::LogicOp::or_inverted,
      render3d::LogicOp::nand,          render3d::LogicOp::set};
  s.server.rs.logic_op = kOps[opcode - GL_CLEAR];
}

void Context::ColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.ColorMask(r, g, b, a); })) return;
  if (s.refuse_inside_begin_end()) return;
  s.server.rs.color_mask = {r != GL_FALSE, g != GL_FALSE, b != GL_FALSE, a != GL_FALSE};
}

void Context::Scissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Scissor(x, y, width, height); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (width < 0 || height < 0) return s.set_error(GL_INVALID_VALUE);
  render3d::ScissorState& box = s.server.rs.scissor;
  box.x = x;
  box.y = y;
  box.width = width;
  box.height = height;
}

void Context::Fog(GLenum pname, const GLfloat* params) {
  State& s = *state_;
  const int n = fog_param_count(pname);
  std::array<GLfloat, 4> p{};
  std::copy_n(params, std::max(n, 0), p.begin());
  if (record(s, [=](Context& c) { c.Fog(pname, p.data()); })) return;
  if (s.refuse_inside_begin_end()) return;
  render3d::FogState& fog = s.server.rs.fog;
  switch (pname) {
    case GL_FOG_MODE: {
      const auto mode = GLenum(p[0]);
      if (mode == GL_LINEAR) {
        fog.mode = render3d::FogMode::linear;
      } else if (mode == GL_EXP) {
        fog.mode = render3d::FogMode::exp;
      } else if (mode == GL_EXP2) {
        fog.mode = render3d::FogMode::exp2;
      } else {
        return s.set_error(GL_INVALID_ENUM);
      }
      s.server.fog_mode = mode;
      break;
    }
    case GL_FOG_DENSITY:
      if (!(p[0] >= 0)) return s.set_error(GL_INVALID_VALUE);
      fog.density = p[0];
      break;
    case GL_FOG_START:
      fog.start = p[0];
      break;
    case GL_FOG_END:
      fog.end = p[0];
      break;
    case GL_FOG_INDEX:
      break;  // colour-index mode is not supported
    case GL_FOG_COLOR: {
      auto c01 = [](float v) { return std::clamp(v, 0.0f, 1.0f); };
      fog.color = {c01(p[0]), c01(p[1]), c01(p[2]), c01(p[3])};
      break;
    }
    default:
      s.set_error(GL_INVALID_ENUM);
      break;
  }
}

void Context::Fog(GLenum pname, GLfloat param) {
  if (fog_param_count(pname) != 1) {
    if (state_->refuse_inside_begin_end()) return;
    state_->set_error(GL_INVALID_ENUM);
    return;
  }
  Fog(pname, &param);
}

// ---- Raster position and bitmaps ----------------------------------------------------------

void Context::RasterPos(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.RasterPos(x, y, z, w); })) return;
  if (s.refuse_inside_begin_end()) return;
  Server& v = s.server;
  const Vec4 object{x, y, z, w};
  const Vec4 eye = render3d::apply(s.modelview.top(), object);
  const Vec4 clip = render3d::apply(s.projection.top(), eye);
  RasterPosition& raster = v.raster;
  bool inside = clip.w > 0 && std::abs(clip.x) <= clip.w && std::abs(clip.y) <= clip.w &&
                std::abs(clip.z) <= clip.w;
  for (int i = 0; i < 6 && inside; ++i) {
    if (!v.clip_enabled[std::size_t(i)]) continue;
    const Vec4& p = v.clip_equation[std::size_t(i)];
    if (p.x * eye.x + p.y * eye.y + p.z * eye.z + p.w * eye.w < 0) inside = false;
  }
  raster.valid = inside;
  if (!inside) return;
  const render3d::Viewport& vp = v.rs.viewport;
  const render3d::DepthRange& dr = v.rs.depth_range;
  const double nx = clip.x / clip.w, ny = clip.y / clip.w, nz = clip.z / clip.w;
  raster.window = {(nx + 1) * vp.width / 2 + vp.x0, (ny + 1) * vp.height / 2 + vp.y0,
                   (dr.far_value - dr.near_value) / 2 * nz + (dr.near_value + dr.far_value) / 2,
                   clip.w};
  raster.distance = std::sqrt(eye.x * eye.x + eye.y * eye.y + eye.z * eye.z);
  // The raster position's texture coordinates are the transformed ones (GL 1.3 2.12).
  raster.texcoord = render3d::apply(s.texture.top(), v.rs.current_texcoord);
  if (v.rs.lighting) {
    Vec3d n = v.rs.current_normal;
    const Mat4& mv = s.modelview.top();
    if (auto inv = render3d::inverse(mv)) {
      // Normals transform by the inverse transpose of the modelview.
      const Mat4& m = *inv;
      n = {m.m[0][0] * n.x + m.m[1][0] * n.y + m.m[2][0] * n.z,
           m.m[0][1] * n.x + m.m[1][1] * n.y + m.m[2][1] * n.z,
           m.m[0][2] * n.x + m.m[1][2] * n.y + m.m[2][2] * n.z};
    }
    if (v.rs.normalize || v.rs.rescale_normal) {
      const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
      if (len > 0) n = {n.x / len, n.y / len, n.z / len};
    }
    const render3d::LitColor lit =
        render3d::light_vertex(v.rs.light, eye, n, v.rs.current_color, false);
    raster.color = lit.primary;
  } else {
    auto c01 = [](float c) { return std::clamp(c, 0.0f, 1.0f); };
    const RgbaF c = v.rs.current_color;
    raster.color = {c01(c.r), c01(c.g), c01(c.b), c01(c.a)};
  }
  select_raster_position(s);
}

void Context::PixelStore(GLenum pname, GLint param) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  PixelStoreModes* store = nullptr;
  GLenum field = pname;
  if (pname >= GL_UNPACK_SWAP_BYTES && pname <= GL_UNPACK_ALIGNMENT) {
    store = &s.client.unpack;
    field = pname - GL_UNPACK_SWAP_BYTES + GL_PACK_SWAP_BYTES;
  } else if (pname >= GL_PACK_SWAP_BYTES && pname <= GL_PACK_ALIGNMENT) {
    store = &s.client.pack;
  } else {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  switch (field) {
    case GL_PACK_SWAP_BYTES:
      store->swap_bytes = param != 0;
      break;
    case GL_PACK_LSB_FIRST:
      store->lsb_first = param != 0;
      break;
    case GL_PACK_ROW_LENGTH:
    case GL_PACK_SKIP_ROWS:
    case GL_PACK_SKIP_PIXELS:
      if (param < 0) return s.set_error(GL_INVALID_VALUE);
      (field == GL_PACK_ROW_LENGTH  ? store->row_length
       : field == GL_PACK_SKIP_ROWS ? store->skip_rows
                                    : store->skip_pixels) = param;
      break;
    case GL_PACK_ALIGNMENT:
      if (param != 1 && param != 2 && param != 4 && param != 8) {
        return s.set_error(GL_INVALID_VALUE);
      }
      store->alignment = param;
      break;
    default:
      s.set_error(GL_INVALID_ENUM);
      break;
  }
}

void Context::Bitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove,
                     GLfloat ymove, const GLubyte* bitmap) {
  State& s = *state_;
  if (width < 0 || height < 0) {
    if (!s.refuse_inside_begin_end()) s.set_error(GL_INVALID_VALUE);
    return;
  }
  // The bitmap is unpacked now, so a display list keeps its own copy.
  const PixelStoreModes& unpack = s.client.unpack;
  std::vector<std::uint8_t> bits(std::size_t(width) * std::size_t(height));
  if (bitmap != nullptr && width > 0 && height > 0) {
    const int row_pixels = unpack.row_length > 0 ? unpack.row_length : width;
    const int a = std::max(unpack.alignment, 1);
    const int row_bytes = ((row_pixels + 7) / 8 + a - 1) / a * a;
    for (int j = 0; j < height; ++j) {
      const GLubyte* row = bitmap + std::size_t(j + unpack.skip_rows) * std::size_t(row_bytes);
      for (int i = 0; i < width; ++i) {
        const int bit = i + unpack.skip_pixels;
        const int shift = unpack.lsb_first ? bit % 8 : 7 - bit % 8;
        bits[std::size_t(j) * std::size_t(width) + std::size_t(i)] = (row[bit / 8] >> shift) & 1;
      }
    }
  }
  if (record(s, [=](Context& c) {
        // Replays from the unpacked copy: repack it MSB first with alignment 1.
        const int row_bytes = (width + 7) / 8;
        std::vector<GLubyte> packed(std::size_t(row_bytes) * std::size_t(height));
        for (int j = 0; j < height; ++j) {
          for (int i = 0; i < width; ++i) {
            if (bits[std::size_t(j) * std::size_t(width) + std::size_t(i)]) {
              packed[std::size_t(j * row_bytes + i / 8)] |= GLubyte(0x80 >> (i % 8));
            }
          }
        }
        const PixelStoreModes saved = c.state_->client.unpack;
        c.state_->client.unpack = PixelStoreModes{};
        c.state_->client.unpack.alignment = 1;
        c.Bitmap(width, height, xorig, yorig, xmove, ymove, packed.data());
        c.state_->client.unpack = saved;
      })) {
    return;
  }
  if (s.refuse_inside_begin_end()) return;
  RasterPosition& raster = s.server.raster;
  if (!raster.valid) return;
  // Fragments at the pixels whose lower-left corners are floor(raster - origin) + (i, j),
  // drawn as one-pixel points in window coordinates so that every per-fragment operation
  // applies to them as GL requires.
  const int x0 = int(std::floor(raster.window.x - xorig));
  const int y0 = int(std::floor(raster.window.y - yorig));
  std::vector<float> positions;
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      if (!bits[std::size_t(j) * std::size_t(width) + std::size_t(i)]) continue;
      positions.insert(positions.end(),
                       {float(x0 + i) + 0.5f, float(y0 + j) + 0.5f, float(raster.window.z), 1.0f});
    }
  }
  feed_back_raster_token(s, GL_BITMAP_TOKEN);
  raster.window.x += xmove;
  raster.window.y += ymove;
  if (positions.empty() || !rendering(s)) return;
  render3d::RenderState rs = s.server.rs;
  const double w = s.framebuffer.width(), h = s.framebuffer.height();
  // Window coordinates to clip coordinates: the viewport is the whole framebuffer.
  rs.projection = Mat4::identity();
  rs.projection.m[0][0] = 2 / w;
  rs.projection.m[0][3] = -1;
  rs.projection.m[1][1] = 2 / h;
  rs.projection.m[1][3] = -1;
  rs.projection.m[2][2] = 2;
  rs.projection.m[2][3] = -1;
  rs.modelview = Mat4::identity();
  rs.viewport = {0, 0, w, h};
  rs.depth_range = {0, 1};
  rs.lighting = false;
  rs.fog.enabled = false;
  rs.point_size = 1;
  rs.point_smooth = false;
  rs.polygon_offset.point = false;
  rs.current_color = raster.color;
  rs.clip_planes = {};
  render3d::VertexArrays arrays;
  arrays.count = positions.size() / 4;
  arrays.positions = {positions.data(), 4, 0};
  render3d::DrawCall call;
  call.mode = render3d::Primitive::points;
  call.count = arrays.count;
  (void)s.renderer.draw(s.framebuffer, rs, arrays, call);
}

}  // namespace rastrum::gl
