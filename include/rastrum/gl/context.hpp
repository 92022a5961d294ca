// An OpenGL 1.x rendering context: GL's state machine over the render3d pipeline.
//
// This is the C++ face of rastrum's GL front end. Every method is one GL command (its
// name without the `gl` prefix) in one canonical parameter type; the C library
// (GL/gl.h, librastrum-gl) converts GL's many variants (glVertex3s, glColor4ub, ...) into
// these calls on the current context. Because nothing here is named `gl*`, a program
// can use a rastrum::gl::Context beside the system's OpenGL.
//
// Errors follow the GL specification: a bad call records an error (the first one is kept
// until GetError reads it) and changes nothing. Enum values are GL's own; take them from
// rastrum's GL/gl.h or from the system's, which agree.
//
// Drawing is deferred, as on a GPU: draws and clears are queued once set up, and the
// queue is rasterized tile by tile at Finish, Flush or when framebuffer() is called, so
// the framebuffer always shows every command issued before it was asked for.
#pragma once

#include <cstdint>
#include <memory>

#include "rastrum/core/result.hpp"
#include "rastrum/render3d/pipeline.hpp"

namespace rastrum::gl {

using GLenum = unsigned int;
using GLboolean = unsigned char;
using GLbitfield = unsigned int;
using GLbyte = signed char;
using GLshort = short;
using GLint = int;
using GLubyte = unsigned char;
using GLushort = unsigned short;
using GLuint = unsigned int;
using GLsizei = int;
using GLfloat = float;
using GLdouble = double;

class Context {
 public:
  // A context with an RGBA8 colour buffer and a 24-bit depth buffer of width x height.
  // Errors: a size outside 1..kMaxImageSide.
  static Result<std::unique_ptr<Context>> create(int width, int height);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // New buffer sizes; GL state is kept, the buffers' contents are cleared.
  Status resize(int width, int height);
  // Rasterizer threads (0: one per hardware thread); the output does not depend on it.
  Status set_threads(int threads);
  render3d::Framebuffer& framebuffer();
  const render3d::Framebuffer& framebuffer() const;

  // -- Errors and queries -------------------------------------------------------------
  GLenum GetError();
  const GLubyte* GetString(GLenum name);
  // glGet in each of GL's four types, with the specification's conversions.
  void GetBooleanv(GLenum pname, GLboolean* params);
  void GetIntegerv(GLenum pname, GLint* params);
  void GetFloatv(GLenum pname, GLfloat* params);
  void GetDoublev(GLenum pname, GLdouble* params);
  void GetPointerv(GLenum pname, void** params);
  void Hint(GLenum target, GLenum mode);
  void Finish();
  void Flush();

  // -- Capabilities ---------------------------------------------------------------------
  void Enable(GLenum cap);
  void Disable(GLenum cap);
  GLboolean IsEnabled(GLenum cap);
  void EnableClientState(GLenum array);
  void DisableClientState(GLenum array);

  // -- Immediate mode -------------------------------------------------------------------
  void Begin(GLenum mode);
  void End();
  void Vertex(GLfloat x, GLfloat y, GLfloat z, GLfloat w);
  void Normal(GLfloat x, GLfloat y, GLfloat z);
  // The C library maps integer colours to [0, 1] (or [-1, 1]) as GL specifies.
  void Color(GLfloat r, GLfloat g, GLfloat b, GLfloat a);
  void TexCoord(GLfloat s, GLfloat t, GLfloat r, GLfloat q);
  void EdgeFlag(GLboolean flag);
  void Rect(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2);
  void ArrayElement(GLint i);

  // -- Matrices ---------------------------------------------------------------------------
  void MatrixMode(GLenum mode);
  void LoadIdentity();
  void LoadMatrix(const GLdouble* m);  // column-major, as GL
  void MultMatrix(const GLdouble* m);
  void Translate(GLdouble x, GLdouble y, GLdouble z);
  void Rotate(GLdouble angle_degrees, GLdouble x, GLdouble y, GLdouble z);
  void Scale(GLdouble x, GLdouble y, GLdouble z);
  void Frustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble near_val,
               GLdouble far_val);
  void Ortho(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble near_val,
             GLdouble far_val);
  void PushMatrix();
  void PopMatrix();
  void Viewport(GLint x, GLint y, GLsizei width, GLsizei height);
  void DepthRange(GLdouble near_val, GLdouble far_val);
  void ClipPlane(GLenum plane, const GLdouble* equation);
  void GetClipPlane(GLenum plane, GLdouble* equation);

