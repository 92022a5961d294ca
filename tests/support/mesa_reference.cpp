#include "support/mesa_reference.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace rastrum::test_support {

namespace r3 = rastrum::render3d;

struct MesaRenderer::Impl {
  OSMesaContext context = nullptr;
  int width = 0, height = 0;
  std::vector<std::uint8_t> buffer;  // the colour buffer OSMesa renders into

  ~Impl() {
    if (context) OSMesaDestroyContext(context);
  }
  // Every call makes the context current: tests may hold several renderers.
  void make_current() {
    OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height);
  }
};

namespace {

std::string gl_error_name(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "GL error " + std::to_string(e);
  }
}

// Clears GL's error flags and returns the first one raised (GL_NO_ERROR when none).
GLenum drain_gl_errors() {
  GLenum first = GL_NO_ERROR;
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
    if (first == GL_NO_ERROR) first = e;
  }
  return first;
}

Status gl_status(const char* what) {
  const GLenum first = drain_gl_errors();
  if (first == GL_NO_ERROR) return {};
  return make_error(std::string(what) + ": " + gl_error_name(first));
}

GLenum gl_primitive(r3::Primitive p) {
  switch (p) {
    case r3::Primitive::points:
      return GL_POINTS;
    case r3::Primitive::lines:
      return GL_LINES;
    case r3::Primitive::line_strip:
      return GL_LINE_STRIP;
    case r3::Primitive::line_loop:
      return GL_LINE_LOOP;
    case r3::Primitive::triangles:
      return GL_TRIANGLES;
    case r3::Primitive::triangle_strip:
      return GL_TRIANGLE_STRIP;
    case r3::Primitive::triangle_fan:
      return GL_TRIANGLE_FAN;
    case r3::Primitive::quads:
      return GL_QUADS;
    case r3::Primitive::quad_strip:
      return GL_QUAD_STRIP;
    case r3::Primitive::polygon:
      return GL_POLYGON;
  }
  return GL_POINTS;
}

GLenum gl_compare(r3::CompareFunc f) {
  switch (f) {
    case r3::CompareFunc::never:
      return GL_NEVER;
    case r3::CompareFunc::less:
      return GL_LESS;
    case r3::CompareFunc::equal:
      return GL_EQUAL;
    case r3::CompareFunc::lequal:
      return GL_LEQUAL;
    case r3::CompareFunc::greater:
      return GL_GREATER;
    case r3::CompareFunc::notequal:
      return GL_NOTEQUAL;
    case r3::CompareFunc::gequal:
      return GL_GEQUAL;
    case r3::CompareFunc::always:
      return GL_ALWAYS;
  }
  return GL_LESS;
}

GLenum gl_faces(r3::Faces f) {
  switch (f) {
    case r3::Faces::front:
      return GL_FRONT;
    case r3::Faces::back:
      return GL_BACK;
    case r3::Faces::front_and_back:
      return GL_FRONT_AND_BACK;
  }
  return GL_FRONT_AND_BACK;
}

GLenum gl_color_material_mode(r3::ColorMaterialMode m) {
  switch (m) {
    case r3::ColorMaterialMode::ambient:
      return GL_AMBIENT;
    case r3::ColorMaterialMode::diffuse:
      return GL_DIFFUSE;
    case r3::ColorMaterialMode::specular:
      return GL_SPECULAR;
    case r3::ColorMaterialMode::emission:
      return GL_EMISSION;
    case r3::ColorMaterialMode::ambient_and_diffuse:
      return GL_AMBIENT_AND_DIFFUSE;
  }
  return GL_AMBIENT_AND_DIFFUSE;
}

