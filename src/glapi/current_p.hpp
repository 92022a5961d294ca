// The calling thread's current context, shared by the gl* entry points and the context API.
#pragma once

#include "rastrum/gl/context.hpp"

namespace rastrum::glapi {

// The Context behind the thread's current RastrumContext, or nullptr when none is current.
rastrum::gl::Context* current_context();

}  // namespace rastrum::glapi
