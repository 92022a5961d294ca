# Installs the library into a scratch prefix and builds a tiny consumer against it, once
# with find_package(rastrum) and once with pkg-config.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DCXX=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600)

# The GL front end: installed headers, libraries and pkg-config files, used by C programs.
if(TARGET rastrum_gl_shared)
  find_program(RASTRUM_INSTALL_CC NAMES gcc cc REQUIRED)
  set(install_glut_program "")
  if(TARGET rastrum_glut_shared AND TARGET rastrum_glu_shared)
    set(install_glut_program ${PROJECT_SOURCE_DIR}/tests/glapi/programs/spinning_teapot.c)
  endif()
  # In the sanitizer build the consumers are built with the same sanitizers as the library.
  set(install_sanitize_flags "")
  if(RASTRUM_SANITIZE)
    set(install_sanitize_flags "-fsanitize=address,undefined")
  endif()
  add_test(NAME install_gl_consumer
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DSANITIZE_FLAGS=${install_sanitize_flags}
      -DCC=${RASTRUM_INSTALL_CC}
      -DGL_PROGRAM=${PROJECT_SOURCE_DIR}/tests/glapi/programs/c_api_check.c
      -DGLUT_PROGRAM=${install_glut_program}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/gl-work
      -P ${CMAKE_CURRENT_SOURCE_DIR}/install_gl_consumer.cmake)
  set_tests_properties(install_gl_consumer PROPERTIES TIMEOUT 600)
endif()
