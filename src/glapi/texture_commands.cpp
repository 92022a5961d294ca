// The gl* entry points for textures: each forwards to the current context, converting
// integer and double forms to the one the Context takes.
#include <GL/gl.h>

#include <array>
#include <cmath>
#include <limits>

#include "glapi/convert_p.hpp"
#include "glapi/current_p.hpp"

using rastrum::gl::Context;
using rastrum::glapi::color_component;
using rastrum::glapi::color_to_int;
using rastrum::glapi::current_context;
using rastrum::glapi::direct;
using rastrum::glapi::round_to_int;

namespace {

using Values = std::array<GLfloat, 4>;

int parameter_count(GLenum pname) {
  return pname == GL_TEXTURE_BORDER_COLOR || pname == GL_TEXTURE_ENV_COLOR ? 4 : 1;
}
bool is_colour(GLenum pname) {
  return pname == GL_TEXTURE_BORDER_COLOR || pname == GL_TEXTURE_ENV_COLOR;
}

Values from_ints(const GLint* params, GLenum pname) {
  Values values{};
  for (int k = 0; k < parameter_count(pname); ++k)
    values[k] = is_colour(pname) ? color_component(params[k]) : direct(params[k]);
  return values;
}

constexpr GLfloat kUnwritten = std::numeric_limits<GLfloat>::quiet_NaN();
Values unwritten() {
  Values values;
  values.fill(kUnwritten);
  return values;
}

// Float results back as integers, left alone when the Context wrote nothing (an error).
void to_ints(const Values& values, GLenum pname, GLint* params) {
  const int count = parameter_count(pname);
  for (int k = 0; k < count; ++k)
    if (std::isnan(values[k])) return;
  for (int k = 0; k < count; ++k)
    params[k] = is_colour(pname) ? color_to_int(values[k]) : round_to_int(values[k]);
}

// A query in integers: the Context's float query, converted when it wrote anything.
template <class Query>
void query_ints(Query&& query, GLenum pname, GLint* params) {
  Context* context = current_context();
  if (context == nullptr) return;
  Values values = unwritten();
  query(*context, values.data());
  to_ints(values, pname, params);
}

}  // namespace

extern "C" {

void glTexImage1D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLint border,
                  GLenum format, GLenum type, const void* pixels) {
  RASTRUM_GL_CALL(TexImage(target, level, internalformat, width, 1, border, format, type, pixels));
}
void glTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                  GLint border, GLenum format, GLenum type, const void* pixels) {
  RASTRUM_GL_CALL(
      TexImage(target, level, internalformat, width, height, border, format, type, pixels));
}
void glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format,
                     GLenum type, const void* pixels) {
  RASTRUM_GL_CALL(TexSubImage(target, level, xoffset, 0, width, 1, format, type, pixels));
}
void glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                     GLsizei height, GLenum format, GLenum type, const void* pixels) {
  RASTRUM_GL_CALL(
      TexSubImage(target, level, xoffset, yoffset, width, height, format, type, pixels));
}
void glCopyTexImage1D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                      GLsizei width, GLint border) {
  RASTRUM_GL_CALL(CopyTexImage(target, level, internalformat, x, y, width, 1, border));
}
void glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                      GLsizei width, GLsizei height, GLint border) {
  RASTRUM_GL_CALL(CopyTexImage(target, level, internalformat, x, y, width, height, border));
}
void glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y,
                         GLsizei width) {
  RASTRUM_GL_CALL(CopyTexSubImage(target, level, xoffset, 0, x, y, width, 1));
}
void glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                         GLsizei width, GLsizei height) {
  RASTRUM_GL_CALL(CopyTexSubImage(target, level, xoffset, yoffset, x, y, width, height));
}
void glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, void* pixels) {
  RASTRUM_GL_CALL(GetTexImage(target, level, format, type, pixels));
}

void glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  RASTRUM_GL_CALL(TexParameter(target, pname, param));
}
void glTexParameteri(GLenum target, GLenum pname, GLint param) {
  RASTRUM_GL_CALL(TexParameter(target, pname, direct(param)));
}
void glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  RASTRUM_GL_CALL(TexParameter(target, pname, params));
}
void glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  const Values values = from_ints(params, pname);
  RASTRUM_GL_CALL(TexParameter(target, pname, values.data()));
}
void glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  RASTRUM_GL_CALL(GetTexParameter(target, pname, params));
}
void glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  query_ints([&](Context& c, GLfloat* v) { c.GetTexParameter(target, pname, v); }, pname, params);
}
void glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat* params) {
  RASTRUM_GL_CALL(GetTexLevelParameter(target, level, pname, params));
}
void glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
  query_ints([&](Context& c, GLfloat* v) { c.GetTexLevelParameter(target, level, pname, v); },
             pname, params);
}

void glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  RASTRUM_GL_CALL(TexEnv(target, pname, param));
}
void glTexEnvi(GLenum target, GLenum pname, GLint param) {
  RASTRUM_GL_CALL(TexEnv(target, pname, direct(param)));
}
void glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  RASTRUM_GL_CALL(TexEnv(target, pname, params));
}
void glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  const Values values = from_ints(params, pname);
  RASTRUM_GL_CALL(TexEnv(target, pname, values.data()));
}
void glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
  RASTRUM_GL_CALL(GetTexEnv(target, pname, params));
}
void glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  query_ints([&](Context& c, GLfloat* v) { c.GetTexEnv(target, pname, v); }, pname, params);
}

void glTexGend(GLenum coord, GLenum pname, GLdouble param) {
  RASTRUM_GL_CALL(TexGen(coord, pname, param));
}
void glTexGenf(GLenum coord, GLenum pname, GLfloat param) {
  RASTRUM_GL_CALL(TexGen(coord, pname, GLdouble(param)));
}
void glTexGeni(GLenum coord, GLenum pname, GLint param) {
  RASTRUM_GL_CALL(TexGen(coord, pname, GLdouble(param)));
}
void glTexGendv(GLenum coord, GLenum pname, const GLdouble* params) {
  RASTRUM_GL_CALL(TexGen(coord, pname, params));
}
void glTexGenfv(GLenum coord, GLenum pname, const GLfloat* params) {
  std::array<GLdouble, 4> d{};
  const int count = pname == GL_TEXTURE_GEN_MODE ? 1 : 4;
  for (int k = 0; k < count; ++k)
    d[k] = params[k];
  RASTRUM_GL_CALL(TexGen(coord, pname, d.data()));
}
void glTexGeniv(GLenum coord, GLenum pname, const GLint* params) {
  std::array<GLdouble, 4> d{};
  const int count = pname == GL_TEXTURE_GEN_MODE ? 1 : 4;
  for (int k = 0; k < count; ++k)
    d[k] = params[k];
  RASTRUM_GL_CALL(TexGen(coord, pname, d.data()));
}
void glGetTexGendv(GLenum coord, GLenum pname, GLdouble* params) {
  RASTRUM_GL_CALL(GetTexGen(coord, pname, params));
}
void glGetTexGenfv(GLenum coord, GLenum pname, GLfloat* params) {
  Context* context = current_context();
  if (context == nullptr) return;
  std::array<GLdouble, 4> d;
  d.fill(std::numeric_limits<GLdouble>::quiet_NaN());
  context->GetTexGen(coord, pname, d.data());
  const int count = pname == GL_TEXTURE_GEN_MODE ? 1 : 4;
  if (std::isnan(d[0])) return;
  for (int k = 0; k < count; ++k)
    params[k] = GLfloat(d[k]);
}
void glGetTexGeniv(GLenum coord, GLenum pname, GLint* params) {
  Context* context = current_context();
  if (context == nullptr) return;
  std::array<GLdouble, 4> d;
  d.fill(std::numeric_limits<GLdouble>::quiet_NaN());
  context->GetTexGen(coord, pname, d.data());
  const int count = pname == GL_TEXTURE_GEN_MODE ? 1 : 4;
  if (std::isnan(d[0])) return;
  for (int k = 0; k < count; ++k)
    params[k] = round_to_int(d[k]);
}

void glGenTextures(GLsizei n, GLuint* textures) {
  RASTRUM_GL_CALL(GenTextures(n, textures));
}
void glDeleteTextures(GLsizei n, const GLuint* textures) {
  RASTRUM_GL_CALL(DeleteTextures(n, textures));
}
void glBindTexture(GLenum target, GLuint texture) {
  RASTRUM_GL_CALL(BindTexture(target, texture));
}
GLboolean glIsTexture(GLuint texture) {
  Context* context = current_context();
  return context != nullptr ? context->IsTexture(texture) : GLboolean(GL_FALSE);
}
void glPrioritizeTextures(GLsizei n, const GLuint* textures, const GLclampf* priorities) {
  RASTRUM_GL_CALL(PrioritizeTextures(n, textures, priorities));
}
GLboolean glAreTexturesResident(GLsizei n, const GLuint* textures, GLboolean* residences) {
  Context* context = current_context();
  return context != nullptr ? context->AreTexturesResident(n, textures, residences)
                            : GLboolean(GL_FALSE);
}

}  // extern "C"
