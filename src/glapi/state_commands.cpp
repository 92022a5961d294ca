// The gl* entry points for state, matrices, lighting, fog, queries, display lists and
// vertex arrays: each forwards to the current context, converting integer and double
// forms to the one the Context takes.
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

// How many values a vector parameter holds; a name the Context rejects gets 1, so that only
// params[0] is read before the error is recorded.
int light_value_count(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION:
      return 4;
    case GL_SPOT_DIRECTION:
      return 3;
    default:
      return 1;
  }
}

int material_value_count(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
      return 4;
    case GL_COLOR_INDEXES:
      return 3;
    default:
      return 1;
  }
}

// Parameters that are colours: integers map linearly to [-1, 1] (GL 1.5, section 2.14.1).
bool is_light_colour(GLenum pname) {
  return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
}
bool is_material_colour(GLenum pname) {
  return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR ||
         pname == GL_EMISSION || pname == GL_AMBIENT_AND_DIFFUSE;
}

using Values = std::array<GLfloat, 4>;

// Integer vector parameters in the Context's float form.
Values from_ints(const GLint* params, int count, bool colour) {
  Values values{};
  for (int k = 0; k < count; ++k)
    values[k] = colour ? color_component(params[k]) : direct(params[k]);
  return values;
}

// Float results back as integers; `filled` false when the Context wrote nothing (an error),
// in which case `params` is left alone as GL requires.
constexpr GLfloat kUnwritten = std::numeric_limits<GLfloat>::quiet_NaN();

Values unwritten() {
  Values values;
  values.fill(kUnwritten);
  return values;
}

bool written(const Values& values, int count) {
  for (int k = 0; k < count; ++k)
    if (!std::isnan(values[k])) return true;
  return false;
}

void to_ints(const Values& values, int count, bool colour, GLint* params) {
  for (int k = 0; k < count; ++k)
    params[k] = colour ? color_to_int(values[k]) : round_to_int(values[k]);
}

std::array<GLdouble, 16> to_doubles(const GLfloat* m) {
  std::array<GLdouble, 16> d{};
  for (int k = 0; k < 16; ++k)
    d[k] = m[k];
  return d;
}

// glPixelStore's boolean parameters: any non-zero float is true.
bool is_pixel_store_boolean(GLenum pname) {
  return pname == GL_PACK_SWAP_BYTES || pname == GL_PACK_LSB_FIRST ||
         pname == GL_UNPACK_SWAP_BYTES || pname == GL_UNPACK_LSB_FIRST;
}

}  // namespace

