// The gl* entry points for selection and feedback: each forwards to the current context.
#include <GL/gl.h>

#include "glapi/current_p.hpp"

using rastrum::gl::Context;
using rastrum::glapi::current_context;

extern "C" {

GLAPI GLint APIENTRY glRenderMode(GLenum mode) {
  Context* c = current_context();
  return c != nullptr ? c->RenderMode(mode) : 0;
}
GLAPI void APIENTRY glSelectBuffer(GLsizei size, GLuint* buffer) {
  RASTRUM_GL_CALL(SelectBuffer(size, buffer));
}
GLAPI void APIENTRY glFeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  RASTRUM_GL_CALL(FeedbackBuffer(size, type, buffer));
}
GLAPI void APIENTRY glInitNames(void) {
  RASTRUM_GL_CALL(InitNames());
}
GLAPI void APIENTRY glPushName(GLuint name) {
  RASTRUM_GL_CALL(PushName(name));
}
GLAPI void APIENTRY glPopName(void) {
  RASTRUM_GL_CALL(PopName());
}
GLAPI void APIENTRY glLoadName(GLuint name) {
  RASTRUM_GL_CALL(LoadName(name));
}
GLAPI void APIENTRY glPassThrough(GLfloat token) {
  RASTRUM_GL_CALL(PassThrough(token));
}

}  // extern "C"