GLenum gl_blend_factor(r3::BlendFactor f) {
  switch (f) {
    case r3::BlendFactor::zero:
      return GL_ZERO;
    case r3::BlendFactor::one:
      return GL_ONE;
    case r3::BlendFactor::src_color:
      return GL_SRC_COLOR;
    case r3::BlendFactor::one_minus_src_color:
      return GL_ONE_MINUS_SRC_COLOR;
    case r3::BlendFactor::dst_color:
      return GL_DST_COLOR;
    case r3::BlendFactor::one_minus_dst_color:
      return GL_ONE_MINUS_DST_COLOR;
    case r3::BlendFactor::src_alpha:
      return GL_SRC_ALPHA;
    case r3::BlendFactor::one_minus_src_alpha:
      return GL_ONE_MINUS_SRC_ALPHA;
    case r3::BlendFactor::dst_alpha:
      return GL_DST_ALPHA;
    case r3::BlendFactor::one_minus_dst_alpha:
      return GL_ONE_MINUS_DST_ALPHA;
    case r3::BlendFactor::constant_color:
      return GL_CONSTANT_COLOR;
    case r3::BlendFactor::one_minus_constant_color:
      return GL_ONE_MINUS_CONSTANT_COLOR;
    case r3::BlendFactor::constant_alpha:
      return GL_CONSTANT_ALPHA;
    case r3::BlendFactor::one_minus_constant_alpha:
      return GL_ONE_MINUS_CONSTANT_ALPHA;
    case r3::BlendFactor::src_alpha_saturate:
      return GL_SRC_ALPHA_SATURATE;
  }
  return GL_ONE;
}

GLenum gl_blend_equation(r3::BlendEquation e) {
  switch (e) {
    case r3::BlendEquation::add:
      return GL_FUNC_ADD;
    case r3::BlendEquation::subtract:
      return GL_FUNC_SUBTRACT;
    case r3::BlendEquation::reverse_subtract:
      return GL_FUNC_REVERSE_SUBTRACT;
    case r3::BlendEquation::min:
      return GL_MIN;
    case r3::BlendEquation::max:
      return GL_MAX;
  }
  return GL_FUNC_ADD;
}

// GL's logic op enums run GL_CLEAR (0x1500) .. GL_SET (0x150F) in LogicOp's order.
GLenum gl_logic_op(r3::LogicOp op) {
  return GL_CLEAR + static_cast<GLenum>(op);
}

GLenum gl_polygon_mode(r3::PolygonMode m) {
  switch (m) {
    case r3::PolygonMode::point:
      return GL_POINT;
    case r3::PolygonMode::line:
      return GL_LINE;
    case r3::PolygonMode::fill:
      return GL_FILL;
  }
  return GL_FILL;
}

GLenum gl_fog_mode(r3::FogMode m) {
  switch (m) {
    case r3::FogMode::linear:
      return GL_LINEAR;
    case r3::FogMode::exp:
      return GL_EXP;
    case r3::FogMode::exp2:
      return GL_EXP2;
  }
  return GL_EXP;
}

void enable(GLenum cap, bool on) {
  if (on) {
    glEnable(cap);
  } else {
    glDisable(cap);
  }
}

std::array<GLfloat, 4> rgba(RgbaF c) {
  return {c.r, c.g, c.b, c.a};
}

void load_matrix(GLenum mode, const Mat4& m) {
  const std::array<double, 16> e = r3::to_column_major(m);
  glMatrixMode(mode);
  glLoadMatrixd(e.data());
}

void set_material(GLenum face, const r3::Material& m) {
  glMaterialfv(face, GL_AMBIENT, rgba(m.ambient).data());
  glMaterialfv(face, GL_DIFFUSE, rgba(m.diffuse).data());
  glMaterialfv(face, GL_SPECULAR, rgba(m.specular).data());
  glMaterialfv(face, GL_EMISSION, rgba(m.emission).data());
  glMaterialf(face, GL_SHININESS, static_cast<GLfloat>(m.shininess));
}

// Must run under an identity modelview: the light's position and direction are in eye
// coordinates already.
void set_light(int index, const r3::Light& light) {
  const GLenum id = GL_LIGHT0 + static_cast<GLenum>(index);
  enable(id, light.enabled);
  glLightfv(id, GL_AMBIENT, rgba(light.ambient).data());
  glLightfv(id, GL_DIFFUSE, rgba(light.diffuse).data());
  glLightfv(id, GL_SPECULAR, rgba(light.specular).data());
  const std::array<GLfloat, 4> position{
      static_cast<GLfloat>(light.position.x), static_cast<GLfloat>(light.position.y),
      static_cast<GLfloat>(light.position.z), static_cast<GLfloat>(light.position.w)};
  glLightfv(id, GL_POSITION, position.data());
  const std::array<GLfloat, 3> direction{static_cast<GLfloat>(light.spot_direction.x),
                                         static_cast<GLfloat>(light.spot_direction.y),
                                         static_cast<GLfloat>(light.spot_direction.z)};
  glLightfv(id, GL_SPOT_DIRECTION, direction.data());
  glLightf(id, GL_SPOT_EXPONENT, static_cast<GLfloat>(light.spot_exponent));
  glLightf(id, GL_SPOT_CUTOFF, static_cast<GLfloat>(light.spot_cutoff));
  glLightf(id, GL_CONSTANT_ATTENUATION, static_cast<GLfloat>(light.constant_attenuation));
  glLightf(id, GL_LINEAR_ATTENUATION, static_cast<GLfloat>(light.linear_attenuation));
  glLightf(id, GL_QUADRATIC_ATTENUATION, static_cast<GLfloat>(light.quadratic_attenuation));
}

