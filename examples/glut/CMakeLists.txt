# GLUT programs written as for any GLUT: they run offscreen and write their frames where
# RASTRUM_GLUT_OUTPUT says (docs/glut.md). They link rastrum's GLUT over rastrum's GL when
# that is part of the build, else the reference build over Mesa.
if(TARGET rastrum_glut_shared)
  set(glut_library rastrum_glut_shared)
elseif(TARGET rastrum_glut_osmesa)
  set(glut_library rastrum_glut_osmesa)
else()
  return()
endif()
enable_language(C)
foreach(program teapot text shapes)
  add_executable(example_glut_${program} ${program}.c)
  target_link_libraries(example_glut_${program} PRIVATE ${glut_library})
  target_compile_options(example_glut_${program} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endforeach()
if(RASTRUM_BUILD_TESTS AND NOT RASTRUM_FUZZ)
  add_test(NAME example_glut_teapot COMMAND example_glut_teapot
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(example_glut_teapot PROPERTIES
    ENVIRONMENT "RASTRUM_GLUT_FRAMES=30;RASTRUM_GLUT_WRITE=0,29;RASTRUM_GLUT_OUTPUT=teapot-%02d.png")
  add_test(NAME example_glut_text COMMAND example_glut_text
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(example_glut_text PROPERTIES
    ENVIRONMENT "RASTRUM_GLUT_FRAMES=3;RASTRUM_GLUT_WRITE=last;RASTRUM_GLUT_EVENTS=frame 1 key x;RASTRUM_GLUT_OUTPUT=text-%d.png")
  add_test(NAME example_glut_shapes COMMAND example_glut_shapes
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(example_glut_shapes PROPERTIES
    ENVIRONMENT "RASTRUM_GLUT_OUTPUT=shapes-%d.png")
endif()
