// The gl* entry points that come in many types: vertices, colours, normals, texture
// coordinates, raster positions and rectangles. Each variant converts its arguments as GL
// specifies and passes them to the current context in the Context's float form.
#include <GL/gl.h>

#include "glapi/convert_p.hpp"
#include "glapi/current_p.hpp"

using rastrum::gl::Context;
using rastrum::glapi::color_component;
using rastrum::glapi::current_context;
using rastrum::glapi::direct;

// glVertex and glRasterPos: two to four coordinates; z defaults to 0 and w to 1.
#define RASTRUM_POSITION_VARIANTS(Command, Method, T, suffix)                        \
  void gl##Command##2##suffix(T x, T y) {                                            \
    RASTRUM_GL_CALL(Method(direct(x), direct(y), 0.0f, 1.0f));                       \
  }                                                                                  \
  void gl##Command##2##suffix##v(const T* v) {                                       \
    RASTRUM_GL_CALL(Method(direct(v[0]), direct(v[1]), 0.0f, 1.0f));                 \
  }                                                                                  \
  void gl##Command##3##suffix(T x, T y, T z) {                                       \
    RASTRUM_GL_CALL(Method(direct(x), direct(y), direct(z), 1.0f));                  \
  }                                                                                  \
  void gl##Command##3##suffix##v(const T* v) {                                       \
    RASTRUM_GL_CALL(Method(direct(v[0]), direct(v[1]), direct(v[2]), 1.0f));         \
  }                                                                                  \
  void gl##Command##4##suffix(T x, T y, T z, T w) {                                  \
    RASTRUM_GL_CALL(Method(direct(x), direct(y), direct(z), direct(w)));             \
  }                                                                                  \
  void gl##Command##4##suffix##v(const T* v) {                                       \
    RASTRUM_GL_CALL(Method(direct(v[0]), direct(v[1]), direct(v[2]), direct(v[3]))); \
  }

// glTexCoord: one to four coordinates; t and r default to 0, q to 1.
#define RASTRUM_TEXCOORD_VARIANTS(T, suffix)                                           \
  void glTexCoord1##suffix(T s) {                                                      \
    RASTRUM_GL_CALL(TexCoord(direct(s), 0.0f, 0.0f, 1.0f));                            \
  }                                                                                    \
  void glTexCoord1##suffix##v(const T* v) {                                            \
    RASTRUM_GL_CALL(TexCoord(direct(v[0]), 0.0f, 0.0f, 1.0f));                         \
  }                                                                                    \
  void glTexCoord2##suffix(T s, T t) {                                                 \
    RASTRUM_GL_CALL(TexCoord(direct(s), direct(t), 0.0f, 1.0f));                       \
  }                                                                                    \
  void glTexCoord2##suffix##v(const T* v) {                                            \
    RASTRUM_GL_CALL(TexCoord(direct(v[0]), direct(v[1]), 0.0f, 1.0f));                 \
  }                                                                                    \
  void glTexCoord3##suffix(T s, T t, T r) {                                            \
    RASTRUM_GL_CALL(TexCoord(direct(s), direct(t), direct(r), 1.0f));                  \
  }                                                                                    \
  void glTexCoord3##suffix##v(const T* v) {                                            \
    RASTRUM_GL_CALL(TexCoord(direct(v[0]), direct(v[1]), direct(v[2]), 1.0f));         \
  }                                                                                    \
  void glTexCoord4##suffix(T s, T t, T r, T q) {                                       \
    RASTRUM_GL_CALL(TexCoord(direct(s), direct(t), direct(r), direct(q)));             \
  }                                                                                    \
  void glTexCoord4##suffix##v(const T* v) {                                            \
    RASTRUM_GL_CALL(TexCoord(direct(v[0]), direct(v[1]), direct(v[2]), direct(v[3]))); \
  }