bool is_integer(double v) {
  return std::isfinite(v) && v == std::floor(v) && std::abs(v) <= 1 << 30;
}

// The shape of the arrays GL can take: position size 2..4, normals 3, colours 3 or 4 (as
// floats or as bytes, not both), texture coordinates 1..4.
Status check_layout(const r3::VertexArrays& a) {
  if (!a.positions.data) return make_error("MesaRenderer: the arrays have no positions");
  // GL counts vertices and indices in GLsizei.
  if (a.count > std::size_t(std::numeric_limits<GLsizei>::max())) {
    return make_error("MesaRenderer: " + std::to_string(a.count) + " vertices, more than GL takes");
  }
  if (a.positions.size < 2 || a.positions.size > 4) {
    return make_error("MesaRenderer: position size " + std::to_string(a.positions.size));
  }
  if (a.normals.data && a.normals.size != 3) {
    return make_error("MesaRenderer: normal size " + std::to_string(a.normals.size));
  }
  if (a.colors.data && a.colors8.data) {
    return make_error("MesaRenderer: both float and byte colours given");
  }
  if (a.colors.data && a.colors.size != 3 && a.colors.size != 4) {
    return make_error("MesaRenderer: colour size " + std::to_string(a.colors.size));
  }
  if (a.colors8.data && a.colors8.size != 3 && a.colors8.size != 4) {
    return make_error("MesaRenderer: byte colour size " + std::to_string(a.colors8.size));
  }
  if (a.texcoords.data && (a.texcoords.size < 1 || a.texcoords.size > 4)) {
    return make_error("MesaRenderer: texture coordinate size " + std::to_string(a.texcoords.size));
  }
  return {};
}

// Points GL's client arrays at `a`: memory addresses, or (with buffers bound) offsets.
void bind_arrays(const r3::VertexArrays& a, const MesaBuffers* buffers,
                 const std::array<unsigned, 5>& names) {
  const auto bind = [&](unsigned name) {
    if (buffers) glBindBuffer(GL_ARRAY_BUFFER, name);
  };
  // Each attribute has a buffer of its own, starting at offset 0.
  const auto at = [&](const void* data) { return buffers ? nullptr : data; };
  const auto stride = [](std::size_t s) { return static_cast<GLsizei>(s); };
  bind(names[0]);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(a.positions.size, GL_FLOAT, stride(a.positions.stride), at(a.positions.data));
  if (a.normals.data) {
    bind(names[1]);
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, stride(a.normals.stride), at(a.normals.data));
  } else {
    glDisableClientState(GL_NORMAL_ARRAY);
  }
  if (a.colors.data) {
    bind(names[2]);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(a.colors.size, GL_FLOAT, stride(a.colors.stride), at(a.colors.data));
  } else if (a.colors8.data) {
    bind(names[3]);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(a.colors8.size, GL_UNSIGNED_BYTE, stride(a.colors8.stride), at(a.colors8.data));
  } else {
    glDisableClientState(GL_COLOR_ARRAY);
  }
  if (a.edge_flags && !buffers) {
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glEdgeFlagPointer(static_cast<GLsizei>(a.edge_flag_stride), a.edge_flags);
  } else {
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
  }
  if (a.texcoords.data) {
    bind(names[4]);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(a.texcoords.size, GL_FLOAT, stride(a.texcoords.stride), at(a.texcoords.data));
  } else {
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  }
  if (buffers) glBindBuffer(GL_ARRAY_BUFFER, 0);
}

