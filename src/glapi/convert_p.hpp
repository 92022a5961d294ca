// GL's conversions between the integer and floating-point forms of a command's arguments.
#pragma once

#include <cmath>
#include <limits>

#include <GL/gl.h>

namespace rastrum::glapi {

// Colours and normals given as integers (GL 1.5, table 2.9): an unsigned b-bit c becomes
// c / (2^b - 1), a signed one (2c + 1) / (2^b - 1). For 8 and 16 bits 2c + 1 and the
// divisor are exact floats, so one float division rounds the exact quotient correctly;
// 32-bit values need double to stay exact before the division.
inline GLfloat color_component(GLubyte c) {
  return static_cast<GLfloat>(c) / 255.0f;
}
inline GLfloat color_component(GLbyte c) {
  return (2.0f * static_cast<GLfloat>(c) + 1.0f) / 255.0f;
}
inline GLfloat color_component(GLushort c) {
  return static_cast<GLfloat>(c) / 65535.0f;
}
inline GLfloat color_component(GLshort c) {
  return (2.0f * static_cast<GLfloat>(c) + 1.0f) / 65535.0f;
}
inline GLfloat color_component(GLuint c) {
  return static_cast<GLfloat>(static_cast<double>(c) / 4294967295.0);
}
inline GLfloat color_component(GLint c) {
  return static_cast<GLfloat>((2.0 * static_cast<double>(c) + 1.0) / 4294967295.0);
}
inline GLfloat color_component(GLfloat c) {
  return c;
}
inline GLfloat color_component(GLdouble c) {
  return static_cast<GLfloat>(c);
}

// Positions, texture coordinates and most parameters: the value itself.
template <class T>
inline GLfloat direct(T value) {
  return static_cast<GLfloat>(value);
}

// A value read back as an integer: rounded to the nearest one, clamped to GLint's range
// (NaN gives 0).
inline GLint round_to_int(double value) {
  if (std::isnan(value)) return 0;
  constexpr double lowest = static_cast<double>(std::numeric_limits<GLint>::min());
  constexpr double highest = static_cast<double>(std::numeric_limits<GLint>::max());
  const double rounded = std::nearbyint(value);
  if (rounded <= lowest) return std::numeric_limits<GLint>::min();
  if (rounded >= highest) return std::numeric_limits<GLint>::max();
  return static_cast<GLint>(rounded);
}

// A colour component read back as an integer: the inverse of the signed mapping above,
// so -1 gives the most negative integer and 1 the most positive.
inline GLint color_to_int(GLfloat value) {
  return round_to_int((static_cast<double>(value) * 4294967295.0 - 1.0) / 2.0);
}

}  // namespace rastrum::glapi
