// glGet in its four types, and the server and client attribute stacks.
#include <algorithm>
#include <cmath>
#include <limits>

#include "gl/state_p.hpp"
#include "rastrum/render3d/transform3d.hpp"

namespace rastrum::gl {

namespace {

// A queried value before conversion to the caller's type. `color` values (colours and
// normals) convert to integers by GL's linear mapping of [-1, 1], `real` ones by rounding.
struct Value {
  enum Kind { integer, real, color, boolean } kind = integer;
  int count = 0;
  std::array<double, 16> v{};
};

Value ints(std::initializer_list<double> values, Value::Kind kind = Value::integer) {
  Value r;
  r.kind = kind;
  for (double x : values)
    r.v[std::size_t(r.count++)] = x;
  return r;
}
Value reals(std::initializer_list<double> values) {
  return ints(values, Value::real);
}
Value rgba(const RgbaF& c) {
  return ints({c.r, c.g, c.b, c.a}, Value::color);
}
Value boolean(bool b) {
  return ints({b ? 1.0 : 0.0}, Value::boolean);
}
Value matrix(const Mat4& m) {
  Value r;
  r.kind = Value::real;
  r.count = 16;
  const auto e = render3d::to_column_major(m);
  std::copy(e.begin(), e.end(), r.v.begin());
  return r;
}

GLenum polygon_mode_enum(render3d::PolygonMode m) {
  switch (m) {
    case render3d::PolygonMode::point:
      return GL_POINT;
    case render3d::PolygonMode::line:
      return GL_LINE;
    default:
      return GL_FILL;
  }
}

GLenum logic_op_enum(render3d::LogicOp op) {
  return GL_CLEAR + GLenum(op);
}

std::optional<Value> query(Context::State& s, GLenum pname) {
  const Server& v = s.server;
  const render3d::RenderState& rs = v.rs;
  const ClientState& c = s.client;
  if (bool* flag = capability_flag(s, pname)) return boolean(*flag);
  if (ClientArray* array = client_array_of(s, pname)) return boolean(array->enabled);
  switch (pname) {
    case GL_CURRENT_COLOR:
      return rgba(rs.current_color);
    case GL_CURRENT_NORMAL:
      return ints({rs.current_normal.x, rs.current_normal.y, rs.current_normal.z}, Value::color);
    case GL_CURRENT_TEXTURE_COORDS:
      return reals({rs.current_texcoord.x, rs.current_texcoord.y, rs.current_texcoord.z,
                    rs.current_texcoord.w});
    case GL_CURRENT_RASTER_POSITION:
      return reals({v.raster.window.x, v.raster.window.y, v.raster.window.z, v.raster.window.w});
    case GL_CURRENT_RASTER_COLOR:
      return rgba(v.raster.color);
    case GL_CURRENT_RASTER_DISTANCE:
      return reals({v.raster.distance});
    case GL_CURRENT_RASTER_POSITION_VALID:
      return boolean(v.raster.valid);
    case GL_CURRENT_RASTER_TEXTURE_COORDS:
      return reals(
          {v.raster.texcoord.x, v.raster.texcoord.y, v.raster.texcoord.z, v.raster.texcoord.w});
    case GL_EDGE_FLAG:
      return boolean(v.edge_flag);
    case GL_MODELVIEW_MATRIX:
      return matrix(s.modelview.top());
    case GL_PROJECTION_MATRIX:
      return matrix(s.projection.top());
    case GL_TEXTURE_MATRIX:
      return matrix(s.texture.top());
    case GL_MATRIX_MODE:
      return ints({double(v.matrix_mode)});
    case GL_MODELVIEW_STACK_DEPTH:
      return ints({double(s.modelview.depth())});
    case GL_PROJECTION_STACK_DEPTH:
      return ints({double(s.projection.depth())});
    case GL_TEXTURE_STACK_DEPTH:
      return ints({double(s.texture.depth())});
    case GL_TEXTURE_BINDING_1D:
      return ints({double(v.textures.bound_1d)});
    case GL_TEXTURE_BINDING_2D:
      return ints({double(v.textures.bound_2d)});
    case GL_MAX_TEXTURE_SIZE:
      return ints({double(kMaxTextureSize)});
    case GL_MAX_MODELVIEW_STACK_DEPTH:
      return ints({double(kModelviewStackDepth)});
    case GL_MAX_PROJECTION_STACK_DEPTH:
      return ints({double(kProjectionStackDepth)});
    case GL_MAX_TEXTURE_STACK_DEPTH:
      return ints({double(kTextureStackDepth)});
    case GL_VIEWPORT:
      return ints({double(v.viewport[0]), double(v.viewport[1]), double(v.viewport[2]),
                   double(v.viewport[3])});
    case GL_MAX_VIEWPORT_DIMS:
      return ints({double(kMaxImageSide), double(kMaxImageSide)});
    case GL_DEPTH_RANGE:
      return reals({rs.depth_range.near_value, rs.depth_range.far_value});
    case GL_SHADE_MODEL:
      return ints({double(rs.shade_model == render3d::ShadeModel::flat ? GL_FLAT : GL_SMOOTH)});
    case GL_LIGHT_MODEL_AMBIENT:
      return rgba(rs.light.model.ambient);
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
      return boolean(rs.light.model.local_viewer);
    case GL_LIGHT_MODEL_TWO_SIDE:
      return boolean(rs.light.model.two_side);
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      return ints({double(rs.light.model.separate_specular ? GL_SEPARATE_SPECULAR_COLOR
                                                           : GL_SINGLE_COLOR)});
    case GL_COLOR_MATERIAL_FACE:
      return ints({double(v.color_material_face)});
    case GL_COLOR_MATERIAL_PARAMETER:
      return ints({double(v.color_material_mode)});
    case GL_MAX_LIGHTS:
      return ints({double(render3d::kMaxLights)});
    case GL_MAX_CLIP_PLANES:
      return ints({6});
    case GL_FRONT_FACE:
      return ints({double(rs.front_face == render3d::FrontFace::ccw ? GL_CCW : GL_CW)});
    case GL_CULL_FACE_MODE:
      return ints({double(v.cull_face_mode)});
    case GL_POLYGON_MODE:
      return ints({double(polygon_mode_enum(rs.polygon_mode_front)),
                   double(polygon_mode_enum(rs.polygon_mode_back))});
    case GL_POLYGON_OFFSET_FACTOR:
      return reals({rs.polygon_offset.factor});
    case GL_POLYGON_OFFSET_UNITS:
      return reals({rs.polygon_offset.units});
    case GL_LINE_STIPPLE_PATTERN:
      return ints({double(rs.line_stipple_pattern)});
    case GL_LINE_STIPPLE_REPEAT:
      return ints({double(rs.line_stipple_factor)});
    case GL_LINE_WIDTH:
      return reals({rs.line_width});
    case GL_LINE_WIDTH_RANGE:
    case GL_ALIASED_LINE_WIDTH_RANGE:
      return reals({1, kMaxLineWidth});
    case GL_LINE_WIDTH_GRANULARITY:
      return reals({1.0 / 8});
    case GL_POINT_SIZE:
      return reals({rs.point_size});
    case GL_POINT_SIZE_RANGE:
    case GL_ALIASED_POINT_SIZE_RANGE:
      return reals({1, kMaxPointSize});
    case GL_POINT_SIZE_GRANULARITY:
      return reals({1.0 / 8});
    case GL_DEPTH_FUNC:
      return ints({double(compare_func_to(rs.depth_func))});
    case GL_DEPTH_WRITEMASK:
      return boolean(rs.depth_mask);
    case GL_DEPTH_CLEAR_VALUE:
      return reals({v.clear_depth});
    case GL_COLOR_CLEAR_VALUE:
      return rgba(v.clear_color);
    case GL_ACCUM_CLEAR_VALUE:
      return ints({v.clear_accum[0], v.clear_accum[1], v.clear_accum[2], v.clear_accum[3]},
                  Value::color);
    case GL_COLOR_WRITEMASK:
      return ints({double(rs.color_mask[0]), double(rs.color_mask[1]), double(rs.color_mask[2]),
                   double(rs.color_mask[3])},
                  Value::boolean);
    case GL_ALPHA_TEST_FUNC:
      return ints({double(compare_func_to(rs.alpha_func))});
    case GL_ALPHA_TEST_REF:
      return ints({rs.alpha_ref}, Value::color);
    case GL_BLEND_SRC:
    case GL_BLEND_SRC_RGB:
      return ints({double(v.blend_src_rgb)});
    case GL_BLEND_DST:
    case GL_BLEND_DST_RGB:
      return ints({double(v.blend_dst_rgb)});
    case GL_BLEND_SRC_ALPHA:
      return ints({double(v.blend_src_alpha)});
    case GL_BLEND_DST_ALPHA:
      return ints({double(v.blend_dst_alpha)});
    case GL_BLEND_EQUATION:
      return ints({double(v.blend_equation)});
    case GL_BLEND_COLOR:
      return rgba(rs.blend.color);
    case GL_LOGIC_OP_MODE:
      return ints({double(logic_op_enum(rs.logic_op))});
    case GL_SCISSOR_BOX:
      return ints({double(rs.scissor.x), double(rs.scissor.y), double(rs.scissor.width),
                   double(rs.scissor.height)});
    case GL_FOG_MODE:
      return ints({double(v.fog_mode)});
    case GL_FOG_DENSITY:
      return reals({rs.fog.density});
    case GL_FOG_START:
      return reals({rs.fog.start});
    case GL_FOG_END:
      return reals({rs.fog.end});
    case GL_FOG_COLOR:
      return rgba(rs.fog.color);
    case GL_FOG_INDEX:
      return reals({0});
    case GL_PERSPECTIVE_CORRECTION_HINT:
      return ints({double(v.perspective_hint)});
    case GL_POINT_SMOOTH_HINT:
      return ints({double(v.point_smooth_hint)});
    case GL_LINE_SMOOTH_HINT:
      return ints({double(v.line_smooth_hint)});
    case GL_POLYGON_SMOOTH_HINT:
      return ints({double(v.polygon_smooth_hint)});
    case GL_FOG_HINT:
      return ints({double(v.fog_hint)});
    case GL_LIST_BASE:
      return ints({double(v.list_base)});
    case GL_LIST_INDEX:
      return ints({double(s.compiling_list)});
    case GL_LIST_MODE:
      return ints({double(s.compiling_list != 0 ? s.list_mode : 0)});
    case GL_RENDER_MODE:
      return ints({double(s.select.render_mode)});
    case GL_NAME_STACK_DEPTH:
      return ints({double(s.select.names.size())});
    case GL_MAX_NAME_STACK_DEPTH:
      return ints({double(kMaxNameStackDepth)});
    case GL_SELECTION_BUFFER_SIZE:
      return ints({double(s.select.select_size)});
    case GL_FEEDBACK_BUFFER_SIZE:
      return ints({double(s.select.feedback_size)});
    case GL_FEEDBACK_BUFFER_TYPE:
      return ints({double(s.select.feedback_type)});
    case GL_MAX_LIST_NESTING:
      return ints({double(kMaxListNesting)});
    case GL_MAX_ATTRIB_STACK_DEPTH:
      return ints({double(kMaxAttribStackDepth)});
    case GL_ATTRIB_STACK_DEPTH:
      return ints({double(s.attrib_stack.size())});
    case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH:
      return ints({double(kMaxClientAttribStackDepth)});
    case GL_CLIENT_ATTRIB_STACK_DEPTH:
      return ints({double(s.client_attrib_stack.size())});
    // Evaluators.
    case GL_MAX_EVAL_ORDER:
      return ints({double(kMaxEvalOrder)});
    case GL_MAP1_GRID_DOMAIN:
      return reals({v.eval.grid1_u1, v.eval.grid1_u2});
    case GL_MAP1_GRID_SEGMENTS:
      return ints({double(v.eval.grid1_n)});
    case GL_MAP2_GRID_DOMAIN:
      return reals({v.eval.grid2_u1, v.eval.grid2_u2, v.eval.grid2_v1, v.eval.grid2_v2});
    case GL_MAP2_GRID_SEGMENTS:
      return ints({double(v.eval.grid2_nu), double(v.eval.grid2_nv)});
    // Pixel rectangles.
    case GL_ZOOM_X:
      return reals({v.zoom_x});
    case GL_ZOOM_Y:
      return reals({v.zoom_y});
    case GL_MAP_COLOR:
      return boolean(v.pixel.map_color);
    case GL_MAP_STENCIL:
      return boolean(v.pixel.map_stencil);
    case GL_INDEX_SHIFT:
      return ints({double(v.pixel.index_shift)});
    case GL_INDEX_OFFSET:
      return ints({double(v.pixel.index_offset)});
    case GL_RED_SCALE:
    case GL_GREEN_SCALE:
    case GL_BLUE_SCALE:
    case GL_ALPHA_SCALE:
      return reals({v.pixel.scale[pname == GL_RED_SCALE     ? 0
                                  : pname == GL_GREEN_SCALE ? 1
                                  : pname == GL_BLUE_SCALE  ? 2
                                                            : 3]});
    case GL_RED_BIAS:
    case GL_GREEN_BIAS:
    case GL_BLUE_BIAS:
    case GL_ALPHA_BIAS:
      return reals({v.pixel.bias[pname == GL_RED_BIAS     ? 0
                                 : pname == GL_GREEN_BIAS ? 1
                                 : pname == GL_BLUE_BIAS  ? 2
                                                          : 3]});
    case GL_DEPTH_SCALE:
      return reals({v.pixel.depth_scale});
    case GL_DEPTH_BIAS:
      return reals({v.pixel.depth_bias});
    case GL_MAX_PIXEL_MAP_TABLE:
      return ints({double(kMaxPixelMapTable)});
    case GL_PIXEL_MAP_I_TO_I_SIZE:
    case GL_PIXEL_MAP_S_TO_S_SIZE:
    case GL_PIXEL_MAP_I_TO_R_SIZE:
    case GL_PIXEL_MAP_I_TO_G_SIZE:
    case GL_PIXEL_MAP_I_TO_B_SIZE:
    case GL_PIXEL_MAP_I_TO_A_SIZE:
    case GL_PIXEL_MAP_R_TO_R_SIZE:
    case GL_PIXEL_MAP_G_TO_G_SIZE:
    case GL_PIXEL_MAP_B_TO_B_SIZE:
    case GL_PIXEL_MAP_A_TO_A_SIZE:
      return ints({double(v.pixel.maps[pname - GL_PIXEL_MAP_I_TO_I_SIZE].size())});
    case GL_RED_BITS:
    case GL_GREEN_BITS:
    case GL_BLUE_BITS:
    case GL_ALPHA_BITS:
      return ints({8});
    case GL_DEPTH_BITS:
      return ints({double(render3d::Framebuffer::kDepthBits)});
    case GL_STENCIL_BITS:
      return ints({double(render3d::Framebuffer::kStencilBits)});
    case GL_STENCIL_FUNC:
      return ints({double(compare_func_to(rs.stencil.func))});
    case GL_STENCIL_REF:
      return ints({double(rs.stencil.ref)});
    case GL_STENCIL_VALUE_MASK:
      return ints({double(v.stencil_value_mask)});
    case GL_STENCIL_WRITEMASK:
      return ints({double(v.stencil_write_mask)});
    case GL_STENCIL_FAIL:
      return ints({double(stencil_op_to(rs.stencil.fail))});
    case GL_STENCIL_PASS_DEPTH_FAIL:
      return ints({double(stencil_op_to(rs.stencil.depth_fail))});
    case GL_STENCIL_PASS_DEPTH_PASS:
      return ints({double(stencil_op_to(rs.stencil.depth_pass))});
    case GL_STENCIL_CLEAR_VALUE:
      return ints({double(v.clear_stencil)});
    case GL_INDEX_BITS:
      return ints({0});
    case GL_ACCUM_RED_BITS:
    case GL_ACCUM_GREEN_BITS:
    case GL_ACCUM_BLUE_BITS:
    case GL_ACCUM_ALPHA_BITS:
      return ints({16});
    case GL_AUX_BUFFERS:
      return ints({0});
    case GL_SUBPIXEL_BITS:
      return ints({8});
    case GL_RGBA_MODE:
      return boolean(true);
    case GL_INDEX_MODE:
    case GL_STEREO:
      return boolean(false);
    case GL_DOUBLEBUFFER:
      return boolean(true);
    case GL_DRAW_BUFFER:
      return ints({double(v.draw_buffer)});
    case GL_READ_BUFFER:
      return ints({double(v.read_buffer)});
    case GL_VERTEX_ARRAY_SIZE:
      return ints({double(c.vertex.size)});
    case GL_VERTEX_ARRAY_TYPE:
      return ints({double(c.vertex.type)});
    case GL_VERTEX_ARRAY_STRIDE:
      return ints({double(c.vertex.stride)});
    case GL_NORMAL_ARRAY_TYPE:
      return ints({double(c.normal.type)});
    case GL_NORMAL_ARRAY_STRIDE:
      return ints({double(c.normal.stride)});
    case GL_COLOR_ARRAY_SIZE:
      return ints({double(c.color.size)});
    case GL_COLOR_ARRAY_TYPE:
      return ints({double(c.color.type)});
    case GL_COLOR_ARRAY_STRIDE:
      return ints({double(c.color.stride)});
    case GL_TEXTURE_COORD_ARRAY_SIZE:
      return ints({double(c.texcoord.size)});
    case GL_TEXTURE_COORD_ARRAY_TYPE:
      return ints({double(c.texcoord.type)});
    case GL_TEXTURE_COORD_ARRAY_STRIDE:
      return ints({double(c.texcoord.stride)});
    case GL_EDGE_FLAG_ARRAY_STRIDE:
      return ints({double(c.edge_flag.stride)});
    case GL_INDEX_ARRAY_TYPE:
      return ints({double(c.index.type)});
    case GL_INDEX_ARRAY_STRIDE:
      return ints({double(c.index.stride)});
    case GL_UNPACK_SWAP_BYTES:
      return boolean(c.unpack.swap_bytes);
    case GL_UNPACK_LSB_FIRST:
      return boolean(c.unpack.lsb_first);
    case GL_UNPACK_ROW_LENGTH:
      return ints({double(c.unpack.row_length)});
    case GL_UNPACK_SKIP_ROWS:
      return ints({double(c.unpack.skip_rows)});
    case GL_UNPACK_SKIP_PIXELS:
      return ints({double(c.unpack.skip_pixels)});
    case GL_UNPACK_ALIGNMENT:
      return ints({double(c.unpack.alignment)});
    case GL_PACK_SWAP_BYTES:
      return boolean(c.pack.swap_bytes);
    case GL_PACK_LSB_FIRST:
      return boolean(c.pack.lsb_first);
    case GL_PACK_ROW_LENGTH:
      return ints({double(c.pack.row_length)});
    case GL_PACK_SKIP_ROWS:
      return ints({double(c.pack.skip_rows)});
    case GL_PACK_SKIP_PIXELS:
      return ints({double(c.pack.skip_pixels)});
    case GL_PACK_ALIGNMENT:
      return ints({double(c.pack.alignment)});
    default:
      return std::nullopt;
  }
}

GLint color_to_int(double c) {
  // GL's linear mapping: 1.0 to the largest integer, -1.0 to the most negative.
  const double mapped = std::floor((4294967295.0 * c - 1.0) / 2.0 + 0.5);
  return GLint(std::clamp(mapped, double(std::numeric_limits<GLint>::min()),
                          double(std::numeric_limits<GLint>::max())));
}

}  // namespace

void Context::GetBooleanv(GLenum pname, GLboolean* params) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  const auto value = query(s, pname);
  if (!value) return s.set_error(GL_INVALID_ENUM);
  for (int i = 0; i < value->count; ++i) {
    params[i] = value->v[std::size_t(i)] != 0 ? GL_TRUE : GL_FALSE;
  }
}

