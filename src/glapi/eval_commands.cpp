// The evaluators' gl* entry points (GL 1.5 section 5.1). Floats widen to the Context's
// doubles exactly; the pointer forms read one or two domain values.
#include <GL/gl.h>

#include "glapi/current_p.hpp"

using rastrum::gl::Context;
using rastrum::glapi::current_context;

void glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order,
             const GLfloat* points) {
  RASTRUM_GL_CALL(Map1(target, u1, u2, stride, order, points));
}
void glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order,
             const GLdouble* points) {
  RASTRUM_GL_CALL(Map1(target, u1, u2, stride, order, points));
}
void glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1,
             GLfloat v2, GLint vstride, GLint vorder, const GLfloat* points) {
  RASTRUM_GL_CALL(Map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points));
}
void glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1,
             GLdouble v2, GLint vstride, GLint vorder, const GLdouble* points) {
  RASTRUM_GL_CALL(Map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points));
}

void glGetMapdv(GLenum target, GLenum query, GLdouble* v) {
  RASTRUM_GL_CALL(GetMap(target, query, v));
}
void glGetMapfv(GLenum target, GLenum query, GLfloat* v) {
  RASTRUM_GL_CALL(GetMap(target, query, v));
}
void glGetMapiv(GLenum target, GLenum query, GLint* v) {
  RASTRUM_GL_CALL(GetMap(target, query, v));
}

void glEvalCoord1f(GLfloat u) {
  RASTRUM_GL_CALL(EvalCoord1(u));
}
void glEvalCoord1d(GLdouble u) {
  RASTRUM_GL_CALL(EvalCoord1(u));
}
void glEvalCoord1fv(const GLfloat* u) {
  RASTRUM_GL_CALL(EvalCoord1(u[0]));
}
void glEvalCoord1dv(const GLdouble* u) {
  RASTRUM_GL_CALL(EvalCoord1(u[0]));
}
void glEvalCoord2f(GLfloat u, GLfloat v) {
  RASTRUM_GL_CALL(EvalCoord2(u, v));
}
void glEvalCoord2d(GLdouble u, GLdouble v) {
  RASTRUM_GL_CALL(EvalCoord2(u, v));
}
void glEvalCoord2fv(const GLfloat* u) {
  RASTRUM_GL_CALL(EvalCoord2(u[0], u[1]));
}
void glEvalCoord2dv(const GLdouble* u) {
  RASTRUM_GL_CALL(EvalCoord2(u[0], u[1]));
}

void glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) {
  RASTRUM_GL_CALL(MapGrid1(un, u1, u2));
}
void glMapGrid1d(GLint un, GLdouble u1, GLdouble u2) {
  RASTRUM_GL_CALL(MapGrid1(un, u1, u2));
}
void glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  RASTRUM_GL_CALL(MapGrid2(un, u1, u2, vn, v1, v2));
}
void glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2) {
  RASTRUM_GL_CALL(MapGrid2(un, u1, u2, vn, v1, v2));
}

void glEvalMesh1(GLenum mode, GLint i1, GLint i2) {
  RASTRUM_GL_CALL(EvalMesh1(mode, i1, i2));
}
void glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  RASTRUM_GL_CALL(EvalMesh2(mode, i1, i2, j1, j2));
}
void glEvalPoint1(GLint i) {
  RASTRUM_GL_CALL(EvalPoint1(i));
}
void glEvalPoint2(GLint i, GLint j) {
  RASTRUM_GL_CALL(EvalPoint2(i, j));
}