// glColor: integer components mapped to [0, 1] or [-1, 1]; glColor3 leaves alpha at 1.
#define RASTRUM_COLOR_VARIANTS(T, suffix)                                                      \
  void glColor3##suffix(T red, T green, T blue) {                                              \
    RASTRUM_GL_CALL(                                                                           \
        Color(color_component(red), color_component(green), color_component(blue), 1.0f));     \
  }                                                                                            \
  void glColor3##suffix##v(const T* v) {                                                       \
    RASTRUM_GL_CALL(                                                                           \
        Color(color_component(v[0]), color_component(v[1]), color_component(v[2]), 1.0f));     \
  }                                                                                            \
  void glColor4##suffix(T red, T green, T blue, T alpha) {                                     \
    RASTRUM_GL_CALL(Color(color_component(red), color_component(green), color_component(blue), \
                          color_component(alpha)));                                            \
  }                                                                                            \
  void glColor4##suffix##v(const T* v) {                                                       \
    RASTRUM_GL_CALL(Color(color_component(v[0]), color_component(v[1]), color_component(v[2]), \
                          color_component(v[3])));                                             \
  }

// glNormal3: integer components mapped to [-1, 1] like signed colours.
#define RASTRUM_NORMAL_VARIANTS(T, suffix)                                                        \
  void glNormal3##suffix(T nx, T ny, T nz) {                                                      \
    RASTRUM_GL_CALL(Normal(color_component(nx), color_component(ny), color_component(nz)));       \
  }                                                                                               \
  void glNormal3##suffix##v(const T* v) {                                                         \
    RASTRUM_GL_CALL(Normal(color_component(v[0]), color_component(v[1]), color_component(v[2]))); \
  }

// glRect: two corners.
#define RASTRUM_RECT_VARIANTS(T, suffix)                                               \
  void glRect##suffix(T x1, T y1, T x2, T y2) {                                        \
    RASTRUM_GL_CALL(Rect(direct(x1), direct(y1), direct(x2), direct(y2)));             \
  }                                                                                    \
  void glRect##suffix##v(const T* v1, const T* v2) {                                   \
    RASTRUM_GL_CALL(Rect(direct(v1[0]), direct(v1[1]), direct(v2[0]), direct(v2[1]))); \
  }

extern "C" {

RASTRUM_POSITION_VARIANTS(Vertex, Vertex, GLshort, s)
RASTRUM_POSITION_VARIANTS(Vertex, Vertex, GLint, i)
RASTRUM_POSITION_VARIANTS(Vertex, Vertex, GLfloat, f)
RASTRUM_POSITION_VARIANTS(Vertex, Vertex, GLdouble, d)

RASTRUM_POSITION_VARIANTS(RasterPos, RasterPos, GLshort, s)
RASTRUM_POSITION_VARIANTS(RasterPos, RasterPos, GLint, i)
RASTRUM_POSITION_VARIANTS(RasterPos, RasterPos, GLfloat, f)
RASTRUM_POSITION_VARIANTS(RasterPos, RasterPos, GLdouble, d)

RASTRUM_TEXCOORD_VARIANTS(GLshort, s)
RASTRUM_TEXCOORD_VARIANTS(GLint, i)
RASTRUM_TEXCOORD_VARIANTS(GLfloat, f)
RASTRUM_TEXCOORD_VARIANTS(GLdouble, d)

RASTRUM_COLOR_VARIANTS(GLbyte, b)
RASTRUM_COLOR_VARIANTS(GLshort, s)
RASTRUM_COLOR_VARIANTS(GLint, i)
RASTRUM_COLOR_VARIANTS(GLfloat, f)
RASTRUM_COLOR_VARIANTS(GLdouble, d)
RASTRUM_COLOR_VARIANTS(GLubyte, ub)
RASTRUM_COLOR_VARIANTS(GLushort, us)
RASTRUM_COLOR_VARIANTS(GLuint, ui)

RASTRUM_NORMAL_VARIANTS(GLbyte, b)
RASTRUM_NORMAL_VARIANTS(GLshort, s)
RASTRUM_NORMAL_VARIANTS(GLint, i)
RASTRUM_NORMAL_VARIANTS(GLfloat, f)
RASTRUM_NORMAL_VARIANTS(GLdouble, d)

RASTRUM_RECT_VARIANTS(GLshort, s)
RASTRUM_RECT_VARIANTS(GLint, i)
RASTRUM_RECT_VARIANTS(GLfloat, f)
RASTRUM_RECT_VARIANTS(GLdouble, d)

void glEdgeFlag(GLboolean flag) {
  RASTRUM_GL_CALL(EdgeFlag(flag));
}
void glEdgeFlagv(const GLboolean* flag) {
  RASTRUM_GL_CALL(EdgeFlag(*flag));
}

}  // extern "C"