// The bytes an attribute of `count` vertices spans in its array.
std::size_t span_bytes(std::size_t count, int size, std::size_t elem, std::size_t stride) {
  if (count == 0) return 0;
  const std::size_t packed = std::size_t(size) * elem;
  return (count - 1) * (stride ? stride : packed) + packed;
}

}  // namespace

MesaRenderer::MesaRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MesaRenderer::MesaRenderer(MesaRenderer&&) noexcept = default;
MesaRenderer& MesaRenderer::operator=(MesaRenderer&&) noexcept = default;
MesaRenderer::~MesaRenderer() = default;

Result<MesaRenderer> MesaRenderer::create(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
    return make_error("MesaRenderer: size " + std::to_string(width) + " x " +
                      std::to_string(height) + " is outside 1 .. " + std::to_string(kMaxImageSide));
  }
  auto impl = std::make_unique<Impl>();
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            0};
  impl->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!impl->context) return make_error("MesaRenderer: OSMesa refused the context");
  impl->width = width;
  impl->height = height;
  impl->buffer.assign(std::size_t(width) * std::size_t(height) * 4, 0);
  if (!OSMesaMakeCurrent(impl->context, impl->buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    return make_error("MesaRenderer: OSMesaMakeCurrent failed");
  }
  // Rows of glReadPixels start on any byte.
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  return MesaRenderer(std::move(impl));
}

int MesaRenderer::width() const {
  return impl_->width;
}
int MesaRenderer::height() const {
  return impl_->height;
}

std::string MesaRenderer::renderer_name() const {
  impl_->make_current();
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return name ? name : "";
}

void MesaRenderer::clear_buffers(const r3::RenderState& state, const r3::ClearRequest& request) {
  (void)set_state(state);
  const RgbaF& c = request.color_value;
  glClearColor(c.r, c.g, c.b, c.a);
  glClearDepth(request.depth_value);
  glClear((request.color ? GL_COLOR_BUFFER_BIT : 0u) | (request.depth ? GL_DEPTH_BUFFER_BIT : 0u));
}

void MesaRenderer::clear(Rgba8 color, double depth) {
  impl_->make_current();
  // The whole of both buffers whatever the masks and the scissor test.
  GLboolean depth_mask = GL_TRUE;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask);
  GLboolean color_mask[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
  glGetBooleanv(GL_COLOR_WRITEMASK, color_mask);
  const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glClearColor(color.r / 255.0f, color.g / 255.0f, color.b / 255.0f, color.a / 255.0f);
  glClearDepth(depth);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDepthMask(depth_mask);
  glColorMask(color_mask[0], color_mask[1], color_mask[2], color_mask[3]);
  if (scissor) glEnable(GL_SCISSOR_TEST);
}

