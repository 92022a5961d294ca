rastrum_test(render3d_tests SOURCES transform3d_test.cpp LIBS rastrum::render3d gmpxx gmp)
rastrum_test(render3d_lighting_tests SOURCES lighting_test.cpp LIBS rastrum::render3d)
rastrum_test(render3d_glm_tests SOURCES glm_test.cpp LIBS rastrum::render3d)
rastrum_test(render3d_mesh_tests SOURCES mesh_test.cpp LIBS rastrum::render3d)
target_compile_definitions(render3d_mesh_tests
  PRIVATE RASTRUM_MESH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
rastrum_test(render3d_pipeline_tests SOURCES pipeline_test.cpp LIBS rastrum::render3d)
# Against Mesa (OSMesa with llvmpipe and softpipe, see tests/support/CMakeLists.txt).
rastrum_test(render3d_mesa_tests SOURCES mesa_compare_test.cpp LIBS rastrum_mesa_reference)
# Fog, per-fragment operations and rasterization options, closed forms and against Mesa.
rastrum_test(render3d_fragment_tests SOURCES fragment_tests.cpp LIBS rastrum_mesa_reference)
rastrum_test(render3d_span_tests SOURCES span_kernel_test.cpp LIBS rastrum::render3d)
rastrum_test(render3d_smooth_coverage_tests SOURCES smooth_coverage_test.cpp LIBS rastrum::render3d)
rastrum_test(render3d_deferred_tests SOURCES deferred_test.cpp LIBS rastrum::render3d)
rastrum_test(render3d_worker_pool_tests SOURCES worker_pool_test.cpp LIBS rastrum::render3d)
rastrum_test(render3d_texture_tests SOURCES texture_test.cpp LIBS rastrum::render3d)
rastrum_test(render3d_stencil_tests SOURCES stencil_test.cpp LIBS rastrum::render3d)
rastrum_test(render3d_feedback_tests SOURCES feedback_test.cpp LIBS rastrum::render3d)
