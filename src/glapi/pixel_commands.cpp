// The gl* entry points for pixel rectangles, the pixel transfer, the accumulation buffer
// and glWindowPos: each forwards to the current context.
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "glapi/current_p.hpp"

using rastrum::gl::Context;
using rastrum::glapi::current_context;

namespace {

// Index maps hold integers, colour maps values in [0, 1]: an unsigned integer of b bits
// maps to c / (2^b - 1) there, as colours do.
bool is_colour_map(GLenum map) {
  return map >= GL_PIXEL_MAP_I_TO_R && map <= GL_PIXEL_MAP_A_TO_A;
}

template <class T>
void pixel_map(GLenum map, GLsizei size, const T* values, double max) {
  Context* c = current_context();
  if (c == nullptr) return;
  if (values == nullptr || size < 1 || size > 256) {
    c->PixelMap(map, size, nullptr);  // records the error, if any
    return;
  }
  std::vector<GLfloat> v(static_cast<std::size_t>(size));
  for (std::size_t k = 0; k < v.size(); ++k)
    v[k] = is_colour_map(map) ? GLfloat(double(values[k]) / max) : GLfloat(values[k]);
  c->PixelMap(map, size, v.data());
}

template <class T>
void get_pixel_map(GLenum map, T* values, double max) {
  Context* c = current_context();
  if (c == nullptr || values == nullptr) return;
  GLint size = 0;
  if (map >= GL_PIXEL_MAP_I_TO_I && map <= GL_PIXEL_MAP_A_TO_A) {
    c->GetIntegerv(map - GL_PIXEL_MAP_I_TO_I + GL_PIXEL_MAP_I_TO_I_SIZE, &size);
  }
  std::vector<GLfloat> v(std::size_t(std::max(size, 1)));
  c->GetPixelMap(map, v.data());  // records GL_INVALID_ENUM for a bad map
  for (GLint k = 0; k < size; ++k) {
    const double x = is_colour_map(map) ? std::nearbyint(double(v[std::size_t(k)]) * max)
                                        : std::nearbyint(double(v[std::size_t(k)]));
    values[k] = T(std::clamp(x, 0.0, max));
  }
}

}  // namespace

extern "C" {

void glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const void* pixels) {
  RASTRUM_GL_CALL(DrawPixels(width, height, format, type, pixels));
}
void glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                  void* pixels) {
  RASTRUM_GL_CALL(ReadPixels(x, y, width, height, format, type, pixels));
}
void glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  RASTRUM_GL_CALL(CopyPixels(x, y, width, height, type));
}
void glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
  RASTRUM_GL_CALL(PixelZoom(xfactor, yfactor));
}
void glPixelTransferf(GLenum pname, GLfloat param) {
  RASTRUM_GL_CALL(PixelTransfer(pname, param));
}
void glPixelTransferi(GLenum pname, GLint param) {
  RASTRUM_GL_CALL(PixelTransfer(pname, GLfloat(param)));
}
void glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat* values) {
  RASTRUM_GL_CALL(PixelMap(map, mapsize, values));
}
void glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint* values) {
  pixel_map(map, mapsize, values, 4294967295.0);
}
void glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort* values) {
  pixel_map(map, mapsize, values, 65535.0);
}
void glGetPixelMapfv(GLenum map, GLfloat* values) {
  RASTRUM_GL_CALL(GetPixelMap(map, values));
}
void glGetPixelMapuiv(GLenum map, GLuint* values) {
  get_pixel_map(map, values, 4294967295.0);
}
void glGetPixelMapusv(GLenum map, GLushort* values) {
  get_pixel_map(map, values, 65535.0);
}
void glAccum(GLenum op, GLfloat value) {
  RASTRUM_GL_CALL(Accum(op, value));
}
void glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  RASTRUM_GL_CALL(ClearAccum(red, green, blue, alpha));
}

// glWindowPos: coordinates taken as they are.
#define RASTRUM_WINDOW_POS(T, suffix)                                        \
  void glWindowPos2##suffix(T x, T y) {                                      \
    RASTRUM_GL_CALL(WindowPos(GLfloat(x), GLfloat(y), 0));                   \
  }                                                                          \
  void glWindowPos2##suffix##v(const T* v) {                                 \
    RASTRUM_GL_CALL(WindowPos(GLfloat(v[0]), GLfloat(v[1]), 0));             \
  }                                                                          \
  void glWindowPos3##suffix(T x, T y, T z) {                                 \
    RASTRUM_GL_CALL(WindowPos(GLfloat(x), GLfloat(y), GLfloat(z)));          \
  }                                                                          \
  void glWindowPos3##suffix##v(const T* v) {                                 \
    RASTRUM_GL_CALL(WindowPos(GLfloat(v[0]), GLfloat(v[1]), GLfloat(v[2]))); \
  }
RASTRUM_WINDOW_POS(GLdouble, d)
RASTRUM_WINDOW_POS(GLfloat, f)
RASTRUM_WINDOW_POS(GLint, i)
RASTRUM_WINDOW_POS(GLshort, s)

}  // extern "C"
