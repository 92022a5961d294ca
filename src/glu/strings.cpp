// GLU's strings: error descriptions, the version and extension strings, and the
// extension-list search.
#include <GL/glu.h>

#include <cstring>

#include "glu/glu_p.hpp"

#ifndef RASTRUM_GLU_VERSION_STRING
#define RASTRUM_GLU_VERSION_STRING "1.3 rastrum"
#endif

namespace {

const GLubyte* text(const char* s) {
  return reinterpret_cast<const GLubyte*>(s);
}

struct ErrorText {
  GLenum code;
  const char* description;
};

constexpr ErrorText kErrors[] = {
    {GL_NO_ERROR, "no error"},
    {GL_INVALID_ENUM, "invalid enumerant"},
    {GL_INVALID_VALUE, "invalid value"},
    {GL_INVALID_OPERATION, "invalid operation"},
    {GL_STACK_OVERFLOW, "stack overflow"},
    {GL_STACK_UNDERFLOW, "stack underflow"},
    {GL_OUT_OF_MEMORY, "out of memory"},
    {0x8031, "table too large"},  // GL_TABLE_TOO_LARGE, GL 1.2's imaging subset
    {GLU_INVALID_ENUM, "invalid enumerant"},
    {GLU_INVALID_VALUE, "invalid value"},
    {GLU_OUT_OF_MEMORY, "out of memory"},
    {GLU_INCOMPATIBLE_GL_VERSION, "incompatible gl version"},
    {GLU_INVALID_OPERATION, "invalid operation"},
};

// GLU_NURBS_ERROR1 to GLU_NURBS_ERROR37, in order.
constexpr const char* kNurbsErrors[] = {
    "unsupported spline order",
    "too few knots for the order",
    "the valid knot range is empty",
    "the knot sequence decreases",
    "a knot's multiplicity exceeds the order",
    "a curve or surface begun inside an unfinished curve",
    "gluEndCurve() without gluBeginCurve()",
    "missing or extra vertex data",
    "piecewise-linear trimming curves cannot be drawn",
    "missing or extra domain data",
    "missing or extra domain data",
    "gluEndSurface() inside an unfinished trimming loop",
    "gluEndSurface() without gluBeginSurface()",
    "a curve of the wrong type as a trimming curve",
    "gluBeginTrim() outside a surface",
    "a trimming loop, curve or surface begun inside an unfinished trimming loop",
    "gluEndTrim() without gluBeginTrim()",
    "an invalid or empty trimming curve",
    "gluPwlCurve() outside a trimming loop",
    "a piecewise-linear trimming curve used twice",
    "piecewise-linear and NURBS trimming curves mixed",
    "trimming data outside a trimming loop",
    "a NURBS curve used twice",
    "NURBS and piecewise-linear trimming curves mixed",
    "a NURBS surface used twice",
    "an invalid property",
    "a curve or surface begun inside an unfinished surface",
    "intersecting or misoriented trimming curves",
    "intersecting trimming curves",
    "unused",
    "trimming curves that do not connect or close",
    "an unknown knot error",
    "a negative count",
    "a stride smaller than a control point",
    "an unknown map type",
    "a null knot or control point array",
    "a repeated point on a piecewise-linear trimming curve",
};

}  // namespace

extern "C" {

RASTRUM_GLU_EXPORT const GLubyte* GLAPIENTRY gluErrorString(GLenum error) {
  for (const ErrorText& entry : kErrors)
    if (entry.code == error) return text(entry.description);
  if (error >= GLU_NURBS_ERROR1 && error <= GLU_NURBS_ERROR37)
    return text(kNurbsErrors[error - GLU_NURBS_ERROR1]);
  return nullptr;
}

RASTRUM_GLU_EXPORT const GLubyte* GLAPIENTRY gluGetString(GLenum name) {
  if (name == GLU_VERSION) return text(RASTRUM_GLU_VERSION_STRING);
  if (name == GLU_EXTENSIONS) return text("");
  return nullptr;
}

RASTRUM_GLU_EXPORT GLboolean GLAPIENTRY gluCheckExtension(const GLubyte* ext_name,
                                                          const GLubyte* ext_string) {
  if (!ext_name || !ext_string) return GL_FALSE;
  const char* name = reinterpret_cast<const char*>(ext_name);
  const std::size_t length = std::strlen(name);
  // An empty name or one holding a space is never a single extension.
  if (length == 0 || std::strchr(name, ' ')) return GL_FALSE;
  const char* cursor = reinterpret_cast<const char*>(ext_string);
  for (;;) {
    while (*cursor == ' ')
      ++cursor;
    if (*cursor == '\0') return GL_FALSE;
    const char* end = std::strchr(cursor, ' ');
    const std::size_t word = end ? std::size_t(end - cursor) : std::strlen(cursor);
    if (word == length && std::strncmp(cursor, name, length) == 0) return GL_TRUE;
    cursor += word;
  }
}

}  // extern "C"