void Context::GetIntegerv(GLenum pname, GLint* params) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  const auto value = query(s, pname);
  if (!value) return s.set_error(GL_INVALID_ENUM);
  for (int i = 0; i < value->count; ++i) {
    const double x = value->v[std::size_t(i)];
    if (value->kind == Value::color) {
      params[i] = color_to_int(x);
    } else {
      const double r = std::floor(x + 0.5);
      params[i] = GLint(std::clamp(r, double(std::numeric_limits<GLint>::min()),
                                   double(std::numeric_limits<GLint>::max())));
    }
  }
}

void Context::GetFloatv(GLenum pname, GLfloat* params) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  const auto value = query(s, pname);
  if (!value) return s.set_error(GL_INVALID_ENUM);
  for (int i = 0; i < value->count; ++i)
    params[i] = GLfloat(value->v[std::size_t(i)]);
}

void Context::GetDoublev(GLenum pname, GLdouble* params) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  const auto value = query(s, pname);
  if (!value) return s.set_error(GL_INVALID_ENUM);
  for (int i = 0; i < value->count; ++i)
    params[i] = value->v[std::size_t(i)];
}

void Context::GetPointerv(GLenum pname, void** params) {
  State& s = *state_;
  const ClientState& c = s.client;
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER:
      *params = const_cast<void*>(c.vertex.pointer);
      break;
    case GL_NORMAL_ARRAY_POINTER:
      *params = const_cast<void*>(c.normal.pointer);
      break;
    case GL_COLOR_ARRAY_POINTER:
      *params = const_cast<void*>(c.color.pointer);
      break;
    case GL_TEXTURE_COORD_ARRAY_POINTER:
      *params = const_cast<void*>(c.texcoord.pointer);
      break;
    case GL_EDGE_FLAG_ARRAY_POINTER:
      *params = const_cast<void*>(c.edge_flag.pointer);
      break;
    case GL_INDEX_ARRAY_POINTER:
      *params = const_cast<void*>(c.index.pointer);
      break;
    case GL_SELECTION_BUFFER_POINTER:
      *params = s.select.select_buffer;
      break;
    case GL_FEEDBACK_BUFFER_POINTER:
      *params = s.select.feedback_buffer;
      break;
    default:
      s.set_error(GL_INVALID_ENUM);
      break;
  }
}

