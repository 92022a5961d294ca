// Context creation, errors, capabilities, immediate mode, matrices and clearing.
#include <algorithm>
#include <cmath>

#include "gl/state_p.hpp"
#include "rastrum/render3d/transform3d.hpp"

namespace rastrum::gl {

using render3d::Vec4;

std::optional<render3d::CompareFunc> compare_func_from(GLenum e) {
  using F = render3d::CompareFunc;
  switch (e) {
    case GL_NEVER:
      return F::never;
    case GL_LESS:
      return F::less;
    case GL_EQUAL:
      return F::equal;
    case GL_LEQUAL:
      return F::lequal;
    case GL_GREATER:
      return F::greater;
    case GL_NOTEQUAL:
      return F::notequal;
    case GL_GEQUAL:
      return F::gequal;
    case GL_ALWAYS:
      return F::always;
    default:
      return std::nullopt;
  }
}

GLenum compare_func_to(render3d::CompareFunc f) {
  return GL_NEVER + static_cast<GLenum>(f);  // GL's eight functions are consecutive
}

std::optional<render3d::Primitive> primitive_from(GLenum e) {
  using P = render3d::Primitive;
  switch (e) {
    case GL_POINTS:
      return P::points;
    case GL_LINES:
      return P::lines;
    case GL_LINE_LOOP:
      return P::line_loop;
    case GL_LINE_STRIP:
      return P::line_strip;
    case GL_TRIANGLES:
      return P::triangles;
    case GL_TRIANGLE_STRIP:
      return P::triangle_strip;
    case GL_TRIANGLE_FAN:
      return P::triangle_fan;
    case GL_QUADS:
      return P::quads;
    case GL_QUAD_STRIP:
      return P::quad_strip;
    case GL_POLYGON:
      return P::polygon;
    default:
      return std::nullopt;
  }
}

void draw_arrays(Context::State& s, const render3d::VertexArrays& arrays,
                 const render3d::DrawCall& call) {
  render3d::RenderState& rs = s.server.rs;
  rs.modelview = s.modelview.top();
  rs.projection = s.projection.top();
  for (int i = 0; i < 6; ++i) {
    if (s.server.clip_enabled[std::size_t(i)]) {
      rs.clip_planes[std::size_t(i)] = s.server.clip_equation[std::size_t(i)];
    } else {
      rs.clip_planes[std::size_t(i)].reset();
    }
  }
  if (!rendering(s)) {
    select_or_feed_back(s, arrays, call);
    return;
  }
  if (rs.viewport.width <= 0 || rs.viewport.height <= 0) return;
  prepare_texturing(s);
  // The pipeline refuses only what GL leaves undefined (non-finite matrices and the like);
  // GL draws nothing then and reports no error.
  (void)s.renderer.draw(s.framebuffer, rs, arrays, call);
  release_texturing(s);
}

Context::Context() = default;
Context::~Context() = default;

Result<std::unique_ptr<Context>> Context::create(int width, int height) {
  auto fb = render3d::Framebuffer::create(width, height);
  if (!fb) return fb.error();
  std::unique_ptr<Context> context(new Context());
  context->state_ = std::make_unique<State>(std::move(*fb));
  State& s = *context->state_;
  s.server.viewport = {0, 0, width, height};
  s.server.rs.set_viewport_to(width, height);
  s.server.rs.scissor = {false, 0, 0, width, height};
  s.server.rs.fog.per_fragment = true;  // GL_FOG_HINT starts at GL_DONT_CARE
  s.framebuffer.clear_color({0, 0, 0, 0});
  s.framebuffer.clear_depth(1.0);
  s.renderer.set_deferred(true);
  return context;
}

Status Context::resize(int width, int height) {
  auto fb = render3d::Framebuffer::create(width, height);
  if (!fb) return fb.error();
  state_->renderer.flush();  // the queue draws into the buffer being replaced
  state_->framebuffer = std::move(*fb);
  state_->framebuffer.clear_color({0, 0, 0, 0});
  state_->framebuffer.clear_depth(1.0);
  state_->accum.clear();  // reallocated at the new size when next used
  return {};
}

Status Context::set_threads(int threads) {
  if (threads < 0 || threads > 256) {
    return make_error("threads must be 0 (automatic) to 256");
  }
  state_->renderer.flush();
  state_->renderer = render3d::Renderer(threads);
  state_->renderer.set_deferred(true);
  return {};
}

render3d::Framebuffer& Context::framebuffer() {
  state_->renderer.flush();
  return state_->framebuffer;
}
const render3d::Framebuffer& Context::framebuffer() const {
  state_->renderer.flush();
  return state_->framebuffer;
}

GLenum Context::GetError() {
  State& s = *state_;
  if (s.inside_begin_end) {
    s.set_error(GL_INVALID_OPERATION);
  }
  GLenum e = s.error;
  if (!s.inside_begin_end) s.error = GL_NO_ERROR;
  return s.inside_begin_end ? GL_NO_ERROR : e;
}

const GLubyte* Context::GetString(GLenum name) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return nullptr;
  const char* text = nullptr;
  switch (name) {
    case GL_VENDOR:
      text = "rastrum";
      break;
    case GL_RENDERER:
      text = "rastrum fixed-function software rasterizer";
      break;
    case GL_VERSION:
      text = "1.1 rastrum";
      break;
    case GL_EXTENSIONS:
      text =
          "GL_EXT_blend_color GL_EXT_blend_func_separate GL_EXT_blend_logic_op "
          "GL_EXT_blend_minmax GL_EXT_blend_subtract GL_EXT_rescale_normal "
          "GL_EXT_separate_specular_color GL_EXT_polygon_offset";
      break;
    default:
      s.set_error(GL_INVALID_ENUM);
      return nullptr;
  }
  return reinterpret_cast<const GLubyte*>(text);
}