extern "C" {

// -- Errors and queries ---------------------------------------------------------------------

GLenum glGetError(void) {
  Context* context = current_context();
  return context != nullptr ? context->GetError() : GLenum{GL_NO_ERROR};
}
const GLubyte* glGetString(GLenum name) {
  Context* context = current_context();
  return context != nullptr ? context->GetString(name) : nullptr;
}
void glGetBooleanv(GLenum pname, GLboolean* data) {
  RASTRUM_GL_CALL(GetBooleanv(pname, data));
}
void glGetIntegerv(GLenum pname, GLint* data) {
  RASTRUM_GL_CALL(GetIntegerv(pname, data));
}
void glGetFloatv(GLenum pname, GLfloat* data) {
  RASTRUM_GL_CALL(GetFloatv(pname, data));
}
void glGetDoublev(GLenum pname, GLdouble* data) {
  RASTRUM_GL_CALL(GetDoublev(pname, data));
}
void glGetPointerv(GLenum pname, void** params) {
  RASTRUM_GL_CALL(GetPointerv(pname, params));
}
void glHint(GLenum target, GLenum mode) {
  RASTRUM_GL_CALL(Hint(target, mode));
}
void glFinish(void) {
  RASTRUM_GL_CALL(Finish());
}
void glFlush(void) {
  RASTRUM_GL_CALL(Flush());
}

// -- Capabilities ---------------------------------------------------------------------------

void glEnable(GLenum cap) {
  RASTRUM_GL_CALL(Enable(cap));
}
void glDisable(GLenum cap) {
  RASTRUM_GL_CALL(Disable(cap));
}
GLboolean glIsEnabled(GLenum cap) {
  Context* context = current_context();
  return context != nullptr ? context->IsEnabled(cap) : GLboolean{GL_FALSE};
}
void glEnableClientState(GLenum array) {
  RASTRUM_GL_CALL(EnableClientState(array));
}
void glDisableClientState(GLenum array) {
  RASTRUM_GL_CALL(DisableClientState(array));
}

// -- Immediate mode -------------------------------------------------------------------------

void glBegin(GLenum mode) {
  RASTRUM_GL_CALL(Begin(mode));
}
void glEnd(void) {
  RASTRUM_GL_CALL(End());
}
void glArrayElement(GLint i) {
  RASTRUM_GL_CALL(ArrayElement(i));
}

// -- Matrices -------------------------------------------------------------------------------

void glMatrixMode(GLenum mode) {
  RASTRUM_GL_CALL(MatrixMode(mode));
}
void glLoadIdentity(void) {
  RASTRUM_GL_CALL(LoadIdentity());
}
void glLoadMatrixd(const GLdouble* m) {
  RASTRUM_GL_CALL(LoadMatrix(m));
}
void glLoadMatrixf(const GLfloat* m) {
  RASTRUM_GL_CALL(LoadMatrix(to_doubles(m).data()));
}
void glMultMatrixd(const GLdouble* m) {
  RASTRUM_GL_CALL(MultMatrix(m));
}
void glMultMatrixf(const GLfloat* m) {
  RASTRUM_GL_CALL(MultMatrix(to_doubles(m).data()));
}
void glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  RASTRUM_GL_CALL(Translate(x, y, z));
}
void glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  RASTRUM_GL_CALL(Translate(x, y, z));
}
void glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
  RASTRUM_GL_CALL(Rotate(angle, x, y, z));
}
void glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
  RASTRUM_GL_CALL(Rotate(angle, x, y, z));
}
void glScaled(GLdouble x, GLdouble y, GLdouble z) {
  RASTRUM_GL_CALL(Scale(x, y, z));
}
void glScalef(GLfloat x, GLfloat y, GLfloat z) {
  RASTRUM_GL_CALL(Scale(x, y, z));
}
void glFrustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble zNear,
               GLdouble zFar) {
  RASTRUM_GL_CALL(Frustum(left, right, bottom, top, zNear, zFar));
}
void glOrtho(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble zNear,
             GLdouble zFar) {
  RASTRUM_GL_CALL(Ortho(left, right, bottom, top, zNear, zFar));
}
void glPushMatrix(void) {
  RASTRUM_GL_CALL(PushMatrix());
}
void glPopMatrix(void) {
  RASTRUM_GL_CALL(PopMatrix());
}
void glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  RASTRUM_GL_CALL(Viewport(x, y, width, height));
}
void glDepthRange(GLclampd n, GLclampd f) {
  RASTRUM_GL_CALL(DepthRange(n, f));
}
void glClipPlane(GLenum plane, const GLdouble* equation) {
  RASTRUM_GL_CALL(ClipPlane(plane, equation));
}
void glGetClipPlane(GLenum plane, GLdouble* equation) {
  RASTRUM_GL_CALL(GetClipPlane(plane, equation));
}

// -- Lighting -------------------------------------------------------------------------------

void glLightf(GLenum light, GLenum pname, GLfloat param) {
  RASTRUM_GL_CALL(Light(light, pname, param));
}
void glLighti(GLenum light, GLenum pname, GLint param) {
  RASTRUM_GL_CALL(Light(light, pname, direct(param)));
}
void glLightfv(GLenum light, GLenum pname, const GLfloat* params) {
  RASTRUM_GL_CALL(Light(light, pname, params));
}
void glLightiv(GLenum light, GLenum pname, const GLint* params) {
  const Values values = from_ints(params, light_value_count(pname), is_light_colour(pname));
  RASTRUM_GL_CALL(Light(light, pname, values.data()));
}
void glGetLightfv(GLenum light, GLenum pname, GLfloat* params) {
  RASTRUM_GL_CALL(GetLight(light, pname, params));
}
void glGetLightiv(GLenum light, GLenum pname, GLint* params) {
  Context* context = current_context();
  if (context == nullptr) return;
  Values values = unwritten();
  context->GetLight(light, pname, values.data());
  const int count = light_value_count(pname);
  if (written(values, count)) to_ints(values, count, is_light_colour(pname), params);
}

void glLightModelf(GLenum pname, GLfloat param) {
  RASTRUM_GL_CALL(LightModel(pname, param));
}
void glLightModeli(GLenum pname, GLint param) {
  RASTRUM_GL_CALL(LightModel(pname, direct(param)));
}
void glLightModelfv(GLenum pname, const GLfloat* params) {
  RASTRUM_GL_CALL(LightModel(pname, params));
}
void glLightModeliv(GLenum pname, const GLint* params) {
  const bool colour = pname == GL_LIGHT_MODEL_AMBIENT;
  const Values values = from_ints(params, colour ? 4 : 1, colour);
  RASTRUM_GL_CALL(LightModel(pname, values.data()));
}

void glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  RASTRUM_GL_CALL(Material(face, pname, param));
}
void glMateriali(GLenum face, GLenum pname, GLint param) {
  RASTRUM_GL_CALL(Material(face, pname, direct(param)));
}
void glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  RASTRUM_GL_CALL(Material(face, pname, params));
}
void glMaterialiv(GLenum face, GLenum pname, const GLint* params) {
  const Values values = from_ints(params, material_value_count(pname), is_material_colour(pname));
  RASTRUM_GL_CALL(Material(face, pname, values.data()));
}
void glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  RASTRUM_GL_CALL(GetMaterial(face, pname, params));
}
void glGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
  Context* context = current_context();
  if (context == nullptr) return;
  Values values = unwritten();
  context->GetMaterial(face, pname, values.data());
  const int count = material_value_count(pname);
  if (written(values, count)) to_ints(values, count, is_material_colour(pname), params);
}
void glColorMaterial(GLenum face, GLenum mode) {
  RASTRUM_GL_CALL(ColorMaterial(face, mode));
}
void glShadeModel(GLenum mode) {
  RASTRUM_GL_CALL(ShadeModel(mode));
}

// -- Rasterization and fragments ------------------------------------------------------------

void glFrontFace(GLenum mode) {
  RASTRUM_GL_CALL(FrontFace(mode));
}
void glCullFace(GLenum mode) {
  RASTRUM_GL_CALL(CullFace(mode));
}
void glPolygonMode(GLenum face, GLenum mode) {
  RASTRUM_GL_CALL(PolygonMode(face, mode));
}
void glPolygonOffset(GLfloat factor, GLfloat units) {
  RASTRUM_GL_CALL(PolygonOffset(factor, units));
}
void glPolygonStipple(const GLubyte* mask) {
  RASTRUM_GL_CALL(PolygonStipple(mask));
}
void glGetPolygonStipple(GLubyte* mask) {
  RASTRUM_GL_CALL(GetPolygonStipple(mask));
}
void glLineStipple(GLint factor, GLushort pattern) {
  RASTRUM_GL_CALL(LineStipple(factor, pattern));
}
void glLineWidth(GLfloat width) {
  RASTRUM_GL_CALL(LineWidth(width));
}
void glPointSize(GLfloat size) {
  RASTRUM_GL_CALL(PointSize(size));
}
void glDepthFunc(GLenum func) {
  RASTRUM_GL_CALL(DepthFunc(func));
}
void glDepthMask(GLboolean flag) {
  RASTRUM_GL_CALL(DepthMask(flag));
}
void glAlphaFunc(GLenum func, GLclampf ref) {
  RASTRUM_GL_CALL(AlphaFunc(func, ref));
}
void glBlendFunc(GLenum sfactor, GLenum dfactor) {
  RASTRUM_GL_CALL(BlendFunc(sfactor, dfactor));
}
void glBlendFuncSeparate(GLenum sfactorRGB, GLenum dfactorRGB, GLenum sfactorAlpha,
                         GLenum dfactorAlpha) {
  RASTRUM_GL_CALL(BlendFuncSeparate(sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha));
}
void glBlendEquation(GLenum mode) {
  RASTRUM_GL_CALL(BlendEquation(mode));
}
void glBlendColor(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  RASTRUM_GL_CALL(BlendColor(red, green, blue, alpha));
}
void glLogicOp(GLenum opcode) {
  RASTRUM_GL_CALL(LogicOp(opcode));
}
void glColorMask(GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha) {
  RASTRUM_GL_CALL(ColorMask(red, green, blue, alpha));
}
void glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  RASTRUM_GL_CALL(Scissor(x, y, width, height));
}

void glFogf(GLenum pname, GLfloat param) {
  RASTRUM_GL_CALL(Fog(pname, param));
}
void glFogi(GLenum pname, GLint param) {
  RASTRUM_GL_CALL(Fog(pname, direct(param)));
}
void glFogfv(GLenum pname, const GLfloat* params) {
  RASTRUM_GL_CALL(Fog(pname, params));
}
void glFogiv(GLenum pname, const GLint* params) {
  const bool colour = pname == GL_FOG_COLOR;
  const Values values = from_ints(params, colour ? 4 : 1, colour);
  RASTRUM_GL_CALL(Fog(pname, values.data()));
}

void glClearColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha) {
  RASTRUM_GL_CALL(ClearColor(red, green, blue, alpha));
}
void glStencilFunc(GLenum func, GLint ref, GLuint mask) {
  RASTRUM_GL_CALL(StencilFunc(func, ref, mask));
}
void glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  RASTRUM_GL_CALL(StencilOp(fail, zfail, zpass));
}
void glStencilMask(GLuint mask) {
  RASTRUM_GL_CALL(StencilMask(mask));
}
void glClearStencil(GLint s) {
  RASTRUM_GL_CALL(ClearStencil(s));
}
void glClearDepth(GLclampd depth) {
  RASTRUM_GL_CALL(ClearDepth(depth));
}
void glClear(GLbitfield mask) {
  RASTRUM_GL_CALL(Clear(mask));
}
void glDrawBuffer(GLenum buf) {
  RASTRUM_GL_CALL(DrawBuffer(buf));
}
void glReadBuffer(GLenum src) {
  RASTRUM_GL_CALL(ReadBuffer(src));
}

// -- Raster position and bitmaps ------------------------------------------------------------

void glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove,
              GLfloat ymove, const GLubyte* bitmap) {
  RASTRUM_GL_CALL(Bitmap(width, height, xorig, yorig, xmove, ymove, bitmap));
}
void glPixelStorei(GLenum pname, GLint param) {
  RASTRUM_GL_CALL(PixelStore(pname, param));
}
// Float values: booleans are true when non-zero, integers are rounded (GL 1.5, 3.6.1).
void glPixelStoref(GLenum pname, GLfloat param) {
  const GLint value = is_pixel_store_boolean(pname) ? GLint{param != 0.0f} : round_to_int(param);
  RASTRUM_GL_CALL(PixelStore(pname, value));
}

// -- Display lists --------------------------------------------------------------------------

GLuint glGenLists(GLsizei range) {
  Context* context = current_context();
  return context != nullptr ? context->GenLists(range) : 0u;
}
void glNewList(GLuint list, GLenum mode) {
  RASTRUM_GL_CALL(NewList(list, mode));
}
void glEndList(void) {
  RASTRUM_GL_CALL(EndList());
}
void glCallList(GLuint list) {
  RASTRUM_GL_CALL(CallList(list));
}
void glCallLists(GLsizei n, GLenum type, const void* lists) {
  RASTRUM_GL_CALL(CallLists(n, type, lists));
}
void glDeleteLists(GLuint list, GLsizei range) {
  RASTRUM_GL_CALL(DeleteLists(list, range));
}
GLboolean glIsList(GLuint list) {
  Context* context = current_context();
  return context != nullptr ? context->IsList(list) : GLboolean{GL_FALSE};
}
void glListBase(GLuint base) {
  RASTRUM_GL_CALL(ListBase(base));
}

// -- Vertex arrays --------------------------------------------------------------------------

void glVertexPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  RASTRUM_GL_CALL(VertexPointer(size, type, stride, pointer));
}
void glNormalPointer(GLenum type, GLsizei stride, const void* pointer) {
  RASTRUM_GL_CALL(NormalPointer(type, stride, pointer));
}
void glColorPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  RASTRUM_GL_CALL(ColorPointer(size, type, stride, pointer));
}
void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  RASTRUM_GL_CALL(TexCoordPointer(size, type, stride, pointer));
}
void glEdgeFlagPointer(GLsizei stride, const void* pointer) {
  RASTRUM_GL_CALL(EdgeFlagPointer(stride, pointer));
}
void glIndexPointer(GLenum type, GLsizei stride, const void* pointer) {
  RASTRUM_GL_CALL(IndexPointer(type, stride, pointer));
}
void glInterleavedArrays(GLenum format, GLsizei stride, const void* pointer) {
  RASTRUM_GL_CALL(InterleavedArrays(format, stride, pointer));
}
void glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  RASTRUM_GL_CALL(DrawArrays(mode, first, count));
}
void glDrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
  RASTRUM_GL_CALL(DrawElements(mode, count, type, indices));
}

// -- Attribute stacks -----------------------------------------------------------------------

void glPushAttrib(GLbitfield mask) {
  RASTRUM_GL_CALL(PushAttrib(mask));
}
void glPopAttrib(void) {
  RASTRUM_GL_CALL(PopAttrib());
}
void glPushClientAttrib(GLbitfield mask) {
  RASTRUM_GL_CALL(PushClientAttrib(mask));
}
void glPopClientAttrib(void) {
  RASTRUM_GL_CALL(PopClientAttrib());
}

}  // extern "C"