// ---- Attribute stacks -------------------------------------------------------------------

void Context::PushAttrib(GLbitfield mask) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.PushAttrib(mask); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (s.attrib_stack.size() >= std::size_t(kMaxAttribStackDepth)) {
    return s.set_error(GL_STACK_OVERFLOW);
  }
  s.attrib_stack.push_back({mask, std::make_unique<Server>(s.server)});
  if (mask & GL_TEXTURE_BIT) {
    TextureBindings& t = s.attrib_stack.back().saved->textures;
    t.pushed_parameters[0] = texture_parameters(bound_texture(s, GL_TEXTURE_1D));
    t.pushed_parameters[1] = texture_parameters(bound_texture(s, GL_TEXTURE_2D));
  }
}

namespace {

// Copies the groups named by `mask` from `from` (the saved state) into `to`.
void restore_groups(GLbitfield mask, const Server& from, Server& to) {
  render3d::RenderState& t = to.rs;
  const render3d::RenderState& f = from.rs;
  if (mask & GL_CURRENT_BIT) {
    t.current_color = f.current_color;
    t.current_normal = f.current_normal;
    t.current_texcoord = f.current_texcoord;
    to.raster = from.raster;
    to.edge_flag = from.edge_flag;
  }
  if (mask & GL_POINT_BIT) {
    t.point_size = f.point_size;
    t.point_smooth = f.point_smooth;
    to.point_smooth_hint = from.point_smooth_hint;
  }
  if (mask & GL_LINE_BIT) {
    t.line_width = f.line_width;
    t.line_smooth = f.line_smooth;
    t.line_stipple_enabled = f.line_stipple_enabled;
    t.line_stipple_factor = f.line_stipple_factor;
    t.line_stipple_pattern = f.line_stipple_pattern;
  }
  if (mask & GL_POLYGON_BIT) {
    t.cull = f.cull;
    t.cull_faces = f.cull_faces;
    to.cull_face_mode = from.cull_face_mode;
    t.front_face = f.front_face;
    t.polygon_mode_front = f.polygon_mode_front;
    t.polygon_mode_back = f.polygon_mode_back;
    t.polygon_smooth = f.polygon_smooth;
    t.polygon_stipple_enabled = f.polygon_stipple_enabled;
    t.polygon_offset = f.polygon_offset;
  }
  if (mask & GL_POLYGON_STIPPLE_BIT) t.polygon_stipple = f.polygon_stipple;
  if (mask & GL_PIXEL_MODE_BIT) {
    to.read_buffer = from.read_buffer;
    // Everything of glPixelTransfer and glPixelZoom; the maps belong to no group.
    auto maps = std::move(to.pixel.maps);
    to.pixel = from.pixel;
    to.pixel.maps = std::move(maps);
    to.zoom_x = from.zoom_x;
    to.zoom_y = from.zoom_y;
  }
  if (mask & GL_LIGHTING_BIT) {
    t.lighting = f.lighting;
    t.light = f.light;
    t.shade_model = f.shade_model;
    to.color_material_face = from.color_material_face;
    to.color_material_mode = from.color_material_mode;
  }
  if (mask & GL_FOG_BIT) {
    t.fog = f.fog;
    to.fog_mode = from.fog_mode;
    to.fog_hint = from.fog_hint;
  }
  if (mask & GL_DEPTH_BUFFER_BIT) {
    t.depth_test = f.depth_test;
    t.depth_func = f.depth_func;
    t.depth_mask = f.depth_mask;
    to.clear_depth = from.clear_depth;
  }
  if (mask & GL_ACCUM_BUFFER_BIT) {
    std::copy(std::begin(from.clear_accum), std::end(from.clear_accum), to.clear_accum);
  }
  if (mask & GL_STENCIL_BUFFER_BIT) {
    t.stencil = f.stencil;
    to.stencil_value_mask = from.stencil_value_mask;
    to.stencil_write_mask = from.stencil_write_mask;
    to.clear_stencil = from.clear_stencil;
  }
  if (mask & GL_VIEWPORT_BIT) {
    to.viewport = from.viewport;
    t.viewport = f.viewport;
    t.depth_range = f.depth_range;
  }
  if (mask & GL_TRANSFORM_BIT) {
    to.matrix_mode = from.matrix_mode;
    to.clip_equation = from.clip_equation;
    to.clip_enabled = from.clip_enabled;
    t.normalize = f.normalize;
    t.rescale_normal = f.rescale_normal;
  }
  if (mask & GL_ENABLE_BIT) {
    t.alpha_test = f.alpha_test;
    to.auto_normal = from.auto_normal;
    t.blend.enabled = f.blend.enabled;
    to.clip_enabled = from.clip_enabled;
    t.light.color_material = f.light.color_material;
    t.cull = f.cull;
    t.depth_test = f.depth_test;
    to.dither = from.dither;
    t.fog.enabled = f.fog.enabled;
    for (int i = 0; i < render3d::kMaxLights; ++i) {
      t.light.lights[std::size_t(i)].enabled = f.light.lights[std::size_t(i)].enabled;
    }
    t.lighting = f.lighting;
    t.line_smooth = f.line_smooth;
    t.line_stipple_enabled = f.line_stipple_enabled;
    t.logic_op_enabled = f.logic_op_enabled;
    to.index_logic_op = from.index_logic_op;
    t.normalize = f.normalize;
    t.rescale_normal = f.rescale_normal;
    t.point_smooth = f.point_smooth;
    t.polygon_offset.fill = f.polygon_offset.fill;
    t.polygon_offset.line = f.polygon_offset.line;
    t.polygon_offset.point = f.polygon_offset.point;
    t.polygon_smooth = f.polygon_smooth;
    t.polygon_stipple_enabled = f.polygon_stipple_enabled;
    t.scissor.enabled = f.scissor.enabled;
    t.stencil.enabled = f.stencil.enabled;
    to.texture_1d = from.texture_1d;
    to.texture_2d = from.texture_2d;
    to.texture_gen = from.texture_gen;
    to.eval.map1_enabled = from.eval.map1_enabled;
    to.eval.map2_enabled = from.eval.map2_enabled;
  }
  if (mask & GL_EVAL_BIT) {
    to.eval = from.eval;
    to.auto_normal = from.auto_normal;
  }
  if (mask & GL_COLOR_BUFFER_BIT) {
    t.alpha_test = f.alpha_test;
    t.alpha_func = f.alpha_func;
    t.alpha_ref = f.alpha_ref;
    t.blend = f.blend;
    to.blend_src_rgb = from.blend_src_rgb;
    to.blend_dst_rgb = from.blend_dst_rgb;
    to.blend_src_alpha = from.blend_src_alpha;
    to.blend_dst_alpha = from.blend_dst_alpha;
    to.blend_equation = from.blend_equation;
    to.dither = from.dither;
    to.draw_buffer = from.draw_buffer;
    t.logic_op_enabled = f.logic_op_enabled;
    to.index_logic_op = from.index_logic_op;
    t.logic_op = f.logic_op;
    t.color_mask = f.color_mask;
    to.clear_color = from.clear_color;
  }
  if (mask & GL_HINT_BIT) {
    to.perspective_hint = from.perspective_hint;
    to.point_smooth_hint = from.point_smooth_hint;
    to.line_smooth_hint = from.line_smooth_hint;
    to.polygon_smooth_hint = from.polygon_smooth_hint;
    to.fog_hint = from.fog_hint;
    t.fog.per_fragment = f.fog.per_fragment;
  }
  if (mask & GL_LIST_BIT) to.list_base = from.list_base;
  if (mask & GL_TEXTURE_BIT) {
    to.texture_1d = from.texture_1d;
    to.texture_2d = from.texture_2d;
    to.texture_gen = from.texture_gen;
    to.textures = from.textures;
    t.texture.env_mode = f.texture.env_mode;
    t.texture.env_color = f.texture.env_color;
    t.texture.texgen = f.texture.texgen;
  }
  if (mask & GL_SCISSOR_BIT) t.scissor = f.scissor;
}

}  // namespace