void Context::Hint(GLenum target, GLenum mode) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Hint(target, mode); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  Server& v = s.server;
  switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT:
      v.perspective_hint = mode;
      break;
    case GL_POINT_SMOOTH_HINT:
      v.point_smooth_hint = mode;
      break;
    case GL_LINE_SMOOTH_HINT:
      v.line_smooth_hint = mode;
      break;
    case GL_POLYGON_SMOOTH_HINT:
      v.polygon_smooth_hint = mode;
      break;
    case GL_FOG_HINT:
      v.fog_hint = mode;
      // Per fragment unless the program asks for speed, as Mesa does.
      v.rs.fog.per_fragment = mode != GL_FASTEST;
      break;
    default:
      s.set_error(GL_INVALID_ENUM);
      break;
  }
}

void Context::Finish() {
  if (!state_->refuse_inside_begin_end()) state_->renderer.flush();
}
void Context::Flush() {
  if (!state_->refuse_inside_begin_end()) state_->renderer.flush();
}

// ---- Capabilities -------------------------------------------------------------------

// The boolean behind a capability, or null for an unknown one.
bool* capability_flag(Context::State& s, GLenum cap) {
  Server& v = s.server;
  render3d::RenderState& rs = v.rs;
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + render3d::kMaxLights) {
    return &rs.light.lights[cap - GL_LIGHT0].enabled;
  }
  if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + 6) {
    return &v.clip_enabled[cap - GL_CLIP_PLANE0];
  }
  if (bool* map = eval_capability_flag(v, cap)) return map;
  switch (cap) {
    case GL_LIGHTING:
      return &rs.lighting;
    case GL_COLOR_MATERIAL:
      return &rs.light.color_material;
    case GL_NORMALIZE:
      return &rs.normalize;
    case GL_RESCALE_NORMAL:
      return &rs.rescale_normal;
    case GL_DEPTH_TEST:
      return &rs.depth_test;
    case GL_CULL_FACE:
      return &rs.cull;
    case GL_BLEND:
      return &rs.blend.enabled;
    case GL_ALPHA_TEST:
      return &rs.alpha_test;
    case GL_COLOR_LOGIC_OP:
      return &rs.logic_op_enabled;
    case GL_INDEX_LOGIC_OP:
      return &v.index_logic_op;
    case GL_FOG:
      return &rs.fog.enabled;
    case GL_SCISSOR_TEST:
      return &rs.scissor.enabled;
    case GL_POLYGON_OFFSET_FILL:
      return &rs.polygon_offset.fill;
    case GL_POLYGON_OFFSET_LINE:
      return &rs.polygon_offset.line;
    case GL_POLYGON_OFFSET_POINT:
      return &rs.polygon_offset.point;
    case GL_POLYGON_STIPPLE:
      return &rs.polygon_stipple_enabled;
    case GL_LINE_STIPPLE:
      return &rs.line_stipple_enabled;
    case GL_POINT_SMOOTH:
      return &rs.point_smooth;
    case GL_LINE_SMOOTH:
      return &rs.line_smooth;
    case GL_POLYGON_SMOOTH:
      return &rs.polygon_smooth;
    case GL_DITHER:
      return &v.dither;
    case GL_TEXTURE_1D:
      return &v.texture_1d;
    case GL_TEXTURE_2D:
      return &v.texture_2d;
    case GL_AUTO_NORMAL:
      return &v.auto_normal;
    case GL_STENCIL_TEST:
      return &v.rs.stencil.enabled;
    case GL_TEXTURE_GEN_S:
      return &v.texture_gen[0];
    case GL_TEXTURE_GEN_T:
      return &v.texture_gen[1];
    case GL_TEXTURE_GEN_R:
      return &v.texture_gen[2];
    case GL_TEXTURE_GEN_Q:
      return &v.texture_gen[3];
    default:
      return nullptr;
  }
}