Status MesaRenderer::set_state(const r3::RenderState& s) {
  impl_->make_current();
  if (s.shade_model == r3::ShadeModel::phong) {
    return make_error("MesaRenderer: phong shading has no GL 1.x equivalent");
  }
  if (s.light.specular_model != r3::SpecularModel::half_vector) {
    return make_error("MesaRenderer: the reflection-vector specular term is not GL's");
  }
  const r3::Viewport& v = s.viewport;
  if (!is_integer(v.x0) || !is_integer(v.y0) || !is_integer(v.width) || !is_integer(v.height)) {
    return make_error("MesaRenderer: glViewport takes integers; the viewport is not");
  }
  drain_gl_errors();  // flags left by earlier calls are not this state's

  load_matrix(GL_PROJECTION, s.projection);
  glViewport(static_cast<GLint>(v.x0), static_cast<GLint>(v.y0), static_cast<GLsizei>(v.width),
             static_cast<GLsizei>(v.height));
  glDepthRange(s.depth_range.near_value, s.depth_range.far_value);
  glShadeModel(s.shade_model == r3::ShadeModel::flat ? GL_FLAT : GL_SMOOTH);

  // Eye-space state under an identity modelview.
  load_matrix(GL_MODELVIEW, Mat4::identity());
  for (int i = 0; i < r3::kMaxLights; ++i)
    set_light(i, s.light.lights[std::size_t(i)]);
  for (int i = 0; i < 6; ++i) {
    const GLenum id = GL_CLIP_PLANE0 + static_cast<GLenum>(i);
    const auto& plane = s.clip_planes[std::size_t(i)];
    if (plane) {
      const std::array<GLdouble, 4> eq{plane->x, plane->y, plane->z, plane->w};
      glClipPlane(id, eq.data());
    }
    enable(id, plane.has_value());
  }

  // Materials before colour material: enabling it copies the current colour in.
  glDisable(GL_COLOR_MATERIAL);
  set_material(GL_FRONT, s.light.front);
  set_material(GL_BACK, s.light.back);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, rgba(s.light.model.ambient).data());
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s.light.model.local_viewer ? 1 : 0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s.light.model.two_side ? 1 : 0);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                s.light.model.separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
  glColorMaterial(gl_faces(s.light.color_material_faces),
                  gl_color_material_mode(s.light.color_material_mode));
  enable(GL_COLOR_MATERIAL, s.light.color_material);
  enable(GL_LIGHTING, s.lighting);
  enable(GL_NORMALIZE, s.normalize);
  enable(GL_RESCALE_NORMAL, s.rescale_normal);

  enable(GL_DEPTH_TEST, s.depth_test);
  glDepthFunc(gl_compare(s.depth_func));
  glDepthMask(s.depth_mask ? GL_TRUE : GL_FALSE);
  enable(GL_CULL_FACE, s.cull);
  glCullFace(gl_faces(s.cull_faces));
  glFrontFace(s.front_face == r3::FrontFace::ccw ? GL_CCW : GL_CW);

  // Rasterization options and per-fragment operations.
  glPolygonMode(GL_FRONT, gl_polygon_mode(s.polygon_mode_front));
  glPolygonMode(GL_BACK, gl_polygon_mode(s.polygon_mode_back));
  enable(GL_POLYGON_OFFSET_FILL, s.polygon_offset.fill);
  enable(GL_POLYGON_OFFSET_LINE, s.polygon_offset.line);
  enable(GL_POLYGON_OFFSET_POINT, s.polygon_offset.point);
  glPolygonOffset(static_cast<GLfloat>(s.polygon_offset.factor),
                  static_cast<GLfloat>(s.polygon_offset.units));
  // rastrum's stipple rows hold pixel x at bit x; GL's bytes hold the leftmost pixel in
  // the most significant bit (GL_UNPACK_LSB_FIRST false).
  std::array<GLubyte, 128> stipple{};
  for (int row = 0; row < 32; ++row) {
    for (int x = 0; x < 32; ++x) {
      if (s.polygon_stipple[std::size_t(row)] >> x & 1u) {
        stipple[std::size_t(row * 4 + x / 8)] |= GLubyte(0x80u >> (x % 8));
      }
    }
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPolygonStipple(stipple.data());
  enable(GL_POLYGON_STIPPLE, s.polygon_stipple_enabled);
  glLineStipple(s.line_stipple_factor, s.line_stipple_pattern);
  enable(GL_LINE_STIPPLE, s.line_stipple_enabled);
  enable(GL_POINT_SMOOTH, s.point_smooth);
  enable(GL_LINE_SMOOTH, s.line_smooth);
  enable(GL_POLYGON_SMOOTH, s.polygon_smooth);

  enable(GL_FOG, s.fog.enabled);
  glFogi(GL_FOG_MODE, static_cast<GLint>(gl_fog_mode(s.fog.mode)));
  glFogf(GL_FOG_DENSITY, static_cast<GLfloat>(s.fog.density));
  glFogf(GL_FOG_START, static_cast<GLfloat>(s.fog.start));
  glFogf(GL_FOG_END, static_cast<GLfloat>(s.fog.end));
  glFogfv(GL_FOG_COLOR, rgba(s.fog.color).data());
  glHint(GL_FOG_HINT, s.fog.per_fragment ? GL_NICEST : GL_FASTEST);

  enable(GL_SCISSOR_TEST, s.scissor.enabled);
  glScissor(s.scissor.x, s.scissor.y, std::max(0, s.scissor.width), std::max(0, s.scissor.height));
  enable(GL_ALPHA_TEST, s.alpha_test);
  glAlphaFunc(gl_compare(s.alpha_func), static_cast<GLfloat>(s.alpha_ref));
  enable(GL_BLEND, s.blend.enabled);
  glBlendFuncSeparate(gl_blend_factor(s.blend.src_rgb), gl_blend_factor(s.blend.dst_rgb),
                      gl_blend_factor(s.blend.src_alpha), gl_blend_factor(s.blend.dst_alpha));
  glBlendEquationSeparate(gl_blend_equation(s.blend.equation_rgb),
                          gl_blend_equation(s.blend.equation_alpha));
  glBlendColor(s.blend.color.r, s.blend.color.g, s.blend.color.b, s.blend.color.a);
  enable(GL_COLOR_LOGIC_OP, s.logic_op_enabled);
  glLogicOp(gl_logic_op(s.logic_op));
  glColorMask(s.color_mask[0], s.color_mask[1], s.color_mask[2], s.color_mask[3]);

  glPointSize(static_cast<GLfloat>(s.point_size));
  glLineWidth(static_cast<GLfloat>(s.line_width));
  glColor4f(s.current_color.r, s.current_color.g, s.current_color.b, s.current_color.a);
  glNormal3d(s.current_normal.x, s.current_normal.y, s.current_normal.z);
  glTexCoord4d(s.current_texcoord.x, s.current_texcoord.y, s.current_texcoord.z,
               s.current_texcoord.w);

  load_matrix(GL_MODELVIEW, s.modelview);
  return gl_status("MesaRenderer: GL refused the state");
}

