// The state behind rastrum::gl::Context, private to the gl module.
//
// `Server` is everything glPushAttrib can save (GL's server state apart from the matrix
// stacks, display lists and the framebuffer); `ClientState` is what glPushClientAttrib
// saves. The pipeline's own RenderState lives inside Server, so most GL commands change a
// field the renderer reads directly.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "gl/eval_p.hpp"
#include "gl/pixels_p.hpp"
#include "rastrum/gl/context.hpp"
#include "rastrum/render3d/matrix_stack.hpp"
#include "rastrum/render3d/pipeline.hpp"

namespace rastrum::gl {

inline constexpr int kMaxAttribStackDepth = 16;
inline constexpr int kMaxClientAttribStackDepth = 16;
inline constexpr int kMaxListNesting = 64;
inline constexpr std::size_t kModelviewStackDepth = 32;
inline constexpr std::size_t kProjectionStackDepth = 32;
inline constexpr std::size_t kTextureStackDepth = 10;
inline constexpr double kMaxPointSize = 64;
inline constexpr double kMaxLineWidth = 64;

struct RasterPosition {
  render3d::Vec4 window{0, 0, 0, 1};  // x, y, z (0..1) in window coordinates, w = w_clip
  bool valid = true;
  RgbaF color{1, 1, 1, 1};
  double distance = 0;
  render3d::Vec4 texcoord{0, 0, 0, 1};
};

// Texturing state glPushAttrib(GL_TEXTURE_BIT) saves beside rs.texture (environment and
// texture generation): the bound texture names.
// A texture object's parameters (not its images), which glPushAttrib(GL_TEXTURE_BIT)
// saves for the textures bound when it is called.
struct TextureParameters {
  GLenum min_filter = GL_NEAREST_MIPMAP_LINEAR, mag_filter = GL_LINEAR;
  GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT;
  RgbaF border_color{0, 0, 0, 0};
  GLfloat priority = 1;
  float min_lod = -1000, max_lod = 1000;
  int base_level = 0, max_level = 1000;
};

struct TextureBindings {
  GLuint bound_1d = 0, bound_2d = 0;
  // Filled by glPushAttrib(GL_TEXTURE_BIT): the parameters of the two bound textures.
  std::array<TextureParameters, 2> pushed_parameters{};
  std::array<GLenum, 4> gen_mode{GL_EYE_LINEAR, GL_EYE_LINEAR, GL_EYE_LINEAR, GL_EYE_LINEAR};
  GLenum env_mode = GL_MODULATE;
};

struct Server {
  render3d::RenderState rs;
  TextureBindings textures;
  // Clip planes in eye coordinates, kept when disabled (glGetClipPlane reads them).
  std::array<render3d::Vec4, 6> clip_equation{};
  std::array<bool, 6> clip_enabled{};
  std::array<GLint, 4> viewport{0, 0, 0, 0};
  RgbaF clear_color{0, 0, 0, 0};
  double clear_depth = 1;
  double clear_accum[4] = {0, 0, 0, 0};
  GLenum matrix_mode = GL_MODELVIEW;
  GLenum perspective_hint = GL_DONT_CARE, point_smooth_hint = GL_DONT_CARE,
         line_smooth_hint = GL_DONT_CARE, polygon_smooth_hint = GL_DONT_CARE,
         fog_hint = GL_DONT_CARE;
  // Capabilities that change nothing in this part of the front end but are GL state.
  bool dither = true, texture_1d = false, texture_2d = false, auto_normal = false;
  bool index_logic_op = false;
  // glStencilFunc's and glStencilMask's masks as given (the pipeline keeps their low 8 bits).
  GLuint stencil_value_mask = 0xFFFFFFFFu, stencil_write_mask = 0xFFFFFFFFu;
  GLint clear_stencil = 0;
  std::array<bool, 4> texture_gen{};
  GLuint list_base = 0;
  GLenum draw_buffer = GL_BACK, read_buffer = GL_BACK;
  bool edge_flag = true;
  RasterPosition raster;
  // glColorMaterial's enums, as given (the pipeline's fields hold the same choice).
  GLenum color_material_face = GL_FRONT_AND_BACK;
  GLenum color_material_mode = GL_AMBIENT_AND_DIFFUSE;
  GLenum cull_face_mode = GL_BACK;
  GLenum blend_src_rgb = GL_ONE, blend_dst_rgb = GL_ZERO, blend_src_alpha = GL_ONE,
         blend_dst_alpha = GL_ZERO, blend_equation = GL_FUNC_ADD;
  GLenum fog_mode = GL_EXP;
  // Evaluators: map enables and grids (GL_EVAL_BIT; AUTO_NORMAL is auto_normal above).
  EvalAttribs eval;
  // glPixelTransfer and glPixelMap (the maps belong to no attribute group), glPixelZoom.
  PixelTransfer pixel;
  double zoom_x = 1, zoom_y = 1;
};

struct ClientArray {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;
  const void* pointer = nullptr;
};

struct ClientState {
  ClientArray vertex, normal{false, 3, GL_FLOAT, 0, nullptr}, color, texcoord,
      edge_flag{false, 1, GL_UNSIGNED_BYTE, 0, nullptr}, index{false, 1, GL_FLOAT, 0, nullptr};
  PixelStoreModes pack, unpack;
};

// A texture object (GL 1.1): its images and parameters, shared with the draws that use it
// until they are rasterized (a change then copies it first), and what glTexImage was given.
inline constexpr int kMaxTextureSize = 4096;
inline constexpr int kMaxTextureLevels = 13;  // log2(kMaxTextureSize) + 1
struct TextureObject {
  GLenum target = 0;  // GL_TEXTURE_1D or GL_TEXTURE_2D once bound; 0 for a name only made
  std::shared_ptr<render3d::Texture> texture = std::make_shared<render3d::Texture>();
  std::array<GLint, kMaxTextureLevels> internal_format{};  // per level, as given
  GLfloat priority = 1;
  GLenum min_filter = GL_NEAREST_MIPMAP_LINEAR, mag_filter = GL_LINEAR;
  GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT;
};

struct AttribEntry {
  GLbitfield mask = 0;
  std::unique_ptr<Server> saved;
};
struct ClientAttribEntry {
  GLbitfield mask = 0;
  ClientState saved;
};

// ---- Selection and feedback (GL 1.3 sections 5.2 and 5.3) --------------------------------
// Not attribute state: glPushAttrib saves none of it, and glRenderMode is never compiled.
inline constexpr int kMaxNameStackDepth = 64;
struct SelectFeedback {
  GLenum render_mode = GL_RENDER;
  // Selection: the caller's buffer, the values counted so far (written while they fit),
  // the hit records and the name stack; a hit is pending from the first primitive or
  // raster position that reaches the pick volume to the next name-stack change.
  GLuint* select_buffer = nullptr;
  GLsizei select_size = 0;
  std::size_t select_count = 0;
  GLint hits = 0;
  std::vector<GLuint> names;
  bool hit = false;
  double hit_min_z = 1, hit_max_z = 0;
  // Feedback: the caller's buffer, its type and the values counted so far.
  GLfloat* feedback_buffer = nullptr;
  GLsizei feedback_size = 0;
  GLenum feedback_type = GL_2D;
  std::size_t feedback_count = 0;
};

// A compiled display-list command: it replays one GL call on the context.
using ListOp = std::function<void(Context&)>;

struct Context::State {
  render3d::Renderer renderer{1};
  render3d::Framebuffer framebuffer;
  Server server;
  ClientState client;
  GLenum error = GL_NO_ERROR;

