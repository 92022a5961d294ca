#include "gl_recorder.hpp"

#include <GL/gl.h>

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

}  // namespace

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

// Pixel-store queries answer GL's initial state; texture images are recorded with their
// sizes, and a proxy level reports the width it was given (every size fits).
void GLAPIENTRY glGetIntegerv(GLenum pname, GLint* params) {
  params[0] = pname == GL_UNPACK_ALIGNMENT || pname == GL_PACK_ALIGNMENT ? 4 : 0;
}
void GLAPIENTRY glPixelStorei(GLenum pname, GLint param) {
  add("pixelstore", {double(pname), double(param)});
}
static GLint proxy_width = 0;
void GLAPIENTRY glTexImage1D(GLenum target, GLint level, GLint internal, GLsizei width,
                             GLint border, GLenum format, GLenum type, const void*) {
  if (target == GL_PROXY_TEXTURE_1D) proxy_width = width;
  add("teximage1d", {double(target), double(level), double(internal), double(width),
                     double(border), double(format), double(type)});
}
void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internal, GLsizei width,
                             GLsizei height, GLint border, GLenum format, GLenum type,
                             const void*) {
  if (target == GL_PROXY_TEXTURE_2D) proxy_width = width;
  add("teximage2d", {double(target), double(level), double(internal), double(width),
                     double(height), double(border), double(format), double(type)});
}
void GLAPIENTRY glGetTexLevelParameteriv(GLenum, GLint, GLenum, GLint* params) {
  params[0] = proxy_width;
}

}  // extern "C"