Status MesaRenderer::submit(const r3::VertexArrays& arrays, const r3::DrawCall& call) {
  impl_->make_current();
  if (Status st = check_layout(arrays); !st) return st;
  if (call.indices.empty()) {
    if (call.first > arrays.count || call.count > arrays.count - call.first) {
      return make_error("MesaRenderer: vertices " + std::to_string(call.first) + " + " +
                        std::to_string(call.count) + " outside the " +
                        std::to_string(arrays.count) + " vertices");
    }
  } else {
    if (call.first > call.indices.size() || call.count > call.indices.size() - call.first) {
      return make_error("MesaRenderer: index range outside the indices");
    }
    if (call.count > std::size_t(std::numeric_limits<GLsizei>::max())) {
      return make_error("MesaRenderer: more indices than GL takes");
    }
    for (std::size_t k = call.first; k < call.first + call.count; ++k) {
      if (call.indices[k] >= arrays.count) {
        return make_error("MesaRenderer: index " + std::to_string(call.indices[k]) +
                          " outside the " + std::to_string(arrays.count) + " vertices");
      }
    }
  }
  bind_arrays(arrays, nullptr, {});
  const GLenum mode = gl_primitive(call.mode);
  if (call.indices.empty()) {
    glDrawArrays(mode, static_cast<GLint>(call.first), static_cast<GLsizei>(call.count));
  } else {
    glDrawElements(mode, static_cast<GLsizei>(call.count), GL_UNSIGNED_INT,
                   call.indices.data() + call.first);
  }
  return gl_status("MesaRenderer: draw");
}