ClientArray* client_array_of(Context::State& s, GLenum array) {
  switch (array) {
    case GL_VERTEX_ARRAY:
      return &s.client.vertex;
    case GL_NORMAL_ARRAY:
      return &s.client.normal;
    case GL_COLOR_ARRAY:
      return &s.client.color;
    case GL_TEXTURE_COORD_ARRAY:
      return &s.client.texcoord;
    case GL_EDGE_FLAG_ARRAY:
      return &s.client.edge_flag;
    case GL_INDEX_ARRAY:
      return &s.client.index;
    default:
      return nullptr;
  }
}

namespace {

void set_capability(Context& c, Context::State& s, GLenum cap, bool on) {
  if (s.refuse_inside_begin_end()) return;
  bool* flag = capability_flag(s, cap);
  if (flag == nullptr) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  *flag = on;
  // While colour material is on, the material tracks the current colour from the moment
  // it is enabled (GL 1.5 section 2.14.3).
  if (cap == GL_COLOR_MATERIAL && on) {
    RgbaF color = s.server.rs.current_color;
    c.Color(color.r, color.g, color.b, color.a);
  }
}

}  // namespace

void Context::Enable(GLenum cap) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Enable(cap); })) return;
  set_capability(*this, s, cap, true);
}

void Context::Disable(GLenum cap) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Disable(cap); })) return;
  set_capability(*this, s, cap, false);
}

GLboolean Context::IsEnabled(GLenum cap) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return GL_FALSE;
  if (bool* flag = capability_flag(s, cap)) return *flag ? GL_TRUE : GL_FALSE;
  if (ClientArray* array = client_array_of(s, cap)) return array->enabled ? GL_TRUE : GL_FALSE;
  s.set_error(GL_INVALID_ENUM);
  return GL_FALSE;
}

void Context::EnableClientState(GLenum array) {
  State& s = *state_;
  ClientArray* a = client_array_of(s, array);
  if (a == nullptr) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  a->enabled = true;
}

void Context::DisableClientState(GLenum array) {
  State& s = *state_;
  ClientArray* a = client_array_of(s, array);
  if (a == nullptr) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  a->enabled = false;
}

// ---- Immediate mode -------------------------------------------------------------------

void Context::Begin(GLenum mode) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Begin(mode); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (!primitive_from(mode)) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  s.inside_begin_end = true;
  s.begin_mode = mode;
  s.positions.clear();
  s.normals.clear();
  s.colors.clear();
  s.texcoords.clear();
  s.edge_flags.clear();
  s.material_per_vertex = false;
  s.vertex_front.clear();
  s.vertex_back.clear();
  s.begin_front = s.server.rs.light.front;
  s.begin_back = s.server.rs.light.back;
}

