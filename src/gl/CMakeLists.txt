# The OpenGL 1.x state machine over render3d. Its sources use GL's enum values from the
# project's own GL/gl.h (include/rastrum-gl), which never reaches its public headers.
rastrum_module(gl
  SOURCES
    context.cpp
    context_state.cpp
    context_stencil.cpp
    context_lists.cpp
    context_query.cpp
    context_eval.cpp
    context_texture.cpp
    context_select.cpp
    context_pixels.cpp
    context_accum.cpp
    pixels.cpp
  DEPS rastrum_render3d)
target_include_directories(rastrum_gl PRIVATE ${PROJECT_SOURCE_DIR}/include/rastrum-gl)
