# The GL state machine; GL's enum values come from the project's GL/gl.h.
rastrum_test(gl_context_tests SOURCES context_test.cpp eval_test.cpp texture_context_test.cpp
             pixels_test.cpp LIBS rastrum::gl gmpxx gmp)
target_include_directories(gl_context_tests PRIVATE ${PROJECT_SOURCE_DIR}/include/rastrum-gl)
rastrum_test(gl_select_tests SOURCES select_test.cpp LIBS rastrum::gl)
target_include_directories(gl_select_tests PRIVATE ${PROJECT_SOURCE_DIR}/include/rastrum-gl)