  // -- Lighting ---------------------------------------------------------------------------
  // `params` holds as many values as `pname` takes (1 for scalars, 3 for GL_SPOT_DIRECTION,
  // 4 for colours and positions). The scalar entry points (glLightf) go through
  // the `scalar` overloads, which reject vector parameters with GL_INVALID_ENUM.
  void Light(GLenum light, GLenum pname, const GLfloat* params);
  void Light(GLenum light, GLenum pname, GLfloat param);
  void GetLight(GLenum light, GLenum pname, GLfloat* params);
  void LightModel(GLenum pname, const GLfloat* params);
  void LightModel(GLenum pname, GLfloat param);
  void Material(GLenum face, GLenum pname, const GLfloat* params);
  void Material(GLenum face, GLenum pname, GLfloat param);
  void GetMaterial(GLenum face, GLenum pname, GLfloat* params);
  void ColorMaterial(GLenum face, GLenum mode);
  void ShadeModel(GLenum mode);

  // -- Rasterization and fragments ------------------------------------------------------
  void FrontFace(GLenum mode);
  void CullFace(GLenum mode);
  void PolygonMode(GLenum face, GLenum mode);
  void PolygonOffset(GLfloat factor, GLfloat units);
  void PolygonStipple(const GLubyte* mask);  // unpacked with the pixel-store state
  void GetPolygonStipple(GLubyte* mask);
  void LineStipple(GLint factor, GLushort pattern);
  void LineWidth(GLfloat width);
  void PointSize(GLfloat size);
  void DepthFunc(GLenum func);
  void DepthMask(GLboolean flag);
  void AlphaFunc(GLenum func, GLfloat ref);
  void BlendFunc(GLenum sfactor, GLenum dfactor);
  void BlendFuncSeparate(GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha, GLenum dst_alpha);
  void BlendEquation(GLenum mode);
  void BlendColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a);
  void LogicOp(GLenum opcode);
  void ColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a);
  void Scissor(GLint x, GLint y, GLsizei width, GLsizei height);
  // glFogf/glFogfv/glFogi: `params` holds 4 values for GL_FOG_COLOR, else 1 (GL_FOG_MODE as
  // the enum's value).
  void Fog(GLenum pname, const GLfloat* params);
  void Fog(GLenum pname, GLfloat param);
  void StencilFunc(GLenum func, GLint ref, GLuint mask);
  void StencilOp(GLenum fail, GLenum zfail, GLenum zpass);
  void StencilMask(GLuint mask);
  void ClearStencil(GLint s);
  void ClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a);
  void ClearDepth(GLdouble depth);
  void Clear(GLbitfield mask);
  void DrawBuffer(GLenum mode);
  void ReadBuffer(GLenum mode);

  // -- Raster position and bitmaps (GLUT's bitmap fonts) ----------------------------------
  void RasterPos(GLfloat x, GLfloat y, GLfloat z, GLfloat w);
  void Bitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove,
              GLfloat ymove, const GLubyte* bitmap);
  void PixelStore(GLenum pname, GLint param);
  // glWindowPos (GL 1.4): the raster position in window coordinates, z in [0, 1] mapped by
  // the depth range; the raster colour and texture coordinates are the current ones.
  void WindowPos(GLfloat x, GLfloat y, GLfloat z);

  // -- Pixel rectangles (GL 1.3 sections 3.6 and 4.3) ------------------------------------
  // Every format of GL 1.3 for an RGBA context (colour formats, GL_COLOR_INDEX through the
  // pixel maps, GL_DEPTH_COMPONENT, GL_STENCIL_INDEX) in every type, packed ones and
  // GL_BITMAP included. Only the part that can reach the framebuffer is read or written.
  void DrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const void* pixels);
  void ReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                  void* pixels);
  void CopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type);
  void PixelZoom(GLfloat xfactor, GLfloat yfactor);
  // glPixelTransferf and glPixelTransferi (booleans and integers as floats).
  void PixelTransfer(GLenum pname, GLfloat param);
  // Colour maps take values in [0, 1]; the C layer maps glPixelMapuiv/usv's integers.
  void PixelMap(GLenum map, GLsizei size, const GLfloat* values);
  void GetPixelMap(GLenum map, GLfloat* values);

  // -- Accumulation buffer (GL 1.3 section 4.2.4) ----------------------------------------
  void Accum(GLenum op, GLfloat value);
  void ClearAccum(GLfloat r, GLfloat g, GLfloat b, GLfloat a);

  // -- Textures ---------------------------------------------------------------------------
  // glTexImage1D (height 1) and glTexImage2D; widths and heights include the border.
  // Sizes need not be powers of two. Images are unpacked with the pixel-store state;
  // internal formats of more than 8 bits a component are stored with 8.
  void TexImage(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                GLint border, GLenum format, GLenum type, const void* pixels);
  void TexSubImage(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                   GLsizei height, GLenum format, GLenum type, const void* pixels);
  void CopyTexImage(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                    GLsizei width, GLsizei height, GLint border);
  void CopyTexSubImage(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                       GLsizei width, GLsizei height);
  void GetTexImage(GLenum target, GLint level, GLenum format, GLenum type, void* pixels);
  // `params` holds 4 values for GL_TEXTURE_BORDER_COLOR, else 1 (enums as their values).
  void TexParameter(GLenum target, GLenum pname, const GLfloat* params);
  void TexParameter(GLenum target, GLenum pname, GLfloat param);
  void GetTexParameter(GLenum target, GLenum pname, GLfloat* params);
  void GetTexLevelParameter(GLenum target, GLint level, GLenum pname, GLfloat* params);
  void TexEnv(GLenum target, GLenum pname, const GLfloat* params);  // 4 for the colour
  void TexEnv(GLenum target, GLenum pname, GLfloat param);
  void GetTexEnv(GLenum target, GLenum pname, GLfloat* params);
  void TexGen(GLenum coord, GLenum pname, const GLdouble* params);  // 4 for the planes
  void TexGen(GLenum coord, GLenum pname, GLdouble param);
  void GetTexGen(GLenum coord, GLenum pname, GLdouble* params);
  void GenTextures(GLsizei n, GLuint* textures);
  void DeleteTextures(GLsizei n, const GLuint* textures);
  void BindTexture(GLenum target, GLuint texture);
  GLboolean IsTexture(GLuint texture);
  void PrioritizeTextures(GLsizei n, const GLuint* textures, const GLfloat* priorities);
  GLboolean AreTexturesResident(GLsizei n, const GLuint* textures, GLboolean* residences);

  // -- Display lists ----------------------------------------------------------------------
  GLuint GenLists(GLsizei range);
  void NewList(GLuint list, GLenum mode);
  void EndList();
  void CallList(GLuint list);
  void CallLists(GLsizei n, GLenum type, const void* lists);
  void DeleteLists(GLuint list, GLsizei range);
  GLboolean IsList(GLuint list);
  void ListBase(GLuint base);

  // -- Vertex arrays ----------------------------------------------------------------------
  void VertexPointer(GLint size, GLenum type, GLsizei stride, const void* pointer);
  void NormalPointer(GLenum type, GLsizei stride, const void* pointer);
  void ColorPointer(GLint size, GLenum type, GLsizei stride, const void* pointer);
  void TexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* pointer);
  void EdgeFlagPointer(GLsizei stride, const void* pointer);
  void IndexPointer(GLenum type, GLsizei stride, const void* pointer);
  void InterleavedArrays(GLenum format, GLsizei stride, const void* pointer);
  void DrawArrays(GLenum mode, GLint first, GLsizei count);
  void DrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices);

  // -- Evaluators ---------------------------------------------------------------------------
  // GL 1.5 section 5.1. Control points are read with the strides given (counted in values)
  // and copied; float points and domains are widened to double exactly. The enables are
  // Enable(GL_MAP1_VERTEX_3) and the like, and Enable(GL_AUTO_NORMAL).
  void Map1(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order,
            const GLfloat* points);
  void Map1(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order,
            const GLdouble* points);
  void Map2(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1,
            GLdouble v2, GLint vstride, GLint vorder, const GLfloat* points);
  void Map2(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1,
            GLdouble v2, GLint vstride, GLint vorder, const GLdouble* points);
  // GL_COEFF (two-dimensional points with the u index varying fastest), GL_ORDER or
  // GL_DOMAIN; integers are rounded to the nearest.
  void GetMap(GLenum target, GLenum query, GLdouble* v);
  void GetMap(GLenum target, GLenum query, GLfloat* v);
  void GetMap(GLenum target, GLenum query, GLint* v);
  void EvalCoord1(GLdouble u);
  void EvalCoord2(GLdouble u, GLdouble v);
  void MapGrid1(GLint un, GLdouble u1, GLdouble u2);
  void MapGrid2(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2);
  void EvalMesh1(GLenum mode, GLint i1, GLint i2);
  void EvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2);
  void EvalPoint1(GLint i);
  void EvalPoint2(GLint i, GLint j);

  // -- Selection and feedback (GL 1.3 sections 5.2 and 5.3) --------------------------------
  // RenderMode returns, on leaving GL_SELECT, the hit records written and on leaving
  // GL_FEEDBACK the values written; -1 when the buffer overflowed, 0 on leaving GL_RENDER.
  GLint RenderMode(GLenum mode);
  void SelectBuffer(GLsizei size, GLuint* buffer);
  void FeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer);
  void InitNames();
  void PushName(GLuint name);
  void PopName();
  void LoadName(GLuint name);
  void PassThrough(GLfloat token);

  // -- Attribute stacks -------------------------------------------------------------------
  void PushAttrib(GLbitfield mask);
  void PopAttrib();
  void PushClientAttrib(GLbitfield mask);
  void PopClientAttrib();

  struct State;  // everything above, private to the implementation

 private:
  Context();
  std::unique_ptr<State> state_;
};

}  // namespace rastrum::gl
