# GLU tests. Mesa's libGLU is the oracle; its symbols clash with ours, so it lives in two
# small reference programs that the tests run: one over a GL call recorder (the calls
# must match exactly) and one over OSMesa (the pictures must match per pixel).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_library(MESA_GLU_LIBRARY NAMES GLU REQUIRED)

add_executable(glu_reference_stream reference_stream.cpp quadric_case.cpp gl_recorder.cpp)
target_link_libraries(glu_reference_stream PRIVATE ${MESA_GLU_LIBRARY})
rastrum_warnings(glu_reference_stream)

add_executable(glu_reference_render reference_render.cpp quadric_case.cpp render_scene.cpp
               osmesa_context.cpp)
target_link_libraries(glu_reference_render PRIVATE ${MESA_GLU_LIBRARY} PkgConfig::OSMESA)
rastrum_warnings(glu_reference_render)

rastrum_test(glu_stream_tests SOURCES stream_test.cpp quadric_case.cpp gl_recorder.cpp
             LIBS rastrum_glu_objects)
target_compile_definitions(glu_stream_tests
  PRIVATE GLU_REFERENCE_STREAM="$<TARGET_FILE:glu_reference_stream>")
add_dependencies(glu_stream_tests glu_reference_stream)

rastrum_test(glu_tests SOURCES render_test.cpp matrix_test.cpp strings_test.cpp
             quadric_case.cpp render_scene.cpp osmesa_context.cpp
             LIBS rastrum_glu_objects PkgConfig::OSMESA gmpxx gmp)
target_compile_definitions(glu_tests
  PRIVATE GLU_REFERENCE_RENDER="$<TARGET_FILE:glu_reference_render>")
add_dependencies(glu_tests glu_reference_render)

# NURBS: the evaluator against independent oracles, the callback stream, and GL mode over
# the call recorder.
rastrum_test(glu_nurbs_tests SOURCES nurbs_test.cpp gl_recorder.cpp
             LIBS rastrum_glu_objects gmpxx gmp)
# The tessellator against its own oracles (winding numbers, exact areas and signs) and
# against Mesa's, which runs in a reference program (the regions must agree, not the
# triangles).
add_executable(glu_reference_tess reference_tess.cpp)
target_link_libraries(glu_reference_tess PRIVATE ${MESA_GLU_LIBRARY} PkgConfig::OSMESA)
rastrum_warnings(glu_reference_tess)

rastrum_test(glu_tess_tests SOURCES tess_test.cpp LIBS rastrum_glu_objects PkgConfig::OSMESA gmpxx gmp)
target_compile_definitions(glu_tess_tests
  PRIVATE GLU_REFERENCE_TESS="$<TARGET_FILE:glu_reference_tess>")
add_dependencies(glu_tess_tests glu_reference_tess)

# The same pictures through librastrum-glu.so over rastrum's own GL library.
if(TARGET rastrum_gl_shared)
  rastrum_test(glu_rastrum_gl_tests SOURCES rastrum_gl_test.cpp quadric_case.cpp render_scene.cpp
               rastrum_context.cpp LIBS rastrum_glu_shared rastrum_gl_image_compare)
  target_compile_definitions(glu_rastrum_gl_tests
    PRIVATE GLU_REFERENCE_RENDER="$<TARGET_FILE:glu_reference_render>")
  add_dependencies(glu_rastrum_gl_tests glu_reference_render)
  # Image scaling and mipmaps, read back through rastrum's GL.
  rastrum_test(glu_mipmap_tests SOURCES mipmap_test.cpp LIBS rastrum_glu_shared)
endif()