void Context::End() {
  State& s = *state_;
  if (record(s, [](Context& c) { c.End(); })) return;
  if (!s.inside_begin_end) {
    s.set_error(GL_INVALID_OPERATION);
    return;
  }
  s.inside_begin_end = false;
  const std::size_t n = s.positions.size() / 4;
  if (n == 0) return;
  render3d::VertexArrays arrays;
  arrays.count = n;
  arrays.positions = {s.positions.data(), 4, 0};
  arrays.normals = {s.normals.data(), 3, 0};
  arrays.colors = {s.colors.data(), 4, 0};
  arrays.texcoords = {s.texcoords.data(), 4, 0};
  // Edge flags matter only when one is false; without them the pipeline keeps its plain path.
  if (std::find(s.edge_flags.begin(), s.edge_flags.end(), 0) != s.edge_flags.end()) {
    arrays.edge_flags = s.edge_flags.data();
  }
  render3d::DrawCall call;
  call.mode = *primitive_from(s.begin_mode);
  call.first = 0;
  call.count = n;
  if (s.material_per_vertex && s.server.rs.lighting) {
    light_immediate_vertices(s);
    s.server.rs.lighting = false;
    draw_arrays(s, arrays, call);
    s.server.rs.lighting = true;
    return;
  }
  draw_arrays(s, arrays, call);
}

void Context::Vertex(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Vertex(x, y, z, w); })) return;
  // Outside glBegin/glEnd a vertex does nothing (GL leaves it undefined).
  if (!s.inside_begin_end) return;
  const render3d::RenderState& rs = s.server.rs;
  const float position[4] = {x, y, z, w};
  append_vertex(s, position, rs.current_normal, rs.current_color, rs.current_texcoord);
}

void append_vertex(Context::State& s, const float position[4], const Vec3d& normal,
                   const RgbaF& color, const render3d::Vec4& texcoord) {
  const render3d::RenderState& rs = s.server.rs;
  s.positions.insert(s.positions.end(), {position[0], position[1], position[2], position[3]});
  s.normals.insert(s.normals.end(), {float(normal.x), float(normal.y), float(normal.z)});
  s.colors.insert(s.colors.end(), {color.r, color.g, color.b, color.a});
  s.texcoords.insert(s.texcoords.end(),
                     {float(texcoord.x), float(texcoord.y), float(texcoord.z), float(texcoord.w)});
  s.edge_flags.push_back(s.server.edge_flag ? 1 : 0);
  if (s.material_per_vertex) {
    s.vertex_front.push_back(rs.light.front);
    s.vertex_back.push_back(rs.light.back);
  }
}

void Context::Normal(GLfloat x, GLfloat y, GLfloat z) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Normal(x, y, z); })) return;
  s.server.rs.current_normal = {x, y, z};
}

void Context::Color(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Color(r, g, b, a); })) return;
  // The current colour is clamped to [0, 1] when it is used, not when it is set; the
  // pipeline clamps, and glGet returns the value given.
  render3d::RenderState& rs = s.server.rs;
  rs.current_color = {r, g, b, a};
  if (!rs.light.color_material) return;
  const RgbaF color{r, g, b, a};
  auto track = [&](render3d::Material& m) {
    switch (s.server.color_material_mode) {
      case GL_AMBIENT:
        m.ambient = color;
        break;
      case GL_DIFFUSE:
        m.diffuse = color;
        break;
      case GL_SPECULAR:
        m.specular = color;
        break;
      case GL_EMISSION:
        m.emission = color;
        break;
      default:
        m.ambient = color;
        m.diffuse = color;
        break;
    }
  };
  if (s.server.color_material_face != GL_BACK) track(rs.light.front);
  if (s.server.color_material_face != GL_FRONT) track(rs.light.back);
}

void Context::TexCoord(GLfloat s_coord, GLfloat t, GLfloat r, GLfloat q) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.TexCoord(s_coord, t, r, q); })) return;
  s.server.rs.current_texcoord = {s_coord, t, r, q};
}

void Context::EdgeFlag(GLboolean flag) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.EdgeFlag(flag); })) return;
  s.server.edge_flag = flag != GL_FALSE;
}

