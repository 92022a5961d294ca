# The C library librastrum-gl: conversions of every variant, the context API, the exported
# names, and a C99 program built against the headers.
if(NOT TARGET rastrum_gl_shared)
  return()
endif()

rastrum_test(glapi_tests
  SOURCES conversion_test.cpp entry_points_test.cpp context_api_test.cpp exports_test.cpp
          eval_entry_points_test.cpp select_entry_points_test.cpp pixel_entry_points_test.cpp
  LIBS rastrum_gl_shared gmpxx gmp Threads::Threads)
target_compile_definitions(glapi_tests PRIVATE
  RASTRUM_NM="${CMAKE_NM}"
  RASTRUM_GL_LIBRARY="$<TARGET_FILE:rastrum_gl_shared>"
  RASTRUM_GL_HEADER="${PROJECT_SOURCE_DIR}/include/rastrum-gl/GL/gl.h"
  RASTRUM_CONTEXT_HEADER="${PROJECT_SOURCE_DIR}/include/rastrum-gl/GL/rastrum.h"
  RASTRUM_LEGACY_GL_DOC="${PROJECT_SOURCE_DIR}/docs/legacy-gl.md")

find_program(RASTRUM_GCC NAMES gcc cc REQUIRED)
# In the sanitizer build the C program is built with the same sanitizers as the library.
set(RASTRUM_C_SANITIZE_FLAGS "")
if(RASTRUM_SANITIZE)
  set(RASTRUM_C_SANITIZE_FLAGS "-fsanitize=address,undefined")
endif()
add_test(NAME glapi_c99_program
  COMMAND ${CMAKE_COMMAND}
    -DCC=${RASTRUM_GCC}
    -DSANITIZE_FLAGS=${RASTRUM_C_SANITIZE_FLAGS}
    -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/programs/c_api_check.c
    -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include/rastrum-gl
    -DLIBRARY_DIR=$<TARGET_FILE_DIR:rastrum_gl_shared>
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/c99
    -P ${CMAKE_CURRENT_SOURCE_DIR}/build_and_run_c.cmake)
