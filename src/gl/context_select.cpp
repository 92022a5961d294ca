// Selection and feedback (GL 1.3 sections 5.2 and 5.3): glRenderMode, the name stack, hit
// records, the feedback buffer and its tokens. Draws reach select_or_feed_back from
// draw_arrays while the render mode is not GL_RENDER; nothing is rasterized then.
#include <algorithm>
#include <cmath>

#include "gl/state_p.hpp"
#include "rastrum/render3d/feedback.hpp"

namespace rastrum::gl {

namespace {

void select_value(SelectFeedback& f, GLuint value) {
  // Values past the buffer's end are counted, not written: the count tells of overflow.
  if (f.select_buffer != nullptr && f.select_count < std::size_t(f.select_size)) {
    f.select_buffer[f.select_count] = value;
  }
  ++f.select_count;
}

// Depths in [0, 1] scaled to [0, 2^32 - 1] and rounded (GL 1.3 section 5.2).
GLuint scaled_depth(double z) {
  const double clamped = std::clamp(z, 0.0, 1.0);
  return GLuint(std::llround(clamped * 4294967295.0));
}

void write_hit_record(SelectFeedback& f) {
  select_value(f, GLuint(f.names.size()));
  select_value(f, scaled_depth(f.hit_min_z));
  select_value(f, scaled_depth(f.hit_max_z));
  for (GLuint name : f.names)
    select_value(f, name);
  ++f.hits;
  f.hit = false;
  f.hit_min_z = 1;
  f.hit_max_z = 0;
}

void record_hit(SelectFeedback& f, double z) {
  f.hit = true;
  f.hit_min_z = std::min(f.hit_min_z, z);
  f.hit_max_z = std::max(f.hit_max_z, z);
}

void feedback_value(SelectFeedback& f, GLfloat value) {
  if (f.feedback_buffer != nullptr && f.feedback_count < std::size_t(f.feedback_size)) {
    f.feedback_buffer[f.feedback_count] = value;
  }
  ++f.feedback_count;
}

// One vertex in the layout of the feedback type (GL 1.3 table 5.2).
void feedback_vertex(SelectFeedback& f, const render3d::Vec4& window, const RgbaF& color,
                     const render3d::Vec4& texcoord) {
  const GLenum type = f.feedback_type;
  feedback_value(f, GLfloat(window.x));
  feedback_value(f, GLfloat(window.y));
  if (type == GL_2D) return;
  feedback_value(f, GLfloat(window.z));
  if (type == GL_4D_COLOR_TEXTURE) feedback_value(f, GLfloat(window.w));
  if (type == GL_3D) return;
  feedback_value(f, color.r);
  feedback_value(f, color.g);
  feedback_value(f, color.b);
  feedback_value(f, color.a);
  if (type == GL_3D_COLOR) return;
  feedback_value(f, GLfloat(texcoord.x));
  feedback_value(f, GLfloat(texcoord.y));
  feedback_value(f, GLfloat(texcoord.z));
  feedback_value(f, GLfloat(texcoord.w));
}

// Changes to the name stack are made only in selection mode, where a pending hit is
// written first. False when the call must do nothing more.
bool name_stack_change(Context::State& s) {
  if (s.refuse_inside_begin_end()) return false;
  SelectFeedback& f = s.select;
  if (f.render_mode != GL_SELECT) return false;
  if (f.hit) write_hit_record(f);
  return true;
}

}  // namespace

void select_or_feed_back(Context::State& s, const render3d::VertexArrays& arrays,
                         const render3d::DrawCall& call) {
  SelectFeedback& f = s.select;
  render3d::FeedbackSink sink;
  if (f.render_mode == GL_SELECT) {
    sink = [&f](const render3d::FeedbackPrimitive& p) {
      for (const render3d::FeedbackVertex& v : p.vertices)
        record_hit(f, v.window.z);
    };
  } else {
    sink = [&f](const render3d::FeedbackPrimitive& p) {
      using K = render3d::FeedbackKind;
      switch (p.kind) {
        case K::point:
          feedback_value(f, GLfloat(GL_POINT_TOKEN));
          break;
        case K::line:
          feedback_value(f, GLfloat(GL_LINE_TOKEN));
          break;
        case K::line_reset:
          feedback_value(f, GLfloat(GL_LINE_RESET_TOKEN));
          break;
        case K::polygon:
          feedback_value(f, GLfloat(GL_POLYGON_TOKEN));
          feedback_value(f, GLfloat(p.vertices.size()));
          break;
      }
      for (const render3d::FeedbackVertex& v : p.vertices) {
        feedback_vertex(f, {v.window.x, v.window.y, v.window.z, v.window.w}, v.color, v.texcoord);
      }
    };
  }
  prepare_texturing(s);
  // As for rendering, what GL leaves undefined (a non-finite matrix) records nothing.
  (void)render3d::feedback_draw(s.server.rs, arrays, call, sink);
  release_texturing(s);
}

void select_raster_position(Context::State& s) {
  SelectFeedback& f = s.select;
  if (f.render_mode == GL_SELECT && s.server.raster.valid) {
    record_hit(f, s.server.raster.window.z);
  }
}

void feed_back_raster_token(Context::State& s, GLenum token) {
  SelectFeedback& f = s.select;
  const RasterPosition& r = s.server.raster;
  if (f.render_mode != GL_FEEDBACK || !r.valid) return;
  feedback_value(f, GLfloat(token));
  feedback_vertex(f, {r.window.x, r.window.y, r.window.z, r.window.w}, r.color, r.texcoord);
}

GLint Context::RenderMode(GLenum mode) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return 0;
  SelectFeedback& f = s.select;
  if (mode != GL_RENDER && mode != GL_SELECT && mode != GL_FEEDBACK) {
    s.set_error(GL_INVALID_ENUM);
    return 0;
  }
  // Entering a mode whose buffer was never given is an error that changes nothing.
  if ((mode == GL_SELECT && f.select_buffer == nullptr) ||
      (mode == GL_FEEDBACK && f.feedback_buffer == nullptr)) {
    s.set_error(GL_INVALID_OPERATION);
    return 0;
  }
  GLint result = 0;
  if (f.render_mode == GL_SELECT) {
    if (f.hit) write_hit_record(f);
    result = f.select_count > std::size_t(f.select_size) ? -1 : f.hits;
    f.names.clear();
  } else if (f.render_mode == GL_FEEDBACK) {
    result = f.feedback_count > std::size_t(f.feedback_size) ? -1 : GLint(f.feedback_count);
  }
  f.select_count = 0;
  f.hits = 0;
  f.hit = false;
  f.hit_min_z = 1;
  f.hit_max_z = 0;
  f.feedback_count = 0;
  f.render_mode = mode;
  return result;
}