void Context::Rect(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Rect(x1, y1, x2, y2); })) return;
  if (s.refuse_inside_begin_end()) return;
  // GL 1.5 section 2.9: exactly this polygon.
  Begin(GL_POLYGON);
  Vertex(x1, y1, 0, 1);
  Vertex(x2, y1, 0, 1);
  Vertex(x2, y2, 0, 1);
  Vertex(x1, y2, 0, 1);
  End();
}

// ---- Matrices -------------------------------------------------------------------------

void Context::MatrixMode(GLenum mode) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.MatrixMode(mode); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  s.server.matrix_mode = mode;
}

void Context::LoadIdentity() {
  State& s = *state_;
  if (record(s, [](Context& c) { c.LoadIdentity(); })) return;
  if (s.refuse_inside_begin_end()) return;
  s.current_stack().load_identity();
}

void Context::LoadMatrix(const GLdouble* m) {
  State& s = *state_;
  std::array<double, 16> e{};
  for (int i = 0; i < 16; ++i)
    e[std::size_t(i)] = m[i];
  if (record(s, [=](Context& c) { c.LoadMatrix(e.data()); })) return;
  if (s.refuse_inside_begin_end()) return;
  s.current_stack().load(render3d::from_column_major(e));
}

void Context::MultMatrix(const GLdouble* m) {
  State& s = *state_;
  std::array<double, 16> e{};
  for (int i = 0; i < 16; ++i)
    e[std::size_t(i)] = m[i];
  if (record(s, [=](Context& c) { c.MultMatrix(e.data()); })) return;
  if (s.refuse_inside_begin_end()) return;
  s.current_stack().mult(render3d::from_column_major(e));
}

void Context::Translate(GLdouble x, GLdouble y, GLdouble z) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Translate(x, y, z); })) return;
  if (s.refuse_inside_begin_end()) return;
  s.current_stack().mult(render3d::gl_translate(x, y, z));
}

void Context::Rotate(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Rotate(angle, x, y, z); })) return;
  if (s.refuse_inside_begin_end()) return;
  // A zero axis leaves GL's result undefined; the matrix is left unchanged.
  if (auto r = render3d::gl_rotate(angle, x, y, z)) s.current_stack().mult(*r);
}

void Context::Scale(GLdouble x, GLdouble y, GLdouble z) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Scale(x, y, z); })) return;
  if (s.refuse_inside_begin_end()) return;
  s.current_stack().mult(render3d::gl_scale(x, y, z));
}

void Context::Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Frustum(l, r, b, t, n, f); })) return;
  if (s.refuse_inside_begin_end()) return;
  auto m = render3d::gl_frustum(l, r, b, t, n, f);
  if (!m) {
    s.set_error(GL_INVALID_VALUE);
    return;
  }
  s.current_stack().mult(*m);
}

void Context::Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Ortho(l, r, b, t, n, f); })) return;
  if (s.refuse_inside_begin_end()) return;
  auto m = render3d::gl_ortho(l, r, b, t, n, f);
  if (!m) {
    s.set_error(GL_INVALID_VALUE);
    return;
  }
  s.current_stack().mult(*m);
}

void Context::PushMatrix() {
  State& s = *state_;
  if (record(s, [](Context& c) { c.PushMatrix(); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (!s.current_stack().push()) s.set_error(GL_STACK_OVERFLOW);
}

void Context::PopMatrix() {
  State& s = *state_;
  if (record(s, [](Context& c) { c.PopMatrix(); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (!s.current_stack().pop()) s.set_error(GL_STACK_UNDERFLOW);
}

void Context::Viewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Viewport(x, y, width, height); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (width < 0 || height < 0) {
    s.set_error(GL_INVALID_VALUE);
    return;
  }
  // Clamped to the implementation's maximum viewport, as GL does.
  width = std::min(width, GLsizei(kMaxImageSide));
  height = std::min(height, GLsizei(kMaxImageSide));
  s.server.viewport = {x, y, width, height};
  s.server.rs.viewport = {double(x), double(y), double(width), double(height)};
}

void Context::DepthRange(GLdouble near_val, GLdouble far_val) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.DepthRange(near_val, far_val); })) return;
  if (s.refuse_inside_begin_end()) return;
  s.server.rs.depth_range = {std::clamp(near_val, 0.0, 1.0), std::clamp(far_val, 0.0, 1.0)};
}

void Context::ClipPlane(GLenum plane, const GLdouble* equation) {
  State& s = *state_;
  const Vec4 eq{equation[0], equation[1], equation[2], equation[3]};
  if (record(s, [=](Context& c) {
        const double e[4] = {eq.x, eq.y, eq.z, eq.w};
        c.ClipPlane(plane, e);
      })) {
    return;
  }
  if (s.refuse_inside_begin_end()) return;
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + 6) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  render3d::RenderState scratch;
  const int index = int(plane - GL_CLIP_PLANE0);
  if (!render3d::set_clip_plane(scratch, index, eq, s.modelview.top())) {
    // A singular modelview: GL's plane is undefined; keep the equation as given.
    s.server.clip_equation[std::size_t(index)] = eq;
    return;
  }
  s.server.clip_equation[std::size_t(index)] = *scratch.clip_planes[std::size_t(index)];
}