Status MesaRenderer::submit(const MesaBuffers& buffers, const r3::DrawCall& call) {
  impl_->make_current();
  if (!call.indices.empty()) {
    return make_error("MesaRenderer: a buffered draw takes its indices from the buffers");
  }
  const std::size_t limit = buffers.indices_ ? buffers.index_count_ : buffers.layout_.count;
  if (call.first > limit || call.count > limit - call.first) {
    return make_error("MesaRenderer: range " + std::to_string(call.first) + " + " +
                      std::to_string(call.count) + " outside the buffers' " +
                      std::to_string(limit));
  }
  bind_arrays(buffers.layout_, &buffers,
              {buffers.positions_, buffers.normals_, buffers.colors_, buffers.colors8_,
               buffers.texcoords_});
  const GLenum mode = gl_primitive(call.mode);
  if (buffers.indices_) {
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers.indices_);
    glDrawElements(mode, static_cast<GLsizei>(call.count), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(call.first * sizeof(std::uint32_t)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  } else {
    glDrawArrays(mode, static_cast<GLint>(call.first), static_cast<GLsizei>(call.count));
  }
  return gl_status("MesaRenderer: buffered draw");
}

Status MesaRenderer::draw(const r3::RenderState& state, const r3::VertexArrays& arrays,
                          const r3::DrawCall& call) {
  if (Status st = set_state(state); !st) return st;
  return submit(arrays, call);
}

Status MesaRenderer::draw(const r3::RenderState& state, const MesaBuffers& buffers,
                          const r3::DrawCall& call) {
  if (Status st = set_state(state); !st) return st;
  return submit(buffers, call);
}

void MesaRenderer::finish() {
  impl_->make_current();
  glFinish();
}

Result<MesaBuffers> MesaRenderer::upload(const r3::VertexArrays& arrays,
                                         std::span<const std::uint32_t> indices) {
  impl_->make_current();
  if (Status st = check_layout(arrays); !st) return st.error();
  for (std::uint32_t i : indices) {
    if (i >= arrays.count) {
      return make_error("MesaRenderer: index " + std::to_string(i) + " outside the " +
                        std::to_string(arrays.count) + " vertices");
    }
  }
  MesaBuffers out;
  out.layout_.count = arrays.count;
  // One buffer per attribute, each starting at offset 0.
  const auto copy = [&](const void* data, std::size_t bytes, unsigned& name) {
    glGenBuffers(1, &name);
    glBindBuffer(GL_ARRAY_BUFFER, name);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
  };
  const std::size_t n = arrays.count;
  const auto& a = arrays;
  copy(a.positions.data, span_bytes(n, a.positions.size, sizeof(float), a.positions.stride),
       out.positions_);
  out.layout_.positions = {nullptr, a.positions.size, a.positions.stride};
  // In the layout a non-null pointer only marks an attribute as given.
  static const float kGivenF = 0;
  static const std::uint8_t kGivenB = 0;
  if (a.normals.data) {
    copy(a.normals.data, span_bytes(n, 3, sizeof(float), a.normals.stride), out.normals_);
    out.layout_.normals = {&kGivenF, 3, a.normals.stride};
  }
  if (a.colors.data) {
    copy(a.colors.data, span_bytes(n, a.colors.size, sizeof(float), a.colors.stride), out.colors_);
    out.layout_.colors = {&kGivenF, a.colors.size, a.colors.stride};
  }
  if (a.colors8.data) {
    copy(a.colors8.data, span_bytes(n, a.colors8.size, 1, a.colors8.stride), out.colors8_);
    out.layout_.colors8 = {&kGivenB, a.colors8.size, a.colors8.stride};
  }
  if (a.texcoords.data) {
    copy(a.texcoords.data, span_bytes(n, a.texcoords.size, sizeof(float), a.texcoords.stride),
         out.texcoords_);
    out.layout_.texcoords = {&kGivenF, a.texcoords.size, a.texcoords.stride};
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  if (!indices.empty()) {
    glGenBuffers(1, &out.indices_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, out.indices_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size_bytes()),
                 indices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    out.index_count_ = indices.size();
  }
  if (Status st = gl_status("MesaRenderer: upload"); !st) {
    release(out);
    return st.error();
  }
  return out;
}

void MesaRenderer::release(MesaBuffers& buffers) {
  impl_->make_current();
  for (unsigned* name : {&buffers.positions_, &buffers.normals_, &buffers.colors_,
                         &buffers.colors8_, &buffers.texcoords_, &buffers.indices_}) {
    if (*name) glDeleteBuffers(1, name);
    *name = 0;
  }
  buffers.layout_ = {};
  buffers.index_count_ = 0;
}

Image MesaRenderer::read_color() {
  impl_->make_current();
  glFinish();
  Image image = std::move(Image::create(impl_->width, impl_->height)).value();
  static_assert(sizeof(Rgba8) == 4);
  glReadPixels(0, 0, impl_->width, impl_->height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels().data());
  return image;
}

std::vector<std::uint32_t> MesaRenderer::read_depth() {
  impl_->make_current();
  glFinish();
  std::vector<std::uint32_t> depth(std::size_t(impl_->width) * std::size_t(impl_->height));
  // GL_UNSIGNED_INT scales [0, 1] to 32 bits: the 24-bit value is the top 24 bits.
  glReadPixels(0, 0, impl_->width, impl_->height, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT,
               depth.data());
  for (std::uint32_t& d : depth)
    d >>= 8;
  return depth;
}

}  // namespace rastrum::test_support
