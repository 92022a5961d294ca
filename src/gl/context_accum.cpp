// The accumulation buffer (GL 1.3 section 4.2.4): glAccum, glClearAccum and its part of
// glClear.
//
// Each component is a 16-bit signed integer standing for the value v / 32767 in [-1, 1];
// every operation computes in float from the stored values, clamps to [-1, 1] (so sums
// saturate, where GL leaves them undefined) and truncates toward zero to 16 bits, as Mesa
// does; GL_RETURN rounds to the nearest 8-bit value. The buffer is
// allocated at the framebuffer's size (zeros) on first use and dropped by a resize.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "gl/state_p.hpp"

namespace rastrum::gl {

namespace {

constexpr float kAccumOne = 32767.0f;

std::int16_t to_accum(float v) {
  if (!(v == v)) v = 0;  // NaN
  return std::int16_t(std::trunc(std::clamp(v, -1.0f, 1.0f) * kAccumOne));
}
float from_accum(std::int16_t a) {
  return float(a) / kAccumOne;
}

std::vector<std::int16_t>& accum_buffer(Context::State& s) {
  const std::size_t n =
      std::size_t(s.framebuffer.width()) * std::size_t(s.framebuffer.height()) * 4;
  if (s.accum.size() != n) s.accum.assign(n, 0);
  return s.accum;
}

// The pixels accumulation operations touch: the scissor box when the test is on.
struct Box {
  int x0, y0, x1, y1;
};
Box operation_box(const Context::State& s) {
  Box b{0, 0, s.framebuffer.width(), s.framebuffer.height()};
  const render3d::ScissorState& sc = s.server.rs.scissor;
  if (sc.enabled) {
    b.x0 = std::max(b.x0, sc.x);
    b.y0 = std::max(b.y0, sc.y);
    b.x1 = std::min<long long>(b.x1, (long long)sc.x + sc.width);
    b.y1 = std::min<long long>(b.y1, (long long)sc.y + sc.height);
  }
  return b;
}

}  // namespace

void clear_accum_buffer(Context::State& s) {
  std::vector<std::int16_t>& a = accum_buffer(s);
  const Box b = operation_box(s);
  const std::size_t w = std::size_t(s.framebuffer.width());
  std::int16_t v[4];
  for (int c = 0; c < 4; ++c)
    v[c] = to_accum(float(s.server.clear_accum[c]));
  for (int y = b.y0; y < b.y1; ++y)
    for (int x = b.x0; x < b.x1; ++x)
      std::copy(v, v + 4, &a[(std::size_t(y) * w + std::size_t(x)) * 4]);
}

void Context::ClearAccum(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.ClearAccum(r, g, b, a); })) return;
  if (s.refuse_inside_begin_end()) return;
  const GLfloat v[4] = {r, g, b, a};
  for (int c = 0; c < 4; ++c)
    s.server.clear_accum[c] = std::clamp(double(v[c]), -1.0, 1.0);
}

void Context::Accum(GLenum op, GLfloat value) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.Accum(op, value); })) return;
  if (s.refuse_inside_begin_end()) return;
  if (op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD) {
    return s.set_error(GL_INVALID_ENUM);
  }
  s.renderer.flush();
  std::vector<std::int16_t>& acc = accum_buffer(s);
  const Box b = operation_box(s);
  const std::size_t w = std::size_t(s.framebuffer.width());
  Image& color = s.framebuffer.color();
  const std::array<bool, 4>& mask = s.server.rs.color_mask;
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x) {
      std::int16_t* a = &acc[(std::size_t(y) * w + std::size_t(x)) * 4];
      Rgba8& px = color.at(x, y);
      std::uint8_t* ch[4] = {&px.r, &px.g, &px.b, &px.a};
      for (int c = 0; c < 4; ++c) {
        const float cf = float(*ch[c]) / 255.0f;
        switch (op) {
          case GL_ACCUM:
            a[c] = to_accum(from_accum(a[c]) + value * cf);
            break;
          case GL_LOAD:
            a[c] = to_accum(value * cf);
            break;
          case GL_ADD:
            a[c] = to_accum(from_accum(a[c]) + value);
            break;
          case GL_MULT:
            a[c] = to_accum(from_accum(a[c]) * value);
            break;
          default:  // GL_RETURN, through the colour mask
            if (mask[std::size_t(c)]) {
              const float v = std::clamp(value * from_accum(a[c]), 0.0f, 1.0f);
              *ch[c] = std::uint8_t(std::lround(v * 255.0f));
            }
            break;
        }
      }
    }
  }
}

}  // namespace rastrum::gl