  render3d::MatrixStack modelview{kModelviewStackDepth};
  render3d::MatrixStack projection{kProjectionStackDepth};
  render3d::MatrixStack texture{kTextureStackDepth};

  // Immediate mode: the vertices of the current glBegin/glEnd, each with its attributes.
  bool inside_begin_end = false;
  GLenum begin_mode = GL_POINTS;
  std::vector<float> positions, normals, colors, texcoords;
  std::vector<std::uint8_t> edge_flags;
  // glMaterial between glBegin and glEnd changes the material from the next vertex on:
  // then every vertex keeps the materials in force at it, and the primitive is lit here.
  bool material_per_vertex = false;
  render3d::Material begin_front, begin_back;  // the materials at glBegin
  std::vector<render3d::Material> vertex_front, vertex_back;

  // Display lists.
  std::unordered_map<GLuint, std::vector<ListOp>> lists;
  GLuint compiling_list = 0;  // 0: not compiling
  GLenum list_mode = GL_COMPILE;
  std::vector<ListOp> compiling_ops;
  int replay_depth = 0;  // > 0 while a list executes

  // Texture objects by name; name 0 is each target's default texture.
  std::unordered_map<GLuint, TextureObject> textures;
  TextureObject default_1d, default_2d;
  TextureObject proxy_1d, proxy_2d;  // sizes and formats only
  GLuint next_texture_name = 1;

  std::vector<AttribEntry> attrib_stack;
  std::vector<ClientAttribEntry> client_attrib_stack;

