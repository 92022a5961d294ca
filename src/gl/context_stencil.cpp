// The stencil test's state (GL 1.3 section 4.1.5): its function, operations and masks.
// The pipeline runs the test; an 8-bit stencil buffer lives beside the depth buffer.
#include <algorithm>

#include "gl/state_p.hpp"

namespace rastrum::gl {

namespace {

std::optional<render3d::StencilOp> stencil_op_from(GLenum e) {
  using O = render3d::StencilOp;
  switch (e) {
    case GL_KEEP:
      return O::keep;
    case GL_ZERO:
      return O::zero;
    case GL_REPLACE:
      return O::replace;
    case GL_INCR:
      return O::incr;
    case GL_DECR:
      return O::decr;
    case GL_INVERT:
      return O::invert;
    case GL_INCR_WRAP:
      return O::incr_wrap;
    case GL_DECR_WRAP:
      return O::decr_wrap;
    default:
      return std::nullopt;
  }
}

}  // namespace

GLenum stencil_op_to(render3d::StencilOp op) {
  using O = render3d::StencilOp;
  switch (op) {
    case O::keep:
      return GL_KEEP;
    case O::zero:
      return GL_ZERO;
    case O::replace:
      return GL_REPLACE;
    case O::incr:
      return GL_INCR;
    case O::decr:
      return GL_DECR;
    case O::invert:
      return GL_INVERT;
    case O::incr_wrap:
      return GL_INCR_WRAP;
    case O::decr_wrap:
      return GL_DECR_WRAP;
  }
  return GL_KEEP;
}

void Context::StencilFunc(GLenum func, GLint ref, GLuint mask) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.StencilFunc(func, ref, mask); })) return;
  if (s.refuse_inside_begin_end()) return;
  const auto f = compare_func_from(func);
  if (!f) return s.set_error(GL_INVALID_ENUM);
  render3d::StencilState& st = s.server.rs.stencil;
  st.func = *f;
  // The reference is clamped to the buffer's range (0 .. 2^8 - 1).
  st.ref = std::clamp(ref, 0, 255);
  st.value_mask = std::uint8_t(mask & 0xFFu);
  s.server.stencil_value_mask = mask;
}

void Context::StencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.StencilOp(fail, zfail, zpass); })) return;
  if (s.refuse_inside_begin_end()) return;
  const auto a = stencil_op_from(fail), b = stencil_op_from(zfail), c = stencil_op_from(zpass);
  if (!a || !b || !c) return s.set_error(GL_INVALID_ENUM);
  render3d::StencilState& st = s.server.rs.stencil;
  st.fail = *a;
  st.depth_fail = *b;
  st.depth_pass = *c;
}

void Context::StencilMask(GLuint mask) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.StencilMask(mask); })) return;
  if (s.refuse_inside_begin_end()) return;
  s.server.rs.stencil.write_mask = std::uint8_t(mask & 0xFFu);
  s.server.stencil_write_mask = mask;
}

void Context::ClearStencil(GLint value) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.ClearStencil(value); })) return;
  if (s.refuse_inside_begin_end()) return;
  s.server.clear_stencil = value;
}

}  // namespace rastrum::gl