void Context::SelectBuffer(GLsizei size, GLuint* buffer) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  SelectFeedback& f = s.select;
  if (size < 0) {
    s.set_error(GL_INVALID_VALUE);
    return;
  }
  if (f.render_mode == GL_SELECT) {
    s.set_error(GL_INVALID_OPERATION);
    return;
  }
  f.select_buffer = buffer;
  f.select_size = buffer != nullptr ? size : 0;
}

void Context::FeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  SelectFeedback& f = s.select;
  if (type != GL_2D && type != GL_3D && type != GL_3D_COLOR && type != GL_3D_COLOR_TEXTURE &&
      type != GL_4D_COLOR_TEXTURE) {
    s.set_error(GL_INVALID_ENUM);
    return;
  }
  if (size < 0) {
    s.set_error(GL_INVALID_VALUE);
    return;
  }
  if (f.render_mode == GL_FEEDBACK) {
    s.set_error(GL_INVALID_OPERATION);
    return;
  }
  f.feedback_buffer = buffer;
  f.feedback_size = buffer != nullptr ? size : 0;
  f.feedback_type = type;
}

void Context::InitNames() {
  State& s = *state_;
  if (record(s, [](Context& c) { c.InitNames(); })) return;
  if (!name_stack_change(s)) return;
  s.select.names.clear();
}

void Context::PushName(GLuint name) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.PushName(name); })) return;
  if (!name_stack_change(s)) return;
  if (s.select.names.size() >= std::size_t(kMaxNameStackDepth)) {
    s.set_error(GL_STACK_OVERFLOW);
    return;
  }
  s.select.names.push_back(name);
}

void Context::PopName() {
  State& s = *state_;
  if (record(s, [](Context& c) { c.PopName(); })) return;
  if (!name_stack_change(s)) return;
  if (s.select.names.empty()) {
    s.set_error(GL_STACK_UNDERFLOW);
    return;
  }
  s.select.names.pop_back();
}

void Context::LoadName(GLuint name) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.LoadName(name); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (s.select.render_mode != GL_SELECT) return;
  // An empty stack has no top to replace: an error, and the pending hit stays pending.
  if (s.select.names.empty()) {
    s.set_error(GL_INVALID_OPERATION);
    return;
  }
  if (s.select.hit) write_hit_record(s.select);
  s.select.names.back() = name;
}

void Context::PassThrough(GLfloat token) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.PassThrough(token); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (s.select.render_mode != GL_FEEDBACK) return;
  feedback_value(s.select, GLfloat(GL_PASS_THROUGH_TOKEN));
  feedback_value(s.select, token);
}

}  // namespace rastrum::gl