  // Evaluators: the maps of glMap1 and glMap2 (context_eval.cpp).
  EvalMaps eval_maps;

  // Selection and feedback (context_select.cpp).
  SelectFeedback select;
  // The accumulation buffer (context_accum.cpp): 16-bit signed components, 4 a pixel,
  // allocated at the framebuffer's size on first use and dropped by a resize.
  std::vector<std::int16_t> accum;

  explicit State(render3d::Framebuffer fb) : framebuffer(std::move(fb)) {}

  void set_error(GLenum e) {
    if (error == GL_NO_ERROR) error = e;
  }
  render3d::MatrixStack& current_stack() {
    if (server.matrix_mode == GL_PROJECTION) return projection;
    if (server.matrix_mode == GL_TEXTURE) return texture;
    return modelview;
  }
  // True (and records GL_INVALID_OPERATION) between glBegin and glEnd, where most
  // commands are errors.
  bool refuse_inside_begin_end() {
    if (!inside_begin_end) return false;
    set_error(GL_INVALID_OPERATION);
    return true;
  }
  // Whether a list-compilable call must be recorded, and whether it must also run now.
  bool recording() const { return compiling_list != 0 && replay_depth == 0; }
  bool execute_now() const { return !recording() || list_mode == GL_COMPILE_AND_EXECUTE; }
};

// Records `op` into the list being compiled. Returns true when the call must not also be
// executed (GL_COMPILE).
inline bool record(Context::State& s, ListOp op) {
  if (!s.recording()) return false;
  s.compiling_ops.push_back(std::move(op));
  return s.list_mode == GL_COMPILE;
}

// Enum conversions shared by the context's sources.
std::optional<render3d::CompareFunc> compare_func_from(GLenum e);
GLenum compare_func_to(render3d::CompareFunc f);
std::optional<render3d::Primitive> primitive_from(GLenum e);
GLenum stencil_op_to(render3d::StencilOp op);

// The flag behind a glEnable capability, or null for an unknown one.
bool* capability_flag(Context::State& s, GLenum cap);
// The client array glEnableClientState names, or null.
ClientArray* client_array_of(Context::State& s, GLenum array);

// Adds one vertex to the current glBegin/glEnd with the attributes given (glVertex passes
// the current ones, the evaluators their evaluated ones).
void append_vertex(Context::State& s, const float position[4], const Vec3d& normal,
                   const RgbaF& color, const render3d::Vec4& texcoord);

// Evaluators: the enable flag of a GL_MAP1_* or GL_MAP2_* target, or null.
bool* eval_capability_flag(Server& v, GLenum cap);

// Lights the vertices of the current glBegin/glEnd with their own materials and turns
// their colours into the lit ones (used when glMaterial was called inside).
void light_immediate_vertices(Context::State& s);

// The texture bound to GL_TEXTURE_1D or GL_TEXTURE_2D (the default one for name 0).
TextureObject& bound_texture(Context::State& s, GLenum target);
// A texture object's parameters, and setting them back (for the attribute stack).
TextureParameters texture_parameters(const TextureObject& o);
void set_texture_parameters(TextureObject& o, const TextureParameters& p);
// Sets the pipeline's texturing for a draw from the enabled target, its texture when
// complete, the texture matrix and the generation flags; `release_texturing` drops the
// draw's reference afterwards, so that a later change of the texture copies nothing.
void prepare_texturing(Context::State& s);
void release_texturing(Context::State& s);

// glClear(GL_ACCUM_BUFFER_BIT): the clear value inside the scissor box.
void clear_accum_buffer(Context::State& s);

// Draws the arrays through the pipeline with the current state (matrices from the
// stacks, clip planes from the enabled equations).
void draw_arrays(Context::State& s, const render3d::VertexArrays& arrays,
                 const render3d::DrawCall& call);

// Selection and feedback (context_select.cpp). In GL_SELECT and GL_FEEDBACK modes a draw
// goes through the pipeline's front half and is recorded instead of rasterized.
inline bool rendering(const Context::State& s) {
  return s.select.render_mode == GL_RENDER;
}
void select_or_feed_back(Context::State& s, const render3d::VertexArrays& arrays,
                         const render3d::DrawCall& call);
// A valid raster position: a hit in selection mode (glRasterPos).
void select_raster_position(Context::State& s);
// GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN or GL_COPY_PIXEL_TOKEN with the raster position, in
// feedback mode and when the raster position is valid.
void feed_back_raster_token(Context::State& s, GLenum token);

}  // namespace rastrum::gl