void Context::GetClipPlane(GLenum plane, GLdouble* equation) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + 6) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  const Vec4& e = s.server.clip_equation[plane - GL_CLIP_PLANE0];
  equation[0] = e.x;
  equation[1] = e.y;
  equation[2] = e.z;
  equation[3] = e.w;
}

// ---- Clearing -------------------------------------------------------------------------

void Context::ClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.ClearColor(r, g, b, a); })) return;
  if (s.refuse_inside_begin_end()) return;
  auto c01 = [](float v) { return std::clamp(v, 0.0f, 1.0f); };
  s.server.clear_color = {c01(r), c01(g), c01(b), c01(a)};
}

void Context::ClearDepth(GLdouble depth) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.ClearDepth(depth); })) return;
  if (s.refuse_inside_begin_end()) return;
  s.server.clear_depth = std::clamp(depth, 0.0, 1.0);
}

void Context::Clear(GLbitfield mask) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Clear(mask); })) return;
  if (s.refuse_inside_begin_end()) return;
  constexpr GLbitfield kKnown =
      GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
  if ((mask & ~kKnown) != 0) {
    s.set_error(GL_INVALID_VALUE);
    return;
  }
  if (mask & GL_ACCUM_BUFFER_BIT) {
    s.renderer.flush();  // in order with the queued draws and clears
    clear_accum_buffer(s);
  }
  render3d::ClearRequest request;
  request.color = (mask & GL_COLOR_BUFFER_BIT) != 0;
  request.depth = (mask & GL_DEPTH_BUFFER_BIT) != 0;
  request.stencil = (mask & GL_STENCIL_BUFFER_BIT) != 0;
  request.color_value = s.server.clear_color;
  request.depth_value = s.server.clear_depth;
  request.stencil_value = std::uint8_t(s.server.clear_stencil & 0xFF);
  // Selection and feedback modes write nothing to the framebuffer, clears included.
  if ((request.color || request.depth || request.stencil) && rendering(s)) {
    s.renderer.clear(s.framebuffer, s.server.rs, request);
  }
}

void Context::DrawBuffer(GLenum mode) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.DrawBuffer(mode); })) return;
  if (s.refuse_inside_begin_end()) return;
  // One colour buffer stands for every buffer a double-buffered window names.
  switch (mode) {
    case GL_NONE:
    case GL_FRONT:
    case GL_BACK:
    case GL_LEFT:
    case GL_FRONT_LEFT:
    case GL_BACK_LEFT:
    case GL_FRONT_AND_BACK:
      s.server.draw_buffer = mode;
      break;
    default:
      s.set_error(GL_INVALID_ENUM);
      break;
  }
}

void Context::ReadBuffer(GLenum mode) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.ReadBuffer(mode); })) return;
  if (s.refuse_inside_begin_end()) return;
  switch (mode) {
    case GL_FRONT:
    case GL_BACK:
    case GL_LEFT:
    case GL_FRONT_LEFT:
    case GL_BACK_LEFT:
      s.server.read_buffer = mode;
      break;
    default:
      s.set_error(GL_INVALID_ENUM);
      break;
  }
}

}  // namespace rastrum::gl
