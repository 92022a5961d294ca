#include "gl_recorder.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cstdio>
#include <initializer_list>
#include <sstream>
#include <utility>

namespace glu_test {

namespace {

std::vector<GlCall>& record() {
  static std::vector<GlCall> calls;
  return calls;
}

void add(const char* name, std::initializer_list<double> args) {
  record().push_back(GlCall{name, std::vector<double>(args)});
}

struct Queries {
  float modelview[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  float projection[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  int viewport[4] = {0, 0, 100, 100};
  bool auto_normal = false;
};

Queries& queries() {
  static Queries q;
  return q;
}

}  // namespace

void set_queries(const float* modelview, const float* projection, const int* viewport,
                 bool auto_normal) {
  Queries& q = queries();
  std::copy(modelview, modelview + 16, q.modelview);
  std::copy(projection, projection + 16, q.projection);
  std::copy(viewport, viewport + 4, q.viewport);
  q.auto_normal = auto_normal;
}

std::vector<GlCall> take_calls() {
  return std::exchange(record(), {});
}

std::string to_text(const std::vector<GlCall>& calls) {
  std::string text;
  char number[64];
  for (const GlCall& call : calls) {
    text += call.name;
    for (double value : call.args) {
      std::snprintf(number, sizeof number, " %a", value);
      text += number;
    }
    text += '\n';
  }
  return text;
}

std::vector<GlCall> calls_from_text(const std::string& text) {
  std::vector<GlCall> calls;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    GlCall call;
    fields >> call.name;
    std::string number;
    while (fields >> number)
      call.args.push_back(std::strtod(number.c_str(), nullptr));
    calls.push_back(std::move(call));
  }
  return calls;
}

}  // namespace glu_test

using glu_test::add;

extern "C" {

void GLAPIENTRY glBegin(GLenum mode) {
  add("begin", {double(mode)});
}
void GLAPIENTRY glEnd() {
  add("end", {});
}
void GLAPIENTRY glVertex2f(GLfloat x, GLfloat y) {
  add("vertex", {x, y, 0.0});
}
void GLAPIENTRY glVertex2fv(const GLfloat* v) {
  add("vertex", {v[0], v[1], 0.0});
}
void GLAPIENTRY glVertex3f(GLfloat x, GLfloat y, GLfloat z) {
  add("vertex", {x, y, z});
}
void GLAPIENTRY glVertex3fv(const GLfloat* v) {
  add("vertex", {v[0], v[1], v[2]});
}
void GLAPIENTRY glVertex2d(GLdouble x, GLdouble y) {
  add("vertex", {x, y, 0.0});
}
void GLAPIENTRY glVertex3d(GLdouble x, GLdouble y, GLdouble z) {
  add("vertex", {x, y, z});
}
void GLAPIENTRY glNormal3f(GLfloat x, GLfloat y, GLfloat z) {
  add("normal", {x, y, z});
}
void GLAPIENTRY glNormal3fv(const GLfloat* v) {
  add("normal", {v[0], v[1], v[2]});
}
void GLAPIENTRY glNormal3d(GLdouble x, GLdouble y, GLdouble z) {
  add("normal", {x, y, z});
}
void GLAPIENTRY glTexCoord2f(GLfloat s, GLfloat t) {
  add("texcoord", {s, t});
}
void GLAPIENTRY glTexCoord2d(GLdouble s, GLdouble t) {
  add("texcoord", {s, t});
}
void GLAPIENTRY glTexCoord1f(GLfloat s) {
  add("texcoord", {s});
}
void GLAPIENTRY glTexCoord3f(GLfloat s, GLfloat t, GLfloat r) {
  add("texcoord", {s, t, r});
}
void GLAPIENTRY glTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  add("texcoord", {s, t, r, q});
}
void GLAPIENTRY glColor4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  add("color", {r, g, b, a});
}
void GLAPIENTRY glGetFloatv(GLenum name, GLfloat* out) {
  const glu_test::Queries& q = glu_test::queries();
  if (name == GL_MODELVIEW_MATRIX) std::copy(q.modelview, q.modelview + 16, out);
  if (name == GL_PROJECTION_MATRIX) std::copy(q.projection, q.projection + 16, out);
  // GL's initial current values.
  static const GLfloat normal[3] = {0, 0, 1}, color[4] = {1, 1, 1, 1}, tex[4] = {0, 0, 0, 1};
  if (name == GL_CURRENT_NORMAL) std::copy(normal, normal + 3, out);
  if (name == GL_CURRENT_COLOR) std::copy(color, color + 4, out);
  if (name == GL_CURRENT_TEXTURE_COORDS) std::copy(tex, tex + 4, out);
}
void GLAPIENTRY glGetIntegerv(GLenum name, GLint* out) {
  const glu_test::Queries& q = glu_test::queries();
  if (name == GL_VIEWPORT) {
    std::copy(q.viewport, q.viewport + 4, out);
  } else {
    // Pixel-store queries answer GL's initial state.
    out[0] = name == GL_UNPACK_ALIGNMENT || name == GL_PACK_ALIGNMENT ? 4 : 0;
  }
}
GLboolean GLAPIENTRY glIsEnabled(GLenum cap) {
  return cap == GL_AUTO_NORMAL && glu_test::queries().auto_normal ? GL_TRUE : GL_FALSE;
}
void GLAPIENTRY glMultMatrixd(const GLdouble* m) {
  add("multmatrix", {m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10], m[11],
                     m[12], m[13], m[14], m[15]});
}
void GLAPIENTRY glMultMatrixf(const GLfloat* m) {
  add("multmatrix", {m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10], m[11],
                     m[12], m[13], m[14], m[15]});
}
void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  add("translate", {x, y, z});
}
void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  add("translate", {x, y, z});
}
void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z) {
  add("scale", {x, y, z});
}
void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) {
  add("scale", {x, y, z});
}
void GLAPIENTRY glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  add("ortho", {l, r, b, t, n, f});
}

// Texture images are recorded with their sizes, and a proxy level reports the width it was
// given (every size fits).
void GLAPIENTRY glPixelStorei(GLenum pname, GLint param) {
  add("pixelstore", {double(pname), double(param)});
}
static GLint proxy_width = 0;
void GLAPIENTRY glTexImage1D(GLenum target, GLint level, GLint internal, GLsizei width,
                             GLint border, GLenum format, GLenum type, const void*) {
  if (target == GL_PROXY_TEXTURE_1D) proxy_width = width;
  add("teximage1d", {double(target), double(level), double(internal), double(width), double(border),
                     double(format), double(type)});
}
void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internal, GLsizei width,
                             GLsizei height, GLint border, GLenum format, GLenum type,
                             const void*) {
  if (target == GL_PROXY_TEXTURE_2D) proxy_width = width;
  add("teximage2d", {double(target), double(level), double(internal), double(width), double(height),
                     double(border), double(format), double(type)});
}
void GLAPIENTRY glGetTexLevelParameteriv(GLenum, GLint, GLenum, GLint* params) {
  params[0] = proxy_width;
}

}  // extern "C"
