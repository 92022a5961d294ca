// The calling thread's current context, shared by the gl* entry points and the context API.
#pragma once

#include "rastrum/gl/context.hpp"

namespace rastrum::glapi {

// The Context behind the thread's current RastrumContext, or nullptr when none is current.
rastrum::gl::Context* current_context();

}  // namespace rastrum::glapi

// Runs `expr` (a Context method call) on the current context, if there is one: every gl*
// entry point without a return value forwards this way.
#define RASTRUM_GL_CALL(expr)                                                                   \
  do {                                                                                          \
    if (rastrum::gl::Context* gl_context = rastrum::glapi::current_context()) gl_context->expr; \
  } while (0)