void Context::PopAttrib() {
  State& s = *state_;
  if (record(s, [](Context& c) { c.PopAttrib(); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (s.attrib_stack.empty()) return s.set_error(GL_STACK_UNDERFLOW);
  AttribEntry entry = std::move(s.attrib_stack.back());
  s.attrib_stack.pop_back();
  restore_groups(entry.mask, *entry.saved, s.server);
  if (entry.mask & GL_TEXTURE_BIT) {
    // The parameters go back to the textures bound again (a deleted one is the default).
    const TextureBindings& t = entry.saved->textures;
    set_texture_parameters(bound_texture(s, GL_TEXTURE_1D), t.pushed_parameters[0]);
    set_texture_parameters(bound_texture(s, GL_TEXTURE_2D), t.pushed_parameters[1]);
  }
}

void Context::PushClientAttrib(GLbitfield mask) {
  State& s = *state_;
  if (s.client_attrib_stack.size() >= std::size_t(kMaxClientAttribStackDepth)) {
    return s.set_error(GL_STACK_OVERFLOW);
  }
  s.client_attrib_stack.push_back({mask, s.client});
}

void Context::PopClientAttrib() {
  State& s = *state_;
  if (s.client_attrib_stack.empty()) return s.set_error(GL_STACK_UNDERFLOW);
  ClientAttribEntry entry = std::move(s.client_attrib_stack.back());
  s.client_attrib_stack.pop_back();
  if (entry.mask & GL_CLIENT_PIXEL_STORE_BIT) {
    s.client.pack = entry.saved.pack;
    s.client.unpack = entry.saved.unpack;
  }
  if (entry.mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
    s.client.vertex = entry.saved.vertex;
    s.client.normal = entry.saved.normal;
    s.client.color = entry.saved.color;
    s.client.texcoord = entry.saved.texcoord;
    s.client.edge_flag = entry.saved.edge_flag;
    s.client.index = entry.saved.index;
  }
}

}  // namespace rastrum::gl
